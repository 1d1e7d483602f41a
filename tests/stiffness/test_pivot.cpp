// The singularity test of a Cholesky pivot: against the largest diagonal entry of its 3x3 block
// (forces with forces, moments with moments), not against its own diagonal, so that one
// collapsed direction is caught however stiff the others are.
#include <gtest/gtest.h>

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
