// The 4-lane AVX2 map kernel against the scalar VsiKernel on whole maps: the same statuses
// everywhere and the same values to rounding. They round differently (FMA, LDL^T instead of
// Cholesky, the limb written out for this machine's structure, other summation orders), and
// kappa = 1 / (W^T K^-1 W) amplifies a rounding of K's entries by its componentwise condition
// number cond = kappa |y|^T |K| |y|, y = K^-1 W (the relative change of kappa when every entry
// of K moves by its own relative eps): at the benchmark's wrench (1, 1, 1, 1000, 1000, 1000)
// cond reaches ~1e4, so eps cond ~ 3e-12, and the scalar kernel itself differs from a
// long-double solve of its own K by up to 1.5e-12 there. Hence the bound per pose: 1e-12
// relative, or 16 eps cond where the problem is worse conditioned than that.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>

#include "pkm/core/units.hpp"
#include "pkm/machines/upr_pru/vsi_kernel.hpp"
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
  double max_rel = 0;     ///< largest relative deviation
  double max_ratio = 0;   ///< largest relative deviation / (eps cond)
  double max_cond = 0;
  std::size_t ok = 0, not_ok = 0, status_mismatch = 0, value_mismatch = 0;
};

constexpr double kEps = std::numeric_limits<double>::epsilon();

// The componentwise condition number of kappa in K at a pose (see the top of the file).
struct Conditioning {
  up::VsiKernel kernel;
  double z;
  double at(double beta, double gamma) const {
    up::VsiRow row;
    kernel.prepare_row(beta, z, row);
    Mat6 K;
    if (kernel.stiffness_lower(row, gamma, std::cos(gamma), std::sin(gamma), K) != PoseStatus::ok) return 0;
    const Mat6 Kf = K.selfadjointView<Eigen::Lower>();
    const Vec6 y = Kf.ldlt().solve(row.W_O);
    return y.cwiseAbs().dot(Kf.cwiseAbs() * y.cwiseAbs()) / row.W_O.dot(y);
  }
};

// Compares two maps of the same grid: statuses equal, values within tol relative (or 16 eps
// cond where cond is given and larger), NaN together.
Deviation compare(const workspace::Map2D& a, const workspace::Map2D& b, double tol,
                  const Conditioning* cond = nullptr) {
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
    const std::size_t nc = a.inner.size();
    const double c = cond ? cond->at(a.outer[k / nc], a.inner[k % nc]) : 0;
    d.max_cond = std::max(d.max_cond, c);
    if (c > 0) d.max_ratio = std::max(d.max_ratio, r / (kEps * c));
    if (!(r <= std::max(tol, 16 * kEps * c))) ++d.value_mismatch;
    if (r > d.max_rel || std::isnan(r)) d.max_rel = std::isnan(r) ? INFINITY : r;
  }
  return d;
}

Deviation g_all;  // over the whole program, printed by the last test

void record(const Deviation& d) {
  g_all.max_rel = std::max(g_all.max_rel, d.max_rel);
  g_all.max_ratio = std::max(g_all.max_ratio, d.max_ratio);
  g_all.max_cond = std::max(g_all.max_cond, d.max_cond);
}

void expect_same(const up::Model& m, const Vec6& W, double z, const std::vector<double>& beta,
                 const std::vector<double>& gamma, std::size_t min_not_ok = 0) {
  const auto s = up::vsi_map(m, W, z, beta, gamma, {}, up::MapKernel::scalar);
  const auto v = up::vsi_map(m, W, z, beta, gamma, {}, up::MapKernel::avx2);
  const Conditioning cond{up::VsiKernel(m, W), z};
  const Deviation d = compare(s, v, 1e-12, &cond);
  EXPECT_EQ(d.status_mismatch, 0u) << "z " << z << " grid " << beta.size() << " x " << gamma.size();
  EXPECT_EQ(d.value_mismatch, 0u) << "z " << z << " grid " << beta.size() << " x " << gamma.size()
                                  << ", max relative deviation " << d.max_rel << ", cond " << d.max_cond;
  EXPECT_GT(d.ok, 0u);
  EXPECT_GE(d.not_ok, min_not_ok);
  record(d);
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
  for (int nc : {1, 2, 3, 5, 6, 7, 8, 23, 41, 100, 101}) {  // blocks of 12, 8, 4 and a tail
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
  for (int nc : {1, 3, 4, 9, 23, 50, 101}) {
    const Vec6 W = random_wrench(rng);
    expect_same(m, W, 350, grid_deg(-40, 40, 7), grid_deg(-40, 25, nc));
    expect_same(m, W, 400, grid_deg(-30, 45, 6), grid_deg(-10, 60, nc));
  }
  // |gamma| >= 90 deg: unreachable; the other lanes of the same block are ok
  const std::vector<double> wide = grid_deg(-100, 100, 23);
  expect_same(m, random_wrench(rng), 380, grid_deg(-40, 40, 5), wide, 5 * 4);  // +-100, +-90.9 deg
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

// Singular poses among ok ones: with l1 = l2 and z = 0 a UPR rod shrinks to a point (A_i = B_i)
// wherever beta = 0 or gamma = 0 (q = 0, its compliance degenerate): a row and a column of the
// map are singular, the rest ok, in the same lanes of the vector blocks.
TEST(VsiLanes, SingularPosesEqualScalar) {
  PKM_REQUIRE_AVX2();
  up::Model m = up::Model::table1();
  m.l1 = m.l2;
  std::mt19937 rng(14);
  for (int nc : {9, 11, 13}) {
    expect_same(m, random_wrench(rng), 0, grid_deg(-40, 40, 9), grid_deg(-40, 40, nc), 9 + nc - 1);
    expect_same(m, random_wrench(rng), 1e-9, grid_deg(-40, 40, 7), grid_deg(-40, 40, nc), 7 + nc - 1);
  }
  const std::vector<double> asym = {-0.3, -0.1, 0.0, 0.2, 0.5, 0.0, 0.6};
  expect_same(m, random_wrench(rng), 0, grid_deg(-40, 40, 9), asym, 9 * 2 + asym.size() - 2);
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
  const Conditioning cond{up::VsiKernel(m, W), 400};
  const Deviation d = compare(s, v, 1e-12, &cond);
  EXPECT_EQ(d.status_mismatch, 0u);
  EXPECT_EQ(d.value_mismatch, 0u) << d.max_rel;
  EXPECT_GT(d.ok, 1000000u);
  record(d);
  // automatic takes the vector kernel, bit for bit; PKM_VSI_KERNEL=scalar the scalar one
  const auto small_b = grid_deg(-40, 40, 5), small_g = grid_deg(-40, 40, 7);
  const auto sv = up::vsi_map(m, W, 400, small_b, small_g, {}, up::MapKernel::avx2);
  const auto ss = up::vsi_map(m, W, 400, small_b, small_g, {}, up::MapKernel::scalar);
  ASSERT_NE(sv.value, ss.value);  // rounding differs somewhere, else the check below is empty
  EXPECT_EQ(up::vsi_map(m, W, 400, small_b, small_g).value, sv.value);
  ::setenv("PKM_VSI_KERNEL", "scalar", 1);
  EXPECT_EQ(up::vsi_map(m, W, 400, small_b, small_g).value, ss.value);
  ::unsetenv("PKM_VSI_KERNEL");
  std::printf("vector vs scalar kernel over these tests: max relative deviation %.3g, max deviation / (eps cond) "
              "%.3g, max cond %.3g\n", g_all.max_rel, g_all.max_ratio, g_all.max_cond);
}
