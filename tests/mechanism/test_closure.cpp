// Loop closure: unreachable and singular poses, warm starts, the velocity consistency of the
// solution with the limbs' wrench systems, and no allocation once PoseData is sized.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <new>
#include <random>

#include "machines.hpp"
#include "pkm/io/machine_format1.hpp"
#include "pkm/core/units.hpp"
#include "pkm/mechanism/chain.hpp"
#include "pkm/mechanism/closure.hpp"
#include "pkm/mechanism/limbs.hpp"
#include "pkm/mechanism/pose.hpp"
#include "pkm/mechanism/vsi.hpp"
#include "pkm/stiffness/assembly.hpp"
#include "pkm/stiffness/limb.hpp"
#include "support/allocation_counter.hpp"

using namespace pkm;
namespace mech = pkm::mechanism;

// the allocation counter (global operator new, counted only while armed)
namespace {
auto& g_armed = pkm::test::alloc::armed;
auto& g_allocs = pkm::test::alloc::count;
}  // namespace

namespace {
bool all_finite(const mech::PoseData& d) {
  if (!d.pose.allFinite() || !d.p.allFinite() || !d.R.allFinite()) return false;
  for (const auto& q : d.q)
    for (double v : q)
      if (!std::isfinite(v)) return false;
  return true;
}
}  // namespace

TEST(Closure, UnreachablePoseIsReportedNamingTaskAndLimb) {
  const auto m = test::upr_pru();
  mech::PoseData d;
  mech::reset_to_home(m, d);
  // the PRU link (l = 550) cannot reach z = 600
  EXPECT_EQ(mech::close_loops(m, {0.0, 0.0, 600.0}, d), PoseStatus::unreachable);
  EXPECT_NE(d.message.find("z = 600 mm"), std::string::npos) << d.message;
  EXPECT_NE(d.message.find("PRU"), std::string::npos) << d.message;
  // the continuation from z = 400 got as far as the link reaches (z = 550 is 75 % of the way to
  // 600), and the message says so
  const auto at = d.message.find("from the start ");
  ASSERT_NE(at, std::string::npos) << d.message;
  const double percent = std::strtod(d.message.c_str() + at + 15, nullptr);
  EXPECT_GT(percent, 60.0) << d.message;
  EXPECT_LE(percent, 75.0) << d.message;
  EXPECT_TRUE(all_finite(d));
  // the configuration is the start one (home), still a valid warm start
  EXPECT_NEAR(d.pose(2), 400.0, 1e-12);
  EXPECT_EQ(mech::close_loops(m, {0.1, 0.2, 380.0}, d), PoseStatus::ok) << d.message;
  EXPECT_THROW(mech::solve_pose(m, {0.0, 0.0, 600.0}), PoseError);
}

TEST(Closure, ThreeRpsFarPoseIsReachableWithUnlimitedStrokes) {
  // A file without joint limits: the 3-RPS legs extend to hypot(rb - rp, 1000) at z = 1000.
  const auto m = test::rps3();
  const auto d = mech::solve_pose(m, {1000.0, 0.0, 0.0});
  for (double a : mech::actuator_values(m, d)) EXPECT_NEAR(a, std::hypot(100.0, 1000.0), 1e-10);
  EXPECT_NEAR(d.pose.head<2>().norm(), 0.0, 1e-12);
}

TEST(Closure, SingularPoseNeverGivesNaN) {
  // z = l: the PRU link stands vertical, its R and U axes (both y) and the slide become dependent
  const auto m = test::upr_pru();
  for (double z : {550.0, 549.9999999}) {
    mech::PoseData d;
    mech::reset_to_home(m, d);
    const auto st = mech::close_loops(m, {0.0, 0.0, z}, d);
    SCOPED_TRACE(d.message);
    EXPECT_TRUE(all_finite(d));
    if (z == 550.0) {
      EXPECT_NE(st, PoseStatus::ok);
    }
    if (st == PoseStatus::ok) {
      EXPECT_NO_FATAL_FAILURE((void)mech::actuator_values(m, d));
    }
    std::printf("z = %.7f: %s %s\n", z, to_string(st), d.message.c_str());
  }
}

