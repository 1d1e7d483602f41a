// Generic dynamics of format-1 machines (pkm/dynamics/machine.hpp) against the dedicated 3PTT-2R
// model, finite differences, a second formulation and invariants.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <regex>
#include <fstream>
#include <iterator>
#include <cstdio>
#include <unistd.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "pkm/dynamics/machine.hpp"
#include "pkm/io/machine_format1.hpp"
#include "pkm/machines/ptt3_2r/dynamics.hpp"
#include "pkm/machines/ptt3_2r/file.hpp"
#include "pkm/machines/registry.hpp"
#include "pkm/machining/any_machine.hpp"
#include "pkm/machines/ptt3_2r/machining.hpp"
#include "pkm/mechanism/chain.hpp"
#include "pkm/mechanism/closure.hpp"
#include "pkm/mechanism/pose.hpp"
#include "machines/ptt3_2r/trajectory.hpp"

using namespace pkm;
namespace mech = pkm::mechanism;
namespace dyn = pkm::dynamics;
namespace ptt = pkm::machines::ptt3_2r;

namespace {

/// The format-1 3PTT-2R task order is x, y, z, C, A: the dedicated model's x, y, z, th1, th2.
std::vector<double> as_task(const ptt::Vec5& x) { return {x(0), x(1), x(2), x(3), x(4)}; }

double rel(const Eigen::VectorXd& a, const Eigen::VectorXd& b) { return (a - b).norm() / std::max(1e-300, b.norm()); }

}  // namespace

TEST(MachineDynamics, Format1Ptt3EqualsTheDedicatedModelAlongATrajectory) {
  const auto res = machines::resolve("3ptt-2r");
  const mech::Machine& m = res.machine;
  const ptt::Model pm = ptt::Model::defaults();
  const dyn::MachineModel model = dyn::dynamics_model(m);
  mech::PoseData d;
  mech::reset_to_home(m, d);
  dyn::Workspace ws;
  dyn::reset(m, model, d, ws);
  dyn::Efforts e;
  test::ptt::Trajectory tr;  // inside the file's joint limits (saddle heights up to 1050 mm)
  tr.c(2) = 450;
  tr.a(2) = 50;
  double worst = 0;
  for (int s = 0; s < 40; ++s) {
    const double t = 0.1 * s;
    const ptt::Vec5 x = tr.x(t), xd = tr.xd(t), xdd = tr.xdd(t);
    const Vec3 F = tr.F(t);
    ASSERT_EQ(mech::close_loops(m, as_task(x), d), PoseStatus::ok) << d.message;
    Vec6 W;
    W << F, Vec3::Zero();
    ASSERT_EQ(dyn::task_terms(m, model, d, xd.data(), xdd.data(), W, ws), PoseStatus::ok);
    dyn::efforts(model, ws, e);
    const ptt::InverseDynamics ref = ptt::inverse_dynamics_checked(pm, x, xd, xdd, F);
    Eigen::VectorXd tref = ref.tau.total;
    const double r = rel(e.total, tref);
    worst = std::max(worst, r);
    EXPECT_LT(r, 2e4 * test::tol::eps) << "t = " << t << "\ngeneric " << e.total.transpose() << "\ndedicated " << tref.transpose();
    EXPECT_LT(rel(e.gravity, ref.tau.gravity), 2e4 * test::tol::eps);
    EXPECT_LT(rel(e.inertial, ref.tau.inertial), 2e4 * test::tol::eps);
    EXPECT_LT(rel(e.velocity, ref.tau.coriolis), 2e4 * test::tol::eps);
    EXPECT_LT(rel(e.tool, ref.tau.external), 2e4 * test::tol::eps);
  }
  std::printf("worst relative difference of the efforts: %.3g\n", worst);
}

// ---------------------------------------------------------------------------------------------
// Every gallery machine, with bodies given by the test on every link (so the checks do not depend
// on which files carry masses): random masses, COMs and full inertia tensors, drive inertias.

namespace {

/// A random symmetric positive definite inertia (t*mm^2) of a body of mass m (t) and size s (mm).
Mat3 random_inertia(std::mt19937& g, double m, double s) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Mat3 A;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) A(i, j) = u(g);
  return m * s * s * (A * A.transpose() + 0.3 * Mat3::Identity()) / 3.0;
}

/// `m` with a body on every limb joint, the platform and every head joint; drive inertias on the
/// actuators. Masses 1..20 kg; COMs within 30 % of the machine's size of the joint point.
mech::Machine with_bodies(mech::Machine m, unsigned seed) {
  std::mt19937 g(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), mass(1e-3, 2e-2);
  const double L = mech::machine_size(m);
  auto body = [&](const Vec3& near) {
    mech::Body b;
    b.mass = mass(g);
    b.com = near + 0.3 * L * Vec3(u(g), u(g), u(g));
    b.inertia = random_inertia(g, b.mass, 0.2 * L);
    return b;
  };
  for (auto& limb : m.limbs)
    for (auto& J : limb.joints) {
      J.body = body(J.has_point() ? J.at : m.home.head<3>());
      if (J.actuated) J.drive_inertia = J.type == mech::JointType::P ? 0.2 : 5e2;  // t, t*mm^2
    }
  m.platform_body = body(m.home.head<3>());
  for (auto& J : m.head.joints) {
    J.body = body(J.at);
    J.drive_inertia = 3e2;
  }
  return m;
}

