// The limbs handed to the stiffness engine: a Stewart platform with rigid legs against k J^T J,
// basis independence and symmetry of K, and the rejection of a limb that cannot carry its
// constraint wrenches.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cstdio>
#include <random>

#include "machines.hpp"
#include "pkm/core/units.hpp"
#include "pkm/mechanism/chain.hpp"
#include "pkm/mechanism/closure.hpp"
#include "pkm/mechanism/limbs.hpp"
#include "pkm/stiffness/assembly.hpp"
#include "support/near.hpp"

using namespace pkm;
namespace mech = pkm::mechanism;

namespace {
/// Rotation axes (or slides) freed by every joint of junction k of the limb's chain.
std::size_t axes_at(const stiffness::Limb& l, std::size_t k) {
  std::size_t n = 0;
  const auto chain = l.joint_chain();
  for (const auto& j : chain.at(k)) n += j.axes.size();
  return n;
}
std::size_t slides_at(const stiffness::Limb& l, std::size_t k) {
  std::size_t n = 0;
  const auto chain = l.joint_chain();
  for (const auto& j : chain.at(k)) n += j.slides.size();
  return n;
}
}  // namespace

TEST(StiffnessLimbs, StewartRigidLegsGiveKJTJ) {
  const auto g = test::stewart_geometry();
  const auto m = test::stewart(g);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> lin(-30, 30), ang(-10 * units::deg, 10 * units::deg);
  double worst = 0;
  for (int n = 0; n < 10; ++n) {
    const std::vector<double> t = {lin(rng), lin(rng), 400 + lin(rng), ang(rng), ang(rng), ang(rng)};
    const auto d = mech::solve_pose(m, t);
    const Vec3 p(t[0], t[1], t[2]);
    const Mat3 R = (Eigen::AngleAxisd(t[3], Vec3::UnitX()) * Eigen::AngleAxisd(t[4], Vec3::UnitY()) *
                    Eigen::AngleAxisd(t[5], Vec3::UnitZ()))
                       .toRotationMatrix();
    // J rows: unit force along each leg line, about o = p
    Mat6 J;
    const auto act = mech::actuator_values(m, d);
    for (int i = 0; i < 6; ++i) {
      const Vec3 a = p + R * g.a_P[i];
      const Vec3 u = (a - g.b[i]).normalized();
      J.row(i) << u.transpose(), (a - p).cross(u).transpose();
      EXPECT_NEAR(act[static_cast<std::size_t>(i)], (a - g.b[i]).norm(), 1e-10);
    }
    const Mat6 K_ref = g.k * J.transpose() * J;
    const auto r = stiffness::evaluate(mech::stiffness_limbs(m, d), mech::reference_point(m, d), Vec6::Ones());
    EXPECT_TRUE(test::near_rel(r.K_o, K_ref, 1e-9, 1e-9 * K_ref.cwiseAbs().maxCoeff()));
    worst = std::max(worst, (r.K_o - K_ref).cwiseAbs().maxCoeff() / K_ref.cwiseAbs().maxCoeff());
  }
  std::printf("6-UPS: K_o vs k J^T J, worst %.2e of max |K|\n", worst);
}

namespace {
/// K_O = sum W C^-1 W^T, not symmetrised.
Mat6 raw_stiffness(const std::vector<stiffness::Limb>& limbs) {
  Mat6 K = Mat6::Zero();
  for (const auto& l : limbs) {
    const Eigen::MatrixXd C = stiffness::limb_compliance(l);
    const Eigen::MatrixXd W = l.W_O;
    K += W * C.inverse() * W.transpose();
  }
  return K;
}
double sym_error(const Mat6& K) {
  // relative to the diagonal scales (mixed units)
  double e = 0;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) e = std::max(e, std::abs(K(i, j) - K(j, i)) / std::sqrt(K(i, i) * K(j, j)));
  return e;
}
}  // namespace