TEST(Closure, LimbRankLossIsSingular) {
  // 3-RPS with rp = rb: at z = 0 each S centre lies on its R axis, the leg's twists lose rank
  const auto m = test::rps3(200, 200, 300);
  mech::PoseData d;
  mech::reset_to_home(m, d);
  EXPECT_EQ(mech::close_loops(m, {0.0, 0.0, 0.0}, d), PoseStatus::singular);
  EXPECT_NE(d.message.find("leg1"), std::string::npos) << d.message;
  EXPECT_TRUE(all_finite(d));
  EXPECT_THROW((void)mech::stiffness_limbs(m, d), PoseError);  // status singular
  mech::reset_to_home(m, d);
  EXPECT_EQ(mech::close_loops(m, {1e-6, 0.0, 0.0}, d), PoseStatus::ok);
}

TEST(Closure, WarmStartEqualsColdStart) {
  const auto m = test::upr_pru();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ang(-35 * units::deg, 35 * units::deg), z(310, 420), dz(-2, 2),
      da(-1 * units::deg, 1 * units::deg);
  for (int i = 0; i < 20; ++i) {
    const std::vector<double> t = {ang(rng), ang(rng), z(rng)};
    const std::vector<double> nb = {t[0] + da(rng), t[1] + da(rng), t[2] + dz(rng)};
    const auto cold = mech::solve_pose(m, t);
    auto warm = mech::solve_pose(m, nb);
    ASSERT_EQ(mech::close_loops(m, t, warm), PoseStatus::ok) << warm.message;
    EXPECT_LT((warm.pose - cold.pose).cwiseAbs().maxCoeff(), 1e-9);
    for (std::size_t l = 0; l < cold.q.size(); ++l)
      for (std::size_t k = 0; k < cold.q[l].size(); ++k) EXPECT_NEAR(warm.q[l][k], cold.q[l][k], 1e-9);
  }
}

namespace {
/// Platform twist about O from a rate of the six pose coordinates (rotation R_a0 R_a1 R_a2).
Vec6 platform_twist(const mech::Machine& m, const Vec6& pose, const Vec6& rate) {
  Vec3 w = Vec3::Zero();
  Mat3 R = Mat3::Identity();
  for (int k = 0; k < 3; ++k) {
    const Vec3 a = Vec3::Unit(m.rotation_axes[static_cast<std::size_t>(k)]);
    w += R * a * rate(3 + k);
    R = R * Eigen::AngleAxisd(pose(3 + k), a).toRotationMatrix();
  }
  Vec6 V;
  V << rate.head<3>() - w.cross(pose.head<3>()), w;
  return V;
}

/// d(pose)/d(task) and d(actuators)/d(task) by central differences must give platform twists
/// reciprocal to every constraint wrench, with actuation-wrench work = actuator rate.
void check_velocities(const mech::Machine& m, const std::vector<double>& t0, double& worst_c, double& worst_a) {
  const auto d0 = mech::solve_pose(m, t0);
  const auto limbs = mech::stiffness_limbs(m, d0);
  for (std::size_t j = 0; j < t0.size(); ++j) {
    const double h = m.task[j].angular ? 1e-5 : 1e-3;
    auto tp = t0, tm = t0;
    tp[j] += h;
    tm[j] -= h;
    auto dp = d0, dm = d0;  // warm starts
    ASSERT_EQ(mech::close_loops(m, tp, dp), PoseStatus::ok);
    ASSERT_EQ(mech::close_loops(m, tm, dm), PoseStatus::ok);
    const Vec6 rate = (dp.pose - dm.pose) / (2 * h);
    const Vec6 V = platform_twist(m, d0.pose, rate);
    const auto ap = mech::actuator_values(m, dp), am = mech::actuator_values(m, dm);
    const double Vscale = V.head<3>().norm() + 1000 * V.tail<3>().norm();  // mm per unit task
    std::size_t a = 0;
    for (std::size_t l = 0; l < limbs.size(); ++l) {
      const auto& W = limbs[l].W_O;
      const bool act = m.limbs[l].actuated >= 0;
      for (Eigen::Index k = 0; k < W.cols(); ++k) {
        const Vec6 w = W.col(k);
        const double wscale = w.head<3>().norm() + w.tail<3>().norm() / 1000;
        const double work = w.dot(V);
        if (act && k == 0) {
          const double qdot = (ap[a] - am[a]) / (2 * h);
          worst_a = std::max(worst_a, std::abs(work - qdot) / (wscale * Vscale));
        } else {
          worst_c = std::max(worst_c, std::abs(work) / (wscale * Vscale));
        }
      }
      if (act) ++a;
    }
  }
}
}  // namespace

