#include "pkm/machines/ptt3_2r/kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "link_motion.hpp"

namespace pkm::machines::ptt3_2r {
namespace {

std::string pose_text(const Vec5& x) {
  return fmt::format("p = ({:.6g}, {:.6g}, {:.6g}) mm, th1 = {:.6g} deg, th2 = {:.6g} deg", x(0), x(1), x(2),
                     x(3) / units::deg, x(4) / units::deg);
}

void fail(Kinematics& k, PoseStatus s, std::string msg) {
  if (k.status != PoseStatus::ok) return;  // keep the first problem
  k.status = s;
  k.message = std::move(msg);
}

// Head kinematics: R1 = Rz(th1), R2 = R1 Rx(th2), tip = p + R1 d2 + R2 d_tip.
void head(const Model& m, Kinematics& k) {
  const double th1 = k.x(3), th2 = k.x(4);
  const double c1 = std::cos(th1), s1 = std::sin(th1), c2 = std::cos(th2), s2 = std::sin(th2);
  k.R1 << c1, -s1, 0, s1, c1, 0, 0, 0, 1;
  Mat3 Rx;
  Rx << 1, 0, 0, 0, c2, -s2, 0, s2, c2;
  k.R2 = k.R1 * Rx;
  k.a_axis = k.R1.col(0);
  const Vec3 r1 = k.R1 * m.d2, rt = k.R2 * m.d_tip;
  k.tip = k.p + r1 + rt;
  const double lt = m.d_tip.norm();
  k.tool_axis = lt > 0 ? Vec3(rt / lt) : Vec3(-k.R2.col(2));
  k.J_tip.leftCols<3>().setIdentity();
  k.J_tip.col(3) = Vec3::UnitZ().cross(r1 + rt);
  k.J_tip.col(4) = k.a_axis.cross(rt);
}

}  // namespace

void validate_finite(const Vec5& v, const char* what) {
  for (int i = 0; i < 5; ++i)
    if (!std::isfinite(v(i))) throw InvalidInput(fmt::format("{}[{}] must be finite, got {}", what, i, v(i)));
}

Kinematics inverse_kinematics(const Model& m, const Vec5& x) {
  Kinematics k;
  k.x = x;
  k.p = x.head<3>();
  if (!x.allFinite()) {
    fail(k, PoseStatus::unreachable, "task position is not finite: " + pose_text(x));
    return k;
  }
  const double L = m.link_length, Re = m.plan_offset();
  for (int i = 0; i < 3; ++i) {
    const std::size_t si = static_cast<std::size_t>(i);
    const double ca = std::cos(m.screw_angle[si]), sa = std::sin(m.screw_angle[si]);
    const Vec3 u(ca, sa, 0.0), t(-sa, ca, 0.0);
    k.u[si] = u;
    k.t[si] = t;
    const double rx = k.p.x() - Re * u.x(), ry = k.p.y() - Re * u.y();
    const double r2 = rx * rx + ry * ry;
    if (r2 >= L * L) {
      fail(k, PoseStatus::unreachable,
           fmt::format("leg {} cannot reach: plan distance |p_xy - R_eff u_{}| = {:.6g} mm >= link length {:.6g} mm at {}",
                       i + 1, i + 1, std::sqrt(r2), L, pose_text(x)));
      k.status = PoseStatus::unreachable;
      return k;
    }
    // eq. 3, lower branch (platform below the saddles)
    const double h = std::sqrt(L * L - r2);
    k.s(i) = k.p.z() + h;
    k.B[si] = (m.screw_radius - m.saddle_offset) * u + k.s(i) * Vec3::UnitZ();
    k.A[si] = k.p + m.platform_radius * u;
    k.d[si] = Vec3(-rx, -ry, h);
    k.n[si] = k.d[si] / L;
    k.J.row(i) = k.d[si].transpose() / h;
    const Vec3& n = k.n[si];
    auto& hk = k.hooke[si];
    hk.beta = -std::asin(std::clamp(n.dot(t), -1.0, 1.0));
    hk.alpha = std::atan2(n.dot(u), n.z());
    hk.bend = std::acos(std::clamp(n.z(), -1.0, 1.0));
    if (hk.bend > m.hooke_limit)
      fail(k, PoseStatus::unreachable,
           fmt::format("Hooke joint limit: leg {} bends {:.6g} deg > limit {:.6g} deg at {}", i + 1, hk.bend / units::deg,
                       m.hooke_limit / units::deg, pose_text(x)));
    if (m.has_stroke && (k.s(i) < m.stroke_min || k.s(i) > m.stroke_max))
      fail(k, PoseStatus::unreachable,
           fmt::format("saddle {} at s = {:.6g} mm leaves its stroke [{:.6g}, {:.6g}] mm at {}", i + 1, k.s(i),
                       m.stroke_min, m.stroke_max, pose_text(x)));
  }
  Mat3 N;
  for (int i = 0; i < 3; ++i) N.row(i) = k.n[static_cast<std::size_t>(i)].transpose();
  const double det = N.determinant();
  if (std::abs(det) < 1e-6)
    fail(k, PoseStatus::singular,
         fmt::format("singular pose: link directions nearly coplanar (det[n1 n2 n3] = {:.3g}) at {}", det, pose_text(x)));
  head(m, k);
  return k;
}

Kinematics inverse_kinematics_checked(const Model& m, const Vec5& x) {
  Kinematics k = inverse_kinematics(m, x);
  if (k.status != PoseStatus::ok) throw PoseError(k.status, k.message);
  return k;
}

PoseCheck check_pose(const Model& m, const Vec5& x) {
  Kinematics k = inverse_kinematics(m, x);
  return {k.status, k.message};
}

Kinematics forward_kinematics(const Model& m, const Vec3& s, double th1, double th2) {
  const double L = m.link_length, Re = m.plan_offset();
  std::array<Vec3, 3> c;
  for (int i = 0; i < 3; ++i) c[static_cast<std::size_t>(i)] = Re * m.u(i) + s(i) * Vec3::UnitZ();
  // |p - c_i|^2 = L^2; differences are linear: 2 (c_j - c_0) . p = |c_j|^2 - |c_0|^2.
  Eigen::Matrix<double, 2, 3> A;
  Eigen::Vector2d b;
  for (int j = 1; j < 3; ++j) {
    const auto sj = static_cast<std::size_t>(j);
    A.row(j - 1) = 2.0 * (c[sj] - c[0]).transpose();
    b(j - 1) = c[sj].squaredNorm() - c[0].squaredNorm();
  }
  Vec3 dir = (c[1] - c[0]).cross(c[2] - c[0]);
  if (dir.z() < 0) dir = -dir;
  const Vec3 p0 = A.transpose() * (A * A.transpose()).ldlt().solve(b);
  const Vec3 e = p0 - c[0];
  const double qa = dir.squaredNorm(), qb = 2.0 * dir.dot(e), qc = e.squaredNorm() - L * L;
  const double disc = qb * qb - 4 * qa * qc;
  Vec5 x;
  if (!(disc >= 0) || !s.allFinite()) {
    Kinematics k;
    k.x << NAN, NAN, NAN, th1, th2;
    k.s = s;
    k.status = PoseStatus::unreachable;
    k.message = fmt::format("forward kinematics: no assembly for s = ({:.6g}, {:.6g}, {:.6g}) mm (the three link spheres do not meet)",
                            s(0), s(1), s(2));
    return k;
  }
  const double lambda = (-qb - std::sqrt(disc)) / (2 * qa);  // lower branch
  x << p0 + lambda * dir, th1, th2;
  return inverse_kinematics(m, x);
}

Mat3 jacobian_dot(const Kinematics& kin, const Vec3& p_dot) {
  // row i = d^T / h with h = d_z; d_dot = -p_dot + e_z (J_i p_dot), h_dot = d_dot_z.
  Mat3 Jd;
  for (int i = 0; i < 3; ++i) {
    const Vec3& d = kin.d[static_cast<std::size_t>(i)];
    const double h = d.z();
    Vec3 dd = -p_dot;
    dd.z() += kin.J.row(i).dot(p_dot);
    Jd.row(i) = (dd.transpose() * h - d.transpose() * dd.z()) / (h * h);
  }
  return Jd;
}

Vec5 actuator_rates(const Kinematics& kin, const Vec5& x_dot) {
  Vec5 q;
  q.head<3>() = kin.J * x_dot.head<3>();
  q.tail<2>() = x_dot.tail<2>();
  return q;
}

Vec5 actuator_accelerations(const Kinematics& kin, const Vec5& x_dot, const Vec5& x_ddot) {
  Vec5 q;
  q.head<3>() = kin.J * x_ddot.head<3>() + jacobian_dot(kin, x_dot.head<3>()) * x_dot.head<3>();
  q.tail<2>() = x_ddot.tail<2>();
  return q;
}

Mat3 link_rotation(const Model& /*m*/, const Kinematics& kin, int leg) {
  // R = Q Ry(alpha) Rx(beta) without trigonometry: with n = (nu, nt, nz) in Q = [u t e_z],
  // cos(beta) = sqrt(nu^2 + nz^2), sin(beta) = -nt, cos(alpha) = nz / cos(beta), sin(alpha) = nu / cos(beta).
  const Vec3 ez = Vec3::UnitZ();
  const Vec3& u = kin.u[static_cast<std::size_t>(leg)];
  const Vec3& n = kin.n[static_cast<std::size_t>(leg)];
  const double nu = n.dot(u), nz = n.z();
  const double cb = std::sqrt(nu * nu + nz * nz);
  Mat3 R;
  R.col(0) = (nz / cb) * u - (nu / cb) * ez;  // Ry(alpha) e_x (Rx leaves e_x alone)
  R.col(2) = n;
  R.col(1) = n.cross(R.col(0));
  return R;
}

Vec3 link_angular_velocity(const Model& m, const Kinematics& kin, int leg, const Vec3& p_dot) {
  return detail::link_angular(m, kin, leg, p_dot, 0.0).w;  // w does not depend on the bias
}

}  // namespace pkm::machines::ptt3_2r
