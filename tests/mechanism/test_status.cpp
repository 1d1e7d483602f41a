// Pose statuses beyond ok / unreachable: joint limits (status limit, naming the joint, its value
// and its limits), a limb at full stretch (singular, a boundary, not unreachable), the
// ill-conditioned thresholds and the soft direction of a singular stiffness in words, on the
// single-pose path (the map path: tests/workspace/test_map_status.cpp).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <iterator>
#include <numbers>
#include <random>
#include <string>

#include "pkm/core/units.hpp"
#include "pkm/io/machine_format1.hpp"
#include "pkm/mechanism/chain.hpp"
#include "pkm/mechanism/closure.hpp"
#include "pkm/mechanism/limbs.hpp"
#include "pkm/mechanism/pose.hpp"
#include "pkm/stiffness/assembly.hpp"

using namespace pkm;
namespace mech = pkm::mechanism;

namespace {
const std::string kData = PKM_TEST_DATA_DIR;
mech::Machine rrr() { return io::load_format1(kData + "/3rrr.yaml"); }
mech::Machine radial() { return io::load_format1(kData + "/3rrr-radial.yaml"); }
mech::Machine gallery(const std::string& n) { return io::load_format1(std::string(PKM_SOURCE_DIR) + "/machines/" + n + ".yaml"); }

/// Closes from home; the status.
PoseStatus close(const mech::Machine& m, const std::vector<double>& task, mech::PoseData& d) {
  mech::reset_to_home(m, d);
  return mech::close_loops(m, task, d);
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }
}  // namespace

TEST(Status, LimbAtFullStretchIsSingularNotUnreachable) {
  // leg1 of tests/data/3rrr.yaml: |A1 - C1| = 400 mm = both links at y = -100 mm
  const auto m = rrr();
  mech::PoseData d;
  EXPECT_EQ(close(m, {0, -100, 0}, d), PoseStatus::singular) << d.message;
  EXPECT_TRUE(contains(d.message, "limb leg1 is at full stretch or fold")) << d.message;
  EXPECT_TRUE(contains(d.message, "y = -100 mm")) << d.message;
  // just beyond: unreachable; just inside: it closes
  EXPECT_EQ(close(m, {0, -100.5, 0}, d), PoseStatus::unreachable) << d.message;
  EXPECT_TRUE(contains(d.message, "cannot meet the platform")) << d.message;
  EXPECT_EQ(close(m, {0, -99.5, 0}, d), PoseStatus::ok) << d.message;
}

TEST(Status, ReachCheckRefusesOnlyWhatTheContinuationRefuses) {
  // A limb of R, U and S joints spans at most the sum of its link lengths (and, when the pose is
  // known whole, at least the longest minus the others): a pose beyond is unreachable at once,
  // without the continuation (ClosureOptions::reach_check). Slides at the base move the chain's
  // first point on a line (or plane): the distance is then from that line. On random poses over
  // and beyond the ranges, every status with the check equals the one without, and the check
  // refuses many of the unreachable poses with no walk of the limbs:
  // - a 6-RUS (every pose coordinate a task coordinate: both bounds, between the first and the
  //   last joint) and two 3-RRR files (x, y only: the upper bound, to the platform origin);
  // - slides: two 6-PUS (whole pose: from the rail to the S centre), the 3PTT-2R (x, y, z known,
  //   from the rail to the platform origin), the 2-UPR-PRU (z only, its PRU limb) and the 3-PRS
  //   (z only along vertical rails: no bound, nothing refused).
  // Bounds just below the counts measured (printed).
  struct Case {
    std::string file;
    int refused_min;  // measured, less a margin of rounding near the slack
    int refused_max;
  };
  const std::string g = std::string(PKM_SOURCE_DIR) + "/machines/";
  // measured: 94 of 99 unreachable poses, 229 of 268, 102 of 166; slides: 117 of 117, 107 of
  // 107, 228 of 238, 0 of 158 (the 2-UPR-PRU's PRU limb refuses only beyond z = 722.5 mm, above
  // these poses), 0 of 4
  const Case cases[] = {{kData + "/6rus.yaml", 92, 300},
                        {kData + "/3rrr.yaml", 227, 300},
                        {g + "3-rrr.yaml", 100, 300},
                        {g + "hexaglide.yaml", 115, 300},
                        {kData + "/hexaglide_6pus.yaml", 105, 300},
                        {g + "3ptt-2r.yaml", 225, 300},
                        {g + "2upr-pru.yaml", 0, 300},
                        {g + "3-prs.yaml", 0, 0}};
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (const auto& c : cases) {
    const auto m = io::load_format1(c.file);
    mech::ClosureOptions no_check;
    no_check.reach_check = false;
    int unreachable = 0, refused = 0, poses = 0;
    for (int i = 0; i < 300; ++i) {
      std::vector<double> t;
      for (const auto& tc : m.task) {
        const double mid = 0.5 * (tc.min + tc.max), half = 0.5 * (tc.max - tc.min);
        t.push_back(mid + 4 * half * u(rng));  // up to twice the range beyond each end
      }
      mech::PoseData a, b;
      mech::reset_to_home(m, a);
      mech::reset_to_home(m, b);
      const PoseStatus sa = mech::close_loops(m, t, a), sb = mech::close_loops(m, t, b, no_check);
      ++poses;
      ASSERT_EQ(sa, sb) << m.name << " pose " << i << ": " << a.message << " / " << b.message;
      if (sa != PoseStatus::unreachable) continue;
      ++unreachable;
      if (a.walks == 0) {
        ++refused;
        EXPECT_TRUE(contains(a.message, "cannot meet the platform (limb ")) << a.message;
      }
    }
    std::printf("%-28s %d poses, %d unreachable, %d of them refused by the reach check\n", m.name.c_str(), poses,
                unreachable, refused);
    EXPECT_GE(refused, c.refused_min) << m.name;
    EXPECT_LE(refused, c.refused_max) << m.name;
  }
}

