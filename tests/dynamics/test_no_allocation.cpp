// The per-state path of the generic dynamics (close_loops warm-started, task_terms, efforts,
// actuator_values) allocates nothing once the workspaces are sized.
#include <gtest/gtest.h>


#include "pkm/dynamics/machine.hpp"
#include "pkm/machines/registry.hpp"
#include "pkm/mechanism/chain.hpp"
#include "pkm/mechanism/closure.hpp"
#include "pkm/mechanism/pose.hpp"
#include "support/allocation_counter.hpp"

namespace {
auto& g_armed = pkm::test::alloc::armed;
auto& g_allocs = pkm::test::alloc::count;
}  // namespace

using namespace pkm;
namespace mech = pkm::mechanism;
namespace dyn = pkm::dynamics;

TEST(MachineDynamicsAllocation, NoAllocationPerTrajectoryPoint) {
  for (const char* name : {"3ptt-2r", "stewart", "tricept", "3-prs"}) {
    const mech::Machine m = machines::resolve(name).machine;
    const dyn::MachineModel model = dyn::dynamics_model(m);
    const int k = model.k;
    mech::PoseData d;
    mech::reset_to_home(m, d);
    dyn::Workspace ws;
    dyn::reset(m, model, d, ws);
    dyn::Efforts e;
    Eigen::VectorXd q, xd = Eigen::VectorXd::Constant(k, 0.3), xdd = Eigen::VectorXd::Constant(k, 2.0);
    std::vector<double> x(static_cast<std::size_t>(k));
    for (int c = 0; c < k; ++c) {
      const auto& t = m.task[static_cast<std::size_t>(c)];
      x[static_cast<std::size_t>(c)] = t.pose_index >= 0 ? m.home(t.pose_index) : 0.0;
    }
    const Vec6 W(10, 20, 30, 400, 500, 600);
    long parts[4] = {0, 0, 0, 0};
    auto step = [&](int i) {
      for (int c = 0; c < k; ++c) x[static_cast<std::size_t>(c)] += (m.task[static_cast<std::size_t>(c)].angular ? 1e-3 : 0.5) * (i % 3 - 1);
      long a0 = g_allocs;
      if (mech::close_loops(m, x, d) != PoseStatus::ok) return false;
      long a1 = g_allocs;
      if (dyn::task_terms(m, model, d, xd.data(), xdd.data(), W, ws) != PoseStatus::ok) return false;
      long a2 = g_allocs;
      dyn::efforts(model, ws, e);
      long a3 = g_allocs;
      dyn::actuator_values(model, d, q);
      dyn::actuator_inertia(ws);  // the inertia maps' per-pose M_q
      parts[0] += a1 - a0, parts[1] += a2 - a1, parts[2] += a3 - a2, parts[3] += g_allocs - a3;
      return true;
    };
    ASSERT_TRUE(step(0)) << name << ": " << d.message;  // sizes every output once
    g_allocs = 0;
    g_armed = true;
    int bad = 0;
    for (int i = 1; i < 30; ++i) bad += step(i) ? 0 : 1;
    g_armed = false;
    EXPECT_EQ(bad, 0) << name;
    EXPECT_EQ(g_allocs.load(), 0) << name << ": closure " << parts[0] << ", task_terms " << parts[1] << ", efforts " << parts[2]
                                  << ", actuator_values " << parts[3];
  }
}
