// 3PTT-2R dynamics: body partial velocities against finite differences of body poses, power
// balance along a trajectory (with its convergence order), a second formulation (Lagrange on
// M(q) and U(q) by finite differences through the forward kinematics) against Kane, M SPD,
// M_dot - 2C skew, statics.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cstdio>
#include <iostream>

#include "pkm/machines/ptt3_2r/dynamics.hpp"
#include "support/near.hpp"
#include "trajectory.hpp"

namespace pkm::machines::ptt3_2r {
namespace {

using test::near_rel;
using test::ptt::PttTol;
using test::ptt::Trajectory;

Motions motions_at(const Model& m, const Vec5& x, const Vec5& xd) {
  Motions mo;
  body_motions(m, inverse_kinematics_checked(m, x), xd, mo);
  return mo;
}

Vec3 omega_from(const Mat3& Rp, const Mat3& Rm, const Mat3& R, double h) {
  const Mat3 W = (Rp - Rm) / (2 * h) * R.transpose();
  return {W(2, 1), W(0, 2), W(1, 0)};
}

// M(q) from the kinetic energy alone, by polarisation: T(q_dot) = 1/2 q_dot^T M q_dot, so
// M_ii = 2 T(e_i) and M_ij = T(e_i + e_j) - T(e_i) - T(e_j). kinetic_energy sums the bodies'
// 1/2 m v^2 + 1/2 w^T I w; joint_space builds M from partial velocities: two formulations.
Mat5 inertia_from_energy(const Model& m, const Kinematics& kin) {
  Mat5 Ja_inv = Mat5::Identity();
  Ja_inv.topLeftCorner<3, 3>() = kin.J.inverse();
  auto T = [&](const Vec5& qd) { return kinetic_energy(m, kin, (Ja_inv * qd).eval()); };
  Mat5 M;
  for (int i = 0; i < 5; ++i) M(i, i) = 2 * T(Vec5::Unit(i));
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j)
      if (i != j) M(i, j) = T((Vec5::Unit(i) + Vec5::Unit(j)).eval()) - 0.5 * (M(i, i) + M(j, j));
  return M;
}

TEST(Ptt3Dynamics, PartialVelocitiesAndBiasMatchFiniteDifferencesOfBodyPoses) {
  const Model m = Model::defaults();
  const Trajectory tr;
  const double h = 1e-5;
  for (double t = 0.1; t < 6; t += 0.7) {
    const Motions mo = motions_at(m, tr.x(t), tr.xd(t));
    const Motions mp = motions_at(m, tr.x(t + h), tr.xd(t + h)), mm = motions_at(m, tr.x(t - h), tr.xd(t - h));
    for (std::size_t b = 0; b < kBodies; ++b) {
      const Vec3 v = mo[b].Jv * tr.xd(t), w = mo[b].Jw * tr.xd(t);
      EXPECT_TRUE(near_rel(v, Vec3((mp[b].com - mm[b].com) / (2 * h)), 1e-6, 1e-6)) << body_name(b) << " t " << t;
      EXPECT_TRUE(near_rel(w, omega_from(mp[b].R, mm[b].R, mo[b].R, h), 1e-6, 1e-8)) << body_name(b) << " t " << t;
      // accelerations a = Jv x_ddot + a_bias against differences of v(t)
      const Vec3 a = mo[b].Jv * tr.xdd(t) + mo[b].a_bias;
      const Vec3 a_fd = (mp[b].Jv * tr.xd(t + h) - mm[b].Jv * tr.xd(t - h)) / (2 * h);
      EXPECT_TRUE(near_rel(a, a_fd, 1e-5, 1e-4)) << body_name(b) << " t " << t;
      const Vec3 al = mo[b].Jw * tr.xdd(t) + mo[b].alpha_bias;
      const Vec3 al_fd = (mp[b].Jw * tr.xd(t + h) - mm[b].Jw * tr.xd(t - h)) / (2 * h);
      EXPECT_TRUE(near_rel(al, al_fd, 1e-5, 1e-6)) << body_name(b) << " t " << t;
    }
  }
}

// Actuator power plus tool-force power against d(T + U)/dt by central differences of step dt.
double power_residual(const Model& m, const Trajectory& tr, double dt, double* peak_power) {
  auto energy = [&](double t) {
    const Kinematics k = inverse_kinematics_checked(m, tr.x(t));
    return kinetic_energy(m, k, tr.xd(t)) + potential_energy(m, k);
  };
  double worst = 0, peak = 0;
  for (double t = 0.05; t < 6; t += 0.05) {
    const auto r = inverse_dynamics_checked(m, tr.x(t), tr.xd(t), tr.xdd(t), tr.F(t));
    const Kinematics k = inverse_kinematics_checked(m, tr.x(t));
    const double P = r.tau.total.dot(r.q_dot) + tr.F(t).dot(k.J_tip * tr.xd(t));
    const double dE = (energy(t + dt) - energy(t - dt)) / (2 * dt);
    worst = std::max(worst, std::abs(P - dE));
    peak = std::max(peak, std::abs(P));
  }
  if (peak_power) *peak_power = peak;
  return worst;
}

TEST(Ptt3Dynamics, PowerBalanceResidualShrinksWithSecondOrder) {
  Model m = Model::defaults();
  m.screw_reflected_mass = 0.05;  // the drive inertia takes part too
  m.rotor_inertia_C = 3.0;
  const Trajectory tr;
  double peak = 0;
  const double r1 = power_residual(m, tr, 1e-2, &peak);
  const double r2 = power_residual(m, tr, 5e-3, nullptr);
  const double r3 = power_residual(m, tr, 2.5e-3, nullptr);
  const double order = std::log2(r2 / r3);
  std::printf("[ power balance ] peak power %.6g W; max residual %.3e / %.3e / %.3e W at dt = 10 / 5 / 2.5 ms; "
              "order %.3f\n", peak * 1e-3, r1 * 1e-3, r2 * 1e-3, r3 * 1e-3, order);
  EXPECT_GT(std::log2(r1 / r2), 1.9);
  EXPECT_GT(order, 1.9);
  EXPECT_LT(order, 2.1);
  EXPECT_LT(r3, 1e-4 * peak);
}

// Lagrange on the joint-space form: M(q) and U(q) as functions of q through the forward
// kinematics, differentiated numerically: tau = M q'' + C q' + dU/dq - J_tip_q^T F with
// C_ij = sum_k 1/2 (dM_ij/dq_k + dM_ik/dq_j - dM_jk/dq_i) q'_k.
struct Lagrange {
  const Model& m;
  Mat5 M(const Vec5& q) const {
    const Kinematics k = forward_kinematics(m, q.head<3>(), q(3), q(4));
    Mat5 Ja_inv = Mat5::Identity();
    Ja_inv.topLeftCorner<3, 3>() = k.J.inverse();
    Mat5 M = Ja_inv.transpose() * task_inertia(m, k) * Ja_inv;
    M.diagonal() += Vec5(m.screw_reflected_mass, m.screw_reflected_mass, m.screw_reflected_mass, m.rotor_inertia_C,
                         m.rotor_inertia_A);
    return M;
  }
  double U(const Vec5& q) const { return potential_energy(m, forward_kinematics(m, q.head<3>(), q(3), q(4))); }
  Vec5 tau(const Vec5& q, const Vec5& qd, const Vec5& qdd, const Vec3& F) const {
    const double h = 1e-3;
    std::array<Mat5, 5> dM;
    Vec5 G;
    for (int k = 0; k < 5; ++k) {
      Vec5 e = Vec5::Zero();
      e(k) = k < 3 ? h : h * 1e-2;  // mm for the screws, rad for the head
      dM[static_cast<std::size_t>(k)] = (M(q + e) - M(q - e)) / (2 * e(k));
      G(k) = (U(q + e) - U(q - e)) / (2 * e(k));
    }
    Vec5 Cqd = Vec5::Zero();
    for (int i = 0; i < 5; ++i)
      for (int j = 0; j < 5; ++j)
        for (int k = 0; k < 5; ++k)
          Cqd(i) += 0.5 * (dM[k](i, j) + dM[j](i, k) - dM[i](j, k)) * qd(j) * qd(k);
    const Kinematics kin = forward_kinematics(m, q.head<3>(), q(3), q(4));
    Mat5 Ja_inv = Mat5::Identity();
    Ja_inv.topLeftCorner<3, 3>() = kin.J.inverse();
    const Mat35 J_tip_q = kin.J_tip * Ja_inv;
    return M(q) * qdd + Cqd + G - J_tip_q.transpose() * F;
  }
};

TEST(Ptt3Dynamics, SecondFormulationLagrangeAgreesWithKane) {
  Model m = Model::defaults();
  m.screw_reflected_mass = 0.02;
  m.rotor_inertia_A = 2.0;
  const Trajectory tr;
  const Lagrange lag{m};
  double worst = 0;
  for (double t = 0.3; t < 6; t += 0.8) {
    const auto r = inverse_dynamics_checked(m, tr.x(t), tr.xd(t), tr.xdd(t), tr.F(t));
    const Vec5 tl = lag.tau(r.q, r.q_dot, r.q_ddot, tr.F(t));
    const Vec5 ref_scale = r.tau.total.cwiseAbs().cwiseMax(Vec5::Constant(1.0));
    worst = std::max(worst, ((tl - r.tau.total).cwiseAbs().cwiseQuotient(ref_scale)).maxCoeff());
    EXPECT_TRUE(near_rel(tl, r.tau.total, PttTol::second_formulation, 1e-6)) << "t = " << t;
    // the non-gravity parts separately (Coriolis is the delicate one)
    const Vec5 tl0 = lag.tau(r.q, r.q_dot, Vec5::Zero(), Vec3::Zero());
    const Vec5 G = lag.tau(r.q, Vec5::Zero(), Vec5::Zero(), Vec3::Zero());
    EXPECT_TRUE(near_rel((tl0 - G).eval(), r.tau.coriolis, 1e-5, 1e-6)) << "t = " << t;
    EXPECT_TRUE(near_rel(G, r.tau.gravity, 1e-7, 1e-6)) << "t = " << t;
  }
  std::printf("[ second formulation ] worst relative difference Lagrange vs Kane: %.3e\n", worst);
}

TEST(Ptt3Dynamics, GravityForcesAreThoseOfThePotentialForAnyGravityDirection) {
  // a machine mounted on a wall or tilted: gravity across the screws, and a head whose A axis
  // is offset from the C axis. The gravity forces of
  // Kane's sums (J^T m g) against the gradient of the potential energy (which needs every
  // body's centre of mass in the right place, the head's offsets included)
  Model m = Model::defaults();
  m.gravity = Vec3(0.6, -0.48, -0.64) * units::standard_gravity;
  m.d2 = Vec3(25, 10, -160);  // an A axis off the C axis: its point turns with th1
  const Trajectory tr;
  const Lagrange lag{m};
  for (double t = 0.3; t < 6; t += 0.8) {
    const auto r = inverse_dynamics_checked(m, tr.x(t), tr.xd(t), tr.xdd(t), tr.F(t));
    const Vec5 G = lag.tau(r.q, Vec5::Zero(), Vec5::Zero(), Vec3::Zero());
    EXPECT_TRUE(near_rel(G, r.tau.gravity, 1e-7, 1e-6)) << "t = " << t;
  }
}

TEST(Ptt3Dynamics, JointSpaceFormReproducesInverseDynamics) {
  Model m = Model::defaults();
  m.screw_reflected_mass = 0.02;
  const Trajectory tr;
  for (double t = 0; t < 6; t += 0.45) {
    const Kinematics k = inverse_kinematics_checked(m, tr.x(t));
    const JointSpace js = joint_space(m, k, tr.xd(t));
    const auto r = inverse_dynamics_checked(m, tr.x(t), tr.xd(t), tr.xdd(t), tr.F(t));
    // M q'' + C q' + G - J_tip^T F = tau
    const Vec5 tau = js.M * r.q_ddot + js.C * js.q_dot + js.G - js.J_tip_q.transpose() * tr.F(t);
    EXPECT_TRUE(near_rel(tau, r.tau.total, PttTol::roundoff, 1e-9)) << "t = " << t;
    EXPECT_TRUE(near_rel((js.C * js.q_dot).eval(), js.Cqd, PttTol::roundoff, 1e-9));
    EXPECT_TRUE(near_rel((js.M * r.q_ddot).eval(), r.tau.inertial, PttTol::roundoff, 1e-9));
    // M equals the inertia of the kinetic energy (a second formulation; js.M is symmetrised by
    // construction, so its symmetry is not a check), is positive definite and full
    const Mat5 M_T = inertia_from_energy(m, k);
    EXPECT_TRUE(near_rel(js.M, M_T, PttTol::inertia_from_energy, PttTol::inertia_from_energy * M_T.cwiseAbs().maxCoeff()))
        << "t = " << t;
    const Eigen::SelfAdjointEigenSolver<Mat5> es(js.M);
    EXPECT_GT(es.eigenvalues().minCoeff(), 0.0);
    const Coupling c = coupling(js, r.q_ddot);
    // coupling force and Coriolis share against the parts of the inverse dynamics (Kane)
    const Vec5 cross = r.tau.inertial - js.M.diagonal().cwiseProduct(r.q_ddot);
    EXPECT_TRUE(near_rel(c.cross_force, cross, PttTol::roundoff, PttTol::roundoff * r.tau.inertial.cwiseAbs().maxCoeff()));
    const double cor = r.tau.coriolis.head<3>().cwiseAbs().sum(), iner = r.tau.inertial.head<3>().cwiseAbs().sum();
    EXPECT_NEAR(c.coriolis_share, cor / (cor + iner), PttTol::roundoff) << "t = " << t;
    EXPECT_GT(c.normalized(0, 1), 1e-3);  // screw-screw
    EXPECT_GT((c.normalized.topRightCorner<3, 2>().maxCoeff()), 1e-3);  // screw-head
    EXPECT_LT(c.max_normalized, 1.0);
    // M_dot - 2C is skew: M_dot = C + C^T
    const double h = 1e-6;
    const Mat5 Mp = joint_space(m, inverse_kinematics(m, tr.x(t + h)), tr.xd(t + h)).M;
    const Mat5 Mm = joint_space(m, inverse_kinematics(m, tr.x(t - h)), tr.xd(t - h)).M;
    EXPECT_TRUE(near_rel(((Mp - Mm) / (2 * h)).eval(), (js.C + js.C.transpose()).eval(), 1e-5, 1e-6)) << "t = " << t;
  }
}

TEST(Ptt3Dynamics, StaticsAtHomeBalanceTheWeight) {
  const Model m = Model::defaults();
  Vec5 x;
  x << 0, 0, 500, 0, 0;
  const auto r = inverse_dynamics_checked(m, x, Vec5::Zero(), Vec5::Zero(), Vec3::Zero());
  EXPECT_TRUE(r.tau.inertial.isZero(1e-12));
  EXPECT_TRUE(r.tau.coriolis.isZero(1e-12));
  // Virtual work with a pure vertical lift of the whole machine: sum F_i = total weight.
  const double W = 9810.0 * (3 * m.saddle_mass + 6 * m.link_mass + m.platform_mass + m.h1_mass + m.h2_mass);
  EXPECT_NEAR(r.tau.total.head<3>().sum(), W, 1e-9 * W);
  // T_C = 0 (vertical axis), T_A balances H2's weight moment about the A axis: m2 g (R2 c2)_y.
  EXPECT_NEAR(r.tau.total(3), 0.0, 1e-9);
  EXPECT_NEAR(r.tau.total(4), 0.0, 1e-9);  // c2 = (30, 0, -80): no moment about x at th2 = 0
  x(4) = 0.5;
  const auto r2 = inverse_dynamics_checked(m, x, Vec5::Zero(), Vec5::Zero(), Vec3::Zero());
  const Vec3 rc2 = inverse_kinematics(m, x).R2 * m.h2_com;
  const double expected = -(rc2.cross(Vec3(0, 0, -9810.0 * m.h2_mass))).x();  // motor holds against gravity
  EXPECT_NEAR(r2.tau.total(4), expected, 1e-9 * std::abs(expected));
  // tool force along +z at the tip: screws carry it, sum = -Fz... plus weight
  const auto r3 = inverse_dynamics_checked(m, x, Vec5::Zero(), Vec5::Zero(), Vec3(0, 0, 27.5));
  EXPECT_NEAR(r3.tau.external.head<3>().sum(), -27.5, 1e-9);
}

TEST(Ptt3Dynamics, BadInputsAndPosesAreReported) {
  const Model m = Model::defaults();
  Vec5 x;
  x << 700, 0, 500, 0, 0;
  const auto r = inverse_dynamics(m, x, Vec5::Zero(), Vec5::Zero(), Vec3::Zero());
  EXPECT_EQ(r.status, PoseStatus::unreachable);
  EXPECT_THROW(inverse_dynamics_checked(m, x, Vec5::Zero(), Vec5::Zero(), Vec3::Zero()), PoseError);
  x << 0, 0, 500, 0, 0;
  Vec5 bad = Vec5::Zero();
  bad(2) = NAN;
  EXPECT_THROW(inverse_dynamics_checked(m, x, bad, Vec5::Zero(), Vec3::Zero()), InvalidInput);
  EXPECT_THROW(inverse_dynamics_checked(m, x, Vec5::Zero(), Vec5::Zero(), Vec3(INFINITY, 0, 0)), InvalidInput);
}

}  // namespace
}  // namespace pkm::machines::ptt3_2r