TEST(Status, ReachCheckWithSlidesNamesTheLineOrPlane) {
  // The distance is from the line (one slide at the base) or plane (two) on which the chain's
  // first point moves, to the chain's end, as the geometry gives it.
  auto refused = [](const mech::Machine& m, const std::vector<double>& t, mech::PoseData& d) {
    EXPECT_EQ(close(m, t, d), PoseStatus::unreachable) << d.message;
    EXPECT_EQ(d.walks, 0) << d.message;
    return d.message;
  };
  mech::PoseData d;
  // a 6-PUS at (0, 0, 750 mm), no rotation: every leg is beyond its reach from its rail; the
  // message names the one farthest beyond. leg1 (rail y = -300, z = 0 mm along x; its S centre
  // at (-26.05, -147.72, 750) mm, its leg 485.478 mm) is beyond by 279.8 mm; leg3 (rail y = 0,
  // z = 0; S centre (-114.91, 96.42, 750) mm, leg 470.953 mm) by 285.2 mm
  const auto hexa = io::load_format1(kData + "/hexaglide_6pus.yaml");
  const std::string far = fmt::format("{:.6g}", std::hypot(96.418141453, 750.0));
  const std::string leg3 = fmt::format("{:.6g}", std::sqrt(300.0 * 300 + 96.418141453 * 96.418141453 + 350.0 * 350));
  std::string msg = refused(hexa, {0, 0, 750, 0, 0, 0}, d);
  EXPECT_TRUE(contains(msg, "limb leg3 would have to span " + far +
                                " mm from the line its joint U3 slides along to its joint S3, more than its links "
                                "reach, " +
                                leg3 + " mm"))
      << msg;
  // z = 400 mm (home 350): within the legs' reach, the check lets it through
  EXPECT_NE(close(hexa, {0, 0, 400, 0, 0, 0}, d), PoseStatus::unreachable) << d.message;
  // a second slide along y under every Hooke joint: the plane z = 0, 750 mm below every S centre
  std::ifstream in(kData + "/hexaglide_6pus.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (int i = 1; i <= 6; ++i) {
    const std::string u = fmt::format("      - {{name: U{}, type: U,", i);
    ASSERT_NE(text.find(u), std::string::npos);
    text.replace(text.find(u), 0, fmt::format("      - {{name: Q{}, type: P, axis: [0, 1, 0]}}\n", i));
  }
  const auto plane = io::parse_format1(text, "6-PUS with XY slides");
  msg = refused(plane, {0, 0, 750, 0, 0, 0}, d);
  EXPECT_TRUE(contains(msg,
                       "limb leg3 would have to span 750 mm from the plane its joint U3 slides in to its "
                       "joint S3, more than its links reach, " +
                           leg3 + " mm"))
      << msg;
  // the 2-UPR-PRU: z only is known; the PRU limb's rail (z = 0) is at most its link (550 mm)
  // and the platform's A3 (172.5 mm) from the platform origin
  msg = refused(gallery("2upr-pru"), {0, 0, 800}, d);
  EXPECT_TRUE(contains(msg,
                       "limb pru would have to span at least 800 mm from the line its joint R3 slides along to "
                       "the platform origin, more than its links reach, 722.5 mm"))
      << msg;
  EXPECT_EQ(close(gallery("2upr-pru"), {0, 0, 700}, d), PoseStatus::unreachable) << d.message;
  EXPECT_GT(d.walks, 0) << "within the bound: the continuation decides";
}

