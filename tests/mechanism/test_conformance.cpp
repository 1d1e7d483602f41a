// The spec's 3-RPS example (written here as a Machine) against the expected results of an
// independent implementation (tests/data/3rps-demo.expected.json), scored as conformance.py
// scores a build; and the 2-UPR-PRU as a generic Machine against the dedicated model.
#include <gtest/gtest.h>

#include <random>

#include "machines.hpp"
#include "pkm/core/units.hpp"
#include "pkm/machines/upr_pru/limbs.hpp"
#include "pkm/machines/upr_pru/seed000.hpp"
#include "pkm/mechanism/chain.hpp"
#include "pkm/mechanism/closure.hpp"
#include "pkm/mechanism/limbs.hpp"
#include "pkm/mechanism/mobility.hpp"
#include "pkm/mechanism/pose.hpp"
#include "pkm/stiffness/assembly.hpp"
#include "support/near.hpp"
#include "support/reference.hpp"

using namespace pkm;
namespace mech = pkm::mechanism;
namespace up = pkm::machines::upr_pru;

namespace {
using test::scaled_error;
double rel1(double a, double b) { return std::abs(a - b) / std::max(1.0, std::abs(b)); }
}  // namespace

TEST(Conformance, ThreeRpsExpectedResults) {
  const auto doc = test::load_reference("3rps-demo.expected.json");
  const char* names[6] = {"x", "y", "z", "a", "b", "c"};
  int n = 0;
  for (const auto& c : doc.at("cases")) {
    double rp = 100, d = 30;
    for (const auto& [k, v] : c.at("set").items()) {
      if (k == "rp") rp = v.get<double>();
      else if (k == "d") d = v.get<double>();
      else FAIL() << "unexpected parameter " << k;
    }
    const auto m = test::rps3(200, rp, 300, d);
    const std::vector<double> task = {c.at("pose").at("z").get<double>(), c.at("pose").at("a").get<double>() * units::deg,
                                      c.at("pose").at("b").get<double>() * units::deg};
    SCOPED_TRACE(c.dump());
    const auto pd = mech::solve_pose(m, task);
    double e_pose = 0, e_act = 0, e_o = 0;
    for (int k = 0; k < 6; ++k) {
      const double v = k < 3 ? pd.pose(k) : pd.pose(k) / units::deg;
      e_pose = std::max(e_pose, rel1(v, c.at("pose_all").at(names[k]).get<double>()));
    }
    const auto act = mech::actuator_values(m, pd);
    ASSERT_EQ(act.size(), 3u);
    for (int k = 0; k < 3; ++k) e_act = std::max(e_act, rel1(act[static_cast<std::size_t>(k)], c.at("actuators").at(k).get<double>()));
    const Vec3 o = mech::reference_point(m, pd);
    for (int k = 0; k < 3; ++k) e_o = std::max(e_o, rel1(o(k), c.at("point_mm").at(k).get<double>()));
    const Vec6 W = test::matrix_from_json<Vec6>(c.at("wrench"));
    const auto r = stiffness::evaluate(mech::stiffness_limbs(m, pd), o, W);
    const double e_C = scaled_error(r.C_o, test::matrix_from_json<Mat6>(c.at("compliance")));
    const Vec6 Dr = test::matrix_from_json<Vec6>(c.at("deformation"));
    const double e_D = (r.D_o - Dr).cwiseAbs().maxCoeff() / Dr.cwiseAbs().maxCoeff();
    // measured: pose <= 2.1e-14, actuators <= 3.5e-16, o <= 2.1e-14, compliance <= 5.3e-13, D <= 6e-13
    EXPECT_LT(e_pose, 1e-9);
    EXPECT_LT(e_act, 1e-9);
    EXPECT_LT(e_o, 1e-9);
    EXPECT_LT(e_C, 1e-9);
    EXPECT_LT(e_D, 1e-9);
    std::printf("3-RPS case %d: pose %.1e act %.1e o %.1e C %.1e D %.1e (%d iterations)\n", n, e_pose, e_act, e_o, e_C,
                e_D, pd.iterations);
    ++n;
  }
  EXPECT_EQ(n, 6);
}

namespace {
void compare_upr_pru(const mech::Machine& m, mech::PoseData& d, const up::Pose& p, const Vec6& W, bool warm) {
  const auto md = up::Model::table1();
  SCOPED_TRACE(testing::Message() << "beta " << p.beta << " gamma " << p.gamma << " z " << p.z);
  const auto k = up::inverse_kinematics_checked(md, p);
  if (!warm) mech::reset_to_home(m, d);
  ASSERT_EQ(mech::close_loops(m, {p.beta, p.gamma, p.z}, d), PoseStatus::ok) << d.message;
  const Vec3 o = mech::reference_point(m, d);
  // measured: o, actuators within 2e-13 relative; compliance 3e-14 scaled
  EXPECT_TRUE(test::near_rel(o, k.o, 1e-12, 1e-12));
  EXPECT_NEAR(d.pose(5), 0.0, 1e-13);  // alpha
  const auto act = mech::actuator_values(m, d);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(act[static_cast<std::size_t>(i)], k.q[i], 1e-12 * k.q[i]);
  const auto r_gen = stiffness::evaluate(mech::stiffness_limbs(m, d), o, W);
  const auto r_ded = stiffness::evaluate(up::limbs(md, k), k.o, W);
  EXPECT_LT(scaled_error(r_gen.C_o, r_ded.C_o), 1e-9);
  EXPECT_LT((r_gen.D_o - r_ded.D_o).cwiseAbs().maxCoeff() / r_ded.D_o.cwiseAbs().maxCoeff(), 1e-9);
}
}  // namespace

TEST(Conformance, UprPruGenericEqualsDedicatedModel) {
  const auto m = test::upr_pru();
  mech::PoseData d;
  const Vec6 W(1, 1, 1, 1000, 1000, 1000);
  for (const auto& c : up::seed000::cases()) compare_upr_pru(m, d, c.pose, c.wrench, false);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> ang(-40 * units::deg, 40 * units::deg), z(300, 430);
  for (int i = 0; i < 40; ++i) compare_upr_pru(m, d, {ang(rng), ang(rng), z(rng)}, W, i % 2 == 1);
}

TEST(Conformance, UprPruMobility) {
  const auto mob = mech::mobility(test::upr_pru());
  EXPECT_EQ(mob.constraint_rank, 3);
  EXPECT_TRUE(mob.ok());
  const auto m3 = mech::mobility(test::rps3());
  EXPECT_EQ(m3.constraint_rank, 3);
  EXPECT_TRUE(m3.ok());
  const auto m6 = mech::mobility(test::stewart(test::stewart_geometry()));
  EXPECT_EQ(m6.constraint_rank, 0);
  EXPECT_TRUE(m6.ok());
  // a 3-RPS with one task coordinate too many fails the check
  auto bad = test::rps3();
  bad.task.push_back(test::task("c", 5));
  EXPECT_FALSE(mech::mobility(bad).ok());
}