/// A pose inside the machine's ranges (or near home), `f` of the way from the middle to the ends.
std::vector<double> pose_in(const mech::Machine& m, std::mt19937& g, double f) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> x;
  for (const auto& t : m.task) {
    const double home = t.pose_index >= 0 ? m.home(t.pose_index) : 0.0;
    const double mid = t.has_range ? 0.5 * (t.min + t.max) : home;
    const double half = t.has_range ? 0.5 * (t.max - t.min) : (t.angular ? 0.1 : 0.05 * mech::machine_size(m));
    x.push_back(mid + f * half * u(g));
  }
  return x;
}

/// Rates scaled to the machine: mm/s of about 20 % of its size, rad/s of about 0.5.
Eigen::VectorXd random_rates(const mech::Machine& m, std::mt19937& g, double lin, double ang) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd v(static_cast<Eigen::Index>(m.task.size()));
  for (std::size_t i = 0; i < m.task.size(); ++i) v(static_cast<Eigen::Index>(i)) = u(g) * (m.task[i].angular ? ang : lin);
  return v;
}

std::vector<double> add(const std::vector<double>& x, const Eigen::VectorXd& a, double s, const Eigen::VectorXd& b, double s2) {
  std::vector<double> y = x;
  for (std::size_t i = 0; i < y.size(); ++i) y[i] += s * a(static_cast<Eigen::Index>(i)) + s2 * b(static_cast<Eigen::Index>(i));
  return y;
}

/// Closes `m` at `x` from `d` (a neighbouring configuration), asserting ok.
void close_at(const mech::Machine& m, const std::vector<double>& x, mech::PoseData& d) {
  const PoseStatus s = mech::close_loops(m, x, d);
  ASSERT_TRUE(s == PoseStatus::ok || s == PoseStatus::ill_conditioned) << m.name << ": " << d.message;
  d.status = PoseStatus::ok;
}

const std::vector<std::string>& gallery() {
  static const std::vector<std::string> names = {"2upr-pru", "3-prs", "3-rrr", "3ptt-2r", "exechon", "hexaglide", "stewart", "tricept"};
  return names;
}

/// Twist and acceleration of the link after limb joint (i, j) from the rates (prefix sums).
void link_motion(const mech::Machine& m, const mech::Rates& r, int i, int j, const Eigen::VectorXd& xdd, Vec6& V, Vec6& A) {
  V.setZero();
  A.setZero();
  const int jf = r.joint_start[static_cast<std::size_t>(i)] + j;
  const int fend = r.freedom_start[static_cast<std::size_t>(jf)] +
                   mech::freedoms(m.limbs[static_cast<std::size_t>(i)].joints[static_cast<std::size_t>(j)].type);
  for (int f = r.freedom_start[static_cast<std::size_t>(r.joint_start[static_cast<std::size_t>(i)])]; f < fend; ++f) {
    V += r.xi.col(f) * r.u(f);
    A += r.xi_dot.col(f) * r.u(f) + r.xi.col(f) * (r.U.row(f).dot(xdd) + r.u_dot_bias(f));
  }
}

}  // namespace