TEST(Status, JointOutsideItsLimitsIsLimit) {
  auto m = rrr();
  const std::vector<double> task{20, 10, 5 * units::deg};
  mech::PoseData d;
  ASSERT_EQ(close(m, task, d), PoseStatus::ok) << d.message;
  // the elbow B1 (leg1, joint 1) and the drive A2 (leg2, joint 0) at this pose
  const double b1 = d.q[0][1], a2 = d.q[1][0];
  auto& B1 = m.limbs[0].joints[1].limits;
  B1.present = true;
  B1.min[0] = b1 - 0.01;
  B1.max[0] = b1 + 0.01;
  EXPECT_EQ(close(m, task, d), PoseStatus::ok) << d.message;
  B1.min[0] = b1 + 0.01;
  B1.max[0] = b1 + 1;
  ASSERT_EQ(close(m, task, d), PoseStatus::limit);
  EXPECT_TRUE(contains(d.message, "joint B1 (R) of limb leg1")) << d.message;
  EXPECT_TRUE(contains(d.message, fmt::format("angle {:.6g} deg", b1 / units::deg))) << d.message;
  EXPECT_TRUE(contains(d.message, fmt::format("[{:.6g}, {:.6g}] deg", B1.min[0] / units::deg, B1.max[0] / units::deg)))
      << d.message;
  EXPECT_THROW(mech::solve_pose(m, task), PoseError);
  // an actuated R: its reported value is offset + joint value
  B1.present = false;
  auto& A2 = m.limbs[1].joints[0];
  A2.offset = 30 * units::deg;
  A2.limits.present = true;
  A2.limits.min[0] = A2.offset + a2 - 0.01;
  A2.limits.max[0] = A2.offset + a2 + 0.01;
  EXPECT_EQ(close(m, task, d), PoseStatus::ok) << d.message;
  A2.limits.max[0] = A2.offset + a2 - 0.005;
  EXPECT_EQ(close(m, task, d), PoseStatus::limit);
  EXPECT_TRUE(contains(d.message, "joint A2 (R) of limb leg2")) << d.message;
}

