// Independent check (c) of issue 3: the 3PTT-2R written as MJCF (machines/ptt3_2r/mjcf.hpp) and
// evaluated by MuJoCo. The closed-loop state is solved with MuJoCo's own constraint residuals
// and Jacobians; the actuator efforts come from MuJoCo's mass matrix (mj_fullM on qM), bias
// forces (qfrc_bias: gravity, Coriolis, centrifugal), equality-constraint Jacobian (efc_J) and
// tool-tip Jacobian (mj_jac), by a square solve of
//   M qacc + qfrc_bias = S^T tau + J_eq^T lambda + J_tip^T F.
// mj_inverse is not used (its soft constraints are off by hundreds of newtons here).
// See docs/mujoco-check.md.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <unistd.h>

#include <Eigen/Dense>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "pkm/core/units.hpp"
#include "pkm/machines/ptt3_2r/dynamics.hpp"
#include "pkm/machines/ptt3_2r/mjcf.hpp"
#include "load_mjcf.hpp"
#include "support/near.hpp"
#include "support/tolerances.hpp"

namespace {

using namespace pkm;
using namespace pkm::machines::ptt3_2r;
using MatX = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using VecX = Eigen::VectorXd;

constexpr double kM = 1e-3;  // mm -> m

/// A compiled MuJoCo model of the machine, with the indices the check needs.
class MjMachine {
 public:
  explicit MjMachine(const Model& pm, const MjcfOptions& opt = {}) : MjMachine(to_mjcf(pm, opt)) {}
  explicit MjMachine(const std::string& xml) {
    m = test::load_mjcf(xml);
    d = mj_makeData(m);
    nv = m->nv;
    for (int i = 0; i < 3; ++i) {
      slide_dof[i] = dof("s" + std::to_string(i + 1));
      dep.push_back(slide_dof[i]);
      for (const char* side : {"a", "b"}) {
        const std::string leg = "leg" + std::to_string(i + 1) + side;
        const int alpha = dof(leg + "_alpha"), beta = dof(leg + "_beta");
        hooke_dof.push_back({alpha, beta});
        dep.push_back(alpha);
        dep.push_back(beta);
        site_end.push_back(id(mjOBJ_SITE, leg + "_end"));
        site_joint.push_back(id(mjOBJ_SITE, leg + "_joint"));
      }
    }
    const int fj = id(mjOBJ_JOINT, "platform");
    free_qpos = m->jnt_qposadr[fj];
    free_dof = m->jnt_dofadr[fj];
    c_dof = dof("C");
    a_dof = dof("A");
    tip_site = id(mjOBJ_SITE, "tip");
    h2_body = id(mjOBJ_BODY, "H2");
  }
  ~MjMachine() {
    mj_deleteData(d);
    mj_deleteModel(m);
  }
  MjMachine(const MjMachine&) = delete;
  MjMachine& operator=(const MjMachine&) = delete;

  int id(int type, const std::string& name) const {
    const int i = mj_name2id(m, type, name.c_str());
    if (i < 0) throw std::runtime_error("MJCF has no object named " + name);
    return i;
  }
  /// dof index of a 1-dof joint (slide/hinge); for these qpos index = jnt_qposadr.
  int dof(const std::string& name) const { return m->jnt_dofadr[id(mjOBJ_JOINT, name)]; }
  int qpos_of_dof(int v) const { return m->jnt_qposadr[m->dof_jntid[v]]; }

  /// Equality rows after mj_fwdPosition: residual (18) and Jacobian (18 x nv).
  VecX eq_pos() const { return Eigen::Map<const VecX>(d->efc_pos, d->ne); }
  MatX eq_jac() const { return Eigen::Map<const MatX>(d->efc_J, d->ne, nv); }
  MatX eq_jac_cols(const std::vector<int>& cols) const {
    const MatX J = eq_jac();
    MatX Jc(J.rows(), static_cast<Eigen::Index>(cols.size()));
    for (std::size_t c = 0; c < cols.size(); ++c) Jc.col(static_cast<Eigen::Index>(c)) = J.col(cols[c]);
    return Jc;
  }

