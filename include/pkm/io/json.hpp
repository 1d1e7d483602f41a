#pragma once
/// \file JSON forms of pkm results (nlohmann::json). Keys carry their units in the docs of
/// each function; matrices are row-major arrays of rows.
#include <nlohmann/json.hpp>
#include <string>

#include "pkm/machines/upr_pru/kinematics.hpp"
#include "pkm/stiffness/assembly.hpp"

namespace pkm::io {

/// Row-major 2-D array.
nlohmann::json to_json(const Eigen::MatrixXd& M);
/// Flat array.
nlohmann::json to_json_vector(const Eigen::VectorXd& v);

/// The `pkm stiffness --json` object: machine, pose {beta_deg, gamma_deg, z_mm},
/// actuators_mm [q1,q2,q3], compliance (6x6 at o: mm/N, 1/N, rad/(N*mm)), stiffness (6x6 at o),
/// deformation [dx,dy,dz (mm), rx,ry,rz (rad)], limb_wrench_magnitudes [[f11,f12,m11],...]
/// (N, N, N*mm), vsi (1/(N*mm)), wrench_at_o, platform_origin_mm, units.
nlohmann::json stiffness_json(const std::string& machine, const machines::upr_pru::Pose& pose,
                              const machines::upr_pru::Kinematics& kin, const stiffness::Result& r);

}  // namespace pkm::io