TEST(Status, PrismaticUniversalAndSphericalLimits) {
  // the Stewart platform: U at the base, actuated P (offset = leg length at home), S at the platform
  auto m = gallery("stewart");
  std::vector<double> task(m.task.size(), 0.0);
  for (std::size_t i = 0; i < m.task.size(); ++i) task[i] = m.home(m.task[i].pose_index);
  task[m.task_index("x")] = 40;
  task[m.task_index("a")] = 6 * units::deg;
  for (auto& L : m.limbs)
    for (auto& J : L.joints) J.limits.present = false;
  mech::PoseData d;
  ASSERT_EQ(close(m, task, d), PoseStatus::ok) << d.message;
  const mech::PoseData free = d;
  auto& L = m.limbs[2];
  // P: the actuator value, offset applied
  const double len = L.joints[1].offset + free.q[2][2];
  L.joints[1].limits.present = true;
  L.joints[1].limits.min[0] = len - 0.1;
  L.joints[1].limits.max[0] = len + 0.1;
  EXPECT_EQ(close(m, task, d), PoseStatus::ok) << d.message;
  L.joints[1].limits.max[0] = len - 0.05;
  ASSERT_EQ(close(m, task, d), PoseStatus::limit);
  EXPECT_TRUE(contains(d.message, fmt::format("joint {} (P) of limb {} has actuator value {:.6g} mm", L.joints[1].name,
                                              L.name, len)))
      << d.message;
  L.joints[1].limits.present = false;
  // U: the second angle
  const double u2 = free.q[2][1];
  auto& U = L.joints[0].limits;
  U.present = true;
  U.min = {-1, -1};
  U.max = {1, 1};
  EXPECT_EQ(close(m, task, d), PoseStatus::ok) << d.message;
  if (u2 > 0)
    U.max[1] = 0.5 * u2;
  else
    U.min[1] = 0.5 * u2;
  ASSERT_EQ(close(m, task, d), PoseStatus::limit);
  EXPECT_TRUE(contains(d.message, fmt::format("angle 2 = {:.6g} deg", u2 / units::deg))) << d.message;
  U.present = false;
  // S: the cone angle between an axis carried by the leg (before S) and by the platform (after):
  // computed independently from the leg's rotation (its U angles) and the platform rotation
  const auto& J0 = L.joints[0];
  const Mat3 R_leg = (Eigen::AngleAxisd(free.q[2][0], J0.axis) * Eigen::AngleAxisd(free.q[2][1], J0.axis2)).toRotationMatrix();
  const Vec3 a = Vec3(0.2, -0.3, 1).normalized();
  const Vec3 before = R_leg * a, after = free.R * a;  // the platform's rotation at home is I
  const double cone = std::acos(std::clamp(before.dot(after), -1.0, 1.0));
  ASSERT_GT(cone, 1e-3);
  auto& S = L.joints[2].limits;
  S.present = true;
  S.axis = a;
  S.cone = cone * 1.01;
  EXPECT_EQ(close(m, task, d), PoseStatus::ok) << d.message;
  S.cone = cone * 0.99;
  ASSERT_EQ(close(m, task, d), PoseStatus::limit);
  EXPECT_TRUE(contains(d.message, fmt::format("cone angle {:.6g} deg", cone / units::deg)) ||
              contains(d.message, fmt::format("cone angle {:.5g}", cone / units::deg)))
      << d.message;
}

TEST(Status, SingularStiffnessNamesTheSoftDirection) {
  // the distal links of the radial 3-RRR meet at the platform centre: rotation about z is free
  const auto m = radial();
  mech::PoseData d;
  ASSERT_EQ(close(m, {0, 0, 0}, d), PoseStatus::ok) << d.message;
  const auto limbs = mech::stiffness_limbs(m, d);
  Vec6 W;
  W << 1, 0, 0, 0, 0, 0;
  try {
    stiffness::evaluate(limbs, mech::reference_point(m, d), W);
    ADD_FAILURE() << "no PoseError";
  } catch (const PoseError& e) {
    EXPECT_EQ(e.status(), PoseStatus::singular);
    EXPECT_TRUE(contains(e.what(), "the soft direction is mostly rotation about z at o")) << e.what();
  }
}

TEST(Status, SoftDirectionInWords) {
  stiffness::Conditioning c;
  c.length = 100;
  c.soft << 0, 0, 0, 0, 0, 1;
  EXPECT_EQ(stiffness::soft_direction_text(c), "mostly rotation about z at o");
  c.soft << 0.05, 0, 0, 0, 0, -0.01;  // scaled rotation 1 against translation 0.05
  EXPECT_EQ(stiffness::soft_direction_text(c), "mostly rotation about z at o");
  c.soft << std::sqrt(0.5), std::sqrt(0.5), 0, 0, 0, 0;
  EXPECT_EQ(stiffness::soft_direction_text(c), "mostly translation along [0.71, 0.71, 0] at o");
  c.soft << 0, -1, 0, 0, 0, 0;
  EXPECT_EQ(stiffness::soft_direction_text(c), "mostly translation along y at o");
  c.soft << 1, 0, 0, 0, 0.01, 0;  // half and half in the scaled metric
  EXPECT_TRUE(contains(stiffness::soft_direction_text(c), "translation along x with rotation about y at o"))
      << stiffness::soft_direction_text(c);
  // from a stiffness matrix: stiff everywhere but a translation along (1, 1, 0)/sqrt(2) at o
  Mat6 K = Mat6::Identity() * 1e6;
  K.block<3, 3>(3, 3) *= 1e4;  // N*mm/rad
  const Vec3 n = Vec3(1, 1, 0).normalized();
  K.block<3, 3>(0, 0) -= (1e6 - 1e-3) * n * n.transpose();
  const auto k = stiffness::conditioning(K, Vec3::Zero());
  EXPECT_EQ(stiffness::soft_direction_text(k), "mostly translation along [0.71, 0.71, 0] at o");
  EXPECT_NEAR(std::log10(k.span), 9, 1e-6);  // 1e6 / 1e-3
  EXPECT_NEAR(k.length, std::sqrt(3e10 / (2e6 + 1e-3)), 1e-9);  // sqrt(tr K_rr / tr K_tt)
}

