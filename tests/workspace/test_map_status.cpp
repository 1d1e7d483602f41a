// The map path (workspace::vsi_map_generic, warm-started along each row, allocation-free) gives
// the statuses of the single-pose path (tests/mechanism/test_status.cpp): a limb at full
// stretch is singular (a boundary) and beyond it unreachable, a joint outside its limits is
// `limit` with no value, a singular stiffness is singular, and an ill-conditioned pose keeps its
// VSI. Beyond the ranges, every status is the single pose's (the retry from home).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "pkm/core/units.hpp"
#include "pkm/io/machine_format1.hpp"
#include "pkm/mechanism/chain.hpp"
#include "pkm/mechanism/closure.hpp"
#include "pkm/mechanism/pose.hpp"
#include "pkm/mechanism/vsi.hpp"
#include "pkm/workspace/vsi_map.hpp"

using namespace pkm;
namespace mech = pkm::mechanism;

namespace {
const std::string kData = PKM_TEST_DATA_DIR;
mech::Machine rrr() { return io::load_format1(kData + "/3rrr.yaml"); }
mech::Machine radial() { return io::load_format1(kData + "/3rrr-radial.yaml"); }

/// A 2 x 2 (or rows x columns) map over task coordinates 0 (outer) and 1 (inner).
workspace::VsiMapRequest request(std::vector<double> outer, std::vector<double> inner, std::vector<double> task) {
  workspace::VsiMapRequest req;
  req.outer = 0;
  req.inner = 1;
  req.outer_values = std::move(outer);
  req.inner_values = std::move(inner);
  req.task = std::move(task);
  req.W_o << 1, 1, 0, 0, 0, 100;
  return req;
}
}  // namespace

TEST(MapStatus, RowThroughFullStretchIsSingularThenUnreachable) {
  // leg1 of tests/data/3rrr.yaml is at full stretch at y = -100 mm (Status.LimbAtFullStretch...)
  const auto m = rrr();
  const auto map = workspace::vsi_map_generic(m, request({0.0, 1e-9}, {-98, -99, -100, -101}, {0, 0, 0}));
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_NE(map.status[i * 4 + 0], PoseStatus::unreachable);
    EXPECT_EQ(map.status[i * 4 + 2], PoseStatus::singular);
    EXPECT_EQ(map.status[i * 4 + 3], PoseStatus::unreachable);
  }
}

TEST(MapStatus, JointOutsideItsLimitsIsLimitWithNoValue) {
  auto m = rrr();
  const std::vector<double> task{20, 10, 5 * units::deg};
  mech::PoseData d;
  mech::reset_to_home(m, d);
  ASSERT_EQ(mech::close_loops(m, task, d), PoseStatus::ok) << d.message;
  // the drive A2 (leg2, joint 0), offset 30 deg, with limits that end just below its value here
  const double a2 = d.q[1][0];
  auto& A2 = m.limbs[1].joints[0];
  A2.offset = 30 * units::deg;
  A2.limits.present = true;
  A2.limits.min[0] = A2.offset + a2 - 0.01;
  A2.limits.max[0] = A2.offset + a2 - 0.005;
  const auto map = workspace::vsi_map_generic(m, request({0, 20}, {0, 10}, task));
  EXPECT_EQ(map.status[3], PoseStatus::limit);  // (20, 10)
  EXPECT_TRUE(std::isnan(map.value[3]));
}

TEST(MapStatus, SingularStiffnessIsSingular) {
  // the distal links of the radial 3-RRR meet at the platform centre: rotation about z is free
  const auto m = radial();
  auto req = request({-1, 0}, {-1, 0}, {0, 0, 0});
  req.W_o << 1, 0, 0, 0, 0, 0;
  const auto map = workspace::vsi_map_generic(m, req);
  EXPECT_EQ(map.status[3], PoseStatus::singular);
}

TEST(MapStatus, IllConditionedPoseKeepsItsVsi) {
  // a moment far beyond the small-displacement range: every pose ill-conditioned, the VSI kept
  const auto m = rrr();
  EXPECT_NEAR(mech::machine_size(m), 400, 1e-9);
  auto req = request({-10, 10}, {-10, 10}, {0, 0, 0});
  req.W_o << 0, 0, 0, 0, 0, 1e12;
  const auto big = workspace::vsi_map_generic(m, req);
  req.W_o << 0, 0, 0, 0, 0, 1;
  const auto small = workspace::vsi_map_generic(m, req);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(big.status[k], PoseStatus::ill_conditioned);
    EXPECT_EQ(small.status[k], PoseStatus::ok);
    // kappa is 1 / (W^T C W): 1e24 times smaller for the 1e12 times larger wrench
    EXPECT_NEAR(big.value[k] * 1e24 / small.value[k], 1, 1e-9);
  }
}