TEST(StiffnessLimbs, StiffnessIndependentOfBasisSymmetricPositive) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1, 1), ang(-30 * units::deg, 30 * units::deg), z(320, 420),
      zr(260, 380);
  double worst_basis = 0, worst_sym = 0;
  for (int n = 0; n < 20; ++n) {
    const bool upr = n % 2 == 0;
    const auto m = upr ? test::upr_pru() : test::rps3();
    const std::vector<double> t =
        upr ? std::vector<double>{ang(rng), ang(rng), z(rng)} : std::vector<double>{zr(rng), ang(rng), ang(rng)};
    const auto d = mech::solve_pose(m, t);
    auto limbs = mech::stiffness_limbs(m, d);
    const Mat6 K = raw_stiffness(limbs);
    for (auto& l : limbs) {
      // mix of comparable sizes: wrench sizes measured as |[L f; m]|, L = 500 mm (a unit force
      // and a unit couple differ by the machine's lever arms)
      Eigen::VectorXd sz(l.W_O.cols());
      for (Eigen::Index j = 0; j < sz.size(); ++j)
        sz(j) = std::hypot(500 * l.W_O.col(j).head<3>().norm(), l.W_O.col(j).tail<3>().norm());
      Eigen::MatrixXd M = Eigen::MatrixXd::Identity(l.W_O.cols(), l.W_O.cols());
      for (Eigen::Index i = 0; i < M.rows(); ++i)
        for (Eigen::Index j = 0; j < M.cols(); ++j) M(i, j) += 0.7 * u(rng) * sz(j) / sz(i);
      ASSERT_GT(std::abs(M.determinant()), 1e-3 * M.diagonal().prod());
      l.W_O = l.W_O * M;
    }
    const Mat6 K2 = raw_stiffness(limbs);
    double e = 0;
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) e = std::max(e, std::abs(K2(i, j) - K(i, j)) / std::sqrt(K(i, i) * K(j, j)));
    worst_basis = std::max(worst_basis, e);
    worst_sym = std::max(worst_sym, sym_error(K));
    // positive definite: Cholesky of the diagonally scaled K
    const Eigen::VectorXd s = K.diagonal().cwiseSqrt().cwiseInverse();
    const Mat6 Ks = s.asDiagonal() * K * s.asDiagonal();
    const Eigen::SelfAdjointEigenSolver<Mat6> es(0.5 * (Ks + Ks.transpose()));
    EXPECT_GT(es.eigenvalues().minCoeff(), 1e-8) << "pose " << t[0] << " " << t[1] << " " << t[2];
  }
  std::printf("basis change: %.2e, asymmetry %.2e (scaled)\n", worst_basis, worst_sym);
  // measured: 1.4e-10 (the mixed bases' compliances are inverted in double precision) and 1.5e-15
  EXPECT_LT(worst_basis, 1e-9);
  EXPECT_LT(worst_sym, 1e-12);
}

TEST(StiffnessLimbs, EndJointsAndSprings) {
  const auto m = test::upr_pru();
  const auto d = mech::solve_pose(m, {0.3, -0.2, 380});
  const auto limbs = mech::stiffness_limbs(m, d);
  ASSERT_EQ(limbs.size(), 3u);
  // UPR: U (2 axes) at the base, R (1) at the tip; PRU: R at B3, U (2) at A3; actuation wrench
  // with unit work on the actuated slide
  for (int i : {0, 2}) ASSERT_EQ(limbs[static_cast<std::size_t>(i)].junctions.size(), 2u) << "limb " << i;
  EXPECT_EQ(axes_at(limbs[0], 0), 2u);
  EXPECT_EQ(axes_at(limbs[0], 1), 1u);
  EXPECT_EQ(axes_at(limbs[2], 0), 1u);
  EXPECT_EQ(axes_at(limbs[2], 1), 2u);
  for (const auto& l : limbs) {
    EXPECT_EQ(l.W_O.cols(), 3);
    EXPECT_TRUE(l.springs.empty());
    // every W_O column is reciprocal to the passive end freedoms
    EXPECT_LT((l.W_O.transpose() * l.passive_twists()).cwiseAbs().maxCoeff(), 1e-9);
  }
  const Vec6 t_act = spatial::prismatic_twist(mech::joint_frame(m, d, 0, 1).axis);
  EXPECT_NEAR(limbs[0].W_O.col(0).dot(t_act), 1.0, 1e-12);
}

TEST(StiffnessLimbs, LimbWithoutSegmentsIsRejected) {
  auto m = test::rps3();
  m.limbs[1].segments.clear();
  const auto d = mech::solve_pose(m, {300.0, 0.0, 0.0});
  try {
    (void)mech::stiffness_limbs(m, d);
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("leg2"), std::string::npos) << e.what();
    // an RPS leg passes one actuation force and one constraint force
    EXPECT_NE(std::string(e.what()).find("its 2 wrenches (1 actuation, 1 constraint)"), std::string::npos) << e.what();
  }
  // a spring alone cannot carry the constraint force either
  m.limbs[1].joints[1].stiffness = 1e5;
  EXPECT_THROW((void)mech::stiffness_limbs(m, d), InvalidInput);
}

