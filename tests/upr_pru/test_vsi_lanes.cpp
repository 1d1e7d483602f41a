// The 4-lane AVX2 map kernel against the scalar VsiKernel on whole maps: the same statuses
// everywhere and the same values to 1e-12 relative (they differ by rounding only: FMA, LDL^T
// instead of Cholesky, the limb written out for this machine's structure).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>

#include "pkm/core/units.hpp"
#include "pkm/machines/upr_pru/vsi_map.hpp"

using namespace pkm;
namespace up = pkm::machines::upr_pru;

namespace {

std::vector<double> grid_deg(double a, double b, int n) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back((n == 1 ? a : a + (b - a) * i / (n - 1)) * units::deg);
  return v;
}

struct Deviation {
  double max_rel = 0;
  std::size_t ok = 0, not_ok = 0, status_mismatch = 0, value_mismatch = 0;
};

// Compares two maps of the same grid: statuses equal, values within tol relative, NaN together.
Deviation compare(const workspace::Map2D& a, const workspace::Map2D& b, double tol) {
  Deviation d;
  EXPECT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size() && k < b.size(); ++k) {
    if (a.status[k] != b.status[k]) {
      ++d.status_mismatch;
      continue;
    }
    if (a.status[k] != PoseStatus::ok) {
      ++d.not_ok;
      if (!std::isnan(a.value[k]) || !std::isnan(b.value[k])) ++d.value_mismatch;
      continue;
    }
    ++d.ok;
    const double r = std::abs(a.value[k] - b.value[k]) / std::abs(a.value[k]);
    if (!(r <= tol)) ++d.value_mismatch;
    if (r > d.max_rel || std::isnan(r)) d.max_rel = std::isnan(r) ? INFINITY : r;
  }
  return d;
}

double g_max_rel = 0;  // over the whole program, printed by the last test

void expect_same(const up::Model& m, const Vec6& W, double z, const std::vector<double>& beta,
                 const std::vector<double>& gamma, std::size_t min_not_ok = 0) {
  const auto s = up::vsi_map(m, W, z, beta, gamma, {}, up::MapKernel::scalar);
  const auto v = up::vsi_map(m, W, z, beta, gamma, {}, up::MapKernel::avx2);
  const Deviation d = compare(s, v, 1e-12);
  EXPECT_EQ(d.status_mismatch, 0u) << "z " << z << " grid " << beta.size() << " x " << gamma.size();
  EXPECT_EQ(d.value_mismatch, 0u) << "z " << z << " grid " << beta.size() << " x " << gamma.size()
                                  << ", max relative deviation " << d.max_rel;
  EXPECT_GT(d.ok, 0u);
  EXPECT_GE(d.not_ok, min_not_ok);
  g_max_rel = std::max(g_max_rel, d.max_rel);
}

Vec6 random_wrench(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  Vec6 W;
  for (int i = 0; i < 6; ++i) W(i) = u(rng) * (i < 3 ? 1.0 : 1000.0);
  return W;
}

#define PKM_REQUIRE_AVX2()                                                  \
  if (!up::avx2_kernel_available()) GTEST_SKIP() << "no AVX2 + FMA kernel here"

}  // namespace

// Symmetric gamma grids (the mirrored-limb path): odd and even sizes, sizes that leave 1, 2, 3
// columns past the last full block of 4, and fewer columns than one block.
TEST(VsiLanes, SymmetricGridsEqualScalar) {
  PKM_REQUIRE_AVX2();
  const auto m = up::Model::table1();
  std::mt19937 rng(11);
  for (int nc : {1, 2, 3, 5, 6, 7, 8, 41, 100, 101}) {
    const Vec6 W = random_wrench(rng);
    for (double z : {300.0, 380.0, 440.0})
      expect_same(m, W, z, grid_deg(-40, 40, 9), grid_deg(nc == 1 ? 0 : -40, nc == 1 ? 0 : 40, nc));
  }
}

// Grids not symmetric about gamma = 0 (both limbs per pose), and grids reaching |gamma| >= 90
// deg (unreachable poses among ok ones, in the same lanes).
TEST(VsiLanes, AsymmetricGridsEqualScalar) {
  PKM_REQUIRE_AVX2();
  const auto m = up::Model::table1();
  std::mt19937 rng(12);
  for (int nc : {1, 3, 4, 9, 50, 101}) {
    const Vec6 W = random_wrench(rng);
    expect_same(m, W, 350, grid_deg(-40, 40, 7), grid_deg(-40, 25, nc));
    expect_same(m, W, 400, grid_deg(-30, 45, 6), grid_deg(-10, 60, nc));
  }
  // |gamma| >= 90 deg: unreachable; the other lanes of the same block are ok
  const std::vector<double> wide = grid_deg(-100, 100, 23);
  expect_same(m, random_wrench(rng), 380, grid_deg(-40, 40, 5), wide, 5 * 6);
  const std::vector<double> with_nan = {0.1, std::nan(""), -0.2, 0.3, 2.0};
  expect_same(m, random_wrench(rng), 380, grid_deg(-40, 40, 5), with_nan, 5 * 2);
}