TEST(MapStatus, BeyondTheRangesEveryStatusIsTheSinglePoses) {
  // Over twice the ranges of each gallery machine (its first two ranged coordinates, a range
  // beyond each end, 25 x 25; the others at the middle of theirs) and ten times those of the
  // 3-PRS (81 x 81), where unreachable, singular and `limit` poses are common, each map point's
  // status is that of the single pose closed from home (`pkm stiffness`), and its VSI the same
  // to the closure's tolerance. The map tries every pose that is not ok again from home (not
  // when its start was home already), and takes the next pose's warm start only from a
  // configuration whose loops closed (ok, or `limit` as from home). Without the retry, or
  // without it for `limit` poses, the 3-PRS's far grid fails: there a row closes the loops
  // beyond the joint limits where the path from home stops at a singularity (pose (1, 64)).
  // Measured: statuses all equal; the VSI of a warm-started pose against the cold one within
  // 2.9e-11 relative (the 2-UPR-PRU), 5.6e-12 (the 3PTT-2R), 2.3e-13 (Exechon), 1.6e-13 (3-PRS),
  // at most 5.1e-14 on the others. The bounds are twice those: the Newton steps taken near the
  // tolerance can differ with the rounding of another build. (At three times the ranges, a row
  // of the 2-UPR-PRU can reach another assembly than the path from home: 4 of 625 poses there,
  // with the map's code before the change that brought this test as after it.)
  const std::map<std::string, double> bound = {
      {"2upr-pru", 6e-11}, {"3ptt-2r", 1.2e-11}, {"exechon", 5e-13}, {"3-prs", 3.5e-13}};
  std::size_t not_ok = 0;
  struct Case {
    std::string name;
    double ranges;  // the grid's width in ranges
    int n;          // points a side
  };
  const Case cases[] = {{"2upr-pru", 2, 25}, {"3-prs", 2, 25},   {"3-rrr", 2, 25},
                        {"3ptt-2r", 2, 25},  {"exechon", 2, 25}, {"hexaglide", 2, 25},
                        {"stewart", 2, 25},  {"tricept", 2, 25}, {"3-prs", 10, 81}};
  std::size_t poses = 0;
  for (const auto& [name, ranges, n] : cases) {
    const auto m = io::load_format1(std::string(PKM_SOURCE_DIR) + "/machines/" + name + ".yaml");
    std::vector<int> axes;
    std::vector<double> task;
    for (std::size_t k = 0; k < m.task.size(); ++k) {
      const auto& t = m.task[k];
      task.push_back(0.5 * (t.min + t.max));
      if (t.max > t.min && axes.size() < 2) axes.push_back(static_cast<int>(k));
    }
    ASSERT_EQ(axes.size(), 2u) << name;
    auto grid = [&](int a) {
      const auto& t = m.task[static_cast<std::size_t>(a)];
      std::vector<double> v;
      for (int j = 0; j < n; ++j)
        v.push_back(0.5 * (t.min + t.max) + 0.5 * ranges * (t.max - t.min) * (-1 + 2.0 * j / (n - 1)));
      return v;
    };
    workspace::VsiMapRequest req;
    req.outer = axes[0];
    req.inner = axes[1];
    req.outer_values = grid(axes[0]);
    req.inner_values = grid(axes[1]);
    req.task = task;
    req.W_o << 0, 0, 1000, 0, 0, 0;
    const auto map = workspace::vsi_map_generic(m, req);
    double worst = 0;
    const auto un = static_cast<std::size_t>(n);
    poses += un * un;
    for (std::size_t i = 0; i < un; ++i)
      for (std::size_t j = 0; j < un; ++j) {
        std::vector<double> t = task;
        t[static_cast<std::size_t>(axes[0])] = req.outer_values[i];
        t[static_cast<std::size_t>(axes[1])] = req.inner_values[j];
        mech::PoseData d;
        mech::reset_to_home(m, d);
        double kappa = 0;
        PoseStatus s = mech::close_loops(m, t, d);
        if (s == PoseStatus::ok) s = mech::vsi(m, d, req.W_o, kappa);
        const std::size_t k = i * un + j;
        ASSERT_EQ(map.status[k], s) << name << " pose " << i << ", " << j << ": " << d.message;
        if (s != PoseStatus::ok) {
          ++not_ok;
          continue;
        }
        worst = std::max(worst, std::abs(map.value[k] - kappa) / kappa);
      }
    EXPECT_LE(worst, bound.count(name) ? bound.at(name) : 1.1e-13) << name;
    std::printf("%-9s %2g ranges: map against single poses: worst VSI deviation %.2g\n", name.c_str(), ranges, worst);
  }
  std::printf("%zu of the %zu poses not ok\n", not_ok, poses);
  EXPECT_GT(not_ok, 6800u);  // (measured 7135: the grids reach far beyond the workspaces)
}