TEST(MachineRates, LinkVelocitiesAndAccelerationsMatchFiniteDifferencesOfTheClosure) {
  // Bounds: the central differences' truncation (h^2 terms) and, for the second difference, the
  // round-off of positions over h^2; measured worst 1.13e-8 (velocity), 8.8e-7 (acceleration),
  // 8 machines x 3 poses. Along x(s) = x0 + s x_dot + s^2/2 x_ddot the link placements from close_loops, differenced
  // (central, step h), against v + w x X and v_dot + w_dot x X + w x v_X of the rates module.
  std::mt19937 g(7);
  double worst_v = 0, worst_a = 0;
  for (const auto& name : gallery()) {
    const mech::Machine m = machines::resolve(name).machine;
    const double L = mech::machine_size(m);
    for (int trial = 0; trial < 3; ++trial) {
      mech::PoseData d0, dp, dm;
      mech::reset_to_home(m, d0);
      const std::vector<double> x0 = pose_in(m, g, 0.3);
      close_at(m, x0, d0);
      const Eigen::VectorXd xd = random_rates(m, g, 0.2 * L, 0.5), xdd = random_rates(m, g, 0.5 * L, 1.0);
      mech::Rates r;
      mech::reset_rates(m, d0, r);
      mech::velocity_map(m, d0, r);
      mech::acceleration_bias(m, d0, xd.data(), r);
      const mech::Rates r0 = r;  // placements at s = 0
      const double h = 1e-4;
      dp = d0;
      dm = d0;
      close_at(m, add(x0, xd, h, xdd, 0.5 * h * h), dp);
      close_at(m, add(x0, xd, -h, xdd, 0.5 * h * h), dm);
      mech::Rates rp = r, rm = r;
      mech::velocity_map(m, dp, rp);
      mech::velocity_map(m, dm, rm);
      for (std::size_t i = 0; i < m.limbs.size(); ++i)
        for (std::size_t j = 0; j < m.limbs[i].joints.size(); ++j) {
          const std::size_t jf = static_cast<std::size_t>(r0.joint_start[i]) + j;
          Vec6 V, A;
          link_motion(m, r0, static_cast<int>(i), static_cast<int>(j), xdd, V, A);
          // a point of the link: its joint's home point moved 0.2 L off
          const Vec3 Xh = (m.limbs[i].joints[j].has_point() ? m.limbs[i].joints[j].at : m.home.head<3>()) + Vec3(0.2 * L, -0.1 * L, 0.15 * L);
          const Vec3 X0 = r0.after_joint[jf](Xh), Xp = rp.after_joint[jf](Xh), Xm = rm.after_joint[jf](Xh);
          const Vec3 v_fd = (Xp - Xm) / (2 * h), a_fd = (Xp - 2 * X0 + Xm) / (h * h);
          const Vec3 w = V.tail<3>(), vX = V.head<3>() + w.cross(X0);
          const Vec3 aX = A.head<3>() + A.tail<3>().cross(X0) + w.cross(vX);
          const double vs = std::max(vX.norm(), 0.2 * L), as = std::max(aX.norm(), 0.5 * L);
          worst_v = std::max(worst_v, (v_fd - vX).norm() / vs);
          worst_a = std::max(worst_a, (a_fd - aX).norm() / as);
          EXPECT_LT((v_fd - vX).norm() / vs, 2e-8) << name << " limb " << i << " joint " << j;
          EXPECT_LT((a_fd - aX).norm() / as, 2e-6) << name << " limb " << i << " joint " << j;
        }
    }
  }
  std::printf("worst relative difference: velocity %.3g, acceleration %.3g\n", worst_v, worst_a);
}

namespace {

/// Task-space terms at (x, xd, xdd) of machine m with `model`, closing from `d`.
struct Eval {
  Eigen::MatrixXd M;
  Eigen::VectorXd Cxd, G, lhs;  // lhs = M xdd + C xd + G
  double T = 0, U = 0;
  Eigen::VectorXd tau, qd;      // efforts and actuator rates
  Eigen::Matrix<double, 6, Eigen::Dynamic> J_tool;
};
Eval evaluate(const mech::Machine& m, const dyn::MachineModel& model, mech::PoseData& d, const std::vector<double>& x,
              const Eigen::VectorXd& xd, const Eigen::VectorXd& xdd, const Vec6& W = Vec6::Zero()) {
  close_at(m, x, d);
  dyn::Workspace ws;
  dyn::reset(m, model, d, ws);
  EXPECT_EQ(dyn::task_terms(m, model, d, xd.data(), xdd.data(), W, ws), PoseStatus::ok);
  Eval e;
  e.M = ws.terms.M;
  e.Cxd = ws.terms.Cxd;
  e.G = ws.terms.G;
  e.lhs = ws.terms.Mxdd + e.Cxd + e.G;
  e.T = dyn::kinetic_energy(ws);
  e.U = dyn::potential_energy(model, ws.rates);
  dyn::Efforts ef;
  dyn::efforts(model, ws, ef);
  e.tau = ef.total;
  e.qd = ws.terms.Ja * xd;
  e.J_tool = ws.terms.J_tool;
  return e;
}

}  // namespace

