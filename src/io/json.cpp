// io layer: outputs (result writers, above what they report; README layer table)
#include "pkm/io/json.hpp"

#include <fmt/format.h>

#include "pkm/core/units.hpp"
#include "pkm/mechanism/chain.hpp"
#include "pkm/mechanism/pose.hpp"
#include "pkm/stiffness/indices.hpp"

namespace pkm::io {

nlohmann::json to_json(const Eigen::MatrixXd& M) {
  nlohmann::json a = nlohmann::json::array();
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index j = 0; j < M.cols(); ++j) row.push_back(M(i, j));
    a.push_back(row);
  }
  return a;
}

nlohmann::json to_json_vector(const Eigen::VectorXd& v) {
  nlohmann::json a = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v(i));
  return a;
}

namespace {
bool angular_coordinate(int k) { return k >= 3; }
const char* unit_of(const mechanism::Joint& j) { return j.type == mechanism::JointType::R ? "deg" : "mm"; }
double to_file_units(const mechanism::Joint& j, double v) { return j.type == mechanism::JointType::R ? v / units::deg : v; }
}  // namespace

std::vector<Reading> pose_readings(const mechanism::Machine& m, const mechanism::PoseData& d, bool head) {
  std::vector<Reading> r;
  for (int k = 0; k < 6; ++k)
    r.push_back({m.coordinate_names[static_cast<std::size_t>(k)], "",
                 angular_coordinate(k) ? d.pose(k) / units::deg : d.pose(k), angular_coordinate(k) ? "deg" : "mm"});
  if (head)
    for (std::size_t j = 0; j < m.head.joints.size() && j < d.head.size(); ++j)
      r.push_back({m.head.joints[j].name, "", to_file_units(m.head.joints[j], d.head[j]), unit_of(m.head.joints[j])});
  return r;
}

std::vector<Reading> actuator_readings(const mechanism::Machine& m, const mechanism::PoseData& d) {
  const auto values = mechanism::actuator_values(m, d);
  std::vector<Reading> r;
  std::size_t k = 0;
  for (const auto& limb : m.limbs) {
    if (limb.actuated < 0) continue;
    const auto& j = limb.joints[static_cast<std::size_t>(limb.actuated)];
    r.push_back({j.name, limb.name, to_file_units(j, values[k++]), unit_of(j)});
  }
  return r;
}

std::string readings_text(const std::vector<Reading>& r, const char* fmt_spec, bool limbs) {
  std::string s;
  for (const auto& x : r) {
    if (!s.empty()) s += ", ";
    s += limbs && !x.limb.empty() ? fmt::format("{} ({}) = ", x.name, x.limb) : x.name + " = ";
    s += fmt::format(fmt::runtime(fmt_spec), x.value + 0.0);
    s += fmt::format(" {}", x.unit);
  }
  return s;
}

nlohmann::json pose_json(const mechanism::Machine& m, const mechanism::PoseData& d) {
  nlohmann::json p = nlohmann::json::object();
  for (const auto& x : pose_readings(m, d)) p[x.name] = x.value;
  return p;
}

nlohmann::json actuators_json(const mechanism::Machine& m, const mechanism::PoseData& d) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& x : actuator_readings(m, d))
    a.push_back({{"name", x.name}, {"limb", x.limb}, {"value", x.value}, {"unit", x.unit}});
  return a;
}

nlohmann::json stiffness_json(const mechanism::Machine& m, const std::string& origin, const mechanism::PoseData& d,
                              const std::vector<stiffness::Limb>& limbs, const stiffness::Result& r) {
  nlohmann::json j;
  j["machine"] = m.name;
  j["origin"] = origin;
  j["pose"] = pose_json(m, d);
  j["actuators"] = actuators_json(m, d);
  j["point_mm"] = {r.o.x(), r.o.y(), r.o.z()};
  j["wrench_at_o"] = to_json_vector(r.W_o);
  j["compliance"] = to_json(r.C_o);
  j["stiffness"] = to_json(r.K_o);
  j["deformation"] = to_json_vector(r.D_o);
  j["vsi"] = r.vsi;
  nlohmann::json L = nlohmann::json::array();
  for (std::size_t i = 0; i < limbs.size(); ++i)
    L.push_back({{"name", limbs[i].name},
                 {"wrenches", limbs[i].W_O.cols()},
                 {"magnitudes", to_json_vector(r.limb_wrench_magnitudes.at(i))}});
  j["limbs"] = L;
  const auto ci = stiffness::classic_indices(r.K_o);
  j["stiffness_eigenvalues"] = {{"translational_N_per_mm", to_json_vector(ci.translational_eigenvalues)},
                                {"rotational_Nmm_per_rad", to_json_vector(ci.rotational_eigenvalues)}};
  j["units"] = {
      {"frame", "base frame B of the machine file; W and D at the reference point o, base axes"},
      {"pose", "x, y, z in mm; angles and R head joints in deg; P head joints in mm"},
      {"actuators", "offset + joint value: mm (P) or deg (R)"},
      {"point_mm", "reference point o in the base frame, mm"},
      {"wrench_at_o", "[Fx Fy Fz] N, [Mx My Mz] N*mm, about o"},
      {"compliance", "6x6 row-major at o: mm/N (force->displacement), 1/N (cross), rad/(N*mm) (moment->rotation)"},
      {"stiffness", "6x6 row-major at o: inverse of compliance (N/mm, N, N*mm/rad)"},
      {"deformation", "[dx dy dz] mm displacement of o, [rx ry rz] rad platform rotation"},
      {"limbs", "per limb: the size of its wrench basis and the wrench magnitudes under the load: the actuation "
                "wrench first (actuator force N or torque N*mm), then constraint wrenches (unit force: N; unit couple: N*mm)"},
      {"vsi", "1/(N*mm): 1 / (W^T C W) (seed 000, eq. 28)"}};
  return j;
}

}  // namespace pkm::io
