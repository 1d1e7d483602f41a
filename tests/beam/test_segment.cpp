// The local frame of a beam segment does not depend on the length of the hint, and a hint
// (nearly) along the axis falls back to a fixed normal.
#include <gtest/gtest.h>

#include "pkm/beam/segment.hpp"

using namespace pkm;

TEST(Segment, LocalFrameIndependentOfTheHintsLength) {
  beam::Segment s;
  s.p0 = Vec3(10, -20, 5);
  s.p1 = Vec3(110, 30, 405);
  const Vec3 z = (s.p1 - s.p0).normalized();
  const Vec3 n = z.unitOrthogonal().cross(z).normalized();  // a normal other than the fallback's
  for (double off : {0.3, 1e-6, 5e-10, 0.0})
    for (double scale : {1e-3, 1.0, 1e3}) {
      s.x_hint = (z + off * n) * scale;
      const Mat3 F = s.local_frame();
      s.x_hint = z + off * n;
      const Mat3 F1 = s.local_frame();
      SCOPED_TRACE(testing::Message() << "offset " << off << ", scale " << scale);
      EXPECT_LT((F - F1).cwiseAbs().maxCoeff(), 1e-9);  // hint - (hint.z) z cancels to ~1e-16/offset
      EXPECT_LT((F.transpose() * F - Mat3::Identity()).cwiseAbs().maxCoeff(), 1e-12);
      EXPECT_LT((F.col(2) - z).norm(), 1e-12);
      // a hint within 1e-9 of the axis gives the fallback normal; farther off, the hint's normal
      const Vec3 x = off > 1e-9 ? n : z.unitOrthogonal();
      EXPECT_LT((F.col(0) - x).norm(), off > 1e-9 ? 1e-6 : 1e-12);
    }
}