TEST(MachineDynamics, LagrangeOnTheMassMatrixAndPotentialAgreesWithKane) {
  // Second formulation: Q = M x_ddot + M_dot x_dot - 1/2 d(x_dot^T M x_dot)/dx + dU/dx with M(x)
  // and U(x) from the closure at neighbouring poses, central differences of step h in every task
  // coordinate. Bound: the differences' truncation, measured worst 2.34e-9 (8 machines x 2 states).
  std::mt19937 g(11);
  double worst = 0;
  for (const auto& name : gallery()) {
    const mech::Machine m = with_bodies(machines::resolve(name).machine, 3);
    const dyn::MachineModel model = dyn::dynamics_model(m);
    const double L = mech::machine_size(m);
    const auto k = static_cast<Eigen::Index>(m.task.size());
    for (int trial = 0; trial < 2; ++trial) {
      mech::PoseData d;
      mech::reset_to_home(m, d);
      const std::vector<double> x0 = pose_in(m, g, 0.3);
      const Eigen::VectorXd xd = random_rates(m, g, 0.2 * L, 0.5), xdd = random_rates(m, g, 0.5 * L, 1.0);
      const Eigen::VectorXd zero = Eigen::VectorXd::Zero(k);
      const Eval e0 = evaluate(m, model, d, x0, xd, xdd);
      Eigen::VectorXd Q = e0.M * xdd;
      for (Eigen::Index j = 0; j < k; ++j) {
        const double h = m.task[static_cast<std::size_t>(j)].angular ? 1e-5 : 1e-5 * L;
        std::vector<double> xp = x0, xm = x0;
        xp[static_cast<std::size_t>(j)] += h;
        xm[static_cast<std::size_t>(j)] -= h;
        mech::PoseData dp = d, dm = d;
        const Eval ep = evaluate(m, model, dp, xp, zero, zero), em = evaluate(m, model, dm, xm, zero, zero);
        const Eigen::MatrixXd dM = (ep.M - em.M) / (2 * h);
        Q += dM * xd * xd(j);                  // M_dot x_dot
        Q(j) -= 0.5 * xd.dot(dM * xd);         // -1/2 d(x_dot^T M x_dot)/dx_j
        Q(j) += (ep.U - em.U) / (2 * h);       // dU/dx_j
      }
      const double r = rel(Q, e0.lhs);
      worst = std::max(worst, r);
      EXPECT_LT(r, 5e-9) << name << "\nLagrange " << Q.transpose() << "\nKane     " << e0.lhs.transpose();
    }
  }
  std::printf("worst relative difference Lagrange vs Kane: %.3g\n", worst);
}

TEST(MachineDynamics, PowerOfTheEffortsIsTheRateOfTheEnergy) {
  // Along x(t) = x0 + a sin(w t) (every machine, random bodies, a tool wrench): d(T + U)/dt from a
  // central difference of step dt against tau . q_dot + W . (J_tool x_dot); the residual is the
  // difference's truncation, of order 2 in dt: halving dt divides it by about 4.
  std::mt19937 g(5);
  double worst = 0;
  for (const auto& name : gallery()) {
    const mech::Machine m = with_bodies(machines::resolve(name).machine, 9);
    const dyn::MachineModel model = dyn::dynamics_model(m);
    const double L = mech::machine_size(m);
    const std::vector<double> x0 = pose_in(m, g, 0.2);
    const Eigen::VectorXd a = random_rates(m, g, 0.05 * L, 0.1), w = random_rates(m, g, 3.0, 3.0).cwiseAbs();
    Vec6 W;
    W << 120, -80, 60, 3e3, -2e3, 1e3;  // N, N*mm
    auto state = [&](double t, std::vector<double>& x, Eigen::VectorXd& xd, Eigen::VectorXd& xdd) {
      x = x0;
      xd.resize(a.size());
      xdd.resize(a.size());
      for (Eigen::Index i = 0; i < a.size(); ++i) {
        x[static_cast<std::size_t>(i)] += a(i) * std::sin(w(i) * t);
        xd(i) = a(i) * w(i) * std::cos(w(i) * t);
        xdd(i) = -a(i) * w(i) * w(i) * std::sin(w(i) * t);
      }
    };
    mech::PoseData d;
    mech::reset_to_home(m, d);
    const double t = 0.3;
    std::vector<double> x;
    Eigen::VectorXd xd, xdd;
    state(t, x, xd, xdd);
    const Eval e = evaluate(m, model, d, x, xd, xdd, W);
    const double power = e.tau.dot(e.qd) + W.dot(e.J_tool * xd);
    double res[2];
    for (int s = 0; s < 2; ++s) {
      const double dt = 1e-3 / (1 << s);
      mech::PoseData dp = d, dm = d;
      state(t + dt, x, xd, xdd);
      const Eval ep = evaluate(m, model, dp, x, xd, xdd);
      state(t - dt, x, xd, xdd);
      const Eval em = evaluate(m, model, dm, x, xd, xdd);
      res[s] = std::abs((ep.T + ep.U - em.T - em.U) / (2 * dt) - power);
    }
    const double scale = std::abs(power) + e.tau.cwiseAbs().dot(e.qd.cwiseAbs());
    worst = std::max(worst, res[0] / scale);
    EXPECT_LT(res[0] / scale, 1.5e-6) << name;  // measured worst 7.8e-7
    EXPECT_NEAR(res[0] / res[1], 4.0, 0.2) << name << ": residuals " << res[0] << ", " << res[1];
  }
  std::printf("worst relative power residual at dt = 1 ms: %.3g\n", worst);
}

