#pragma once
/// \file The mobility check of a generic machine (src/mechanism/mobility.cpp).
#include "pkm/mechanism/model.hpp"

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

}  // namespace pkm::mechanism
