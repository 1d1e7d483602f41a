#pragma once
// Private: angular motion of the links of one leg from the Hooke parametrisation
// n = Q Ry(alpha) Rx(beta) e_z (see HookeAngles): w = alpha_dot t + beta_dot a2 with
// a2 = cos(alpha) u - sin(alpha) e_z, alpha_dot = g_a . n_dot, beta_dot = g_b . n_dot.
#include <cmath>

#include "pkm/machines/ptt3_2r/kinematics.hpp"

namespace pkm::machines::ptt3_2r::detail {

struct LinkAngular {
  Mat3 Jw_p;   ///< w = Jw_p p_dot (rad/mm)
  Vec3 bias;   ///< Jw_dot p_dot (rad/s^2)
  Vec3 w;      ///< angular velocity (rad/s)
};

/// Angular velocity Jacobian and bias of leg i's links, for platform velocity p_dot.
/// `sdd_bias` = (J_dot p_dot)_i, the saddle acceleration at p_ddot = 0.
inline LinkAngular link_angular(const Model& m, const Kinematics& kin, int i, const Vec3& p_dot, double sdd_bias) {
  const Vec3 ez = Vec3::UnitZ();
  const Vec3& u = kin.u[static_cast<std::size_t>(i)];
  const Vec3& t = kin.t[static_cast<std::size_t>(i)];
  const double L = m.link_length;
  const Vec3& n = kin.n[static_cast<std::size_t>(i)];
  const Eigen::RowVector3d Ji = kin.J.row(i);
  const double nu = n.dot(u), nt = n.dot(t), nz = n.z();
  const double c2 = nu * nu + nz * nz;  // cos^2(beta)
  const double cb = std::sqrt(c2);
  // cos(alpha) = nz / cos(beta), sin(alpha) = nu / cos(beta)
  const Vec3 a2 = (nz / cb) * u - (nu / cb) * ez;
  // d = B - A: d_dot = D p_dot with D = -I + e_z J_i; n_dot = d_dot / L.
  Mat3 D = -Mat3::Identity();
  D.row(2) += Ji;
  const Vec3 n_dot = D * p_dot / L;
  const Vec3 g_a = (nz * u - nu * ez) / c2;
  const Vec3 g_b = -t / cb;
  LinkAngular r;
  r.Jw_p = (t * g_a.transpose() + a2 * g_b.transpose()) * D / L;
  const double alpha_dot = g_a.dot(n_dot), beta_dot = g_b.dot(n_dot);
  r.w = alpha_dot * t + beta_dot * a2;
  // Bias: n_ddot at p_ddot = 0 is D_dot p_dot / L, D_dot = e_z J_dot_i.
  const Vec3 n_dd_bias = ez * sdd_bias / L;
  const double nu_d = n_dot.dot(u), nz_d = n_dot.z(), nt_d = n_dot.dot(t);
  // d/dt g_a = (nz_d u - nu_d e_z) / c2 - g_a 2 (nu nu_d + nz nz_d) / c2. Its first part is
  // normal to n_dot (u . n_dot = nu_d, e_z . n_dot = nz_d), so only the second reaches
  // g_a_dot . n_dot, with g_a . n_dot = alpha_dot.
  const double g_a_dot_n_dot = -alpha_dot * (2.0 * (nu * nu_d + nz * nz_d) / c2);
  // g_b = -t / cos(beta); d/dt (1/cb) = -(d cb/dt) / c2, d cb/dt = -nt nt_d / cb (since cb^2 = 1 - nt^2).
  const Vec3 g_b_dot = -t * (nt * nt_d / (cb * c2));
  const double alpha_dd_bias = g_a.dot(n_dd_bias) + g_a_dot_n_dot;
  const double beta_dd_bias = g_b.dot(n_dd_bias) + g_b_dot.dot(n_dot);
  // a2 turns with alpha_dot about t: a2_dot = alpha_dot t x a2.
  r.bias = alpha_dd_bias * t + beta_dd_bias * a2 + beta_dot * alpha_dot * t.cross(a2);
  return r;
}

}  // namespace pkm::machines::ptt3_2r::detail