TEST(MachineDynamics, MassMatrixIsSymmetricPositiveDefiniteBeforeAnySymmetrisation) {
  std::mt19937 g(2);
  for (const auto& name : gallery()) {
    const mech::Machine m = with_bodies(machines::resolve(name).machine, 4);
    const dyn::MachineModel model = dyn::dynamics_model(m);
    const auto k = static_cast<Eigen::Index>(m.task.size());
    for (int trial = 0; trial < 3; ++trial) {
      mech::PoseData d;
      mech::reset_to_home(m, d);
      const Eval e = evaluate(m, model, d, pose_in(m, g, 0.4), Eigen::VectorXd::Zero(k), Eigen::VectorXd::Zero(k));
      // round-off: a sum of 6x6 triple products per body
      EXPECT_LE((e.M - e.M.transpose()).cwiseAbs().maxCoeff(), test::tol::roundoff * e.M.cwiseAbs().maxCoeff()) << name;
      const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(e.M);
      EXPECT_GT(es.eigenvalues().minCoeff(), 0.0) << name;
    }
  }
}

TEST(MachineDynamics, PointMassOnATranslatingPlatformIsTheTextbookJacobianTransposeForm) {
  // The 3PTT-2R's parallel part with its only mass a point on the platform centre and no head
  // mass: tau_s = J^-T m (a - g), J the dedicated kinematics' s_dot = J p_dot; head torques zero.
  const auto res = machines::resolve("3ptt-2r");
  mech::Machine m = res.machine;
  for (auto& l : m.limbs)
    for (auto& J : l.joints) J.body.reset();
  for (auto& J : m.head.joints) J.body.reset();
  mech::Body b;
  b.mass = 0.05;  // 50 kg
  b.com = m.home.head<3>();
  m.platform_body = b;
  const dyn::MachineModel model = dyn::dynamics_model(m);
  std::mt19937 g(3);
  for (int trial = 0; trial < 5; ++trial) {
    const std::vector<double> x = pose_in(m, g, 0.5);
    const Eigen::VectorXd xd = random_rates(m, g, 200, 1), xdd = random_rates(m, g, 2000, 3);
    mech::PoseData d;
    mech::reset_to_home(m, d);
    const Eval e = evaluate(m, model, d, x, xd, xdd);
    const ptt::Kinematics k = ptt::inverse_kinematics_checked(ptt::Model::defaults(), ptt::Vec5(x[0], x[1], x[2], x[3], x[4]));
    const Vec3 f = b.mass * (xdd.head<3>() - m.gravity);
    const Vec3 tau_s = k.J.transpose().lu().solve(f);
    EXPECT_LT((e.tau.head<3>() - tau_s).norm(), test::tol::roundoff * 1e2 * tau_s.norm()) << e.tau.transpose();
    EXPECT_LT(e.tau.tail<2>().norm(), test::tol::roundoff * 1e2 * tau_s.norm());
  }
}

TEST(MachineDynamics, AMachineWithoutMassesIsRefusedNamingWhatIsMissing) {
  mech::Machine m = machines::resolve("3ptt-2r").machine;
  for (auto& l : m.limbs)
    for (auto& J : l.joints) J.body.reset();
  for (auto& J : m.head.joints) J.body.reset();
  m.platform_body.reset();
  try {
    (void)dyn::dynamics_model(m);
    FAIL() << "no error";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("no masses"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("`body`"), std::string::npos) << e.what();
  }
}