TEST(Closure, VelocitiesAgreeWithWrenchSystems) {
  double wc = 0, wa = 0;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> ang(-30 * units::deg, 30 * units::deg), z(320, 420), zr(260, 380);
  for (int i = 0; i < 8; ++i) check_velocities(test::upr_pru(), {ang(rng), ang(rng), z(rng)}, wc, wa);
  for (int i = 0; i < 8; ++i) check_velocities(test::rps3(), {zr(rng), 0.5 * ang(rng), 0.5 * ang(rng)}, wc, wa);
  // a 6-CPS: the Stewart platform with each base U replaced by a cylindrical joint about (and
  // sliding along) the U's first axis; every leg still has six freedoms and passes one force
  auto cps = test::stewart(test::stewart_geometry());
  cps.name = "6-CPS";
  for (auto& l : cps.limbs) l.joints[0].type = mech::JointType::C;
  std::uniform_real_distribution<double> u(-1, 1);
  double slide = 0;
  for (int i = 0; i < 8; ++i) {
    const std::vector<double> t = {20 * u(rng), 20 * u(rng), 400 + 20 * u(rng), 0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng)};
    check_velocities(cps, t, wc, wa);
    const auto d = mech::solve_pose(cps, t);
    for (const auto& q : d.q) slide = std::max(slide, std::abs(q[1]));  // the C's translation
  }
  EXPECT_GT(slide, 1.0);  // the slides really move (mm)
  std::printf("velocity check: constraint work %.2e, actuation work %.2e (relative)\n", wc, wa);
  // measured: 2.3e-11 and 6.1e-11 (central differences, h = 1e-5 rad / 1e-3 mm)
  EXPECT_LT(wc, 1e-9);
  EXPECT_LT(wa, 1e-9);
}

TEST(Closure, NoAllocationOnceSized) {
  const auto m = test::upr_pru();
  mech::PoseData d;
  mech::reset_to_home(m, d);
  std::vector<std::vector<double>> tasks;
  for (int i = 0; i < 20; ++i) tasks.push_back({0.02 * i, -0.015 * i, 400.0 - 3 * i});
  ASSERT_EQ(mech::close_loops(m, tasks[0], d), PoseStatus::ok);
  g_allocs = 0;
  g_armed = true;
  int bad = 0;
  for (const auto& t : tasks) bad += mech::close_loops(m, t, d) == PoseStatus::ok ? 0 : 1;
  g_armed = false;
  EXPECT_EQ(bad, 0);
  EXPECT_EQ(g_allocs.load(), 0);
}

TEST(Closure, NoAllocationWithJointLimits) {
  // the Stewart platform of the gallery has limits on every joint (U, P, S): checking them after
  // the closure, and the map kernel vsi() with its conditioning test, allocate nothing
  auto m = io::load_format1(std::string(PKM_SOURCE_DIR) + "/machines/stewart.yaml");
  ASSERT_TRUE(m.has_limits());
  mech::PoseData d;
  mech::reset_to_home(m, d);
  std::vector<std::vector<double>> tasks;
  for (int i = 0; i < 20; ++i) tasks.push_back({2.0 * i, -1.5 * i, 700.0 + 3 * i, 0.002 * i, -0.001 * i, 0.003 * i});
  ASSERT_EQ(mech::close_loops(m, tasks[0], d), PoseStatus::ok) << d.message;
  const Vec6 W(1, 2, 3, 400, 500, 600);
  double kappa = 0;
  g_allocs = 0;
  g_armed = true;
  int bad = 0;
  for (const auto& t : tasks) {
    bad += mech::close_loops(m, t, d) == PoseStatus::ok ? 0 : 1;
    bad += mech::vsi(m, d, W, kappa) == PoseStatus::ok ? 0 : 1;
  }
  g_armed = false;
  EXPECT_EQ(bad, 0);
  EXPECT_EQ(g_allocs.load(), 0);
}

