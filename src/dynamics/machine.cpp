// Kane's equations over the bodies of a format-1 machine (machine.hpp), in spatial form: each
// body's partial twists T_b (6 x k), spatial inertia about O, inertial and gravity wrenches.
#include "pkm/dynamics/machine.hpp"

#include <cmath>
#include <fmt/format.h>

#include "pkm/mechanism/chain.hpp"
#include "pkm/mechanism/closure.hpp"
#include "pkm/mechanism/pose.hpp"

namespace pkm::dynamics {

using mechanism::Machine;
using mechanism::PoseData;

namespace {

Mat3 skew(const Vec3& c) {
  Mat3 S;
  S << 0, -c.z(), c.y(), c.z(), 0, -c.x(), -c.y(), c.x(), 0;
  return S;
}

MachineBody body_of(const mechanism::Body& b, std::string name, MachineBody::Carrier carrier, int limb, int joint) {
  MachineBody out;
  out.name = std::move(name);
  out.carrier = carrier;
  out.limb = limb;
  out.joint = joint;
  out.mass = b.mass;
  out.com_home = b.com;
  out.inertia_home = b.inertia;
  return out;
}

/// Spatial inertia about O of a body of mass m, COM c and world inertia I about the COM.
Mat6 spatial_inertia(double m, const Vec3& c, const Mat3& I) {
  const Mat3 C = skew(c);
  Mat6 M;
  M.topLeftCorner<3, 3>() = m * Mat3::Identity();
  M.topRightCorner<3, 3>() = -m * C;
  M.bottomLeftCorner<3, 3>() = m * C;
  M.bottomRightCorner<3, 3>() = I - m * C * C;
  return M;
}

}  // namespace

double MachineModel::total_mass() const {
  double s = 0;
  for (const auto& b : bodies) s += b.mass;
  return s;
}

MachineModel dynamics_model(const Machine& m) {
  MachineModel model;
  model.gravity = m.gravity;
  model.k = static_cast<int>(m.task.size());
  int f = 0;
  for (std::size_t i = 0; i < m.limbs.size(); ++i) {
    const auto& L = m.limbs[i];
    const int limb_start = f;
    for (std::size_t j = 0; j < L.joints.size(); ++j) {
      const auto& J = L.joints[j];
      model.limb_joint_body.push_back(-1);
      if (J.body && (J.body->mass > 0 || !J.body->inertia.isZero(0.0))) {
        model.limb_joint_body.back() = static_cast<int>(model.bodies.size());
        model.bodies.push_back(body_of(*J.body, J.name, MachineBody::Carrier::limb, static_cast<int>(i), static_cast<int>(j)));
      }
      if (static_cast<int>(j) == L.actuated) {
        Actuator a;
        a.name = J.name;
        a.angular = J.type == mechanism::JointType::R;
        a.limb = static_cast<int>(i);
        a.freedom = f;
        a.limb_freedom = f - limb_start;
        a.offset = J.offset;
        a.drive_inertia = J.drive_inertia;
        model.actuators.push_back(a);
      }
      f += mechanism::freedoms(J.type);
    }
  }
  if (m.platform_body && (m.platform_body->mass > 0 || !m.platform_body->inertia.isZero(0.0))) {
    model.platform_body = static_cast<int>(model.bodies.size());
    model.bodies.push_back(body_of(*m.platform_body, "platform", MachineBody::Carrier::platform, -1, -1));
  }
  for (std::size_t j = 0; j < m.head.joints.size(); ++j) {
    const auto& J = m.head.joints[j];
    model.head_joint_body.push_back(-1);
    if (J.body && (J.body->mass > 0 || !J.body->inertia.isZero(0.0))) {
      model.head_joint_body.back() = static_cast<int>(model.bodies.size());
      model.bodies.push_back(body_of(*J.body, J.name, MachineBody::Carrier::head, -1, static_cast<int>(j)));
    }
    Actuator a;
    a.name = J.name;
    a.angular = J.type == mechanism::JointType::R;
    a.head_joint = static_cast<int>(j);
    a.task = m.task_index(J.name);
    a.offset = J.offset;
    a.drive_inertia = J.drive_inertia;
    model.actuators.push_back(a);
  }
  if (model.bodies.empty()) {
    throw InvalidInput(fmt::format(
        "machine {}{}: no masses, so no dynamics: give the moving links a `body` ({{mass: kg, com: [x, y, z] mm, "
        "inertia: [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] kg m^2}}) on the joints that move them, and the platform "
        "`platform: {{body: ...}}` (docs/machine-format.md, \"Masses\")",
        m.name, m.file.empty() ? "" : " (" + m.file + ")"));
  }
  require(static_cast<int>(model.actuators.size()) == model.k,
          fmt::format("machine {}: {} actuators (actuated limb joints and head joints) for {} task coordinates",
                      m.name, model.actuators.size(), model.k));
  return model;
}

void reset(const Machine& m, const MachineModel& model, const PoseData& d, Workspace& ws) {
  mechanism::reset_rates(m, d, ws.rates);
  const int k = model.k;
  auto& t = ws.terms;
  t.M.setZero(k, k);
  t.Cxd.setZero(k);
  t.G.setZero(k);
  t.Mxdd.setZero(k);
  t.tool.setZero(k);
  t.Ja.setZero(k, k);
  t.J_tool.setZero(6, k);
  ws.T.setZero(6, k);
  ws.MT.setZero(6, k);
  ws.T_last.setZero(6, k);
  ws.x_dot.setZero(k);
  ws.x_ddot.setZero(k);
  ws.rhs.setZero(k);
  ws.qdd_bias.setZero(k);
  ws.Mb.setZero(k);
  ws.Ja_inv.setZero(k, k);
  ws.MJ.setZero(k, k);
  ws.Mq.setZero(k, k);
  ws.Ja_scaled.setZero(k, k);
  // ws.lu sizes itself at its first compute() (assigning a new one would copy its unset members)
  ws.row_scale.setOnes(k);
  ws.col_scale.setOnes(k);
  const double L = mechanism::machine_size(m);
  for (int a = 0; a < k; ++a)
    if (model.actuators[static_cast<std::size_t>(a)].angular) ws.row_scale(a) = 1.0 / L;
  for (int j = 0; j < k; ++j)
    if (m.task[static_cast<std::size_t>(j)].angular) ws.col_scale(j) = L;
}

namespace {

/// Adds body b's terms: M += T^T Mb T, Cxd += T^T W_velocity, G -= T^T W_gravity.
void add_body(const MachineBody& b, const mechanism::Placement& P, const Vec6& twist, const Vec6& acc_bias,
              const Vec3& g, Workspace& ws) {
  auto& t = ws.terms;
  const Vec3 c = P(b.com_home);
  const Mat3 I = P.R * b.inertia_home * P.R.transpose();
  const Mat6 Mb = spatial_inertia(b.mass, c, I);
  ws.MT.noalias() = Mb * ws.T;
  t.M.noalias() += ws.T.transpose() * ws.MT;
  const Vec3 v = twist.head<3>(), w = twist.tail<3>();
  const Vec3 vc = v + w.cross(c);
  const Vec3 ac = acc_bias.head<3>() + acc_bias.tail<3>().cross(c) + w.cross(vc);
  Vec6 W;
  W.head<3>() = b.mass * ac;
  W.tail<3>() = I * acc_bias.tail<3>() + w.cross(I * w) + c.cross(W.head<3>());
  t.Cxd.noalias() += ws.T.transpose() * W;
  Vec6 Wg;
  Wg.head<3>() = b.mass * g;
  Wg.tail<3>() = c.cross(Wg.head<3>());
  t.G.noalias() -= ws.T.transpose() * Wg;
}

}  // namespace

PoseStatus task_terms(const Machine& m, const MachineModel& model, const PoseData& d, const double* x_dot,
                      const double* x_ddot, const Vec6& W_tool, Workspace& ws) {
  auto& r = ws.rates;
  mechanism::velocity_map(m, d, r);
  mechanism::acceleration_bias(m, d, x_dot, r);
  const int k = model.k;
  for (int j = 0; j < k; ++j) {
    ws.x_dot(j) = x_dot[j];
    ws.x_ddot(j) = x_ddot[j];
  }
  auto& t = ws.terms;
  t.M.setZero();
  t.Cxd.setZero();
  t.G.setZero();

  // limbs: partial twists and bias accelerations accumulated joint by joint from the base
  for (std::size_t i = 0; i < m.limbs.size(); ++i) {
    ws.T.setZero();
    Vec6 twist = Vec6::Zero(), acc = Vec6::Zero();
    const auto& L = m.limbs[i];
    for (std::size_t j = 0; j < L.joints.size(); ++j) {
      const int jf = r.joint_start[i] + static_cast<int>(j);
      const int f0 = r.freedom_start[static_cast<std::size_t>(jf)];
      for (int f = f0; f < f0 + mechanism::freedoms(L.joints[j].type); ++f) {
        ws.T.noalias() += r.xi.col(f) * r.U.row(f);
        twist += r.xi.col(f) * r.u(f);
        acc += r.xi_dot.col(f) * r.u(f) + r.xi.col(f) * r.u_dot_bias(f);
      }
      const int b = model.limb_joint_body[static_cast<std::size_t>(jf)];
      if (b >= 0)
        add_body(model.bodies[static_cast<std::size_t>(b)], r.after_joint[static_cast<std::size_t>(jf)], twist, acc,
                 model.gravity, ws);
    }
  }
  // platform and head
  ws.T = r.platform;
  Vec6 twist = r.platform * ws.x_dot;
  Vec6 acc = r.platform_acc_bias;
  if (model.platform_body >= 0)
    add_body(model.bodies[static_cast<std::size_t>(model.platform_body)], r.platform_placement, twist, acc,
             model.gravity, ws);
  mechanism::Placement last = r.platform_placement;
  for (std::size_t j = 0; j < m.head.joints.size(); ++j) {
    const auto c = static_cast<Eigen::Index>(j);
    const int tj = r.head_task[j];
    ws.T.col(tj) += r.head_xi.col(c);
    twist += r.head_xi.col(c) * ws.x_dot(tj);
    acc += r.head_xi_dot.col(c) * ws.x_dot(tj);
    last = r.after_head[j];
    const int b = model.head_joint_body[j];
    if (b >= 0) add_body(model.bodies[static_cast<std::size_t>(b)], last, twist, acc, model.gravity, ws);
  }
  ws.T_last = ws.T;
  ws.tool_R = last.R;
  ws.tool_twist = twist;
  ws.tool_acc_bias = acc;

  // drives and the actuator rates
  t.Ja.setZero();
  for (int a = 0; a < k; ++a) {
    const Actuator& A = model.actuators[static_cast<std::size_t>(a)];
    if (A.freedom >= 0) {
      t.Ja.row(a) = r.U.row(A.freedom);
      if (A.drive_inertia > 0) {
        t.M.noalias() += A.drive_inertia * (r.U.row(A.freedom).transpose() * r.U.row(A.freedom));
        t.Cxd.noalias() += r.U.row(A.freedom).transpose() * (A.drive_inertia * r.u_dot_bias(A.freedom));
      }
    } else {
      t.Ja(a, A.task) = 1.0;
      t.M(A.task, A.task) += A.drive_inertia;
    }
  }
  t.Mxdd.noalias() = t.M * ws.x_ddot;

  // the tool: at the tip of the head, or at o
  const Vec3 tip = m.head.present() ? last(m.head.tool) : Vec3(d.p + d.R * m.point);
  ws.tool_tip = tip;
  for (int j = 0; j < k; ++j) {
    const Vec6 Tj = ws.T_last.col(j);
    t.J_tool.col(j) << Tj.head<3>() + Tj.tail<3>().cross(tip), Tj.tail<3>();
  }
  t.tool.noalias() = t.J_tool.transpose() * W_tool;

  // are the task rates fixed by the actuators? (J_a in scaled units: mm and rad * machine size)
  ws.Ja_scaled = ws.row_scale.asDiagonal() * t.Ja * ws.col_scale.asDiagonal();
  ws.lu.compute(ws.Ja_scaled);
  // the pivots' spread as the test (rcond() would allocate its work vectors)
  const auto piv = ws.lu.matrixLU().diagonal().cwiseAbs();
  if (!(piv.minCoeff() > 1e-12 * piv.maxCoeff())) return PoseStatus::singular;
  return PoseStatus::ok;
}

void efforts(const MachineModel& model, Workspace& ws, Efforts& out) {
  const int k = model.k;
  out.total.resize(k);
  out.inertial.resize(k);
  out.velocity.resize(k);
  out.gravity.resize(k);
  out.tool.resize(k);
  const auto& t = ws.terms;
  // with R J_a C the factorised matrix: J_a^T tau = f  <=>  tau = R (R J_a C)^-T (C f)
  auto solve_T = [&](Eigen::VectorXd& tau) {
    ws.rhs.array() *= ws.col_scale.array();
    tau.noalias() = ws.lu.transpose().solve(ws.rhs);
    tau.array() *= ws.row_scale.array();
  };
  // the split is that of the actuator coordinates q (seed 001, eq. 22): inertial = M_q q_ddot with
  // q_ddot = J_a x_ddot + (J_a)_dot x_dot, so the task-space M x_ddot gains M J_a^-1 (J_a)_dot x_dot
  for (int a = 0; a < k; ++a) {
    const Actuator& A = model.actuators[static_cast<std::size_t>(a)];
    ws.rhs(a) = A.freedom >= 0 ? ws.rates.u_dot_bias(A.freedom) : 0.0;
  }
  ws.rhs.array() *= ws.row_scale.cwiseInverse().array();
  ws.qdd_bias.noalias() = ws.lu.solve(ws.rhs);  // C^-1 J_a^-1 (J_a)_dot x_dot
  ws.qdd_bias.array() *= ws.col_scale.array();
  ws.Mb.noalias() = t.M * ws.qdd_bias;
  ws.rhs = t.Mxdd + ws.Mb;
  solve_T(out.inertial);
  ws.rhs = t.Cxd - ws.Mb;
  solve_T(out.velocity);
  ws.rhs = t.G;
  solve_T(out.gravity);
  ws.rhs = -t.tool;
  solve_T(out.tool);
  out.total = out.inertial + out.velocity + out.gravity + out.tool;
}

void actuator_inertia(Workspace& ws) {
  // J_a^-1 = C (R J_a C)^-1 R, from the factorisation of the last task_terms()
  ws.MJ.setZero();
  ws.MJ.diagonal() = ws.row_scale;
  ws.Ja_inv.noalias() = ws.lu.solve(ws.MJ);
  ws.Ja_inv.array().colwise() *= ws.col_scale.array();
  ws.MJ.noalias() = ws.terms.M * ws.Ja_inv;
  ws.Mq.noalias() = ws.Ja_inv.transpose() * ws.MJ;
}

ActuatorSpace actuator_space(const MachineModel& model, Workspace& ws) {
  actuator_inertia(ws);
  ActuatorSpace out;
  out.M = ws.Mq;
  Efforts e;
  efforts(model, ws, e);
  out.Cqd = e.velocity;
  out.G = e.gravity;
  return out;
}

Eigen::MatrixXd coriolis_matrix(const Machine& m, const MachineModel& model, const PoseData& d, const Eigen::VectorXd& x_dot,
                                Workspace& ws, std::vector<Eigen::MatrixXd>* dM_out) {
  const int k = model.k;
  require(x_dot.size() == k, "coriolis_matrix: x_dot has the wrong size");
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(k);
  auto h = [&](const Eigen::VectorXd& v) -> Eigen::VectorXd {
    require(task_terms(m, model, d, v.data(), zero.data(), Vec6::Zero(), ws) == PoseStatus::ok,
            "coriolis_matrix: actuation singularity");
    return ws.terms.Cxd;
  };
  // S[j][k] = 2 B(e_j, e_k) = (h(e_j + e_k) - h(e_j - e_k)) / 2; the rates' scale cancels
  std::vector<std::vector<Eigen::VectorXd>> S(static_cast<std::size_t>(k), std::vector<Eigen::VectorXd>(static_cast<std::size_t>(k)));
  for (int j = 0; j < k; ++j)
    for (int l = j; l < k; ++l) {
      Eigen::VectorXd a = Eigen::VectorXd::Zero(k), b = Eigen::VectorXd::Zero(k);
      a(j) += 1;
      a(l) += 1;
      b(j) += 1;
      b(l) -= 1;
      const Eigen::VectorXd v = j == l ? Eigen::VectorXd(2.0 * h(a) / 4.0) : Eigen::VectorXd((h(a) - h(b)) / 2.0);
      // for j == l: h(2 e_j) = 4 B(e_j, e_j), so 2 B = h(2 e_j) / 2
      S[static_cast<std::size_t>(j)][static_cast<std::size_t>(l)] = v;
      S[static_cast<std::size_t>(l)][static_cast<std::size_t>(j)] = v;
    }
  std::vector<Eigen::MatrixXd> dM(static_cast<std::size_t>(k), Eigen::MatrixXd::Zero(k, k));
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j)
      for (int l = 0; l < k; ++l)
        dM[static_cast<std::size_t>(l)](i, j) =
            0.5 * (S[static_cast<std::size_t>(j)][static_cast<std::size_t>(l)](i) + S[static_cast<std::size_t>(i)][static_cast<std::size_t>(l)](j));
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(k, k);
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j)
      for (int l = 0; l < k; ++l)
        C(i, j) += 0.5 * (dM[static_cast<std::size_t>(l)](i, j) + dM[static_cast<std::size_t>(j)](i, l) - dM[static_cast<std::size_t>(i)](j, l)) * x_dot(l);
  // leave the workspace at the caller's state without rates
  (void)h(zero);
  if (dM_out) *dM_out = std::move(dM);
  return C;
}