TEST(MachineDynamics, Format1Ptt3EqualsTheDedicatedModelAlongTheMachiningCasesAndAtRandomStates) {
  // efforts and their parts, M_q, C_q q_dot and G_q in the actuator coordinates. Both models are
  // exact, so only round-off differs: bound 2e4 eps relative (measured worst 4.4e-13 = 2000 eps,
  // in the velocity-product part, small next to the others; the issue asks for 1e-9)
  const auto res = machines::resolve("3ptt-2r");
  const mech::Machine& m = res.machine;
  const ptt::Model pm = ptt::Model::defaults();
  const dyn::MachineModel model = dyn::dynamics_model(m);
  double worst = 0;
  auto compare = [&](const ptt::Vec5& x, const ptt::Vec5& xd, const ptt::Vec5& xdd, const Vec3& F, mech::PoseData& d) {
    close_at(m, as_task(x), d);
    dyn::Workspace ws;
    dyn::reset(m, model, d, ws);
    Vec6 W;
    W << F, Vec3::Zero();
    ASSERT_EQ(dyn::task_terms(m, model, d, xd.data(), xdd.data(), W, ws), PoseStatus::ok);
    dyn::Efforts e;
    dyn::efforts(model, ws, e);
    const dyn::ActuatorSpace as = dyn::actuator_space(model, ws);
    const ptt::InverseDynamics ref = ptt::inverse_dynamics_checked(pm, x, xd, xdd, F);
    const ptt::JointSpace js = ptt::joint_space(pm, ptt::inverse_kinematics_checked(pm, x), xd);
    const double r[] = {rel(e.total, ref.tau.total), rel(e.inertial, ref.tau.inertial), rel(e.velocity, ref.tau.coriolis),
                        rel(e.gravity, ref.tau.gravity), (as.M - js.M).norm() / js.M.norm(), rel(as.G, js.G)};
    const double bound = 2e4 * test::tol::eps;
    for (double v : r) {
      worst = std::max(worst, v);
      EXPECT_LT(v, bound) << "x = " << x.transpose();
    }
    if (xd.norm() > 0) {
      worst = std::max(worst, rel(as.Cqd, js.Cqd));
      EXPECT_LT(rel(as.Cqd, js.Cqd), bound);
    }
  };
  for (const auto& name : machining::case_names()) {
    const auto samples = ptt::simulate(pm, machining::named_case(name));
    mech::PoseData d;
    mech::reset_to_home(m, d);
    for (std::size_t i = 0; i < samples.size(); i += std::max<std::size_t>(1, samples.size() / 60)) {
      const auto& s = samples[i];
      compare(s.x, s.x_dot, s.x_ddot, s.force.total, d);
    }
  }
  std::mt19937 g(13);
  for (int trial = 0; trial < 30; ++trial) {
    mech::PoseData d;
    mech::reset_to_home(m, d);
    const std::vector<double> x = pose_in(m, g, 0.8);
    const Eigen::VectorXd xd = random_rates(m, g, 300, 2), xdd = random_rates(m, g, 3000, 10);
    compare(ptt::Vec5(x[0], x[1], x[2], x[3], x[4]), xd, xdd, Vec3(30, -20, 50), d);
  }
  std::printf("worst relative difference (efforts, parts, M_q, C_q q_dot, G_q): %.3g\n", worst);
}

TEST(AnyMachineMachining, Format1Ptt3FollowsTheBenchmarkAsTheDedicatedModelDoes) {
  // The generic tool-pose inverse (Newton on tip and direction) and dynamics on machines/3ptt-2r.yaml
  // against the dedicated simulation (explicit head angles, dedicated dynamics): task states and
  // efforts along the three cases.
  const auto res = machines::resolve("3ptt-2r");
  double worst_x = 0, worst_tau = 0, worst_res = 0;
  for (const auto& name : machining::case_names()) {
    const auto mc = machining::named_case(name);
    const auto ref = ptt::simulate(ptt::Model::defaults(), mc);
    const auto any = machining::simulate_any(res.machine, mc, Vec3::Zero(), true);
    ASSERT_EQ(ref.size(), any.size());
    std::size_t compared = 0;
    for (std::size_t i = 0; i < ref.size(); ++i) {
      // near the 2R head's singularity (A -> 0 with A moving) the tool fixes C only weakly: the
      // dedicated law's C and the Newton solution part there; compared where |A| > 0.02 rad or A
      // stays 0 (3axis)
      if (!(std::abs(ref[i].x(4)) > 0.02 || name == "3axis")) continue;
      ++compared;
      Eigen::VectorXd x(5);
      for (int c = 0; c < 5; ++c) x(c) = any[i].x[static_cast<std::size_t>(c)];
      const Eigen::VectorXd xr = ref[i].x;
      worst_x = std::max(worst_x, (x - xr).cwiseAbs().maxCoeff());
      const Eigen::VectorXd tr = ref[i].tau.total;
      worst_tau = std::max(worst_tau, rel(any[i].tau.total, tr));
      worst_res = std::max(worst_res, std::abs(any[i].power_residual - ref[i].power_residual) /
                                          std::max(1.0, std::abs(ref[i].power_actuators)));
    }
    EXPECT_GT(compared, ref.size() / 2) << name;
  }
  std::printf("worst: task state %.3g (mm or rad), efforts %.3g relative, power residual %.3g\n", worst_x, worst_tau, worst_res);
  // Newton stops at 1e-10 of the machine size (0.08 um here): measured 2.0e-8 mm/rad, 2.3e-9
  EXPECT_LT(worst_x, 5e-8);
  EXPECT_LT(worst_tau, 5e-9);
}

