#include <gtest/gtest.h>

#include <random>

#include "pkm/core/units.hpp"
#include "pkm/machines/upr_pru/limbs.hpp"
#include "pkm/machines/upr_pru/vsi_kernel.hpp"
#include "pkm/stiffness/assembly.hpp"
#include "pkm/machines/upr_pru/vsi_map.hpp"
#include "support/near.hpp"

using namespace pkm;
namespace up = pkm::machines::upr_pru;

namespace {
std::vector<double> grid(double a, double b, int n) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back((a + (b - a) * i / (n - 1)) * units::deg);
  return v;
}
}  // namespace

// The fast map kernel (row constants, Cholesky) and the general path (limbs + evaluate)
// give the same index.
TEST(VsiKernel, EqualsGeneralEvaluation) {
  const auto m = up::Model::table1();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> ang(-40 * units::deg, 40 * units::deg), z(280, 440), u(-1, 1);
  for (int t = 0; t < 200; ++t) {
    Vec6 W;
    for (int i = 0; i < 6; ++i) W(i) = u(rng) * (i < 3 ? 1.0 : 1000.0);
    const up::Pose p{ang(rng), ang(rng), z(rng)};
    const up::VsiKernel kern(m, W);
    up::VsiRow row;
    kern.prepare_row(p.beta, p.z, row);
    double kappa = 0;
    const auto st = kern.vsi(row, p.gamma, kappa);
    const auto k = up::inverse_kinematics(m, p);
    ASSERT_EQ(st, k.status);
    if (st != PoseStatus::ok) continue;
    const auto r = stiffness::evaluate(up::limbs(m, k), k.o, W);
    EXPECT_NEAR(kappa, r.vsi, 1e-9 * r.vsi);
    Mat6 C;
    ASSERT_EQ(kern.compliance_at_o(row, p.gamma, C), PoseStatus::ok);
    EXPECT_TRUE(test::near_rel(C, r.C_o, 1e-7, 1e-9 * r.C_o.cwiseAbs().maxCoeff()));
  }
}

// Seed 000, Fig. 6: with W = Fz the map is symmetric about gamma = 0.
TEST(VsiMap, FzMapSymmetricInGamma) {
  const auto m = up::Model::table1();
  Vec6 W;
  W << 0, 0, 1, 0, 0, 0;
  for (double z : {300.0, 350.0, 400.0}) {
    const auto map = up::vsi_map(m, W, z, grid(-40, 40, 41), grid(-40, 40, 41));
    const std::size_t nc = map.inner.size();
    for (std::size_t i = 0; i < map.outer.size(); ++i)
      for (std::size_t j = 0; j < nc; ++j) {
        const double a = map.value[i * nc + j], b = map.value[i * nc + nc - 1 - j];
        ASSERT_EQ(map.status[i * nc + j], PoseStatus::ok);
        EXPECT_NEAR(a, b, 1e-9 * a) << "z " << z << " beta " << map.outer[i] << " gamma " << map.inner[j];
      }
    // and W = ones is not symmetric: the check can fail
  }
  Vec6 W1;
  W1 << 1, 1, 1, 1000, 1000, 1000;
  const auto map = up::vsi_map(m, W1, 300, grid(-40, 40, 11), grid(-40, 40, 11));
  EXPECT_GT(std::abs(map.value[3 * 11 + 2] - map.value[3 * 11 + 8]), 1e-3 * map.value[3 * 11 + 2]);
}

// Fig. 6 as the paper describes it: best along gamma = 0, rising with the height.
TEST(VsiMap, FzMapBestAlongGammaZeroAndRisingWithHeight) {
  const auto m = up::Model::table1();
  Vec6 W;
  W << 0, 0, 1, 0, 0, 0;
  double prev_median = 0;
  for (double z : {300.0, 350.0, 400.0}) {
    auto map = up::vsi_map(m, W, z, grid(-40, 40, 41), grid(-40, 40, 41));
    const auto best = std::max_element(map.value.begin(), map.value.end()) - map.value.begin();
    EXPECT_NEAR(map.inner[static_cast<std::size_t>(best) % 41], 0.0, 1e-12);
    std::vector<double> v = map.value;
    std::nth_element(v.begin(), v.begin() + 840, v.end());
    EXPECT_GT(v[840], prev_median);
    prev_median = v[840];
  }
}

TEST(VsiMap, UnreachablePosesAreMarkedNotNaNValues) {
  const auto m = up::Model::table1();
  Vec6 W;
  W << 0, 0, 1, 0, 0, 0;
  const auto map = up::vsi_map(m, W, 450, grid(-40, 40, 17), grid(-40, 40, 5));
  EXPECT_GT(map.count(PoseStatus::unreachable), 0u);
  EXPECT_GT(map.count(PoseStatus::ok), 0u);
  for (std::size_t k = 0; k < map.size(); ++k)
    if (map.status[k] == PoseStatus::ok) {
      EXPECT_TRUE(std::isfinite(map.value[k]));
    }
  // the unreachable poses are exactly those with z + l3 sin(beta) >= l (seed-000 note 9)
  for (std::size_t i = 0; i < map.outer.size(); ++i) {
    const bool reach = 450 + m.l3 * std::sin(map.outer[i]) < m.l;
    EXPECT_EQ(map.status[i * 5] == PoseStatus::ok, reach) << map.outer[i];
  }
}

// Maps over a gamma grid symmetric about 0 take the mirrored-limb path; an asymmetric grid the
// direct one. Both equal the general evaluation.
TEST(VsiMap, MirroredAndDirectPathsAgreeWithGeneralEvaluation) {
  const auto m = up::Model::table1();
  Vec6 W;
  W << 1, -2, 3, 1000, -500, 700;
  const auto sym = grid(-40, 40, 9);
  const auto asym = grid(-40, 30, 8);
  // one column off zero, and a constant one: neither is symmetric about gamma = 0
  const std::vector<double> single = {12 * units::deg}, constant = {-20 * units::deg, -20 * units::deg};
  for (const auto* gam : {&sym, &asym, &single, &constant}) {
    const auto map = up::vsi_map(m, W, 380, grid(-40, 40, 9), *gam);
    for (std::size_t i = 0; i < map.outer.size(); ++i)
      for (std::size_t j = 0; j < map.inner.size(); ++j) {
        const auto k = up::inverse_kinematics(m, {map.outer[i], map.inner[j], 380});
        ASSERT_EQ(map.status[i * map.inner.size() + j], k.status);
        const auto r = stiffness::evaluate(up::limbs(m, k), k.o, W);
        EXPECT_NEAR(map.value[i * map.inner.size() + j], r.vsi, 1e-9 * r.vsi);
      }
  }
}
