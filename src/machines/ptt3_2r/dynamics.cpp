#include "pkm/machines/ptt3_2r/dynamics.hpp"

#include <cmath>
#include <fmt/format.h>

#include "link_motion.hpp"

namespace pkm::machines::ptt3_2r {
namespace {

Vec5 drive_inertia(const Model& m) {
  Vec5 d;
  d << m.screw_reflected_mass, m.screw_reflected_mass, m.screw_reflected_mass, m.rotor_inertia_C, m.rotor_inertia_A;
  return d;
}

// tau = J_a^{-T} Q with J_a = blockdiag(J, I2).
struct ActuatorMap {
  Mat3 Jinv, JinvT;
  explicit ActuatorMap(const Mat3& J) : Jinv(J.inverse()), JinvT(Jinv.transpose()) {}
  Vec5 to_actuator(const Vec5& Q) const {
    Vec5 t;
    t.head<3>() = JinvT * Q.head<3>();
    t.tail<2>() = Q.tail<2>();
    return t;
  }
};

const Bodies& cached_bodies(const Model& m, Bodies& storage) {
  storage = bodies(m);
  return storage;
}

}  // namespace

Bodies bodies(const Model& m) {
  Bodies b{};
  for (int i = 0; i < 3; ++i) b[static_cast<std::size_t>(i)].mass = m.saddle_mass;
  // Solid rod along its z axis: I_x = I_y = m (3 r^2 + L^2) / 12, I_z = m r^2 / 2.
  const double r = m.link_radius, L = m.link_length, ml = m.link_mass;
  Mat3 I_link = Mat3::Zero();
  I_link.diagonal() << ml * (3 * r * r + L * L) / 12, ml * (3 * r * r + L * L) / 12, ml * r * r / 2;
  for (std::size_t k = 3; k < 9; ++k) b[k] = {ml, I_link};
  b[9].mass = m.platform_mass;
  b[10] = {m.h1_mass, m.h1_inertia.asDiagonal()};
  b[11] = {m.h2_mass, m.h2_inertia.asDiagonal()};
  return b;
}

const char* body_name(std::size_t b) {
  static const char* names[kBodies] = {"saddle1", "saddle2", "saddle3", "link1a", "link1b", "link2a",
                                       "link2b",  "link3a",  "link3b",  "platform", "head_C", "head_A"};
  return b < kBodies ? names[b] : "unknown";
}

namespace {

// body_motions with J_dot already computed.
void body_motions_jd(const Model& m, const Kinematics& kin, const Vec5& x_dot, const Mat3& Jd, Motions& out) {
  const Vec3 ez = Vec3::UnitZ();
  const Vec3 pd = x_dot.head<3>();
  const double w1 = x_dot(3), w2 = x_dot(4);
  for (int i = 0; i < 3; ++i) {
    const auto si = static_cast<std::size_t>(i);
    const Vec3& u = kin.u[si];
    const Vec3& t = kin.t[si];
    const double sdd_bias = Jd.row(i).dot(pd);
    // saddle: point mass on the screw axis, v = s_dot e_z
    auto& sd = out[si];
    sd.com = m.screw_radius * u + kin.s(i) * ez;
    sd.R.setIdentity();
    sd.Jv.setZero();
    sd.Jv.block<1, 3>(2, 0) = kin.J.row(i);
    sd.Jw.setZero();
    sd.a_bias = sdd_bias * ez;
    sd.alpha_bias.setZero();
    // the two links: COM (A + B)/2 -/+ w/2 t, v = (p_dot + s_dot e_z) / 2
    const auto la = detail::link_angular(m, kin, i, pd, sdd_bias);
    const Mat3 R = link_rotation(m, kin, i);
    Mat3 Jv_p = 0.5 * Mat3::Identity();
    Jv_p.row(2) += 0.5 * kin.J.row(i);
    for (int k = 0; k < 2; ++k) {
      auto& lk = out[static_cast<std::size_t>(3 + 2 * i + k)];
      lk.com = 0.5 * (kin.A[si] + kin.B[si]) + (k == 0 ? -0.5 : 0.5) * m.link_spacing * t;
      lk.R = R;
      lk.Jv.setZero();
      lk.Jv.leftCols<3>() = Jv_p;
      lk.Jw.setZero();
      lk.Jw.leftCols<3>() = la.Jw_p;
      lk.a_bias = 0.5 * sdd_bias * ez;
      lk.alpha_bias = la.bias;
    }
  }
  // platform: point mass at p
  auto& pl = out[9];
  pl.com = kin.p;
  pl.R.setIdentity();
  pl.Jv.setZero();
  pl.Jv.leftCols<3>().setIdentity();
  pl.Jw.setZero();
  pl.a_bias.setZero();
  pl.alpha_bias.setZero();
  // H1: turns with w1 e_z about the vertical through p
  const Vec3 w1v = w1 * ez;
  auto& h1 = out[10];
  const Vec3 rc1 = kin.R1 * m.h1_com;
  h1.com = kin.p + rc1;
  h1.R = kin.R1;
  h1.Jv.setZero();
  h1.Jv.leftCols<3>().setIdentity();
  h1.Jv.col(3) = ez.cross(rc1);
  h1.Jw.setZero();
  h1.Jw.col(3) = ez;
  h1.a_bias = w1v.cross(w1v.cross(rc1));
  h1.alpha_bias.setZero();
  // H2: w = w1 e_z + w2 a, a = R1 e_x located at p + R1 d2
  const Vec3& a = kin.a_axis;
  const Vec3 r1 = kin.R1 * m.d2, rc2 = kin.R2 * m.h2_com;
  const Vec3 w = w1v + w2 * a;
  auto& h2 = out[11];
  h2.com = kin.p + r1 + rc2;
  h2.R = kin.R2;
  h2.Jv.setZero();
  h2.Jv.leftCols<3>().setIdentity();
  h2.Jv.col(3) = ez.cross(r1 + rc2);
  h2.Jv.col(4) = a.cross(rc2);
  h2.Jw.setZero();
  h2.Jw.col(3) = ez;
  h2.Jw.col(4) = a;
  h2.alpha_bias = w1 * w2 * ez.cross(a);
  h2.a_bias = w1v.cross(w1v.cross(r1)) + h2.alpha_bias.cross(rc2) + w.cross(w.cross(rc2));
}

}  // namespace

void body_motions(const Model& m, const Kinematics& kin, const Vec5& x_dot, Motions& out) {
  body_motions_jd(m, kin, x_dot, jacobian_dot(kin, x_dot.head<3>()), out);
}

void inverse_dynamics(const Model& m, const Bodies& bodies_, const Kinematics& kin, const Vec5& x_dot,
                      const Vec5& x_ddot, const Vec3& F_tip, Motions& work, Effort& out) {
  const Vec3 pd = x_dot.head<3>();
  const Mat3 Jd = jacobian_dot(kin, pd);
  body_motions_jd(m, kin, x_dot, Jd, work);
  const ActuatorMap map(kin.J);
  const Vec3 Jd_pd = Jd * pd;
  // q_ddot and the task acceleration y = J_a^{-1} q_ddot (the part of x_ddot that M(q) sees)
  Vec5 qdd;
  qdd.head<3>() = kin.J * x_ddot.head<3>() + Jd_pd;
  qdd.tail<2>() = x_ddot.tail<2>();
  Vec5 y = x_ddot;
  y.head<3>() += map.Jinv * Jd_pd;
  const auto terms = dynamics::kane_terms(bodies_, work, x_dot, x_ddot, y, m.gravity);
  const Vec5& F_star = terms.inertia_force;
  const Vec5& My = terms.inertia_times;
  const Vec5& F_g = terms.gravity;
  const Vec5 F_ext = kin.J_tip.transpose() * F_tip;
  // J_a^T tau = F* - F_g - J_tip^T F (Kane: active + gravity - inertia = 0)
  out.inertial = map.to_actuator(My) + drive_inertia(m).cwiseProduct(qdd);
  out.coriolis = map.to_actuator(F_star - My);
  out.gravity = map.to_actuator(-F_g);
  out.external = map.to_actuator(-F_ext);
  out.total = out.inertial + out.coriolis + out.gravity + out.external;
}

InverseDynamics inverse_dynamics(const Model& m, const Vec5& x, const Vec5& x_dot, const Vec5& x_ddot,
                                 const Vec3& F_tip) {
  InverseDynamics r;
  const Kinematics kin = inverse_kinematics(m, x);
  r.status = kin.status;
  r.message = kin.message;
  r.q << kin.s, x.tail<2>();
  if (kin.status != PoseStatus::ok) return r;
  r.q_dot = actuator_rates(kin, x_dot);
  r.q_ddot = actuator_accelerations(kin, x_dot, x_ddot);
  Bodies b;
  Motions work;
  inverse_dynamics(m, cached_bodies(m, b), kin, x_dot, x_ddot, F_tip, work, r.tau);
  return r;
}

InverseDynamics inverse_dynamics_checked(const Model& m, const Vec5& x, const Vec5& x_dot, const Vec5& x_ddot,
                                         const Vec3& F_tip) {
  validate_finite(x, "x");
  validate_finite(x_dot, "x_dot");
  validate_finite(x_ddot, "x_ddot");
  if (!F_tip.allFinite()) throw InvalidInput("tool-tip force F_tip must be finite");
  InverseDynamics r = inverse_dynamics(m, x, x_dot, x_ddot, F_tip);
  if (r.status != PoseStatus::ok) throw PoseError(r.status, r.message);
  return r;
}

Mat5 task_inertia(const Model& m, const Kinematics& kin) {
  const Bodies b = bodies(m);
  Motions mo;
  body_motions(m, kin, Vec5::Zero(), mo);
  return dynamics::generalized_inertia(b, mo);
}

JointSpace joint_space(const Model& m, const Kinematics& kin, const Vec5& x_dot) {
  JointSpace js;
  const Bodies b = bodies(m);
  const ActuatorMap map(kin.J);
  Mat5 Ja_inv = Mat5::Identity();
  Ja_inv.topLeftCorner<3, 3>() = map.Jinv;
  js.q << kin.s, kin.x.tail<2>();
  js.q_dot = actuator_rates(kin, x_dot);
  Motions mo;
  body_motions(m, kin, x_dot, mo);
  const Mat5 Mx = dynamics::generalized_inertia(b, mo);
  js.M = Ja_inv.transpose() * Mx * Ja_inv;
  js.M.diagonal() += drive_inertia(m);
  js.M = 0.5 * (js.M + js.M.transpose());
  js.G = map.to_actuator(-dynamics::generalized_gravity_force(b, mo, m.gravity));
  js.J_tip_q = kin.J_tip * Ja_inv;
  // h(q_dot) = C(q, q_dot) q_dot: the inertia force at q_ddot = 0, i.e. x_ddot = -J_a^{-1} J_a_dot x_dot.
  auto h = [&](const Vec5& qd) {
    const Vec5 xd = Ja_inv * qd;
    Motions w;
    body_motions(m, kin, xd, w);
    Vec5 xdd = Vec5::Zero();
    const Vec3 pd = xd.head<3>();
    xdd.head<3>() = -map.Jinv * (jacobian_dot(kin, pd) * pd);
    return Vec5(map.to_actuator(dynamics::generalized_inertia_force(b, w, xd, xdd)));
  };
  js.Cqd = h(js.q_dot);
  // Christoffel symbols by polarisation of the quadratic form h: Gamma_.jj = h(e_j),
  // Gamma_.jk = (h(e_j + e_k) - h(e_j) - h(e_k)) / 2; then C_ij = sum_k Gamma_ijk q_dot_k.
  std::array<Vec5, 5> hj;
  for (int j = 0; j < 5; ++j) hj[static_cast<std::size_t>(j)] = h(Vec5::Unit(j));
  js.C.setZero();
  for (int j = 0; j < 5; ++j)
    for (int k = 0; k < 5; ++k) {
      Vec5 G_jk;
      if (j == k)
        G_jk = hj[static_cast<std::size_t>(j)];
      else if (k > j)
        G_jk = 0.5 * (h(Vec5::Unit(j) + Vec5::Unit(k)) - hj[static_cast<std::size_t>(j)] - hj[static_cast<std::size_t>(k)]);
      else
        continue;
      // column j gets Gamma_.jk q_dot_k, and column k gets Gamma_.kj q_dot_j (symmetric)
      js.C.col(j) += G_jk * js.q_dot(k);
      if (k != j) js.C.col(k) += G_jk * js.q_dot(j);
    }
  return js;
}

Coupling coupling(const JointSpace& js, const Vec5& q_ddot) {
  Coupling c;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) {
      c.normalized(i, j) = std::abs(js.M(i, j)) / std::sqrt(js.M(i, i) * js.M(j, j));
      if (i != j) c.max_normalized = std::max(c.max_normalized, c.normalized(i, j));
    }
  const Vec5 Mqdd = js.M * q_ddot;
  c.cross_force = Mqdd - js.M.diagonal().cwiseProduct(q_ddot);
  const double cor = js.Cqd.head<3>().cwiseAbs().sum(), iner = Mqdd.head<3>().cwiseAbs().sum();
  c.coriolis_share = cor + iner > 0 ? cor / (cor + iner) : 0.0;
  return c;
}

double kinetic_energy(const Model& m, const Kinematics& kin, const Vec5& x_dot) {
  const Bodies b = bodies(m);
  Motions mo;
  body_motions(m, kin, x_dot, mo);
  const Vec5 qd = actuator_rates(kin, x_dot);
  return dynamics::kinetic_energy(b, mo, x_dot) + 0.5 * qd.dot(drive_inertia(m).cwiseProduct(qd));
}

double potential_energy(const Model& m, const Kinematics& kin) {
  const Bodies b = bodies(m);
  Motions mo;
  body_motions(m, kin, Vec5::Zero(), mo);
  return dynamics::potential_energy(b, mo, m.gravity);
}

}  // namespace pkm::machines::ptt3_2r