// PoseData is a plain value: a copy owns its buffers (the solver's warm-start memory with
// them), so solving one leaves the other as it was, and each evaluates as a PoseData that took
// the same path without a copy. Copy-assigning between two sized PoseData allocates nothing.
TEST(Closure, CopiedPoseDataIsIndependent) {
  auto m = io::load_format1(std::string(PKM_SOURCE_DIR) + "/machines/stewart.yaml");
  const std::vector<double> t1{2, -1.5, 703, 0.002, -0.001, 0.003}, t2{4, -3, 706, 0.004, -0.002, 0.006},
      t3{-6, 5, 695, -0.003, 0.004, -0.002};
  const Vec6 W(1, 2, 3, 400, 500, 600);
  auto kappa_of = [&](mech::PoseData& d) {
    double k = 0;
    EXPECT_EQ(mech::vsi(m, d, W, k), PoseStatus::ok) << d.message;
    return k;
  };
  // the fresh ones: home -> t1, and home -> t1 -> t2 (a warm start along a line)
  mech::PoseData f1, f12;
  mech::reset_to_home(m, f1);
  mech::reset_to_home(m, f12);
  ASSERT_EQ(mech::close_loops(m, t1, f1), PoseStatus::ok) << f1.message;
  ASSERT_EQ(mech::close_loops(m, t1, f12), PoseStatus::ok) << f12.message;
  ASSERT_EQ(mech::close_loops(m, t2, f12), PoseStatus::ok) << f12.message;
  const double k1 = kappa_of(f1), k12 = kappa_of(f12);

  mech::PoseData d;
  mech::reset_to_home(m, d);
  ASSERT_EQ(mech::close_loops(m, t1, d), PoseStatus::ok) << d.message;
  mech::PoseData c = d;  // copy construction
  ASSERT_TRUE(c.work && d.work);
  EXPECT_NE(&*c.work, &*d.work);  // its own buffers, not shared ones
  ASSERT_EQ(mech::close_loops(m, t2, c), PoseStatus::ok) << c.message;
  // d is where it was: the same configuration and kappa, to the last bit, as f1
  EXPECT_EQ(d.pose, f1.pose);
  EXPECT_EQ(d.q, f1.q);
  EXPECT_EQ(kappa_of(d), k1);
  // c continued from t1 as f12 did (the copied warm-start memory included)
  EXPECT_EQ(c.pose, f12.pose);
  EXPECT_EQ(c.q, f12.q);
  EXPECT_EQ(c.iterations, f12.iterations);
  EXPECT_EQ(kappa_of(c), k12);

  // copy assignment into a PoseData sized for the same machine: no allocation, and the same
  mech::PoseData e;
  mech::reset_to_home(m, e);
  g_allocs = 0;
  g_armed = true;
  e = d;
  g_armed = false;
  EXPECT_EQ(g_allocs.load(), 0);
  // changing the source afterwards leaves the copy alone
  ASSERT_EQ(mech::close_loops(m, t3, d), PoseStatus::ok) << d.message;
  EXPECT_EQ(e.pose, f1.pose);
  EXPECT_EQ(e.q, f1.q);
  EXPECT_EQ(kappa_of(e), k1);
  ASSERT_EQ(mech::close_loops(m, t2, e), PoseStatus::ok) << e.message;
  EXPECT_EQ(e.q, f12.q);
  EXPECT_EQ(kappa_of(e), k12);
}

