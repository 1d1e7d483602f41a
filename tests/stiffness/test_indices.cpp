// The stiffness indices: the VSI scales as 1/|W|^2 and with the stiffness, does not depend on
// the point both are taken about, and the directional stiffnesses are the VSI of a unit force
// or couple.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>

#include "support/tolerances.hpp"
#include "pkm/spatial/screw.hpp"
#include "pkm/stiffness/assembly.hpp"
#include "pkm/stiffness/indices.hpp"

using namespace pkm;

namespace {
Mat6 random_compliance(std::mt19937& g) {
  std::uniform_real_distribution<double> u(-1, 1);
  Mat6 A;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) A(i, j) = u(g);
  Vec6 s;
  s << 1e-4, 1e-4, 1e-4, 1e-9, 1e-9, 1e-9;  // mm/N and rad/(N*mm)
  const Mat6 C = s.cwiseSqrt().asDiagonal() * (A * A.transpose() + Mat6::Identity()) * s.cwiseSqrt().asDiagonal();
  return C;
}
}  // namespace

TEST(Indices, VsiScalesAndDoesNotDependOnThePoint) {
  std::mt19937 g(12);
  std::uniform_real_distribution<double> u(-1, 1);
  double w_scale = 0, w_point = 0, w_dir = 0;
  for (int i = 0; i < 20; ++i) {
    const Mat6 C = random_compliance(g);
    const Vec6 W(u(g), u(g), u(g), 300 * u(g), 300 * u(g), 300 * u(g));
    const double k = stiffness::vsi(C, W);
    EXPECT_GT(k, 0);
    // round-off only, bounds about 8x the measured (printed): another build rounds differently
    EXPECT_NEAR(stiffness::vsi(C, 2 * W), k / 4, test::tol::roundoff * k);  // measured 0 (powers of 2)
    EXPECT_NEAR(stiffness::vsi(2 * C, W), k / 2, test::tol::roundoff * k);
    // the same load and compliance about another point P
    const Vec3 P(u(g) * 200, u(g) * 200, u(g) * 200);
    const Vec6 W_P = spatial::transport_wrench(W, Vec3::Zero(), P);
    EXPECT_NEAR(stiffness::vsi(stiffness::compliance_at(C, P), W_P), k, test::tol::roundoff * k);  // measured 3.5e-16
    // a unit force or couple: the directional stiffnesses
    const Vec3 d(u(g), u(g), u(g));
    Vec6 F = Vec6::Zero(), M = Vec6::Zero();
    F.head<3>() = d.normalized();
    M.tail<3>() = d.normalized();
    EXPECT_NEAR(stiffness::directional_stiffness(C, 3 * d), stiffness::vsi(C, F), test::tol::roundoff * stiffness::vsi(C, F));  // 4.4e-16
    EXPECT_NEAR(stiffness::directional_rotational_stiffness(C, 0.2 * d), stiffness::vsi(C, M),
                test::tol::roundoff * stiffness::vsi(C, M));
    w_scale = std::max({w_scale, std::abs(stiffness::vsi(C, 2 * W) - k / 4) / k, std::abs(stiffness::vsi(2 * C, W) - k / 2) / k});
    w_point = std::max(w_point, std::abs(stiffness::vsi(stiffness::compliance_at(C, P), W_P) - k) / k);
    w_dir = std::max({w_dir, std::abs(stiffness::directional_stiffness(C, 3 * d) / stiffness::vsi(C, F) - 1),
                      std::abs(stiffness::directional_rotational_stiffness(C, 0.2 * d) / stiffness::vsi(C, M) - 1)});
  }
  std::printf("indices: scaling %.2e, point %.2e, directional %.2e (relative)\n", w_scale, w_point, w_dir);
}