  /// Constraint accelerations a(link end) - a(platform joint) of the six connects (18), from
  /// MuJoCo's body accelerations (mj_rnePostConstraint on d->qacc) at the current qpos, qvel.
  VecX eq_acc() const {
    mj_rnePostConstraint(m, d);
    VecX a(3 * 6);
    for (int k = 0; k < 6; ++k) {
      mjtNum a1[6], a2[6];
      mj_objectAcceleration(m, d, mjOBJ_SITE, site_end[static_cast<std::size_t>(k)], a1, 0);
      mj_objectAcceleration(m, d, mjOBJ_SITE, site_joint[static_cast<std::size_t>(k)], a2, 0);
      for (int j = 0; j < 3; ++j) a(3 * k + j) = a1[3 + j] - a2[3 + j];
    }
    return a;
  }

  mjModel* m = nullptr;
  mjData* d = nullptr;
  int nv = 0;
  std::array<int, 3> slide_dof{};
  std::vector<std::array<int, 2>> hooke_dof;  ///< per link (leg-major, a then b): alpha, beta
  std::vector<int> dep;                       ///< dependent dofs: slides and link hinges (15)
  std::vector<int> site_end, site_joint;      ///< per connect: site on the link end, site on the platform
  int free_qpos = 0, free_dof = 0, c_dof = 0, a_dof = 0, tip_site = 0, h2_body = 0;
};

/// A MuJoCo state closed by MuJoCo's own constraints, and what MuJoCo says about it.
struct MjState {
  VecX qpos, qvel, qacc;
  double pos_residual = 0;  ///< max |efc_pos| of the equalities, m
  double acc_residual = 0;  ///< max |J qacc + J_dot qvel| of the equalities, m/s^2
  Vec5 tau = Vec5::Zero();  ///< MuJoCo efforts [F1 F2 F3 (N) T_C T_A (N*mm)]
  double cond = 0;          ///< condition number of [S^T J_eq^T]
  double kinetic = 0;       ///< 1/2 qvel^T M qvel, J
  double rne_diff = 0;      ///< |mj_rne(qacc) - (M qacc + qfrc_bias)|_inf / |M qacc + qfrc_bias|_inf
  MatX G;                   ///< d qvel / d x_dot (nv x 5), SI per pkm unit converted: columns for m/s and rad/s
};

/// Sets the task position x (mm, rad) and closes the loops by Gauss-Newton on the dependent
/// joints with MuJoCo's efc_pos / efc_J (platform orientation held at identity).
double close_position(MjMachine& mj, const Vec5& x) {
  mjModel* m = mj.m;
  mjData* d = mj.d;
  for (int i = 0; i < m->nq; ++i) d->qpos[i] = m->qpos0[i];
  for (int j = 0; j < 3; ++j) d->qpos[mj.free_qpos + j] = x(j) * kM;
  d->qpos[mj.free_qpos + 3] = 1;
  for (int j = 4; j < 7; ++j) d->qpos[mj.free_qpos + j] = 0;
  d->qpos[mj.qpos_of_dof(mj.c_dof)] = x(3);
  d->qpos[mj.qpos_of_dof(mj.a_dof)] = x(4);
  double res = 0;
  for (int it = 0; it < 30; ++it) {
    mj_fwdPosition(m, d);
    const VecX r = mj.eq_pos();
    res = r.cwiseAbs().maxCoeff();
    if (res < 1e-15) break;
    const VecX dq = mj.eq_jac_cols(mj.dep).colPivHouseholderQr().solve(-r);
    for (std::size_t c = 0; c < mj.dep.size(); ++c)
      d->qpos[mj.qpos_of_dof(mj.dep[c])] += dq(static_cast<Eigen::Index>(c));
  }
  mj_fwdPosition(m, d);
  if (d->nefc != d->ne || d->ne != 18)
    throw std::runtime_error("expected only the 18 equality rows, got nefc = " + std::to_string(d->nefc) +
                             ", ne = " + std::to_string(d->ne));
  return mj.eq_pos().cwiseAbs().maxCoeff();
}

/// qvel with the independent speeds (platform translation, zero rotation, head rates) set to
/// x_dot (mm/s, rad/s) and the dependent ones from J_eq qvel = 0.
VecX close_velocity(const MjMachine& mj, const Vec5& x_dot) {
  VecX qv = VecX::Zero(mj.nv);
  for (int j = 0; j < 3; ++j) qv(mj.free_dof + j) = x_dot(j) * kM;
  qv(mj.c_dof) = x_dot(3);
  qv(mj.a_dof) = x_dot(4);
  const VecX rhs = -(mj.eq_jac() * qv);
  const VecX dep = mj.eq_jac_cols(mj.dep).colPivHouseholderQr().solve(rhs);
  for (std::size_t c = 0; c < mj.dep.size(); ++c) qv(mj.dep[c]) = dep(static_cast<Eigen::Index>(c));
  return qv;
}

/// Full MuJoCo evaluation at (x, x_dot, x_ddot) with tool force F (N, on the tool tip).
MjState mujoco_efforts(MjMachine& mj, const Vec5& x, const Vec5& x_dot, const Vec5& x_ddot, const Vec3& F) {
  mjModel* m = mj.m;
  mjData* d = mj.d;
  const int nv = mj.nv;
  MjState s;
  s.pos_residual = close_position(mj, x);
  s.qpos = Eigen::Map<const VecX>(d->qpos, m->nq);

  // velocities
  s.qvel = close_velocity(mj, x_dot);
  s.G.resize(nv, 5);
  for (int k = 0; k < 5; ++k) {
    Vec5 e = Vec5::Zero();
    e(k) = k < 3 ? 1.0 / kM : 1.0;  // 1 m/s or 1 rad/s
    s.G.col(k) = close_velocity(mj, e);
  }
  Eigen::Map<VecX>(d->qvel, nv) = s.qvel;

  // accelerations: bias J_dot qvel from the body accelerations at qacc = 0
  mj_fwdVelocity(m, d);
  Eigen::Map<VecX>(d->qacc, nv).setZero();
  const VecX c = mj.eq_acc();
  VecX qa = VecX::Zero(nv);
  for (int j = 0; j < 3; ++j) qa(mj.free_dof + j) = x_ddot(j) * kM;
  qa(mj.c_dof) = x_ddot(3);
  qa(mj.a_dof) = x_ddot(4);
  const VecX rhs = -(mj.eq_jac() * qa + c);
  const VecX dep = mj.eq_jac_cols(mj.dep).colPivHouseholderQr().solve(rhs);
  for (std::size_t k = 0; k < mj.dep.size(); ++k) qa(mj.dep[k]) = dep(static_cast<Eigen::Index>(k));
  s.qacc = qa;
  Eigen::Map<VecX>(d->qacc, nv) = qa;
  s.acc_residual = mj.eq_acc().cwiseAbs().maxCoeff();

  // MuJoCo's own M, bias, J_eq, actuator moments and tip Jacobian (mj_fwdPosition + mj_fwdVelocity done)
  MatX M(nv, nv);
  mj_fullM(m, M.data(), d->qM);
  const VecX bias = Eigen::Map<const VecX>(d->qfrc_bias, nv);
  const MatX S = Eigen::Map<const MatX>(d->actuator_moment, m->nu, nv);
  const MatX Jeq = mj.eq_jac();
  MatX Jtip(3, nv);
  mj_jac(m, d, Jtip.data(), nullptr, d->site_xpos + 3 * mj.tip_site, mj.h2_body);
  s.kinetic = 0.5 * s.qvel.dot(M * s.qvel);
  VecX rne(nv);
  mj_rne(m, d, 1, rne.data());  // MuJoCo's recursive Newton-Euler on the same qacc: a second route to M qacc + bias
  const VecX Mqa_bias = M * qa + bias;
  s.rne_diff = (rne - Mqa_bias).cwiseAbs().maxCoeff() / Mqa_bias.cwiseAbs().maxCoeff();

  MatX A(nv, m->nu + d->ne);
  A << S.transpose(), Jeq.transpose();
  const VecX b = M * qa + bias - Jtip.transpose() * Eigen::Vector3d(F);
  Eigen::FullPivLU<MatX> lu(A);
  const VecX z = lu.solve(b);
  Eigen::JacobiSVD<MatX> svd(A);
  s.cond = svd.singularValues()(0) / svd.singularValues()(svd.singularValues().size() - 1);
  for (int k = 0; k < 5; ++k) s.tau(k) = z(k) * (k < 3 ? 1.0 : units::N_m);  // N, N*mm
  return s;
}

/// Random reachable state: p in the r <= 250 mm disc, z in [350, 650] mm, |th1| <= 3 rad, |th2| <= 1 rad.
struct RandomState {
  Vec5 x, xd, xdd;
  Vec3 F;
};
RandomState random_state(std::mt19937& rng) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  RandomState r;
  double px, py;
  do {
    px = 250 * U(rng);
    py = 250 * U(rng);
  } while (px * px + py * py > 250.0 * 250.0);
  r.x << px, py, 500 + 150 * U(rng), 3.0 * U(rng), 1.0 * U(rng);
  r.xd << 300 * U(rng), 300 * U(rng), 300 * U(rng), 3 * U(rng), 3 * U(rng);        // mm/s, rad/s
  r.xdd << 3000 * U(rng), 3000 * U(rng), 3000 * U(rng), 20 * U(rng), 20 * U(rng);  // mm/s^2, rad/s^2
  r.F << 50 * U(rng), 50 * U(rng), 50 * U(rng);                                    // N
  return r;
}

