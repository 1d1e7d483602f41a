#pragma once
/// \file Inverse kinematics of the 2-UPR-PRU (seed 000, eqs. 1-3).
#include "pkm/core/error.hpp"
#include "pkm/machines/upr_pru/model.hpp"
#include "pkm/spatial/types.hpp"

namespace pkm::machines::upr_pru {

/// Task coordinates p = [beta gamma z_o]: rotation about y (rad), rotation about u (rad),
/// height of o along z (mm).
struct Pose {
  double beta = 0;
  double gamma = 0;
  double z = 400;
};

/// Per-pose kinematic data (world frame O-xyz, mm).
struct Kinematics {
  PoseStatus status = PoseStatus::ok;
  double q[3] = {0, 0, 0};  ///< actuator displacements |B1A1|, |B2A2|, |OB3| (mm), eq. 3
  Vec3 o;                   ///< platform origin, with the parasitic x_o = z_o tan(beta)
  Mat3 R;                   ///< platform rotation R_y(beta) R_u(gamma), eq. 1
  Vec3 A[3];                ///< platform joint centres
  Vec3 B[3];                ///< base joint centres (B3 = [-q3 0 0])
};

/// Inverse kinematics; status `unreachable` when the PRU link cannot reach
/// (l <= |z_o + l3 sin(beta)|) or |beta| >= 90 deg. Never throws.
Kinematics inverse_kinematics(const Model& m, const Pose& p);

/// Same, throwing PoseError with a message naming the pose when it is not reachable.
Kinematics inverse_kinematics_checked(const Model& m, const Pose& p);

/// Throws InvalidInput if a pose coordinate is not finite.
void validate_pose(const Pose& p);

}  // namespace pkm::machines::upr_pru
