#pragma once
/// \file The limbs of a generic machine as the stiffness engine sees them (src/mechanism/
/// limbs.cpp): the step from a closed pose to stiffness::evaluate().
#include <vector>

#include "pkm/mechanism/model.hpp"
#include "pkm/mechanism/pose.hpp"
#include "pkm/stiffness/limb.hpp"

namespace pkm::mechanism {

/// The limbs as the stiffness engine sees them at the current configuration: wrench basis
/// about O (the actuation wrench first, scaled so its reciprocal product with the actuated
/// joint's unit twist is 1, so its magnitude is the actuator force in N or torque in N*mm;
/// then the constraint wrenches, each scaled to a unit force, or a unit couple when it has no
/// force), the segments at the current configuration, the passive freedoms at each end (for the
/// FE model) and the actuator spring. Throws PoseError (singular) when a wrench system loses
/// rank against home, and InvalidInput when a limb's compliance is singular by construction.
/// Call stiffness::evaluate() with them at reference_point() (chain.hpp).
std::vector<stiffness::Limb> stiffness_limbs(const Machine& m, const PoseData& d);

}  // namespace pkm::mechanism