double kinetic_energy(const Workspace& ws) { return 0.5 * ws.x_dot.dot(ws.terms.M * ws.x_dot); }

double potential_energy(const MachineModel& model, const mechanism::Rates& r) {
  double U = 0;
  for (const auto& b : model.bodies) {
    mechanism::Placement P = r.platform_placement;
    if (b.carrier == MachineBody::Carrier::limb) {
      const int jf = r.joint_start[static_cast<std::size_t>(b.limb)] + b.joint;
      P = r.after_joint[static_cast<std::size_t>(jf)];
    } else if (b.carrier == MachineBody::Carrier::head) {
      P = r.after_head[static_cast<std::size_t>(b.joint)];
    }
    U -= b.mass * model.gravity.dot(P(b.com_home));
  }
  return U;
}

void actuator_values(const MachineModel& model, const PoseData& d, Eigen::VectorXd& out) {
  out.resize(model.k);
  for (int a = 0; a < model.k; ++a) {
    const Actuator& A = model.actuators[static_cast<std::size_t>(a)];
    const double v = A.limb >= 0 ? d.q[static_cast<std::size_t>(A.limb)][static_cast<std::size_t>(A.limb_freedom)]
                                 : d.head[static_cast<std::size_t>(A.head_joint)];
    out(a) = A.offset + v;
  }
}

