#pragma once
/// \file JSON forms of pkm results (nlohmann::json). Keys carry their units in the docs of
/// each function; matrices are row-major arrays of rows.
/// io layer: outputs (result writers, above what they report; README layer table)
#include <nlohmann/json.hpp>
#include <string>

#include <vector>

#include "pkm/mechanism/model.hpp"
#include "pkm/mechanism/pose.hpp"
#include "pkm/stiffness/assembly.hpp"

namespace pkm::io {

/// Row-major 2-D array.
nlohmann::json to_json(const Eigen::MatrixXd& M);
/// Flat array.
nlohmann::json to_json_vector(const Eigen::VectorXd& v);

/// One named value of a solved pose in file units: a pose coordinate, a head joint or an actuator.
struct Reading {
  std::string name;
  std::string limb;  ///< the actuator's limb (empty for pose coordinates and head joints)
  double value = 0;  ///< mm or deg (an actuator's offset applied)
  const char* unit = "mm";
};

/// The six pose coordinates (mm, deg) and, with `head`, the head joints.
std::vector<Reading> pose_readings(const mechanism::Machine& m, const mechanism::PoseData& d, bool head = true);
/// The actuator values in limb order (offset applied).
std::vector<Reading> actuator_readings(const mechanism::Machine& m, const mechanism::PoseData& d);
/// "name = value unit, ..." with `fmt_spec` for the values (e.g. "{:.6g}"); with `limbs`, "name (limb) = ...".
std::string readings_text(const std::vector<Reading>& r, const char* fmt_spec, bool limbs = false);

/// Task and pose coordinates of a solved pose by name, in file units (mm, deg): the six pose
/// coordinates, then the head joints.
nlohmann::json pose_json(const mechanism::Machine& m, const mechanism::PoseData& d);

/// Actuator values in limb order: [{"name": joint, "limb": limb, "value": mm or deg (offset
/// applied), "unit": "mm" | "deg"}].
nlohmann::json actuators_json(const mechanism::Machine& m, const mechanism::PoseData& d);

/// The `pkm stiffness --json` object: machine (the file's name), origin, pose (pose_json),
/// actuators (actuators_json), point_mm (o in B), wrench_at_o, compliance and stiffness (6x6
/// row-major at o: mm/N, 1/N, rad/(N*mm) and N/mm, N, N*mm/rad), deformation [dx dy dz (mm),
/// rx ry rz (rad)], vsi (1/(N*mm)), limbs [{name, wrenches (basis size), magnitudes (N or N*mm,
/// actuation first)}], stiffness eigenvalues of the translational and rotational blocks,
/// units.
nlohmann::json stiffness_json(const mechanism::Machine& m, const std::string& origin, const mechanism::PoseData& d,
                              const std::vector<stiffness::Limb>& limbs, const stiffness::Result& r);

}  // namespace pkm::io
