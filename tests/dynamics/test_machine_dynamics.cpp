// Generic dynamics of format-1 machines (pkm/dynamics/machine.hpp) against the dedicated 3PTT-2R
// model, finite differences, a second formulation and invariants.
#include <gtest/gtest.h>

#include <cmath>

#include "pkm/dynamics/machine.hpp"
#include "pkm/machines/ptt3_2r/dynamics.hpp"
#include "pkm/machines/registry.hpp"
#include "ptt3_2r/trajectory.hpp"

using namespace pkm;
namespace mech = pkm::mechanism;
namespace dyn = pkm::dynamics;
namespace ptt = pkm::machines::ptt3_2r;

namespace {

/// The format-1 3PTT-2R task order is x, y, z, C, A: the dedicated model's x, y, z, th1, th2.
std::vector<double> as_task(const ptt::Vec5& x) { return {x(0), x(1), x(2), x(3), x(4)}; }

double rel(const Eigen::VectorXd& a, const Eigen::VectorXd& b) { return (a - b).norm() / std::max(1e-300, b.norm()); }

}  // namespace

TEST(MachineDynamics, Format1Ptt3EqualsTheDedicatedModelAlongATrajectory) {
  const auto res = machines::resolve("3ptt-2r");
  const mech::Machine& m = res.machine;
  const ptt::Model& pm = *res.ptt3_2r;
  const dyn::MachineModel model = dyn::dynamics_model(m);
  mech::PoseData d;
  mech::reset_to_home(m, d);
  dyn::Workspace ws;
  dyn::reset(m, model, d, ws);
  dyn::Efforts e;
  test::ptt::Trajectory tr;  // inside the file's joint limits (saddle heights up to 1050 mm)
  tr.c(2) = 450;
  tr.a(2) = 50;
  double worst = 0;
  for (int s = 0; s < 40; ++s) {
    const double t = 0.1 * s;
    const ptt::Vec5 x = tr.x(t), xd = tr.xd(t), xdd = tr.xdd(t);
    const Vec3 F = tr.F(t);
    ASSERT_EQ(mech::close_loops(m, as_task(x), d), PoseStatus::ok) << d.message;
    Vec6 W;
    W << F, Vec3::Zero();
    ASSERT_EQ(dyn::task_terms(m, model, d, xd.data(), xdd.data(), W, ws), PoseStatus::ok);
    dyn::efforts(model, ws, e);
    const ptt::InverseDynamics ref = ptt::inverse_dynamics_checked(pm, x, xd, xdd, F);
    Eigen::VectorXd tref = ref.tau.total;
    const double r = rel(e.total, tref);
    worst = std::max(worst, r);
    EXPECT_LT(r, 1e-9) << "t = " << t << "\ngeneric " << e.total.transpose() << "\ndedicated " << tref.transpose();
    EXPECT_LT(rel(e.gravity, ref.tau.gravity), 1e-9);
    EXPECT_LT(rel(e.inertial, ref.tau.inertial), 1e-9);
    EXPECT_LT(rel(e.velocity, ref.tau.coriolis), 1e-9);
    EXPECT_LT(rel(e.tool, ref.tau.external), 1e-9);
  }
  std::printf("worst relative difference of the efforts: %.3g\n", worst);
}
