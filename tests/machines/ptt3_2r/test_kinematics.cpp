// 3PTT-2R kinematics: IK/FK round trip, J and J_dot against finite differences, head and tip
// Jacobian, Hooke angles, workspace and joint-limit errors.
#include <gtest/gtest.h>

#include <random>

#include "pkm/machines/ptt3_2r/kinematics.hpp"
#include "support/near.hpp"
#include "trajectory.hpp"

namespace pkm::machines::ptt3_2r {
namespace {

using test::near_rel;
using test::ptt::PttTol;
using test::ptt::Trajectory;

std::vector<Vec5> sample_poses() {
  std::vector<Vec5> poses;
  Vec5 x;
  x << 0, 0, 500, 0, 0;  // home
  poses.push_back(x);
  x << 240, 0, 500, 0.3, -0.2;  // near the disc edge
  poses.push_back(x);
  x << -120, -215, 0, -3, 1.2;
  poses.push_back(x);
  x << 0, -290, 300, 0.1, 0.1;  // near-singular: leg 1 almost horizontal (bend 81.9 deg, J row ~ 7)
  poses.push_back(x);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1, 1);
  while (poses.size() < 40) {
    x << 250 * U(rng), 250 * U(rng), 800 * U(rng), 3.1 * U(rng), 1.5 * U(rng);
    if (x.head<2>().norm() <= 250) poses.push_back(x);
  }
  return poses;
}

TEST(Ptt3Kinematics, DefaultsValidateAndPlanOffsetIs200) {
  const Model m = Model::defaults();
  EXPECT_NO_THROW(m.validate());
  EXPECT_DOUBLE_EQ(m.plan_offset(), 200.0);
  EXPECT_STREQ(kName, "3ptt-2r");
}

TEST(Ptt3Kinematics, LinksHaveLengthLAndIkMatchesEq3) {
  const Model m = Model::defaults();
  for (const Vec5& x : sample_poses()) {
    const Kinematics k = inverse_kinematics_checked(m, x);
    for (int i = 0; i < 3; ++i) {
      const auto si = static_cast<std::size_t>(i);
      EXPECT_NEAR((k.B[si] - k.A[si]).norm(), m.link_length, 1e-9);
      EXPECT_GT(k.B[si].z(), k.A[si].z());  // platform below the saddles
      // eq. 3: (Q_i - z)^2 + |p_xy - R_eff u_i|^2 = L^2
      const Vec3 c = m.plan_offset() * m.u(i);
      const double lhs = std::pow(k.s(i) - x(2), 2) + std::pow(x(0) - c.x(), 2) + std::pow(x(1) - c.y(), 2);
      EXPECT_NEAR(lhs, m.link_length * m.link_length, 1e-7);
      // Hooke angles reproduce the link direction
      const Mat3 R = link_rotation(m, k, i);
      EXPECT_TRUE(near_rel(R.col(2), k.n[si], 0, 1e-12));
      EXPECT_TRUE(near_rel(R * R.transpose(), Mat3::Identity().eval(), 0, 1e-12));
      EXPECT_NEAR(k.hooke[si].bend, std::acos(std::cos(k.hooke[si].alpha) * std::cos(k.hooke[si].beta)), 1e-12);
    }
  }
}

TEST(Ptt3Kinematics, WholeWorkspaceDiscReachableWithTiltBelow66Deg) {
  const Model m = Model::defaults();
  double max_bend = 0;
  for (double r = 0; r <= 250; r += 25)
    for (double phi = 0; phi < 2 * M_PI; phi += M_PI / 36) {
      Vec5 x;
      x << r * std::cos(phi), r * std::sin(phi), 400, 0, 0;
      const Kinematics k = inverse_kinematics(m, x);
      ASSERT_EQ(k.status, PoseStatus::ok) << k.message;
      for (const auto& h : k.hooke) max_bend = std::max(max_bend, h.bend);
    }
  // the note: link tilt 0..65.4 deg over the r <= 250 mm disc
  EXPECT_NEAR(max_bend / units::deg, 65.4, 0.1);
}

TEST(Ptt3Kinematics, ForwardKinematicsInvertsInverse) {
  const Model m = Model::defaults();
  for (const Vec5& x : sample_poses()) {
    const Kinematics k = inverse_kinematics_checked(m, x);
    const Kinematics f = forward_kinematics(m, k.s, x(3), x(4));
    ASSERT_EQ(f.status, PoseStatus::ok) << f.message;
    EXPECT_TRUE(near_rel(f.p, x.head<3>().eval(), 0, 1e-8));
  }
}

TEST(Ptt3Kinematics, JacobianMatchesFiniteDifferencesOfIk) {
  const Model m = Model::defaults();
  const double h = 1e-4;
  for (const Vec5& x : sample_poses()) {
    const Kinematics k = inverse_kinematics_checked(m, x);
    Mat3 Jfd;
    for (int j = 0; j < 3; ++j) {
      Vec5 xp = x, xm = x;
      xp(j) += h;
      xm(j) -= h;
      Jfd.col(j) = (inverse_kinematics(m, xp).s - inverse_kinematics(m, xm).s) / (2 * h);
    }
    EXPECT_TRUE(near_rel(k.J, Jfd, PttTol::fd_central, 1e-7));
  }
}

TEST(Ptt3Kinematics, TipJacobianMatchesFiniteDifferences) {
  const Model m = Model::defaults();
  const double h = 1e-5;
  for (const Vec5& x : sample_poses()) {
    const Kinematics k = inverse_kinematics_checked(m, x);
    Mat35 Jfd;
    for (int j = 0; j < 5; ++j) {
      Vec5 xp = x, xm = x;
      xp(j) += h;
      xm(j) -= h;
      Jfd.col(j) = (inverse_kinematics(m, xp).tip - inverse_kinematics(m, xm).tip) / (2 * h);
    }
    EXPECT_TRUE(near_rel(k.J_tip, Jfd, PttTol::fd_central, 1e-6));
    EXPECT_NEAR(k.tool_axis.norm(), 1.0, 1e-12);
  }
  // home: tip straight below p at d2 + d_tip = 380 mm
  Vec5 x;
  x << 0, 0, 500, 0, 0;
  EXPECT_TRUE(near_rel(inverse_kinematics(m, x).tip, Vec3(0, 0, 120), 0, 1e-12));
}

TEST(Ptt3Kinematics, JacobianDotMatchesFiniteDifferencesAlongTrajectory) {
  const Model m = Model::defaults();
  const Trajectory tr;
  const double h = 1e-5;
  for (double t = 0; t < 6; t += 0.37) {
    const Kinematics k = inverse_kinematics_checked(m, tr.x(t));
    const Mat3 Jd = jacobian_dot(k, tr.xd(t).head<3>());
    const Mat3 Jfd = (inverse_kinematics(m, tr.x(t + h)).J - inverse_kinematics(m, tr.x(t - h)).J) / (2 * h);
    EXPECT_TRUE(near_rel(Jd, Jfd, 1e-5, 1e-7)) << "t = " << t;
    // s_ddot = J p_ddot + J_dot p_dot against second differences of s(t)
    const Vec3 sdd = actuator_accelerations(k, tr.xd(t), tr.xdd(t)).head<3>();
    const double h2 = 1e-3;
    const Vec3 sfd = (inverse_kinematics(m, tr.x(t + h2)).s - 2 * k.s + inverse_kinematics(m, tr.x(t - h2)).s) / (h2 * h2);
    EXPECT_TRUE(near_rel(sdd, sfd, 1e-4, 1e-4)) << "t = " << t;
  }
}

TEST(Ptt3Kinematics, LinkAngularVelocityMatchesRotationDerivativeAndHasSpin) {
  const Model m = Model::defaults();
  const Trajectory tr;
  const double h = 1e-6;
  double max_spin = 0;
  for (double t = 0; t < 6; t += 0.5) {
    const Kinematics k = inverse_kinematics_checked(m, tr.x(t));
    const Kinematics kp = inverse_kinematics(m, tr.x(t + h)), km = inverse_kinematics(m, tr.x(t - h));
    for (int i = 0; i < 3; ++i) {
      const Mat3 Rd = (link_rotation(m, kp, i) - link_rotation(m, km, i)) / (2 * h);
      const Mat3 W = Rd * link_rotation(m, k, i).transpose();
      const Vec3 w_fd(W(2, 1), W(0, 2), W(1, 0));
      const Vec3 w = link_angular_velocity(m, k, i, tr.xd(t).head<3>());
      EXPECT_TRUE(near_rel(w, w_fd, 1e-6, 1e-8)) << "t = " << t << " leg " << i;
      max_spin = std::max(max_spin, std::abs(w.dot(k.n[static_cast<std::size_t>(i)])));
    }
  }
  EXPECT_GT(max_spin, 1e-3);  // the spin about the link's own axis is really there
}

TEST(Ptt3Kinematics, UnreachablePoseIsReportedNotNaN) {
  const Model m = Model::defaults();
  Vec5 x;
  x << 800, 0, 500, 10 * units::deg, -5 * units::deg;
  const Kinematics k = inverse_kinematics(m, x);
  EXPECT_EQ(k.status, PoseStatus::unreachable);
  // leg 1 (saddle at azimuth 0, on the +x side) is the one out of reach; the pose in file units
  EXPECT_NE(k.message.find("leg 1 cannot reach"), std::string::npos) << k.message;
  EXPECT_NE(k.message.find("R_eff u_1"), std::string::npos) << k.message;
  EXPECT_NE(k.message.find("th1 = 10 deg, th2 = -5 deg"), std::string::npos) << k.message;
  try {
    inverse_kinematics_checked(m, x);
    FAIL() << "expected PoseError";
  } catch (const PoseError& e) {
    EXPECT_EQ(e.status(), PoseStatus::unreachable);
    EXPECT_NE(std::string(e.what()).find("leg"), std::string::npos);
  }
  x << NAN, 0, 0, 0, 0;
  EXPECT_EQ(inverse_kinematics(m, x).status, PoseStatus::unreachable);
  // saddles too far apart for the links: no assembly
  EXPECT_EQ(forward_kinematics(m, Vec3(0, 2000, 0), 0, 0).status, PoseStatus::unreachable);
}

TEST(Ptt3Kinematics, HookeLimitAndStrokeAreChecked) {
  Model m = Model::defaults();
  m.hooke_limit = 30 * units::deg;
  Vec5 x;
  x << 240, 0, 500, 0, 0;
  Kinematics k = inverse_kinematics(m, x);
  EXPECT_EQ(k.status, PoseStatus::unreachable);
  EXPECT_NE(k.message.find("Hooke joint limit: leg 1 bends "), std::string::npos) << k.message;
  EXPECT_NE(k.message.find(" deg > limit 30 deg at p = (240, 0, 500) mm"), std::string::npos) << k.message;
  // the bend named is leg 1's, in degrees, beyond the limit
  const auto at = k.message.find("bends ");
  ASSERT_NE(at, std::string::npos);
  const double bend = std::strtod(k.message.c_str() + at + 6, nullptr);
  EXPECT_GT(bend, 30.0) << k.message;
  EXPECT_LT(bend, 90.0) << k.message;
  m = Model::defaults();
  m.has_stroke = true;
  m.stroke_min = 0;
  m.stroke_max = 850;
  x << 0, 0, 900, 0, 0;
  k = inverse_kinematics(m, x);
  EXPECT_EQ(k.status, PoseStatus::unreachable);
  EXPECT_NE(k.message.find("stroke"), std::string::npos) << k.message;
  x << 0, 0, 200, 0, 0;
  EXPECT_EQ(inverse_kinematics(m, x).status, PoseStatus::ok);
}

TEST(Ptt3Kinematics, ValidateListsEveryProblem) {
  Model m = Model::defaults();
  m.link_length = -1;
  m.saddle_mass = 0;
  m.h1_inertia(0) = -2;
  try {
    m.validate();
    FAIL();
  } catch (const InvalidInput& e) {
    const std::string s = e.what();
    EXPECT_NE(s.find("link_length"), std::string::npos) << s;
    EXPECT_NE(s.find("saddle_mass"), std::string::npos) << s;
    EXPECT_NE(s.find("h1_inertia"), std::string::npos) << s;
  }
  m = Model::defaults();
  m.saddle_offset = 0;
  m.platform_radius = 100;  // R_eff = 714 > L: cannot be assembled (the paper's literal Table 1 problem)
  EXPECT_THROW(m.validate(), InvalidInput);
}

TEST(Ptt3Kinematics, ValidateScrewAnglesAndPrincipalMoments) {
  auto problems = [](const Model& m) -> std::string {
    try {
      m.validate();
      return "";
    } catch (const InvalidInput& e) {
      return e.what();
    }
  };
  Model m = Model::defaults();
  m.screw_angle = {0, 120 * units::deg, 240 * units::deg};  // any three distinct azimuths
  EXPECT_EQ(problems(m), "");
  m.screw_angle = {90 * units::deg, 90 * units::deg, 210 * units::deg};
  EXPECT_NE(problems(m).find("screw angles 1 and 2 coincide"), std::string::npos) << problems(m);
  m.screw_angle = {30 * units::deg, 270 * units::deg, 390 * units::deg};  // 30 and 390 deg: one place
  EXPECT_NE(problems(m).find("screw angles 1 and 3 coincide"), std::string::npos) << problems(m);
  m = Model::defaults();
  // a thin disc (I_z = I_x + I_y exactly) is a body; a little beyond is not
  m.h2_inertia = Vec3(1000, 3000, 4000);
  EXPECT_EQ(problems(m), "");
  m.h1_inertia = Vec3(4000, 1000, 3000);
  EXPECT_EQ(problems(m), "");
  m.h2_inertia = Vec3(1000, 4000, 3000);
  EXPECT_EQ(problems(m), "");
  m.h1_inertia = Vec3(1000, 3000, 4000.001);
  EXPECT_NE(problems(m).find("h1_inertia violates the triangle inequality"), std::string::npos) << problems(m);
  m = Model::defaults();
  m.hooke_limit = 200 * units::deg;
  EXPECT_NE(problems(m).find("hooke_limit must lie in (0, 180) deg, got 200 deg"), std::string::npos) << problems(m);
}

}  // namespace
}  // namespace pkm::machines::ptt3_2r