TEST(StiffnessLimbs, EndJointsWithinRoundingOfEachOtherKeepTheirAxes) {
  // the UPR limbs' base U written as two R joints whose points differ by 1e-9 mm (a file's
  // rounding): both rotations are in the base junction handed to the FE model, each R at its
  // own point, with the U's axes
  auto m = test::upr_pru();
  const auto ref = mech::stiffness_limbs(m, mech::solve_pose(m, {0.3, -0.2, 380}));
  for (int i = 0; i < 2; ++i) {
    auto& l = m.limbs[static_cast<std::size_t>(i)];
    const auto U = l.joints[0];
    l.joints.insert(l.joints.begin() + 1, test::joint(U.name + "b", mech::JointType::R, U.at + Vec3(1e-9, 0, 0), U.axis2));
    l.joints[0] = test::joint(U.name + "a", mech::JointType::R, U.at, U.axis);
    l.segments[0].from.joint = 1;
    l.segments[0].to.joint = 3;
    test::set_actuated(l);
  }
  const auto limbs = mech::stiffness_limbs(m, mech::solve_pose(m, {0.3, -0.2, 380}));
  double worst = 0;
  for (int i = 0; i < 2; ++i) {
    const auto& a = limbs[static_cast<std::size_t>(i)].junctions.at(0);
    const auto& b = ref[static_cast<std::size_t>(i)].junctions.at(0);
    ASSERT_EQ(a.size(), 2u) << "limb " << i;
    ASSERT_EQ(b.size(), 1u) << "limb " << i;
    ASSERT_EQ(b[0].axes.size(), 2u);
    EXPECT_EQ(a[0].type + a[1].type, "RR");
    // 1e-9 mm apart (turned with the first R); round-off of ~500 mm points is ~1e-13 mm
    EXPECT_NEAR((a[1].point - a[0].point).norm(), 1e-9, 1e-12);
    for (int k = 0; k < 2; ++k) {
      ASSERT_EQ(a[static_cast<std::size_t>(k)].axes.size(), 1u);
      const double e = (a[static_cast<std::size_t>(k)].axes[0] - b[0].axes[static_cast<std::size_t>(k)]).norm();
      // the 1e-9 mm offset may move the joint angles by ~1e-9 / 500 rad; measured 0 here
      EXPECT_LT(e, 1e-11);
      worst = std::max(worst, e);
    }
  }
  std::printf("two R joints 1e-9 mm apart vs the U: axes differ by %.2e\n", worst);
}

TEST(StiffnessLimbs, EndJointsOfSpringOnlyLegsAndSlidesOfCylindricalJoints) {
  // the Stewart's rigid legs (a spring, no segment): U (2 rotations) at the base, S (3) at the
  // platform, the actuated P between them
  auto m = test::stewart(test::stewart_geometry());
  const auto d = mech::solve_pose(m, {5, -3, 410, 0.02, -0.01, 0.03});
  for (const auto& l : mech::stiffness_limbs(m, d)) {
    // no segments: one junction with both joints, each at its own point
    ASSERT_EQ(l.junctions.size(), 1u);
    ASSERT_EQ(l.junctions[0].size(), 2u);
    EXPECT_EQ(l.junctions[0][0].type, "U");
    EXPECT_EQ(l.junctions[0][0].axes.size(), 2u);
    EXPECT_EQ(l.junctions[0][1].type, "S");
    EXPECT_EQ(l.junctions[0][1].axes.size(), 3u);
    EXPECT_GT((l.junctions[0][1].point - l.junctions[0][0].point).norm(), 100.0);
    EXPECT_EQ(slides_at(l, 0), 0u);
  }
  // the same with each base U a cylindrical joint (a 6-CPS): one rotation and one slide, both
  // along the C's axis
  for (auto& l : m.limbs) l.joints[0].type = mech::JointType::C;
  const auto dc = mech::solve_pose(m, {5, -3, 410, 0.02, -0.01, 0.03});
  const auto limbs = mech::stiffness_limbs(m, dc);
  for (int i = 0; i < 6; ++i) {
    const auto& l = limbs[static_cast<std::size_t>(i)];
    const Vec3 axis = mech::joint_frame(m, dc, i, 0).axis;
    const auto& c = l.junctions.at(0).at(0);
    ASSERT_EQ(c.type, "C");
    ASSERT_EQ(c.axes.size(), 1u);
    ASSERT_EQ(c.slides.size(), 1u);
    EXPECT_NEAR(std::abs(c.axes[0].dot(axis)), 1.0, 1e-12);
    EXPECT_NEAR(std::abs(c.slides[0].normalized().dot(axis)), 1.0, 1e-12);
  }
}

