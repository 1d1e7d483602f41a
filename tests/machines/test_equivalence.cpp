// The format-1 descriptions of the gallery against the dedicated models they replace at the
// command line: the 2-UPR-PRU (kinematics and stiffness, seed 000) and the 3PTT-2R (parallel
// kinematics, seed 001); and the 2-UPR-PRU map kernel against the generic map.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "pkm/core/units.hpp"
#include "pkm/machines/ptt3_2r/kinematics.hpp"
#include "pkm/machines/registry.hpp"
#include "pkm/machines/upr_pru/kinematics.hpp"
#include "pkm/machines/upr_pru/limbs.hpp"
#include "pkm/machines/upr_pru/seed000.hpp"
#include "pkm/mechanism/chain.hpp"
#include "pkm/mechanism/closure.hpp"
#include "pkm/mechanism/limbs.hpp"
#include "pkm/stiffness/assembly.hpp"
#include "pkm/workspace/vsi_map.hpp"
#include "support/near.hpp"

using namespace pkm;
namespace up = pkm::machines::upr_pru;
namespace ptt = pkm::machines::ptt3_2r;

namespace {

using test::scaled_error;

// Agreement measured at about 1e-13 (scaled compliance) and 1e-12 mm: two exact formulations
// in double precision; the format's contract is 1e-9.
constexpr double kEquivalence = 1e-9;

struct UprCase {
  up::Pose pose;
  Vec6 W;
};

void expect_upr_equal(const machines::Resolved& r, const up::Model& model, const UprCase& c) {
  const auto& m = r.machine;
  const auto kin = up::inverse_kinematics_checked(model, c.pose);
  const auto ded = stiffness::evaluate(up::limbs(model, kin), kin.o, c.W);
  std::vector<double> task(3);
  task[static_cast<std::size_t>(m.task_index("beta"))] = c.pose.beta;
  task[static_cast<std::size_t>(m.task_index("gamma"))] = c.pose.gamma;
  task[static_cast<std::size_t>(m.task_index("z"))] = c.pose.z;
  const auto d = mechanism::solve_pose(m, task);
  const Vec3 o = mechanism::reference_point(m, d);
  const auto gen = stiffness::evaluate(mechanism::stiffness_limbs(m, d), o, c.W);
  const std::string where = ::testing::PrintToString(std::vector<double>{c.pose.beta / units::deg,
                                                                         c.pose.gamma / units::deg, c.pose.z});
  EXPECT_LT((o - kin.o).norm(), kEquivalence) << where;
  const auto q = mechanism::actuator_values(m, d);
  ASSERT_EQ(q.size(), 3u);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(q[static_cast<std::size_t>(i)], kin.q[i], kEquivalence) << where << " q" << i + 1;
  EXPECT_LT(scaled_error(gen.C_o, ded.C_o), kEquivalence) << where;
  EXPECT_LT((gen.D_o - ded.D_o).cwiseAbs().maxCoeff() / ded.D_o.cwiseAbs().maxCoeff(), kEquivalence) << where;
}

}  // namespace

TEST(Equivalence, Format1UprPruEqualsDedicatedAtTable3Cases) {
  const auto r = machines::resolve("2upr-pru");
  for (const auto& c : up::seed000::cases()) expect_upr_equal(r, up::Model::table1(), {c.pose, c.wrench});
}

TEST(Equivalence, Format1UprPruEqualsDedicatedAtRandomPoses) {
  const auto builtin = machines::resolve("2upr-pru");
  const auto file = machines::resolve(std::string(PKM_SOURCE_DIR) + "/machines/2upr-pru.yaml");
  EXPECT_FALSE(file.accelerator) << "a format-1 file always runs the generic path";
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ang(-40, 40), z(300, 450), w(-1000, 1000);
  for (int k = 0; k < 25; ++k) {
    UprCase c{{ang(rng) * units::deg, ang(rng) * units::deg, z(rng)}, Vec6::Zero()};
    for (int i = 0; i < 6; ++i) c.W(i) = w(rng);
    double q3 = 0;
    if (!up::pru_slider(up::Model::table1(), c.pose.z, std::cos(c.pose.beta), std::sin(c.pose.beta), q3)) continue;
    expect_upr_equal(k % 2 ? builtin : file, up::Model::table1(), c);
  }
}

