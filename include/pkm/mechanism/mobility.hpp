#pragma once
/// \file The mobility check of a generic machine and the task-coordinate check (src/mechanism/mobility.cpp).
#include <string>
#include <vector>

#include "pkm/mechanism/model.hpp"
#include "pkm/mechanism/pose.hpp"
#include "pkm/stiffness/limb.hpp"

namespace pkm::mechanism {

/// The mobility check of the format: 6 - rank(all constraint wrenches at home) must equal the
/// number of parallel task coordinates and of actuated joints.
struct Mobility {
  int constraint_rank = 0;  ///< rank of all limbs' constraint wrenches at home
  int mobility = 0;         ///< 6 - constraint_rank
  int task = 0;             ///< parallel-part task coordinates
  int actuators = 0;        ///< actuated limb joints
  bool ok() const { return mobility == task && mobility == actuators; }
};
Mobility mobility(const Machine& m);

/// The task coordinates must parametrise the motion the limbs allow at home: the counts of the
/// mobility check can agree while a task coordinate is one the limbs fix (a Tricept-like machine
/// with task [x, y, z, a, c] whose central leg blocks c). `d` is the home configuration and
/// `limbs` its stiffness_limbs() (limbs.hpp); the test is the rank (SVD, relative 1e-8) of the
/// task coordinates' rates over the platform twists the limbs leave free, in coordinates scaled
/// by the machine's size (so a machine scaled by s reads as the same machine). Throws InvalidInput
/// naming the coordinates, prefixed with `what` (the machine's origin); no test when the angles
/// are degenerate at home or the counts differ (the mobility check reports those).
void check_task_coordinates(const Machine& m, const PoseData& d, const std::vector<stiffness::Limb>& limbs,
                            const std::string& what);

}  // namespace pkm::mechanism