TEST(Closure, VsiEqualsEvaluateWithoutAllocation) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> ang(-35 * units::deg, 35 * units::deg), z(310, 420), u(-1, 1);
  const auto gs = test::stewart_geometry();
  // with sections that face a way (the section's y turned with the link after `from`) too
  const mech::Machine machines[5] = {test::upr_pru(), test::rps3(), test::stewart(gs), test::oriented(test::rps3()),
                                     test::oriented(test::stewart(gs), true)};
  double worst = 0;
  for (const auto& m : machines) {
    mech::PoseData d;
    mech::reset_to_home(m, d);
    for (int i = 0; i < 10; ++i) {
      std::vector<double> t;
      if (m.name == "2-UPR-PRU") t = {ang(rng), ang(rng), z(rng)};
      else if (m.name == "6-UPS") t = {20 * u(rng), 20 * u(rng), 400 + 20 * u(rng), 0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng)};
      else t = {z(rng) - 40, 0.5 * ang(rng), 0.5 * ang(rng)};
      const Vec6 W(u(rng), u(rng), u(rng), 500 * u(rng), 500 * u(rng), 500 * u(rng));
      g_allocs = 0;
      g_armed = true;
      const auto st = mech::close_loops(m, t, d);
      double kappa = 0;
      const auto sv = mech::vsi(m, d, W, kappa);
      g_armed = false;
      ASSERT_EQ(st, PoseStatus::ok) << d.message;
      ASSERT_EQ(sv, PoseStatus::ok);
      EXPECT_EQ(g_allocs.load(), 0) << m.name;
      const auto r = stiffness::evaluate(mech::stiffness_limbs(m, d), mech::reference_point(m, d), W);
      worst = std::max(worst, std::abs(kappa - r.vsi) / r.vsi);
    }
  }
  std::printf("vsi vs evaluate: worst relative %.2e\n", worst);
  EXPECT_LT(worst, 1e-10);  // measured: 1.3e-12
}

TEST(Closure, VsiReportsSingularAndUnclosedPoses) {
  const auto m = test::rps3(200, 200, 300);
  mech::PoseData d;
  mech::reset_to_home(m, d);
  double kappa = -1;
  ASSERT_EQ(mech::close_loops(m, {0.0, 0.0, 0.0}, d), PoseStatus::singular);
  EXPECT_EQ(mech::vsi(m, d, Vec6::Ones(), kappa), PoseStatus::singular);
  EXPECT_EQ(kappa, -1);
}

TEST(Closure, FarPosesCloseInFewIterations) {
  // from home to poses across the ranges: the continuation takes its full step whenever Newton
  // converges, and Newton converges quadratically, so a pose costs a handful of iterations. The
  // bounds sit just above the counts measured (printed); a step limit or a divergence test that
  // refused good steps would multiply them.
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> ang(-35 * units::deg, 35 * units::deg), z(310, 420), u(-1, 1);
  const auto gs = test::stewart_geometry();
  const mech::Machine machines[3] = {test::upr_pru(), test::rps3(), test::stewart(gs)};
  int total[3] = {0, 0, 0};
  for (int k = 0; k < 3; ++k) {
    const auto& m = machines[k];
    for (int i = 0; i < 20; ++i) {
      std::vector<double> t;
      if (k == 0) t = {ang(rng), ang(rng), z(rng)};
      else if (k == 2) t = {40 * u(rng), 40 * u(rng), 400 + 40 * u(rng), 0.2 * u(rng), 0.2 * u(rng), 0.2 * u(rng)};
      else t = {z(rng) - 40, 0.7 * ang(rng), 0.7 * ang(rng)};
      mech::PoseData d;
      mech::reset_to_home(m, d);
      ASSERT_EQ(mech::close_loops(m, t, d), PoseStatus::ok) << d.message;
      total[k] += d.iterations;
    }
  }
  std::printf("Newton iterations for 20 cold poses: 2-UPR-PRU %d, 3-RPS %d, 6-UPS %d\n", total[0], total[1], total[2]);
  // measured 146, 97 and 80 (g++ 12 -O3 and the sanitizer build); 5 % above for rounding near
  // the tolerance on another compiler
  EXPECT_LE(total[0], 154);
  EXPECT_LE(total[1], 102);
  EXPECT_LE(total[2], 84);
}