TEST(Equivalence, SetReachesTheDescriptionAndTheAccelerator) {
  // --set of the dedicated model's own parameters changes the description as it changes the
  // dedicated model, and the accelerator (built from the description's parameters) follows
  const auto r = machines::resolve("2upr-pru", {{"l1", 150.0}, {"d_upr", 80.0}});
  ASSERT_TRUE(r.accelerator);
  up::Model model = up::Model::table1();
  model.l1 = 150.0;
  model.upr_section = beam::Section::solid_circle(80.0);
  const UprCase c{{0.2, -0.3, 380}, (Vec6() << 1, 2, 3, 400, 500, 600).finished()};
  expect_upr_equal(r, model, c);
  const auto& m = r.machine;
  workspace::VsiMapRequest req;
  req.outer = m.task_index("beta");
  req.inner = m.task_index("gamma");
  req.task.assign(3, 0.0);
  req.task[static_cast<std::size_t>(m.task_index("z"))] = c.pose.z;
  req.W_o = c.W;
  req.outer_values = {-0.3, 0.2};
  req.inner_values = {-0.3, 0.1, 0.25};
  const auto fast = workspace::vsi_map(m, req, {}, r.accelerator.get());
  const auto slow = workspace::vsi_map_generic(m, req);
  ASSERT_EQ(fast.size(), slow.size());
  for (std::size_t k = 0; k < fast.size(); ++k) {
    ASSERT_EQ(slow.status[k], PoseStatus::ok) << k;
    ASSERT_EQ(fast.status[k], PoseStatus::ok) << k;
    EXPECT_LT(std::abs(fast.value[k] - slow.value[k]) / slow.value[k], kEquivalence) << "pose " << k;
  }
  // a parameter the dedicated model does not have: the generic path alone
  const auto g = machines::resolve("2upr-pru", {{"z0", 350.0}});
  EXPECT_FALSE(g.accelerator);
}

TEST(Equivalence, MapKernelEqualsGenericMap) {
  const auto r = machines::resolve("2upr-pru");
  ASSERT_TRUE(r.accelerator);
  const auto& m = r.machine;
  workspace::VsiMapRequest req;
  req.outer = m.task_index("beta");
  req.inner = m.task_index("gamma");
  req.task.assign(3, 0.0);
  for (double z : {300.0, 440.0}) {  // 440: the reach limit cuts the map (unreachable poses)
    req.task[static_cast<std::size_t>(m.task_index("z"))] = z;
    req.W_o << 1, 1, 1, 1000, 1000, 1000;
    req.outer_values.clear();
    req.inner_values.clear();
    for (int i = 0; i < 9; ++i) req.outer_values.push_back((-40 + 10 * i) * units::deg);
    for (int j = 0; j < 7; ++j) req.inner_values.push_back((-36 + 12 * j) * units::deg);  // symmetric: mirror path
    for (int pass = 0; pass < 2; ++pass) {
      if (pass == 1) req.inner_values.back() = 30 * units::deg;  // not symmetric: the direct path
      const auto fast = workspace::vsi_map(m, req, {}, r.accelerator.get());
      const auto slow = workspace::vsi_map_generic(m, req);
      ASSERT_EQ(fast.size(), slow.size());
      std::size_t ok = 0;
      for (std::size_t k = 0; k < fast.size(); ++k) {
        EXPECT_EQ(fast.status[k], slow.status[k]) << "z " << z << " pose " << k;
        if (fast.status[k] != PoseStatus::ok || slow.status[k] != PoseStatus::ok) continue;
        ++ok;
        EXPECT_LT(std::abs(fast.value[k] - slow.value[k]) / slow.value[k], kEquivalence) << "z " << z << " pose " << k;
      }
      EXPECT_GT(ok, fast.size() / 2);
      if (z > 400) {
        EXPECT_LT(ok, fast.size()) << "the reach limit must cut the map at z = 440 mm";
      }
    }
  }
}

TEST(Equivalence, Format1PttParallelPartEqualsDedicatedKinematics) {
  const auto r = machines::resolve("3ptt-2r");
  const auto& m = r.machine;
  const auto model = ptt::Model::defaults();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> xy(-150, 150), z(300, 500), th(-1.0, 1.0);
  int checked = 0;
  for (int k = 0; k < 30; ++k) {
    const ptt::Vec5 x(xy(rng), xy(rng), z(rng), th(rng), 0.5 * th(rng));
    const auto kin = ptt::inverse_kinematics(model, x);
    if (kin.status != PoseStatus::ok) continue;
    std::vector<double> task(m.task.size());
    for (std::size_t i = 0; i < m.task.size(); ++i) {
      const auto& t = m.task[i];
      if (t.pose_index >= 0) task[i] = x(t.pose_index);  // x, y, z
      else task[i] = x(3 + t.head_joint);                // C, A
    }
    const auto d = mechanism::solve_pose(m, task);
    EXPECT_LT((d.p - kin.p).norm(), kEquivalence);
    EXPECT_LT(d.pose.tail<3>().cwiseAbs().maxCoeff(), kEquivalence) << "the parallelogram legs keep the platform level";
    const auto s = mechanism::actuator_values(m, d);
    ASSERT_EQ(s.size(), 3u);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(s[static_cast<std::size_t>(i)], kin.s(i), kEquivalence) << "saddle " << i + 1;
    EXPECT_LT((mechanism::tool_tip(m, d) - kin.tip).norm(), kEquivalence) << "tool tip";
    ++checked;
  }
  EXPECT_GE(checked, 20);
}