// Rows out of reach (z + l3 sin(beta) >= l) mixed with reachable ones.
TEST(VsiLanes, UnreachableRowsEqualScalar) {
  PKM_REQUIRE_AVX2();
  const auto m = up::Model::table1();
  std::mt19937 rng(13);
  const auto b = grid_deg(-40, 40, 17);
  expect_same(m, random_wrench(rng), 450, b, grid_deg(-40, 40, 21), 21);
  expect_same(m, random_wrench(rng), 450, b, grid_deg(-40, 30, 21), 21);
}

// Singular poses among ok ones: with l1 = l2 and beta = 0 the UPR limb 1 shrinks to a point at
// gamma = 0, z = 0 ... instead: rods with a vanishing torsion constant leave the constraint
// couples' direction to the PRU limb alone; poses where that is lost are singular. Whatever
// the cause, the statuses must match and some poses must be singular for the test to mean it.
TEST(VsiLanes, SingularPosesEqualScalar) {
  PKM_REQUIRE_AVX2();
  up::Model m = up::Model::table1();
  m.upr_section.J = 0;  // infinite torsion compliance: the UPR couples carry nothing
  m.pru_section.J = 0;
  std::mt19937 rng(14);
  for (int nc : {9, 10}) {
    const auto gs = grid_deg(-40, 40, nc), ga = grid_deg(-40, 35, nc);
    expect_same(m, random_wrench(rng), 380, grid_deg(-40, 40, 7), gs, 1);
    expect_same(m, random_wrench(rng), 380, grid_deg(-40, 40, 7), ga, 1);
  }
}

// The comparison can fail: a map for another wrench differs from the scalar one.
TEST(VsiLanes, ComparisonDetectsADifferentMap) {
  PKM_REQUIRE_AVX2();
  const auto m = up::Model::table1();
  Vec6 W1, W2;
  W1 << 1, 1, 1, 1000, 1000, 1000;
  W2 = W1;
  W2(5) *= 1.0 + 1e-9;
  const auto s = up::vsi_map(m, W1, 400, grid_deg(-40, 40, 5), grid_deg(-40, 40, 9), {}, up::MapKernel::scalar);
  const auto v = up::vsi_map(m, W2, 400, grid_deg(-40, 40, 5), grid_deg(-40, 40, 9), {}, up::MapKernel::avx2);
  EXPECT_GT(compare(s, v, 1e-12).value_mismatch, 0u);
}

// The 1001 x 1001 map of the benchmark, and the environment switch to the scalar kernel.
TEST(VsiLanes, BenchmarkMapEqualsScalarAndEnvironmentSelectsScalar) {
  PKM_REQUIRE_AVX2();
  const auto m = up::Model::table1();
  Vec6 W;
  W << 1, 1, 1, 1000, 1000, 1000;
  const auto g = grid_deg(-40, 40, 1001);
  const auto s = up::vsi_map(m, W, 400, g, g, {}, up::MapKernel::scalar);
  const auto v = up::vsi_map(m, W, 400, g, g, {}, up::MapKernel::avx2);
  const Deviation d = compare(s, v, 1e-12);
  EXPECT_EQ(d.status_mismatch, 0u);
  EXPECT_EQ(d.value_mismatch, 0u) << d.max_rel;
  g_max_rel = std::max(g_max_rel, d.max_rel);
  // automatic takes the vector kernel, bit for bit; PKM_VSI_KERNEL=scalar the scalar one
  const auto small_b = grid_deg(-40, 40, 5), small_g = grid_deg(-40, 40, 7);
  const auto sv = up::vsi_map(m, W, 400, small_b, small_g, {}, up::MapKernel::avx2);
  const auto ss = up::vsi_map(m, W, 400, small_b, small_g, {}, up::MapKernel::scalar);
  ASSERT_NE(sv.value, ss.value);  // rounding differs somewhere, else the check below is empty
  EXPECT_EQ(up::vsi_map(m, W, 400, small_b, small_g).value, sv.value);
  ::setenv("PKM_VSI_KERNEL", "scalar", 1);
  EXPECT_EQ(up::vsi_map(m, W, 400, small_b, small_g).value, ss.value);
  ::unsetenv("PKM_VSI_KERNEL");
  std::printf("max relative deviation vector vs scalar kernel over these tests: %.3g\n", g_max_rel);
}