/// Largest |a_i - b_i| / |b_i| over the five efforts.
double worst_rel(const Vec5& a, const Vec5& b) {
  double w = 0;
  for (int i = 0; i < 5; ++i) w = std::max(w, test::rel_err(a(i), b(i)));
  return w;
}

constexpr double kEffortTol = test::tol::mujoco::effort;
constexpr double kClosure = test::tol::mujoco::closure;

TEST(MujocoModel, CompilesAssembledWithTheModelsMasses) {
  const Model pm = Model::defaults();
  MjMachine mj(pm);
  EXPECT_EQ(mj.m->nq, 24);
  EXPECT_EQ(mj.m->nv, 23);
  EXPECT_EQ(mj.m->nu, 5);
  EXPECT_EQ(mj.m->neq, 6);
  const double total_kg = (3 * pm.saddle_mass + 6 * pm.link_mass + pm.platform_mass + pm.h1_mass + pm.h2_mass) * 1e3;
  EXPECT_NEAR(mj_getTotalmass(mj.m), total_kg, 1e-12 * total_kg);
  // qpos0 is assembled: the connect residual is rounding only, and MuJoCo's second anchor
  // (computed at qpos0) is the platform joint site.
  mj_fwdPosition(mj.m, mj.d);
  EXPECT_EQ(mj.d->ne, 18);
  EXPECT_EQ(mj.d->nefc, 18);
  for (int r = 0; r < mj.d->nefc; ++r) EXPECT_EQ(mj.d->efc_type[r], mjCNSTR_EQUALITY);
  EXPECT_LT(mj.eq_pos().cwiseAbs().maxCoeff(), kClosure);
  for (int k = 0; k < 6; ++k) {
    const Eigen::Map<const Eigen::Vector3d> anchor2(mj.m->eq_data + mjNEQDATA * k + 3);
    const Eigen::Map<const Eigen::Vector3d> site(mj.m->site_pos + 3 * mj.site_joint[static_cast<std::size_t>(k)]);
    EXPECT_LT((anchor2 - site).norm(), 1e-15);
  }
}