TEST(MachineDynamics, CoriolisMatrixMakesMdotMinus2CSkewAndGivesTheVelocityProductForce) {
  // C from the Christoffel symbols of M (derivatives of M by polarisation of the exact
  // velocity-product force): C x_dot equals that force (round-off), and M_dot - 2C is skew with
  // M_dot from central differences of M along x_dot (test only; truncation, measured printed).
  std::mt19937 g(21);
  double worst_skew = 0, worst_dM = 0;
  for (const auto& name : gallery()) {
    const mech::Machine m = with_bodies(machines::resolve(name).machine, 5);
    const dyn::MachineModel model = dyn::dynamics_model(m);
    const double L = mech::machine_size(m);
    const auto k = static_cast<Eigen::Index>(m.task.size());
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(k);
    mech::PoseData d;
    mech::reset_to_home(m, d);
    const std::vector<double> x0 = pose_in(m, g, 0.3);
    const Eigen::VectorXd xd = random_rates(m, g, 0.2 * L, 0.5);
    const Eval e0 = evaluate(m, model, d, x0, xd, zero);
    dyn::Workspace ws;
    dyn::reset(m, model, d, ws);
    std::vector<Eigen::MatrixXd> dM;
    const Eigen::MatrixXd C = dyn::coriolis_matrix(m, model, d, xd, ws, &dM);
    EXPECT_LT((C * xd - e0.Cxd).norm(), test::tol::roundoff * 1e2 * e0.Cxd.norm() + 1e-300) << name;
    const double h = 1e-6;
    mech::PoseData dp = d, dm = d;
    const Eval ep = evaluate(m, model, dp, add(x0, xd, h, zero, 0), zero, zero);
    const Eval em = evaluate(m, model, dm, add(x0, xd, -h, zero, 0), zero, zero);
    const Eigen::MatrixXd Mdot = (ep.M - em.M) / (2 * h);
    Eigen::MatrixXd dM_xd = Eigen::MatrixXd::Zero(k, k);
    for (Eigen::Index l = 0; l < k; ++l) dM_xd += dM[static_cast<std::size_t>(l)] * xd(l);
    const Eigen::MatrixXd N = Mdot - 2 * C;
    worst_skew = std::max(worst_skew, (N + N.transpose()).norm() / Mdot.norm());
    worst_dM = std::max(worst_dM, (dM_xd - Mdot).norm() / Mdot.norm());
    // the differences' round-off, eps |M| / (h |M_dot|): measured worst 5.9e-8 and 2.9e-8
    EXPECT_LT((N + N.transpose()).norm() / Mdot.norm(), 1e-7) << name;
    EXPECT_LT((dM_xd - Mdot).norm() / Mdot.norm(), 6e-8) << name;
  }
  std::printf("worst relative: M_dot - 2C + its transpose %.3g, dM/dx x_dot against differences %.3g\n", worst_skew, worst_dM);
}

TEST(MachineDynamics, ADedicated3Ptt2RFileMeansTheSameMachineThroughTheGenericPath) {
  // A dedicated file with non-default head bodies, drives, gravity and stroke: its format-1
  // translation (what every dynamics command now runs) gives the dedicated model's efforts.
  std::ifstream in(std::string(PKM_SOURCE_DIR) + "/machines/dedicated/3ptt-2r.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto replace = [&](const std::string& a, const std::string& b) {
    const auto p = text.find(a);
    ASSERT_NE(p, std::string::npos) << a;
    text.replace(p, a.size(), b);
  };
  replace("h1_com: [40, 0, -80]", "h1_com: [35, 12, -70]");
  replace("h1_inertia: [0.08, 0.08, 0.05]", "h1_inertia: [0.09, 0.07, 0.04]");
  replace("h2_com: [30, 0, -80]", "h2_com: [25, -8, -95]");
  replace("h2_inertia: [0.06, 0.06, 0.02]", "h2_inertia: [0.05, 0.065, 0.025]");
  replace("gravity: 9.81", "gravity: 9.79");
  replace("# stroke: [0, 850]", "stroke: [100, 1100]");
  replace("screw_reflected_mass: 0", "screw_reflected_mass: 150");
  replace("rotor_inertia_C: 0", "rotor_inertia_C: 0.002");
  replace("rotor_inertia_A: 0", "rotor_inertia_A: 0.0015");
  const std::string path = ::testing::TempDir() + "/pkm_dedicated_3ptt2r_" + std::to_string(::getpid()) + ".yaml";
  {
    std::ofstream f(path);
    f << text;
  }
  const auto res = machines::resolve(path);
  const ptt::Model dedicated = ptt::load_file(path);  // the reference: the dedicated model of the same file
  std::remove(path.c_str());
  const mech::Machine& m = res.machine;
  const dyn::MachineModel model = dyn::dynamics_model(m);
  std::mt19937 g(31);
  double worst = 0;
  for (int trial = 0; trial < 20; ++trial) {
    mech::PoseData d;
    mech::reset_to_home(m, d);
    const std::vector<double> x = pose_in(m, g, 0.6);
    const Eigen::VectorXd xd = random_rates(m, g, 300, 2), xdd = random_rates(m, g, 3000, 10);
    const Vec3 F(20, -10, 30);
    Vec6 W;
    W << F, Vec3::Zero();
    const Eval e = evaluate(m, model, d, x, xd, xdd, W);
    const ptt::Vec5 xv(x[0], x[1], x[2], x[3], x[4]);
    const ptt::InverseDynamics ref = ptt::inverse_dynamics_checked(dedicated, xv, xd, xdd, F);
    const Eigen::VectorXd tr = ref.tau.total;
    worst = std::max(worst, rel(e.tau, tr));
  }
  std::printf("dedicated file through the generic path: worst %.3g\n", worst);
  EXPECT_LT(worst, 2e4 * test::tol::eps);
  // the stroke reaches the format-1 limits: a saddle height of 1100 + is refused
  mech::PoseData d;
  mech::reset_to_home(m, d);
  EXPECT_EQ(mech::close_loops(m, {0, 0, 700, 0, 0}, d), PoseStatus::limit) << d.message;
}

