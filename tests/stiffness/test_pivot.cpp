// The singularity test of a Cholesky pivot: against the largest diagonal entry of its 3x3 block
// (forces with forces, moments with moments), not against its own diagonal, so that one
// collapsed direction is caught however stiff the others are.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <string>
#include <vector>

#include "pkm/core/error.hpp"
#include "pkm/stiffness/assembly.hpp"

using namespace pkm;

namespace {
/// Diagonal K and its Cholesky factor.
struct Diag {
  Mat6 K = Mat6::Zero(), L = Mat6::Zero();
  explicit Diag(const Vec6& d) {
    K.diagonal() = d;
    L.diagonal() = d.cwiseSqrt();
  }
};
}  // namespace

TEST(Pivot, EachPivotAgainstTheLargestDiagonalOfItsBlock) {
  // pivot 1e-3 against 1e10 elsewhere in its block: 1e-3 < 1e-12 * 1e10, singular, wherever in
  // the block the large entry sits; against 1 (the other block) it would pass
  for (int big = 0; big < 3; ++big)
    for (int blk = 0; blk < 2; ++blk) {
      Vec6 d = Vec6::Ones();
      const int small = 3 * blk + (big + 1) % 3;
      d(3 * blk + big) = 1e10;
      d(small) = 1e-3;
      const Diag k(d);
      SCOPED_TRACE(testing::Message() << "block " << blk << ", large entry " << big);
      EXPECT_FALSE(stiffness::pivot_ok(k.L, k.K, small));
      EXPECT_TRUE(stiffness::pivot_ok(k.L, k.K, 3 * blk + big));
      // the other block is not looked at: the same small pivot there passes
      Vec6 e = Vec6::Ones();
      e(3 * (1 - blk) + big) = 1e10;
      e(small) = 1e-3;
      const Diag k2(e);
      EXPECT_TRUE(stiffness::pivot_ok(k2.L, k2.K, small));
    }
  // the threshold is relative: 1e-12 of the block's largest entry
  Vec6 d = Vec6::Ones() * 1e6;
  d(4) = 0.9e-6;
  EXPECT_FALSE(stiffness::pivot_ok(Diag(d).L, Diag(d).K, 4));
  d(4) = 1.1e-6;
  EXPECT_TRUE(stiffness::pivot_ok(Diag(d).L, Diag(d).K, 4));
}

namespace {
/// Six spring-only limbs giving K = sum k_i w_i w_i^T: the w_i orthonormal, the last one a
/// collapsed direction that is almost a pure force along x with a little moment about z.
std::vector<stiffness::Limb> six_springs(double k, double k_last) {
  Eigen::Matrix<double, 6, 6> V = Eigen::Matrix<double, 6, 6>::Identity();
  V.col(0) = (Vec6::Unit(0) + 1e-3 * Vec6::Unit(5)).normalized();
  V.col(5) = (Vec6::Unit(5) - 1e-3 * Vec6::Unit(0)).normalized();
  std::vector<stiffness::Limb> limbs(6);
  for (int i = 0; i < 6; ++i) {
    auto& l = limbs[static_cast<std::size_t>(i)];
    l.name = "spring " + std::to_string(i);
    const Vec6 w = V.col(i == 5 ? 0 : (i == 0 ? 5 : i));
    l.W_O = w;
    l.springs.push_back({w, i == 5 ? k_last : k});  // unit work: (w . w) = 1
  }
  return limbs;
}
}  // namespace

TEST(Pivot, CollapsedDirectionThatNoPivotShowsIsSingular) {
  // K = 1e4 everywhere but 1e-10 (N/mm) along w = x-force + 1e-3 z-moment: every Cholesky pivot
  // passes its block test (the small one is 1e-10 / (1e-3)^2 = 1e-4 against 1e-12 * 1e4), the
  // eigenvalue ratio 1e-14 does not
  const auto soft = six_springs(1e4, 1e-10);
  Mat6 K = Mat6::Zero();
  for (const auto& l : soft) K += l.springs[0].k * l.W_O * l.W_O.transpose();
  const Eigen::LLT<Mat6> llt(K);
  ASSERT_EQ(llt.info(), Eigen::Success);
  const Mat6 L = llt.matrixL();
  for (int i = 0; i < 6; ++i) EXPECT_TRUE(stiffness::pivot_ok(L, K, i)) << i;
  EXPECT_THROW((void)stiffness::evaluate(soft, Vec3::Zero(), Vec6::Unit(0)), PoseError);
  // 1e-6 of the others: not singular
  EXPECT_NO_THROW((void)stiffness::evaluate(six_springs(1e4, 1e-2), Vec3::Zero(), Vec6::Unit(0)));
}