TEST(MujocoModel, WriterRejectsBadOptions) {
  const Model pm = Model::defaults();
  MjcfOptions far;
  far.reference << 600, 0, 500, 0, 0;  // |p_xy - R_eff u_i| >= L for leg 2
  EXPECT_THROW(to_mjcf(pm, far), PoseError);
  MjcfOptions tiny;
  tiny.point_inertia = 0;
  EXPECT_THROW(to_mjcf(pm, tiny), InvalidInput);
  MjcfOptions soft;
  soft.constraint_timeconst = 1e-4;  // below 2 timestep
  EXPECT_THROW(to_mjcf(pm, soft), InvalidInput);
  Model bad = pm;
  bad.link_length = -1;
  EXPECT_THROW(to_mjcf(bad), InvalidInput);
}

TEST(MujocoModel, JointValuesEqualPkmCoordinates) {
  // Closing the loops with MuJoCo's own residuals reproduces pkm's inverse kinematics: saddle
  // heights (slide values) and the Hooke angles alpha, beta of every link.
  const Model pm = Model::defaults();
  MjMachine mj(pm);
  std::mt19937 rng(7);
  double worst_s = 0, worst_angle = 0, worst_rate = 0, worst_acc = 0;
  for (int n = 0; n < 10; ++n) {
    const RandomState r = random_state(rng);
    const Kinematics kin = inverse_kinematics_checked(pm, r.x);
    const double res = close_position(mj, r.x);
    EXPECT_LT(res, kClosure);
    for (int i = 0; i < 3; ++i) {
      const double s_mj = mj.d->qpos[mj.qpos_of_dof(mj.slide_dof[static_cast<std::size_t>(i)])] / kM;
      EXPECT_NEAR(s_mj, kin.s(i), 1e-9);
      worst_s = std::max(worst_s, std::abs(s_mj - kin.s(i)));
      for (int side = 0; side < 2; ++side) {
        const auto& hd = mj.hooke_dof[static_cast<std::size_t>(2 * i + side)];
        const auto& hk = kin.hooke[static_cast<std::size_t>(i)];
        EXPECT_NEAR(mj.d->qpos[mj.qpos_of_dof(hd[0])], hk.alpha, 1e-12);
        EXPECT_NEAR(mj.d->qpos[mj.qpos_of_dof(hd[1])], hk.beta, 1e-12);
        worst_angle = std::max({worst_angle, std::abs(mj.d->qpos[mj.qpos_of_dof(hd[0])] - hk.alpha),
                                std::abs(mj.d->qpos[mj.qpos_of_dof(hd[1])] - hk.beta)});
      }
    }
    // saddle rates and accelerations agree with pkm's J and J_dot
    const MjState s = mujoco_efforts(mj, r.x, r.xd, r.xdd, r.F);
    const Vec5 qd = actuator_rates(kin, r.xd), qdd = actuator_accelerations(kin, r.xd, r.xdd);
    for (int i = 0; i < 3; ++i) {
      const int v = mj.slide_dof[static_cast<std::size_t>(i)];
      EXPECT_NEAR(s.qvel(v) / kM, qd(i), 1e-9 * (1 + std::abs(qd(i))));
      EXPECT_NEAR(s.qacc(v) / kM, qdd(i), 1e-9 * (1 + std::abs(qdd(i))));
      worst_rate = std::max(worst_rate, test::rel_err(s.qvel(v) / kM, qd(i)));
      worst_acc = std::max(worst_acc, test::rel_err(s.qacc(v) / kM, qdd(i)));
    }
  }
  std::cout << "[mujoco] joint values: worst |s_mj - s| " << worst_s << " mm, worst Hooke angle difference "
            << worst_angle << " rad, slide rates " << worst_rate << " rel., slide accelerations " << worst_acc
            << " rel.\n";
}