TEST(Closure, MapRowsUseThePredictorAndWalkTheLimbsOnce) {
  // along a straight row of task values each pose starts from the polynomial extrapolation of
  // the last solutions (degree up to 4): one Newton iteration a pose. On a row as fine as a map's
  // (0.25 deg steps: 241 points over 60 deg) that step is so small that it certainly closes the
  // loops, and the limbs are walked once a pose (at the prediction); on a coarse one (1 deg) a
  // second walk checks the step's end. A turn (a step not in line with the last) is not
  // extrapolated (an extrapolation the wrong way costs more). Bounds just above the counts
  // measured (printed).
  const auto m = test::upr_pru();
  mech::PoseData d;
  auto row = [&](double step, int& iterations, int& walks) {
    mech::reset_to_home(m, d);
    iterations = walks = 0;
    for (int i = 0; i * step <= 60; ++i) {
      ASSERT_EQ(mech::close_loops(m, {(-30 + i * step) * units::deg, 10 * units::deg, 380}, d), PoseStatus::ok);
      // (from the sixth pose: the predictor has its five nodes)
      if (i >= 5) {
        iterations += d.iterations;
        walks += d.walks;
      }
    }
  };
  int fine_it = 0, fine_walks = 0, coarse_it = 0, coarse_walks = 0;
  row(0.25, fine_it, fine_walks);
  row(1.0, coarse_it, coarse_walks);
  // a zig-zag: every step turns by 90 degrees in the (beta, z) plane
  int turn = 0;
  for (int i = 0; i < 20; ++i) {
    const double b = 30 * units::deg + (i / 2) * 1 * units::deg, z = 380 + ((i + 1) / 2) * 2.0;
    ASSERT_EQ(mech::close_loops(m, {b, 10 * units::deg, z}, d), PoseStatus::ok);
    if (i >= 2) turn += d.iterations;
  }
  std::printf("236 poses of a 0.25 deg row: %d Newton iterations, %d limb walks; 56 poses of a 1 deg row: %d, %d; 18 "
              "poses of a zig-zag: %d iterations\n",
              fine_it, fine_walks, coarse_it, coarse_walks, turn);
  EXPECT_LE(fine_it, 238);     // measured 236 (one a pose)
  EXPECT_LE(fine_walks, 238);  // measured 236 (472 would be two a pose)
  EXPECT_LE(coarse_it, 58);    // measured 56
  EXPECT_LE(coarse_walks, 114);  // measured 112
  EXPECT_LE(turn, 57);           // measured 54
}

TEST(Closure, OneWalkLinearisationEqualsTheWalk) {
  // A pose closed by a step that certainly closes the loops keeps the linearisation of the walk
  // before the step carried to first order (twists, joint frames, link rotations): vsi() uses
  // it, stiffness_limbs() walks the limbs again at the joint values. Along fine rows the two
  // kappas agree as closely as at the poses closed with a second walk (printed): a U joint's
  // second axis, S joints and sections that face a way included. (kappa is not sensitive enough
  // to tell a carry term left out from rounding: ClosureLinearisation checks the carried
  // quantities themselves.) Bounds just above the deviations measured (the 2-UPR-PRU's noise is
  // its conditioning: 1e-12 after a walk too).
  const auto gs = test::stewart_geometry();
  const mech::Machine machines[3] = {test::upr_pru(), test::oriented(test::rps3()), test::oriented(test::stewart(gs), true)};
  const double bound[3] = {2e-12, 8e-13, 1e-14};  // measured 1.3e-12, 3.8e-13, 4.1e-15
  const Vec6 W(0.3, -0.5, 1.0, 40.0, -60.0, 25.0);
  for (int k = 0; k < 3; ++k) {
    const auto& m = machines[k];
    mech::PoseData d;
    mech::reset_to_home(m, d);
    double worst[2] = {0, 0};
    int one_walk = 0;
    for (int i = 0; i <= 120; ++i) {
      const double u = -1 + i / 60.0;
      std::vector<double> t;
      if (k == 0) t = {30 * u * units::deg, 10 * units::deg, 380};
      else if (k == 2) t = {20 * u, -5, 400 + 10 * u, 0.1 * u, 0.05, -0.1 * u};
      else t = {330 + 40 * u, 10 * u * units::deg, 5 * units::deg};
      ASSERT_EQ(mech::close_loops(m, t, d), PoseStatus::ok) << m.name << ": " << d.message;
      const bool one = d.walks == 1 && d.iterations == 1;
      one_walk += one ? 1 : 0;
      double kappa = 0;
      ASSERT_EQ(mech::vsi(m, d, W, kappa), PoseStatus::ok) << m.name;
      const auto r = stiffness::evaluate(mech::stiffness_limbs(m, d), mech::reference_point(m, d), W);
      double& e = worst[one ? 0 : 1];
      e = std::max(e, std::abs(kappa - r.vsi) / r.vsi);
    }
    std::printf("%-10s %3d of 121 poses closed with one walk: vsi against evaluate, worst relative %.2e there, %.2e "
                "at the others\n",
                m.name.c_str(), one_walk, worst[0], worst[1]);
    EXPECT_GE(one_walk, k == 0 ? 20 : 110) << m.name;  // measured 23 (0.5 deg steps), 116, 117
    EXPECT_LT(worst[0], bound[k]) << m.name;
  }
}

