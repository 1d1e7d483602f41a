// White-box: the linearisation a pose closed with one walk keeps (the walk before its last
// Newton step, carried to first order across the step, closure.cpp update_linearisation())
// against a walk at the converged joint values.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <limits>

#include "machines.hpp"
#include "mechanism/work.hpp"
#include "pkm/core/units.hpp"
#include "pkm/mechanism/chain.hpp"
#include "pkm/mechanism/closure.hpp"
#include "pkm/mechanism/rates.hpp"

namespace {
using namespace pkm;
namespace mech = pkm::mechanism;


struct Deviation {
  double twist = 0, frame = 0, rotation = 0;  // relative to the machine length (twists, points) or 1
};

/// The closure's twists, joint frames and link rotations against a walk at d.q (velocity_map()
/// and joint_frame() walk the limbs themselves), largest deviations scaled by L (points and the
/// twists' v) or 1 (directions, rotations).
Deviation compare(const mech::Machine& m, const mech::PoseData& d, mech::Rates& r) {
  mech::velocity_map(m, d, r);
  const auto& w = *d.work;
  Deviation dev;
  const double L = w.L;
  for (Eigen::Index c = 0; c < w.T.cols(); ++c) {
    const Vec6 e = w.T.col(c) - r.xi.col(c);
    dev.twist = std::max({dev.twist, e.head<3>().cwiseAbs().maxCoeff() / L, e.tail<3>().cwiseAbs().maxCoeff()});
  }
  for (std::size_t i = 0; i < m.limbs.size(); ++i) {
    const auto jo = static_cast<std::size_t>(w.limbs[i].joint_offset);
    for (std::size_t j = 0; j < m.limbs[i].joints.size(); ++j) {
      const mech::JointFrame f = mech::joint_frame(m, d, static_cast<int>(i), static_cast<int>(j));
      const mech::JointFrame& g = w.frames[jo + j];
      dev.frame = std::max({dev.frame, (f.point - g.point).cwiseAbs().maxCoeff() / L,
                            (f.axis - g.axis).cwiseAbs().maxCoeff(), (f.axis2 - g.axis2).cwiseAbs().maxCoeff()});
      // the link after joint j: Rates' placement after it
      const Mat3& R = r.after_joint[static_cast<std::size_t>(r.joint_start[i]) + j].R;
      dev.rotation = std::max(dev.rotation, (R - w.link_R[jo + j]).cwiseAbs().maxCoeff());
    }
  }
  return dev;
}

TEST(ClosureLinearisation, OneWalkPosesKeepTheWalksLinearisation) {
  // Along rows as fine as a map's, most poses close with one walk (step_closes()). There the
  // twists, joint frames (a U joint's second axis, S joints) and link rotations the closure
  // keeps agree with a walk at the converged joint values to rounding: the first-order carry's
  // error is (s / L)^2 with the step s below 1e-9 L. Measured: at most 2.6 eps (printed); the
  // bound 8 eps. Each carry term left out (the U joint's second twist or axis, the link
  // rotations, the joint points) was measured at 4.8e3 to 3.5e5 eps on one of these machines.
  constexpr double eps = std::numeric_limits<double>::epsilon();
  const auto gs = test::stewart_geometry();
  const mech::Machine machines[3] = {test::upr_pru(), test::oriented(test::rps3()),
                                     test::oriented(test::stewart(gs), true)};
  for (int k = 0; k < 3; ++k) {
    const auto& m = machines[k];
    mech::PoseData d;
    mech::reset_to_home(m, d);
    mech::Rates r;
    mech::reset_rates(m, d, r);
    Deviation worst;
    int one_walk = 0;
    const int n = k == 0 ? 241 : 121;
    for (int i = 0; i < n; ++i) {
      const double u = -1 + 2.0 * i / (n - 1);
      std::vector<double> t;
      if (k == 0) t = {30 * u * units::deg, 10 * units::deg, 380};
      else if (k == 2) t = {20 * u, -5, 400 + 10 * u, 0.1 * u, 0.05, -0.1 * u};
      else t = {330 + 40 * u, 10 * u * units::deg, 5 * units::deg};
      ASSERT_EQ(mech::close_loops(m, t, d), PoseStatus::ok) << m.name << ": " << d.message;
      if (d.walks != 1 || d.iterations != 1) continue;
      ++one_walk;
      const Deviation dv = compare(m, d, r);
      worst.twist = std::max(worst.twist, dv.twist);
      worst.frame = std::max(worst.frame, dv.frame);
      worst.rotation = std::max(worst.rotation, dv.rotation);
    }
    std::printf("%-10s %3d of %d poses with one walk; deviation from a walk: twists %.2g eps, frames %.2g eps, link "
                "rotations %.2g eps\n",
                m.name.c_str(), one_walk, n, worst.twist / eps, worst.frame / eps, worst.rotation / eps);
    EXPECT_GE(one_walk, n - 8) << m.name;  // measured: all but the first 5 and 0 to 3 more
    EXPECT_LT(worst.twist, 8 * eps) << m.name;
    EXPECT_LT(worst.frame, 8 * eps) << m.name;
    EXPECT_LT(worst.rotation, 8 * eps) << m.name;
  }
}

}  // namespace
