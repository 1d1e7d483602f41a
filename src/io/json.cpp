#include "pkm/io/json.hpp"

#include "pkm/core/units.hpp"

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

nlohmann::json stiffness_json(const std::string& machine, const machines::upr_pru::Pose& pose,
                              const machines::upr_pru::Kinematics& kin, const stiffness::Result& r) {
  nlohmann::json j;
  j["machine"] = machine;
  j["pose"] = {{"beta_deg", pose.beta / units::deg}, {"gamma_deg", pose.gamma / units::deg}, {"z_mm", pose.z}};
  j["actuators_mm"] = {kin.q[0], kin.q[1], kin.q[2]};
  j["platform_origin_mm"] = {kin.o.x(), kin.o.y(), kin.o.z()};
  j["wrench_at_o"] = to_json_vector(r.W_o);
  j["compliance"] = to_json(r.C_o);
  j["stiffness"] = to_json(r.K_o);
  j["deformation"] = to_json_vector(r.D_o);
  nlohmann::json f = nlohmann::json::array();
  for (const auto& v : r.limb_wrench_magnitudes) f.push_back(to_json_vector(v));
  j["limb_wrench_magnitudes"] = f;
  j["vsi"] = r.vsi;
  j["units"] = {
      {"frame", "fixed frame O-xyz (z down); W and D at the platform origin o"},
      {"pose", "deg, deg, mm"},
      {"actuators_mm", "mm: |B1A1|, |B2A2|, |OB3|"},
      {"wrench_at_o", "[Fx Fy Fz] N, [Mx My Mz] N*mm, about o"},
      {"compliance", "6x6 row-major at o: mm/N (force->displacement), 1/N (cross), rad/(N*mm) (moment->rotation)"},
      {"stiffness", "6x6 row-major at o: inverse of compliance (N/mm, N, N*mm/rad)"},
      {"deformation", "[dx dy dz] mm displacement of o, [rx ry rz] rad platform rotation"},
      {"limb_wrench_magnitudes", "[[f11 f12 m11] [f21 f22 m21] [f31 f32 m31]]: N, N, N*mm (eq. 22)"},
      {"vsi", "1/(N*mm) (eq. 28)"}};
  return j;
}

}  // namespace pkm::io