namespace {
/// A twist about O in the rank tests' scaled form: [(v + w x c) / L; w].
Vec6 scaled(const Vec6& t, const Vec3& c, double L) {
  Vec6 s;
  s << (t.head<3>() + t.tail<3>().cross(c)) / L, t.tail<3>();
  return s;
}
}  // namespace

TEST(MachineRates, AnIdleSpinTakesTheMinimumNormRatesAndTheLoopsStayClosed) {
  // The Hexaglide with P-S-S legs (its U joints made balls): each leg has 7 freedoms of rank 6,
  // the spin of the rod about its axis is idle (the eigenvector path of the rates). Every limb's
  // velocity and acceleration closure holds for the rates found (round-off: measured 3.4e-15),
  // and the idle spin's rates are the minimum-norm ones (orthogonal to the spin's null
  // direction: 1.9e-16).
  std::ifstream in(std::string(PKM_SOURCE_DIR) + "/machines/hexaglide.yaml");
  std::string text, line;
  const std::regex u(R"(type: U, at: (\[[^\]]*\]), axes: .*\}$)");
  while (std::getline(in, line)) text += std::regex_replace(line, u, "type: S, at: $1}") + "\n";
  ASSERT_EQ(text.find("type: U"), std::string::npos);
  const mech::Machine m = io::parse_format1(text, "hexaglide-pss.yaml");
  std::mt19937 g(41);
  double worst_v = 0, worst_a = 0, worst_null = 0;
  for (int trial = 0; trial < 5; ++trial) {
    mech::PoseData d;
    mech::reset_to_home(m, d);
    const std::vector<double> x0 = pose_in(m, g, 0.3);
    close_at(m, x0, d);
    const double L = mech::machine_size(m);
    const Eigen::VectorXd xd = random_rates(m, g, 0.2 * L, 0.5), xdd = random_rates(m, g, 0.5 * L, 1.0);
    mech::Rates r;
    mech::reset_rates(m, d, r);
    mech::velocity_map(m, d, r);
    mech::acceleration_bias(m, d, xd.data(), r);
    const Eigen::VectorXd ud = r.U * xdd + r.u_dot_bias;
    const Vec6 V = r.platform * xd, A = r.platform * xdd + r.platform_acc_bias;
    for (std::size_t i = 0; i < m.limbs.size(); ++i) {
      const int f0 = r.freedom_start[static_cast<std::size_t>(r.joint_start[i])];
      const int nf = static_cast<int>(d.q[i].size());
      Vec6 v = Vec6::Zero(), a = Vec6::Zero();
      for (int f = f0; f < f0 + nf; ++f) {
        v += r.xi.col(f) * r.u(f);
        a += r.xi.col(f) * ud(f) + r.xi_dot.col(f) * r.u(f);
      }
      const Vec6 sv = scaled(v - V, d.p, L), sa = scaled(a - A, d.p, L);
      worst_v = std::max(worst_v, sv.norm() / scaled(V, d.p, L).norm());
      worst_a = std::max(worst_a, sa.norm() / scaled(A, d.p, L).norm());
      // the idle direction: rates n with sum xi_f n_f = 0; the minimum-norm u has no part along it
      Eigen::MatrixXd W(6, nf);
      for (int f = 0; f < nf; ++f) W.col(f) = scaled(r.xi.col(f0 + f), d.p, L);
      const Eigen::FullPivLU<Eigen::MatrixXd> lu(W);
      ASSERT_EQ(lu.kernel().cols(), 1) << "leg " << i << ": one idle freedom";
      Eigen::VectorXd n = lu.kernel().col(0);
      Eigen::VectorXd us = r.u.segment(f0, nf);
      for (int f = 0; f < nf; ++f)
        if (m.limbs[i].joints[0].type == mech::JointType::P && f == 0) {
          n(f) /= L;  // the slider's rate in machine lengths, as the minimum norm weighs it
          us(f) /= L;
        }
      worst_null = std::max(worst_null, std::abs(n.normalized().dot(us)) / us.norm());
    }
  }
  std::printf("idle spin: velocity closure %.2g, acceleration closure %.2g, along the idle direction %.2g\n", worst_v, worst_a,
              worst_null);
  EXPECT_LT(worst_v, 1e3 * test::tol::eps);
  EXPECT_LT(worst_a, 1e3 * test::tol::eps);
  EXPECT_LT(worst_null, 1e3 * test::tol::eps);
}