TEST(MujocoDynamics, StaticGravityOnly) {
  // Sub-case: at rest, no tool force: only gravity (MuJoCo's qfrc_bias at qvel = 0).
  const Model pm = Model::defaults();
  MjMachine mj(pm);
  std::mt19937 rng(3);
  double worst = 0;
  for (int n = 0; n < 10; ++n) {
    const RandomState r = random_state(rng);
    const MjState s = mujoco_efforts(mj, r.x, Vec5::Zero(), Vec5::Zero(), Vec3::Zero());
    const InverseDynamics id = inverse_dynamics_checked(pm, r.x, Vec5::Zero(), Vec5::Zero(), Vec3::Zero());
    EXPECT_LT(s.pos_residual, kClosure);
    EXPECT_TRUE(test::near_rel(s.tau, id.tau.total, kEffortTol)) << "x = " << r.x.transpose();
    worst = std::max(worst, worst_rel(s.tau, id.tau.total));
  }
  std::cout << "[mujoco] static gravity: worst relative effort difference " << worst << "\n";
}

TEST(MujocoDynamics, RandomStatesAgreeWithPkm) {
  const Model pm = Model::defaults();
  MjMachine mj(pm);
  std::mt19937 rng(2026);
  double worst = 0, worst_pos = 0, worst_acc = 0, worst_cond = 0, worst_T = 0;
  constexpr int kStates = 50;
  for (int n = 0; n < kStates; ++n) {
    const RandomState r = random_state(rng);
    const MjState s = mujoco_efforts(mj, r.x, r.xd, r.xdd, r.F);
    const InverseDynamics id = inverse_dynamics_checked(pm, r.x, r.xd, r.xdd, r.F);
    const Kinematics kin = inverse_kinematics_checked(pm, r.x);
    EXPECT_LT(s.pos_residual, kClosure);
    EXPECT_LT(s.acc_residual, kClosure);
    EXPECT_TRUE(test::near_rel(s.tau, id.tau.total, kEffortTol))
        << "x = " << r.x.transpose() << "\nx_dot = " << r.xd.transpose() << "\nx_ddot = " << r.xdd.transpose()
        << "\nF = " << r.F.transpose();
    // kinetic energy: MuJoCo 1/2 qvel' M qvel (J) against pkm (N*mm = mJ)
    const double T_pkm = kinetic_energy(pm, kin, r.xd) * 1e-3;
    EXPECT_NEAR(s.kinetic, T_pkm, 1e-10 * T_pkm);
    EXPECT_LT(s.rne_diff, test::Tol::roundoff);
    worst = std::max(worst, worst_rel(s.tau, id.tau.total));
    worst_pos = std::max(worst_pos, s.pos_residual);
    worst_acc = std::max(worst_acc, s.acc_residual);
    worst_cond = std::max(worst_cond, s.cond);
    worst_T = std::max(worst_T, test::rel_err(s.kinetic, T_pkm));
  }
  std::cout << "[mujoco] " << kStates << " random states: worst relative effort difference " << worst
            << ", worst |efc_pos| " << worst_pos << " m, worst |constraint acceleration| " << worst_acc
            << " m/s^2, worst cond([S^T J_eq^T]) " << worst_cond << ", worst kinetic-energy rel. difference " << worst_T
            << "\n";
}