TEST(Closure, UnreachablePosesAreGivenUpInFewWalks) {
  // A pose beyond the workspace costs the continuation's halvings down to its smallest step,
  // each a Newton attempt that fails. An attempt beyond the edge wanders about the least-squares
  // residual: it is given up after three iterations without a residual below 0.9 of its best
  // (before: only after nine, when the last step gained less than 10 %). The bound is just above
  // the walks measured (printed) for 20 poses of the 2-UPR-PRU out of its PRU link's reach.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  const auto m = test::upr_pru();
  int walks = 0;
  for (int i = 0; i < 20; ++i) {
    const std::vector<double> t = {20 * u(rng) * units::deg, 20 * u(rng) * units::deg, 700 + 100 * u(rng)};
    mech::PoseData d;
    mech::reset_to_home(m, d);
    mech::ClosureOptions continuation;  // (the reach check refuses those above z = 722.5 mm at once)
    continuation.reach_check = false;
    ASSERT_EQ(mech::close_loops(m, t, d, continuation), PoseStatus::unreachable) << d.message;
    walks += d.walks;
  }
  std::printf("limb walks for 20 unreachable poses of the 2-UPR-PRU: %d\n", walks);
  EXPECT_LE(walks, 2420);  // measured 2299 (3342 with the old stall test alone); 5 % above for rounding
}

TEST(Closure, ReferencePointMovesWithThePlatform) {
  // o is a point of the platform: its distances to the platform joints (the S centres) stay
  // those at home, whatever the pose
  auto m = test::stewart(test::stewart_geometry());
  m.point = Vec3(40, -25, 60);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1, 1);
  const auto home = mech::solve_pose(m, {0, 0, 400, 0, 0, 0});
  const Vec3 o0 = mech::reference_point(m, home);
  double worst_r = 0;
  EXPECT_LT((o0 - Vec3(40, -25, 460)).norm(), 1e-9);
  for (int i = 0; i < 10; ++i) {
    const auto d = mech::solve_pose(m, {30 * u(rng), 30 * u(rng), 400 + 30 * u(rng), 0.2 * u(rng), 0.2 * u(rng), 0.2 * u(rng)});
    const Vec3 o = mech::reference_point(m, d);
    for (int l = 0; l < 6; ++l) {
      const double r0 = (mech::joint_frame(m, home, l, 2).point - o0).norm();
      // round-off of the closure (1e-15 relative at 500 mm): measured 8.5e-14 mm
      EXPECT_NEAR((mech::joint_frame(m, d, l, 2).point - o).norm(), r0, 5e-13) << "leg " << l + 1;
      worst_r = std::max(worst_r, std::abs((mech::joint_frame(m, d, l, 2).point - o).norm() - r0));
    }
  }
  std::printf("reference point to joints: worst distance change %.2e mm\n", worst_r);
}

