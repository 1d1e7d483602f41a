// Screw algebra: moving a wrench and a twist to another point leaves their reciprocal product
// (the power) unchanged, and the moved wrench has the moment about the new point.
#include <gtest/gtest.h>

#include <random>

#include "pkm/spatial/screw.hpp"

using namespace pkm;
using namespace pkm::spatial;

TEST(Screw, TransportKeepsPowerAndMovesTheMoment) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-500, 500);
  auto v3 = [&] { return Vec3(u(rng), u(rng), u(rng)); };
  for (int i = 0; i < 50; ++i) {
    const Vec3 A = v3(), B = v3(), P = v3(), f = v3(), w = v3() / 500;
    // a force f along the line through P: its moment about any point C is (P - C) x f
    Vec6 W_A;
    W_A << f, (P - A).cross(f);
    const Vec6 W_B = transport_wrench(W_A, A, B);
    EXPECT_LT((W_B.tail<3>() - (P - B).cross(f)).norm(), 1e-9 * f.norm() * 1000);
    EXPECT_LT((wrench_transport(A, B) * W_A - W_B).norm(), 1e-9 * W_B.norm());
    // a rotation w about the axis through P: the velocity of the point C is w x (C - P)
    Vec6 T_A;
    T_A << w.cross(A - P), w;
    const Vec6 T_B = transport_twist(T_A, A, B);
    EXPECT_LT((T_B.head<3>() - w.cross(B - P)).norm(), 1e-12 * 1000);
    EXPECT_LT((twist_transport(A, B) * T_A - T_B).norm(), 1e-12 * 1000);
    EXPECT_NEAR(W_B.dot(T_B), W_A.dot(T_A), 1e-9 * f.norm() * w.norm() * 1000);
  }
}
