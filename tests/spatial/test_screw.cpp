// Screw algebra: moving a wrench and a twist to another point leaves their reciprocal product
// (the power) unchanged, and the moved wrench has the moment about the new point.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>

#include "support/tolerances.hpp"
#include "pkm/core/error.hpp"
#include "pkm/spatial/screw.hpp"

using namespace pkm;
using namespace pkm::spatial;

TEST(Screw, TransportKeepsPowerAndMovesTheMoment) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-500, 500);
  auto v3 = [&] { return Vec3(u(rng), u(rng), u(rng)); };
  double worst_m = 0, worst_p = 0;
  for (int i = 0; i < 50; ++i) {
    const Vec3 A = v3(), B = v3(), P = v3(), f = v3(), w = v3() / 500;
    // a force f along the line through P: its moment about any point C is (P - C) x f
    Vec6 W_A;
    W_A << f, (P - A).cross(f);
    const Vec6 W_B = transport_wrench(W_A, A, B);
    // round-off only; bounds about 8x the measured (printed), for another build's rounding
    EXPECT_LT((W_B.tail<3>() - (P - B).cross(f)).norm(), test::tol::roundoff * f.norm() * 1000);  // round-off (measured 1.8e-16 at this scale)
    EXPECT_LT((wrench_transport(A, B) * W_A - W_B).norm(), 1e-9 * W_B.norm());
    // a rotation w about the axis through P: the velocity of the point C is w x (C - P)
    Vec6 T_A;
    T_A << w.cross(A - P), w;
    const Vec6 T_B = transport_twist(T_A, A, B);
    EXPECT_LT((T_B.head<3>() - w.cross(B - P)).norm(), 1e-12 * 1000);
    EXPECT_LT((twist_transport(A, B) * T_A - T_B).norm(), 1e-12 * 1000);
    EXPECT_NEAR(W_B.dot(T_B), W_A.dot(T_A), test::tol::roundoff * f.norm() * w.norm() * 1000);  // measured 1.4e-16
    worst_m = std::max(worst_m, (W_B.tail<3>() - (P - B).cross(f)).norm() / (f.norm() * 1000));
    worst_p = std::max(worst_p, std::abs(W_B.dot(T_B) - W_A.dot(T_A)) / (f.norm() * w.norm() * 1000));
  }
  std::printf("transport: moment %.2e, power %.2e (relative to |f| 1000 mm)\n", worst_m, worst_p);
}

TEST(Screw, ActuationWrenchOfAPrismaticLegIsTheUnitForceAlongIt) {
  // a U-P-S leg from B to A: the wrench reciprocal to the U and S rotations is a force along
  // the leg line; scaled to unit work on the slide it is the unit force through A along e
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  double worst_w = 0;
  for (int i = 0; i < 20; ++i) {
    const Vec3 B(300 * u(rng), 300 * u(rng), 0), A(150 * u(rng), 150 * u(rng), 400 + 50 * u(rng));
    const Vec3 e = (A - B).normalized(), a1 = e.unitOrthogonal(), a2 = e.cross(a1);
    Eigen::Matrix<double, 6, 5> passive;
    passive << revolute_twist(a1, B), revolute_twist(a2, B), revolute_twist(Vec3::UnitX(), A),
        revolute_twist(Vec3::UnitY(), A), revolute_twist(Vec3::UnitZ(), A);
    const Vec6 w = actuation_wrench(passive, prismatic_twist(e));
    EXPECT_LT((w - line_force(e, A)).norm(), test::tol::roundoff * w.norm()) << i;  // round-off, measured 5.7e-16
    worst_w = std::max(worst_w, (w - line_force(e, A)).norm() / w.norm());
    EXPECT_NEAR(w.dot(prismatic_twist(e)), 1.0, 1e-12);
    // the slide along a line the S can already move along: no actuation wrench (the S here turns
    // about A, the slide moves A along e: not in the span; a rotation about the leg is)
    EXPECT_THROW((void)actuation_wrench(passive, revolute_twist(Vec3::UnitZ(), A)), PoseError);
  }
  std::printf("actuation wrench vs unit force: worst %.2e (relative)\n", worst_w);
}

TEST(Screw, ReciprocalSystemDoesNotDependOnTheTwistsScale) {
  // five twists of which the last is the first plus 1e-13 (relative) of another: rank 4 to the
  // 1e-10 tolerance, so a 2-dimensional reciprocal system, whatever unit the twists are in
  Eigen::Matrix<double, 6, 5> T;
  T << revolute_twist(Vec3::UnitX(), Vec3(0, 0, 1)), revolute_twist(Vec3::UnitY(), Vec3(1, 0, 0)),
      prismatic_twist(Vec3::UnitZ()), revolute_twist(Vec3::UnitZ(), Vec3(0, 1, 0)), Vec6::Zero();
  T.col(4) = T.col(0) + 1e-13 * revolute_twist(Vec3(1, 1, 0).normalized(), Vec3(0, 0, 2));
  for (double scale : {1e-3, 1.0, 1e3}) {
    const auto R = reciprocal_wrenches(scale * T);
    EXPECT_EQ(R.cols(), 2) << "scale " << scale;
    EXPECT_LT((R.transpose() * T).cwiseAbs().maxCoeff(), 1e-9);
  }
}

TEST(Screw, ActuatorThroughTheSphericalJointCentreIsSingular) {
  // a revolute actuator whose axis passes 1e-4 mm from the centre of an S joint 300 mm from O:
  // no lever arm worth the name (unit work would need a wrench of 1e4 times the load), an
  // actuation singularity; 1 mm off, an ordinary actuator
  const Vec3 A(0, 300, 0);
  Eigen::Matrix<double, 6, 3> S;
  S << revolute_twist(Vec3::UnitX(), A), revolute_twist(Vec3::UnitY(), A), revolute_twist(Vec3::UnitZ(), A);
  const Vec6 near = revolute_twist(Vec3::UnitZ(), A + Vec3(1e-4, 0, 0));
  EXPECT_THROW((void)actuation_wrench(S, near), PoseError);
  const Vec6 off = revolute_twist(Vec3::UnitZ(), A + Vec3(1, 0, 0));
  const Vec6 w = actuation_wrench(S, off);
  EXPECT_NEAR(w.dot(off), 1.0, 1e-9);
  EXPECT_LT((S.transpose() * w).cwiseAbs().maxCoeff(), 1e-9 * w.norm());
}