TEST(Closure, SegmentEndingAtThePlatformPointOfItsJoint) {
  // the 3-RPS legs' segments ending at the S joint, or at the platform point where that joint
  // sits: the same beams, the same stiffness, in the map path (vsi) and in evaluate
  const auto m = test::rps3();
  auto mp = m;
  for (std::size_t i = 0; i < mp.limbs.size(); ++i) {
    auto& sg = mp.limbs[i].segments[0];
    const Vec3 pp = mp.limbs[i].joints[2].at - Vec3(0, 0, 300);  // S centre, platform frame
    if (i == 0) {  // written from the platform to the R joint
      sg.from.joint = -1;
      sg.from.platform_point = pp;
      sg.to.joint = 0;
    } else {
      sg.to.joint = -1;
      sg.to.platform_point = pp;
    }
  }
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> z(260, 380), ang(-15 * units::deg, 15 * units::deg), u(-1, 1);
  mech::PoseData d, dp;
  mech::reset_to_home(m, d);
  mech::reset_to_home(mp, dp);
  double worst = 0;
  for (int i = 0; i < 10; ++i) {
    const std::vector<double> t = {z(rng), ang(rng), ang(rng)};
    const Vec6 W(u(rng), u(rng), u(rng), 500 * u(rng), 500 * u(rng), 500 * u(rng));
    ASSERT_EQ(mech::close_loops(m, t, d), PoseStatus::ok);
    ASSERT_EQ(mech::close_loops(mp, t, dp), PoseStatus::ok);
    double k = 0, kp = 0;
    ASSERT_EQ(mech::vsi(m, d, W, k), PoseStatus::ok);
    ASSERT_EQ(mech::vsi(mp, dp, W, kp), PoseStatus::ok);
    // round-off only (the same beams): measured 1.2e-13; the bound 8x that for another build's rounding
    EXPECT_NEAR(kp, k, 1e-12 * k);
    const auto r = stiffness::evaluate(mech::stiffness_limbs(m, d), mech::reference_point(m, d), W);
    const auto rp = stiffness::evaluate(mech::stiffness_limbs(mp, dp), mech::reference_point(mp, dp), W);
    EXPECT_NEAR(rp.vsi, r.vsi, 1e-12 * r.vsi);
    worst = std::max({worst, std::abs(kp - k) / k, std::abs(rp.vsi - r.vsi) / r.vsi});
  }
  std::printf("platform-point ends vs joint ends: worst relative VSI difference %.2e\n", worst);
}

TEST(Closure, SegmentShorterThanRoundingIsSingularInBothPaths) {
  // a segment 1e-8 mm long (1e-9 of the machine is the limit): singular in the map path, a
  // zero-length error in the single evaluation
  auto m = test::rps3();
  m.limbs[1].segments.push_back(test::segment(0, 2, 30, 210000, 80000));  // the leg itself, second
  auto& sg = m.limbs[1].segments[0];
  sg.from.joint = 2;  // from the S centre
  sg.to.joint = -1;
  sg.to.platform_point = m.limbs[1].joints[2].at - Vec3(0, 0, 300) + Vec3(1e-8, 0, 0);
  mech::PoseData d;
  mech::reset_to_home(m, d);
  ASSERT_EQ(mech::close_loops(m, {320.0, 0.05, -0.03}, d), PoseStatus::ok);
  double kappa = -1;
  EXPECT_EQ(mech::vsi(m, d, Vec6::Unit(2), kappa), PoseStatus::singular);
  EXPECT_THROW((void)mech::stiffness_limbs(m, d), InvalidInput);
  m.limbs[1].segments[0].to.platform_point += Vec3(1e-3, 0, 0);  // 1 micron: a (very stiff) beam
  EXPECT_EQ(mech::vsi(m, d, Vec6::Unit(2), kappa), PoseStatus::ok);
  EXPECT_NO_THROW((void)mech::stiffness_limbs(m, d));
}