TEST(MujocoDynamics, CentreAndWorkspaceEdgeAgreeWithPkm) {
  // The workspace centre (head at zero) and the edge of the r = 250 mm disc toward and between
  // the legs (largest link tilt), low and high, with random rates, accelerations and forces.
  const Model pm = Model::defaults();
  MjMachine mj(pm);
  std::mt19937 rng(99);
  std::vector<Vec5> poses = {(Vec5() << 0, 0, 500, 0, 0).finished()};
  for (int k = 0; k < 12; ++k) {
    const double a = k * std::numbers::pi / 6;
    for (double z : {350.0, 650.0})
      poses.push_back((Vec5() << 250 * std::cos(a), 250 * std::sin(a), z, a, k % 2 ? 1.2 : -1.2).finished());
  }
  double worst = 0;
  for (const Vec5& x : poses) {
    RandomState r = random_state(rng);
    r.x = x;
    const MjState s = mujoco_efforts(mj, r.x, r.xd, r.xdd, r.F);
    const InverseDynamics id = inverse_dynamics_checked(pm, r.x, r.xd, r.xdd, r.F);
    EXPECT_LT(s.pos_residual, kClosure);
    EXPECT_LT(s.acc_residual, kClosure);
    EXPECT_TRUE(test::near_rel(s.tau, id.tau.total, kEffortTol)) << "x = " << r.x.transpose();
    worst = std::max(worst, worst_rel(s.tau, id.tau.total));
  }
  std::cout << "[mujoco] centre and " << poses.size() - 1 << " edge poses: worst relative effort difference " << worst
            << "\n";
}