TEST(StiffnessLimbs, SectionYTurnsWithTheLinkAfterFrom) {
  // 3-RPS with oriented legs: each leg's y turns with the link after its R joint (a rotation by
  // the joint's value about its fixed axis); a segment written from the platform's S centre to
  // the R joint turns with the platform instead.
  auto m = test::oriented(test::rps3());
  auto& sg = m.limbs[2].segments[0];  // leg 3 written from the platform to the R joint
  const Vec3 pp = m.limbs[2].joints[2].at - Vec3(0, 0, 300);
  sg.from.joint = -1;
  sg.from.platform_point = pp;
  sg.to.joint = 0;
  sg.y = -sg.y;  // facing the same way about the reversed segment: x and y reversed, z kept
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> z(270, 370), ang(-15 * units::deg, 15 * units::deg);
  double worst = 0, turned = 0;
  for (int n = 0; n < 10; ++n) {
    const auto d = mech::solve_pose(m, {z(rng), ang(rng), ang(rng)});
    const auto limbs = mech::stiffness_limbs(m, d);
    for (int i = 0; i < 3; ++i) {
      const auto& L = m.limbs[static_cast<std::size_t>(i)];
      const auto& seg = limbs[static_cast<std::size_t>(i)].segments.at(0);
      const Mat3 R = i < 2 ? Mat3(Eigen::AngleAxisd(d.q[static_cast<std::size_t>(i)][0], L.joints[0].axis)) : d.R;
      const Vec3 x = (seg.p1 - seg.p0).normalized();
      const Vec3 y = R * L.segments[0].y;
      const Vec3 want = (y - y.dot(x) * x).normalized();
      const Mat3 F = seg.local_frame();
      worst = std::max(worst, (F.col(0) - want).norm());
      turned = std::max(turned, (F.col(0) - L.segments[0].y).norm());
      EXPECT_LT((F.col(0) - want).norm(), 1e-14) << "leg " << i + 1;  // round-off of a rotation and a projection
    }
  }
  std::printf("section y against its link's rotation: worst %.2e (the y turned by up to %.2f)\n", worst, turned);
  EXPECT_GT(turned, 0.05);  // the poses turn the legs enough to see a frame left at home
}

TEST(StiffnessLimbs, SectionYTurnsWithTheLinkAfterAUJoint) {
  // 6-UPS with oriented legs (U - P - S): the link after U carries the U's second axis a2 and the
  // P axis e (orthogonal at home), so the section's y keeps its coordinates in {a2, e, a2 x e}
  const auto g = test::stewart_geometry();
  const auto m = test::oriented(test::stewart(g), true);
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> lin(-30, 30), ang(-10 * units::deg, 10 * units::deg);
  const auto home = mech::solve_pose(m, {0, 0, 400, 0, 0, 0});
  double worst = 0, turned = 0;
  for (int n = 0; n < 10; ++n) {
    const auto d = mech::solve_pose(m, {lin(rng), lin(rng), 400 + lin(rng), ang(rng), ang(rng), ang(rng)});
    const auto limbs = mech::stiffness_limbs(m, d);
    for (int i = 0; i < 6; ++i) {
      const Vec3 y0 = m.limbs[static_cast<std::size_t>(i)].segments[0].y;
      const Vec3 a2h = mech::joint_frame(m, home, i, 0).axis2, eh = mech::joint_frame(m, home, i, 1).axis;
      const Vec3 a2 = mech::joint_frame(m, d, i, 0).axis2, e = mech::joint_frame(m, d, i, 1).axis;
      ASSERT_LT(std::abs(a2h.dot(eh)), 1e-15);
      const Vec3 want = y0.dot(a2h) * a2 + y0.dot(eh) * e + y0.dot(a2h.cross(eh)) * a2.cross(e);
      const Vec3 got = limbs[static_cast<std::size_t>(i)].segments.at(0).local_frame().col(0);
      worst = std::max(worst, (got - want).norm());
      turned = std::max(turned, (got - y0).norm());
      EXPECT_LT((got - want).norm(), 1e-14) << "leg " << i + 1;  // round-off of the walk and a projection
    }
  }
  std::printf("section y against the U link's axes: worst %.2e (the y turned by up to %.2f)\n", worst, turned);
  EXPECT_GT(turned, 0.05);
}