TEST(Status, IllConditionedThresholds) {
  using stiffness::conditioning_status;
  const double size = 400;
  Vec6 D = Vec6::Zero();
  EXPECT_EQ(conditioning_status(1e7, D, size), PoseStatus::ok);
  EXPECT_EQ(conditioning_status(1.01e8, D, size), PoseStatus::ill_conditioned);
  EXPECT_EQ(conditioning_status(INFINITY, D, size), PoseStatus::ill_conditioned);
  D(5) = 0.0099;
  EXPECT_EQ(conditioning_status(10, D, size), PoseStatus::ok);
  D(5) = 0.0101;
  EXPECT_EQ(conditioning_status(10, D, size), PoseStatus::ill_conditioned);
  D.setZero();
  D(1) = 3.99;  // 1 % of 400 mm
  EXPECT_EQ(conditioning_status(10, D, size), PoseStatus::ok);
  D(1) = 4.01;
  EXPECT_EQ(conditioning_status(10, D, size), PoseStatus::ill_conditioned);
  const std::string why = stiffness::ill_conditioned_reason(stiffness::Conditioning{1e9, Vec6::Zero(), 1}, D, size);
  EXPECT_TRUE(contains(why, "span 9.0 decades")) << why;
  EXPECT_TRUE(contains(why, "moves o by 4.01 mm")) << why;
}

TEST(Status, GalleryLimitsHoldTheirRanges) {
  // every gallery machine but the 2-UPR-PRU (whose dedicated map kernel knows no limits) has
  // joint limits; no pose of a 3^n grid over the file's ranges is outside them
  for (const std::string n : {"2upr-pru", "3-prs", "3ptt-2r", "exechon", "stewart", "tricept"}) {
    const auto m = gallery(n);
    EXPECT_EQ(m.has_limits(), n != "2upr-pru") << n;
    std::vector<std::array<double, 3>> axes;
    for (const auto& t : m.task) {
      const double home = t.pose_index >= 0 ? m.home(t.pose_index) : 0.0;
      const double lo = t.has_range ? t.min : home, hi = t.has_range ? t.max : home;
      axes.push_back({lo, 0.5 * (lo + hi), hi});
    }
    std::size_t N = 1;
    for (std::size_t k = 0; k < axes.size(); ++k) N *= 3;
    std::size_t closed = 0;
    mech::PoseData d;
    for (std::size_t idx = 0; idx < N; ++idx) {
      std::vector<double> task;
      for (std::size_t k = 0, r = idx; k < axes.size(); ++k, r /= 3) task.push_back(axes[k][r % 3]);
      const PoseStatus s = close(m, task, d);
      EXPECT_NE(s, PoseStatus::limit) << n << ": " << d.message;
      closed += s == PoseStatus::ok ? 1 : 0;
    }
    // all close but three corners of the 2-UPR-PRU (beta = 40 deg, z = 450 mm: the PRU link is short)
    EXPECT_EQ(closed, n == "2upr-pru" ? N - 3 : N) << n;
  }
  // the 3-PRS "reaches" z = 1200 mm with 500 mm legs only by moving its sliders past their stroke
  const auto m = gallery("3-prs");
  mech::PoseData d;
  ASSERT_EQ(close(m, {1200, 0, 0}, d), PoseStatus::limit) << d.message;
  EXPECT_TRUE(contains(d.message, "(P) of limb leg1 has actuator value")) << d.message;
  EXPECT_TRUE(contains(d.message, "its limits [50, 600] mm")) << d.message;
}