TEST(MujocoDynamics, MjInverseIsNotTheReference) {
  // Why the check does not use mj_inverse: with soft equality constraints, MuJoCo's inverse
  // dynamics at the same closed-loop state leaves forces on the unactuated joints and gets the
  // screw forces wrong. The test holds the claim: both errors are far above the agreement of
  // the check that is used (kEffortTol); it also prints them for docs/mujoco-check.md.
  const Model pm = Model::defaults();
  MjMachine mj(pm);
  std::mt19937 rng(2026);
  double worst_screw = 0, worst_unactuated = 0, worst_screw_rel = 0;
  for (int n = 0; n < 10; ++n) {
    const RandomState r = random_state(rng);
    const MjState s = mujoco_efforts(mj, r.x, r.xd, r.xdd, Vec3::Zero());
    mjData* d = mj.d;
    Eigen::Map<VecX>(d->qacc, mj.nv) = s.qacc;
    mj_inverse(mj.m, d);
    for (int i = 0; i < 3; ++i) {
      const double f = d->qfrc_inverse[mj.slide_dof[static_cast<std::size_t>(i)]];
      worst_screw = std::max(worst_screw, std::abs(f - s.tau(i)));
      worst_screw_rel = std::max(worst_screw_rel, test::rel_err(f, s.tau(i)));
    }
    for (int v = 0; v < mj.nv; ++v) {
      const bool actuated =
          v == mj.c_dof || v == mj.a_dof || v == mj.slide_dof[0] || v == mj.slide_dof[1] || v == mj.slide_dof[2];
      if (!actuated) worst_unactuated = std::max(worst_unactuated, std::abs(d->qfrc_inverse[v]));
    }
  }
  std::cout << "[mujoco] mj_inverse (soft constraints) at the same states, no tool force: screw forces off by up to "
            << worst_screw << " N (relative " << worst_screw_rel << "), up to " << worst_unactuated
            << " N (N m) left on unactuated joints\n";
  EXPECT_GT(worst_screw_rel, test::tol::mujoco::mj_inverse_off);
  EXPECT_GT(worst_unactuated, test::tol::mujoco::mj_inverse_unactuated);
}

TEST(MujocoModel, HoldsAGravityCompensatedPoseInSimulation) {
  // Viewer use: with pkm's static efforts as motor controls the simulated machine stays put
  // (MuJoCo's soft loop closures sag slightly; constraint_timeconst = 4 ms).
  const Model pm = Model::defaults();
  MjMachine mj(pm);
  mj_resetData(mj.m, mj.d);
  const Vec5 x = MjcfOptions{}.reference;
  const InverseDynamics id = inverse_dynamics_checked(pm, x, Vec5::Zero(), Vec5::Zero(), Vec3::Zero());
  for (int k = 0; k < 5; ++k) mj.d->ctrl[k] = id.tau.total(k) / (k < 3 ? 1.0 : units::N_m);
  double worst_res = 0;
  for (int n = 0; n < 1000; ++n) {
    mj_step(mj.m, mj.d);
    worst_res = std::max(worst_res, mj.eq_pos().cwiseAbs().maxCoeff());
  }
  const Eigen::Map<const Eigen::Vector3d> p(mj.d->qpos + mj.free_qpos);
  EXPECT_LT((p - x.head<3>() * kM).norm(), 2e-4);  // m, after 1 s
  EXPECT_LT(worst_res, 2e-4);                      // m
  EXPECT_EQ(mj.d->warning[mjWARN_BADQACC].number, 0);
  std::cout << "[mujoco] 1 s simulated at a gravity-compensated pose: platform drift " << (p - x.head<3>() * kM).norm()
            << " m, worst |efc_pos| " << worst_res << " m\n";
}