namespace pkm::machines::ptt3_2r {
namespace {

TEST(Ptt3Dynamics, CouplingReportOverTheWorkspace) {
  const Model m = Model::defaults();
  double worst = 0, worst_r = 0;
  for (double r = 0; r <= 250; r += 50)
    for (double phi = 0; phi < 2 * M_PI; phi += M_PI / 6)
      for (double th2 : {-0.6, 0.0, 0.6}) {
        Vec5 x;
        x << r * std::cos(phi), r * std::sin(phi), 400, phi, th2;
        const Kinematics kin = inverse_kinematics_checked(m, x);
        const JointSpace js = joint_space(m, kin, Vec5::Zero());
        const Coupling c = coupling(js, Vec5::Zero());
        if (c.max_normalized > worst) {
          worst = c.max_normalized;
          worst_r = r;
        }
        // the largest normalised coupling of the energy's inertia (second formulation)
        const Mat5 M_T = inertia_from_energy(m, kin);
        double max_T = 0;
        for (int i = 0; i < 5; ++i)
          for (int j = 0; j < 5; ++j)
            if (i != j) max_T = std::max(max_T, std::abs(M_T(i, j)) / std::sqrt(M_T(i, i) * M_T(j, j)));
        EXPECT_NEAR(c.max_normalized, max_T, PttTol::inertia_from_energy) << "x = " << x.transpose();
      }
  Vec5 x;
  x << 0, 0, 400, 0, 0;
  const JointSpace js = joint_space(m, inverse_kinematics_checked(m, x), Vec5::Zero());
  Eigen::IOFormat f(5, 0, ", ", "\n", "  [", "]");
  std::cout << "[ coupling ] M(q) at home (t; t*mm; t*mm^2):\n" << js.M.format(f) << "\n"
            << "[ coupling ] max |M_ij|/sqrt(M_ii M_jj) over r <= 250 mm: " << worst << " (at r = " << worst_r
            << " mm)\n";
}

}  // namespace
}  // namespace pkm::machines::ptt3_2r
