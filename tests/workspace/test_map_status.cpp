// The map path (workspace::vsi_map_generic, warm-started along each row, allocation-free) gives
// the statuses of the single-pose path (tests/mechanism/test_status.cpp): a limb at full
// stretch is singular (a boundary) and beyond it unreachable, a joint outside its limits is
// `limit` with no value, a singular stiffness is singular, and an ill-conditioned pose keeps its
// VSI.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "pkm/core/units.hpp"
#include "pkm/io/machine_format1.hpp"
#include "pkm/mechanism/chain.hpp"
#include "pkm/mechanism/closure.hpp"
#include "pkm/mechanism/pose.hpp"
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