PoseStatus state_efforts(const mechanism::Machine& m, const MachineModel& model, PoseData& d, Workspace& ws,
                         const std::vector<double>& x, const double* x_dot, const double* x_ddot, const Vec6& W_tool,
                         Efforts& e, Eigen::VectorXd& q, double* out, std::string& message) {
  PoseStatus st = mechanism::close_loops(m, x, d);
  if (st != PoseStatus::ok && st != PoseStatus::ill_conditioned) {  // from home, in case the warm start was far
    mechanism::reset_to_home(m, d);
    st = mechanism::close_loops(m, x, d);
  }
  if (st == PoseStatus::ill_conditioned) st = PoseStatus::ok;
  if (st == PoseStatus::ok) {
    d.status = PoseStatus::ok;
    st = task_terms(m, model, d, x_dot, x_ddot, W_tool, ws);
    if (st != PoseStatus::ok) message = "the actuators do not fix the task rates here (an actuation singularity)";
  } else {
    message = d.message;
  }
  if (st != PoseStatus::ok) {
    mechanism::reset_to_home(m, d);
    return st;
  }
  efforts(model, ws, e);
  actuator_values(model, d, q);
  const int k = model.k;
  for (int a = 0; a < k; ++a) {
    // + 0.0: a negative zero (a part that vanishes) is printed as 0
    out[a] = q(a) + 0.0;
    out[k + a] = e.total(a) + 0.0;
    out[2 * k + a] = e.gravity(a) + 0.0;
    out[3 * k + a] = e.inertial(a) + 0.0;
    out[4 * k + a] = e.velocity(a) + 0.0;
    out[5 * k + a] = e.tool(a) + 0.0;
  }
  return PoseStatus::ok;
}

double max_coupling(const Eigen::MatrixXd& M) {
  double c = 0;
  for (Eigen::Index i = 0; i < M.rows(); ++i)
    for (Eigen::Index j = 0; j < M.cols(); ++j)
      if (i != j) c = std::max(c, std::abs(M(i, j)) / std::sqrt(M(i, i) * M(j, j)));
  return c;
}

}  // namespace pkm::dynamics