TEST(MujocoDynamics, TaskInertiaEqualsProjectedMujocoMassMatrix) {
  // G^T M_mujoco G with G = d qvel / d x_dot (the closed-loop velocity map) is pkm's 5x5 task
  // inertia (in SI: kg, kg m, kg m^2; pkm t, t*mm, t*mm^2).
  const Model pm = Model::defaults();
  MjMachine mj(pm);
  std::mt19937 rng(11);
  double worst = 0;
  for (int n = 0; n < 5; ++n) {
    const RandomState r = random_state(rng);
    const MjState s = mujoco_efforts(mj, r.x, r.xd, r.xdd, r.F);
    MatX M(mj.nv, mj.nv);
    mj_fullM(mj.m, M.data(), mj.d->qM);
    const MatX Mx_si = s.G.transpose() * M * s.G;
    Mat5 Mx;
    for (int i = 0; i < 5; ++i)
      for (int j = 0; j < 5; ++j) {
        // SI -> pkm: kg -> t (1e-3); each rotational index (m -> mm per length power)
        const int lin = (i < 3 ? 0 : 1) + (j < 3 ? 0 : 1);  // number of rotational indices
        Mx(i, j) = Mx_si(i, j) * 1e-3 * std::pow(1e3, lin);
      }
    const Mat5 Mx_pkm = task_inertia(pm, inverse_kinematics_checked(pm, r.x));
    EXPECT_TRUE(test::near_rel(Mx, Mx_pkm, 1e-9, 1e-12 * Mx_pkm.norm()));
    worst = std::max(worst, (Mx - Mx_pkm).cwiseAbs().maxCoeff() / Mx_pkm.cwiseAbs().maxCoeff());
  }
  std::cout << "[mujoco] task inertia: worst |G^T M G - M_x| / max|M_x| " << worst << "\n";
}

TEST(MujocoDynamics, ModifiedMachineWithDriveInertiaAgreesWithPkm) {
  // The writer is generic in the model: uneven screw angles, other lengths, masses, COMs and
  // inertias, gravity not along -z; the drives' reflected inertias become joint armature
  // (pkm adds them to M_ii).
  Model pm = Model::defaults();
  pm.screw_angle = {80 * units::deg, 205 * units::deg, 340 * units::deg};
  pm.screw_radius = 800;
  pm.saddle_offset = 280;
  pm.platform_radius = 300;
  pm.link_length = 520;
  pm.link_spacing = 150;
  pm.link_radius = 18;
  pm.saddle_mass = 12 * units::kg;
  pm.link_mass = 2.1 * units::kg;
  pm.platform_mass = 17 * units::kg;
  pm.h1_mass = 9 * units::kg;
  pm.h1_com = Vec3(15, -10, -60);
  pm.h1_inertia = Vec3(70, 90, 40);
  pm.d2 = Vec3(10, 5, -150);
  pm.h2_mass = 11 * units::kg;
  pm.h2_com = Vec3(20, 8, -90);
  pm.h2_inertia = Vec3(50, 65, 25);
  pm.d_tip = Vec3(0, 10, -200);
  pm.gravity = Vec3(300, -200, -9800);
  pm.screw_reflected_mass = 2.5 * units::kg;
  pm.rotor_inertia_C = 0.01 * units::kg_m2;
  pm.rotor_inertia_A = 0.004 * units::kg_m2;
  MjMachine mj(pm);
  std::mt19937 rng(5);
  double worst = 0;
  for (int n = 0; n < 20; ++n) {
    const RandomState r = random_state(rng);
    const MjState s = mujoco_efforts(mj, r.x, r.xd, r.xdd, r.F);
    const InverseDynamics id = inverse_dynamics_checked(pm, r.x, r.xd, r.xdd, r.F);
    EXPECT_LT(s.pos_residual, kClosure);
    EXPECT_LT(s.acc_residual, kClosure);
    EXPECT_TRUE(test::near_rel(s.tau, id.tau.total, kEffortTol)) << "x = " << r.x.transpose();
    worst = std::max(worst, worst_rel(s.tau, id.tau.total));
  }
  std::cout << "[mujoco] modified machine with drive inertia, 20 random states: worst relative effort difference "
            << worst << "\n";
}

}  // namespace
