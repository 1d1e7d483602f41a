#include "pkm/machining/any_machine.hpp"

#include <algorithm>
#include <Eigen/QR>
#include <cmath>
#include <fmt/format.h>

#include "pkm/core/error.hpp"
#include "pkm/machining/power_balance.hpp"
#include "pkm/mechanism/chain.hpp"
#include "pkm/mechanism/closure.hpp"
#include "pkm/mechanism/pose.hpp"

namespace pkm::machining {

namespace mech = pkm::mechanism;
namespace dyn = pkm::dynamics;

Vec3 tool_direction_home(const mech::Machine& m) {
  if (!m.head.present()) return -Vec3::UnitZ();
  for (auto it = m.head.joints.rbegin(); it != m.head.joints.rend(); ++it)
    if (it->type == mech::JointType::R) {
      const Vec3 d = m.head.tool - it->at;
      const double n = d.norm();
      // relative to the machine's size and the rounding of the points (no 1 mm floor: a machine
      // scaled by s has the same tool direction)
      return n > 1e-9 * std::max({mech::machine_size(m), it->at.norm(), m.head.tool.norm()}) ? Vec3(d / n)
                                                                                           : Vec3(-Vec3::UnitZ());
    }
  return -Vec3::UnitZ();
}

ToolTarget target_of(const ToolState& ts, const Vec3& origin, bool orient) {
  ToolTarget t;
  t.p = ts.p_tip + origin;
  t.v = ts.v_tip;
  t.a = ts.a_tip;
  t.orient = orient;
  const Mat3 R1 = Eigen::AngleAxisd(ts.th(0), Vec3::UnitZ()).toRotationMatrix();
  const Mat3 R2 = R1 * Eigen::AngleAxisd(ts.th(1), Vec3::UnitX()).toRotationMatrix();
  const Vec3 a = R1.col(0);
  const Vec3 w1 = ts.th_dot(0) * Vec3::UnitZ();
  t.u = R2 * -Vec3::UnitZ();
  t.w = w1 + ts.th_dot(1) * a;
  t.al = ts.th_ddot(0) * Vec3::UnitZ() + ts.th_ddot(1) * a + ts.th_dot(1) * w1.cross(a);
  return t;
}

namespace {

/// Two unit vectors normal to u and to each other.
void normals(const Vec3& u, Vec3& t1, Vec3& t2) {
  const Vec3 h = std::abs(u.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  t1 = u.cross(h).normalized();
  t2 = u.cross(t1);
}

}  // namespace

// long-function: one inverse of the tool pose: Newton on the pose, then rates and accelerations
// from the same Jacobian factorisation and preferred-value projection.
PoseStatus tool_inverse(const mech::Machine& m, const dyn::MachineModel& model, const Vec3& u_home, const ToolTarget& t,
                        mech::PoseData& d,
                        dyn::Workspace& ws, std::vector<double>& x, Eigen::VectorXd& x_dot, Eigen::VectorXd& x_ddot,
                        std::string& message) {
  const int k = model.k;
  const int rows = t.orient ? 5 : 3;
  const double L = mech::machine_size(m);
  Vec3 t1, t2;
  normals(t.u, t1, t2);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(k);
  Eigen::MatrixXd J(rows, k);
  Eigen::VectorXd e(rows), rhs(rows);
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(rows, k);
  // directions 1e7 times softer than the stiffest are left to the preference (near a wrist
  // singularity the tool fixes them only through round-off)
  cod.setThreshold(1e-7);
  // min |y - g| subject to J y = b: y = g + J^+ (b - J g), g the preferred values (or y's own)
  const bool has_pref = t.prefer.size() == static_cast<std::size_t>(k);
  auto preferred = [&](const Eigen::VectorXd& pref, const Eigen::VectorXd& fallback) {
    Eigen::VectorXd g = fallback;
    if (has_pref)
      for (int j = 0; j < k; ++j)
        if (t.prefer[static_cast<std::size_t>(j)]) g(j) = pref(j);
    return g;
  };
  auto solve = [&](const Eigen::VectorXd& b, const Eigen::VectorXd& g) -> Eigen::VectorXd {
    return g + cod.solve(b - J * g);
  };
  Vec3 u = u_home;
  auto linearise = [&]() -> PoseStatus {
    PoseStatus s = mech::close_loops(m, x, d);
    if (s == PoseStatus::ill_conditioned) s = PoseStatus::ok;
    if (s != PoseStatus::ok) {
      message = d.message;
      return s;
    }
    d.status = PoseStatus::ok;
    s = dyn::task_terms(m, model, d, zero.data(), zero.data(), Vec6::Zero(), ws);
    if (s != PoseStatus::ok) {
      message = "the actuators do not fix the task rates here (an actuation singularity)";
      return s;
    }
    u = ws.tool_R * u_home;
    const auto& Jt = ws.terms.J_tool;
    J.topRows(3) = Jt.topRows(3);
    if (t.orient) {  // d(t_i . u) = (u x t_i) . w dt
      J.row(3) = u.cross(t1).transpose() * Jt.bottomRows(3);
      J.row(4) = u.cross(t2).transpose() * Jt.bottomRows(3);
    }
    cod.compute(J);
    return PoseStatus::ok;
  };
  // Newton on the tool pose (tip in mm, direction components in machine lengths)
  bool converged = false;
  for (int it = 0; it < 30; ++it) {
    const PoseStatus s = linearise();
    if (s != PoseStatus::ok) return s;
    e.head<3>() = ws.tool_tip - t.p;
    if (t.orient) {
      e(3) = t1.dot(u - t.u);
      e(4) = t2.dot(u - t.u);
    }
    const double err = std::max(e.head<3>().cwiseAbs().maxCoeff(), t.orient ? L * e.tail(rows - 3).cwiseAbs().maxCoeff() : 0.0);
    if (err < 1e-10 * L) {
      converged = true;
      break;
    }
    Eigen::VectorXd xv(k);
    for (int j = 0; j < k; ++j) xv(j) = x[static_cast<std::size_t>(j)];
    const Eigen::VectorXd dx = solve(-e, preferred(t.pref_x - xv, Eigen::VectorXd::Zero(k)));
    for (int j = 0; j < k; ++j) x[static_cast<std::size_t>(j)] += dx(j);
  }
  if (!converged) {
    message = fmt::format("the machine cannot put its tool there (Newton on the tool tip{} did not converge)",
                          t.orient ? " and direction" : "");
    return PoseStatus::unreachable;
  }
  // rates: J x_dot = [v; t_i . (w x u)]
  rhs.head<3>() = t.v;
  if (t.orient) {
    const Vec3 ud = t.w.cross(t.u);
    rhs(3) = t1.dot(ud);
    rhs(4) = t2.dot(ud);
  }
  x_dot = solve(rhs, preferred(t.pref_xd, Eigen::VectorXd::Zero(k)));
  auto reached = [&](const Eigen::VectorXd& y) {  // the tool can move as asked (not a singularity)
    return (J * y - rhs).norm() <= 1e-8 * (rhs.norm() + J.norm() * y.norm());
  };
  if (!reached(x_dot)) {
    message = "the tool cannot move in every direction it must here (the tool Jacobian loses rank)";
    return PoseStatus::singular;
  }
  // accelerations: the bias of the tool link at x_dot
  if (dyn::task_terms(m, model, d, x_dot.data(), zero.data(), Vec6::Zero(), ws) != PoseStatus::ok) {
    message = "actuation singularity";
    return PoseStatus::singular;
  }
  const Vec6& V = ws.tool_twist;
  const Vec6& A = ws.tool_acc_bias;
  const Vec3 w = V.tail<3>(), v_tip = V.head<3>() + w.cross(ws.tool_tip);
  const Vec3 a_bias = A.head<3>() + A.tail<3>().cross(ws.tool_tip) + w.cross(v_tip);
  rhs.head<3>() = t.a - a_bias;
  if (t.orient) {  // u_ddot = al x u + w x (w x u): match its normal components
    const Vec3 udd = t.al.cross(t.u) + t.w.cross(t.w.cross(t.u));
    const Vec3 rest = A.tail<3>().cross(u) + w.cross(w.cross(u));
    rhs(3) = t1.dot(udd - rest);
    rhs(4) = t2.dot(udd - rest);
  }
  x_ddot = solve(rhs, preferred(t.pref_xdd, Eigen::VectorXd::Zero(k)));
  if (!reached(x_ddot)) {
    message = "the tool cannot accelerate in every direction it must here (the tool Jacobian loses rank)";
    return PoseStatus::singular;
  }
  return PoseStatus::ok;
}

std::vector<AnySample> simulate_any(const mech::Machine& m, const MachiningCase& mc, const Vec3& origin, bool orient,
                                    const std::function<void(double)>& progress) {
  mc.surface.validate();
  mc.force.validate();
  if (!origin.allFinite()) throw InvalidInput("the surface origin must be finite");
  const dyn::MachineModel model = dyn::dynamics_model(m);
  if (orient && model.k < 5)
    throw InvalidInput(fmt::format("machine {} has {} task coordinates: it cannot turn its tool to follow the case's "
                                   "tool direction (give --tip-only to follow the tool tip only)",
                                   m.name, model.k));
  const std::vector<PathPoint> path = sample_spiral(mc.law);
  std::vector<AnySample> out(path.size());
  mech::PoseData d;
  mech::reset_to_home(m, d);
  dyn::Workspace ws;
  dyn::reset(m, model, d, ws);
  std::vector<double> x;
  for (const auto& tc : m.task) x.push_back(tc.pose_index >= 0 ? m.home(tc.pose_index) : 0.0);
  std::string message;
  const Vec3 u_home = tool_direction_home(m);  // constant: once, not per sample
  const std::size_t every = std::max<std::size_t>(1, path.size() / 100);
  for (std::size_t s = 0; s < path.size(); ++s) {
    AnySample& a = out[s];
    a.path = path[s];
    const ToolState ts = tool_state(mc.surface, mc.law, path[s], mc.axes);
    a.tool_state = ts;
    a.tool = target_of(ts, origin, orient);
    // the case's head law fills what the tool leaves open (the first two head joints)
    a.tool.prefer.assign(m.task.size(), false);
    a.tool.pref_x.setZero(model.k);
    a.tool.pref_xd.setZero(model.k);
    a.tool.pref_xdd.setZero(model.k);
    for (std::size_t j = 0; j < std::min<std::size_t>(2, m.head.joints.size()); ++j) {
      const int tj = m.task_index(m.head.joints[j].name);
      if (tj < 0 || m.head.joints[j].type != mech::JointType::R) continue;
      a.tool.prefer[static_cast<std::size_t>(tj)] = true;
      a.tool.pref_x(tj) = ts.th(static_cast<Eigen::Index>(j));
      a.tool.pref_xd(tj) = ts.th_dot(static_cast<Eigen::Index>(j));
      a.tool.pref_xdd(tj) = ts.th_ddot(static_cast<Eigen::Index>(j));
    }
    a.force = cutting_force(mc.force, path[s].t, path[s].sigma, ts);
    const PoseStatus st = tool_inverse(m, model, u_home, a.tool, d, ws, x, a.x_dot, a.x_ddot, message);
    if (st != PoseStatus::ok)
      throw PoseError(st, fmt::format("machining case '{}' on {} at t = {:.3f} s (tool tip ({:.2f}, {:.2f}, {:.2f}) mm): {}",
                                      mc.name, m.name, path[s].t, a.tool.p.x(), a.tool.p.y(), a.tool.p.z(), message));
    a.x = x;
    Vec6 W = Vec6::Zero();
    W.head<3>() = a.force.total;
    dyn::task_terms(m, model, d, a.x_dot.data(), a.x_ddot.data(), W, ws);
    dyn::efforts(model, ws, a.tau);
    dyn::actuator_values(model, d, a.q);
    a.q_dot = ws.terms.Ja * a.x_dot;
    a.q_ddot = ws.terms.Ja * a.x_ddot;  // + (J_a)_dot x_dot: the actuated freedoms' bias
    for (int j = 0; j < model.k; ++j) {
      const auto& A = model.actuators[static_cast<std::size_t>(j)];
      if (A.freedom >= 0) a.q_ddot(j) += ws.rates.u_dot_bias(A.freedom);
    }
    dyn::actuator_inertia(ws);  // M_q: the coupling in the actuator coordinates, as seed 001
    const Eigen::MatrixXd& Mq = ws.Mq;
    a.coupling = dyn::max_coupling(Mq);
    a.coupling_matrix = Mq;
    a.cross_force = Mq * a.q_ddot - Mq.diagonal().cwiseProduct(a.q_ddot);
    for (int i = 0; i < model.k; ++i)
      for (int j = 0; j < model.k; ++j) a.coupling_matrix(i, j) = std::abs(Mq(i, j)) / std::sqrt(Mq(i, i) * Mq(j, j));
    a.energy = dyn::kinetic_energy(ws) + dyn::potential_energy(model, ws.rates);
    a.power_actuators = a.tau.total.dot(a.q_dot);
    const Vec6 tool_twist = ws.terms.J_tool * a.x_dot;  // [tip velocity; tool angular velocity]
    a.power_tool = W.dot(tool_twist);
    if (progress && s % every == 0) progress(static_cast<double>(s) / static_cast<double>(path.size()));
  }
  set_power_balance(out);  // d(T + U)/dt by three-point differences, and the residual
  if (progress) progress(1.0);
  return out;
}

}  // namespace pkm::machining
