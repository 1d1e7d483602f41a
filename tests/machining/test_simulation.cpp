// Machining benchmark of seed 001 on the built-in 3PTT-2R: head kinematics, power balance.
#include <gtest/gtest.h>

#include "pkm/machines/ptt3_2r/machining.hpp"
#include "support/near.hpp"
#include "support/reference.hpp"

using namespace pkm;
using namespace pkm::machining;
using namespace pkm::machines::ptt3_2r;  // the dedicated simulation (Sample, simulate, summarize)
namespace ptt = pkm::machines::ptt3_2r;

namespace {
const std::vector<Sample>& nominal() {
  static const std::vector<Sample> s = simulate(ptt::Model::defaults(), named_case("nominal"));
  return s;
}
}  // namespace

// The platform state puts the machine's own tool tip on the path, with the machine's tip Jacobian
// giving the path velocity.
TEST(MachiningSimulation, PlatformStateReproducesToolTip) {
  const ptt::Model m = ptt::Model::defaults();
  for (const auto& name : case_names()) {
    SCOPED_TRACE(name);
    const MachiningCase mc = named_case(name);
    const auto path = sample_spiral(mc.law);
    for (std::size_t k = 0; k < path.size(); k += 331) {
      const ToolState ts = tool_state(mc.surface, mc.law, path[k], mc.axes);
      ptt::Vec5 x, xd, xdd;
      platform_state(m, ts, x, xd, xdd);
      const ptt::Kinematics kin = ptt::inverse_kinematics_checked(m, x);
      EXPECT_TRUE(test::near_rel(kin.tip, ts.p_tip, 1e-12, 1e-9));
      EXPECT_TRUE(test::near_rel(Vec3(kin.J_tip * xd), ts.v_tip, 1e-9, 1e-9));
      if (mc.axes == ToolAxes::five_axis) {
        EXPECT_NEAR(kin.tool_axis.dot(-ts.n), 1.0, 1e-12);
      }
    }
  }
}

// Platform acceleration consistent with differences of the platform velocity along the exact law.
TEST(MachiningSimulation, PlatformAccelerationConsistent) {
  const ptt::Model m = ptt::Model::defaults();
  const MachiningCase mc = named_case("fast");
  const auto path = sample_spiral(mc.law);
  for (std::size_t k : {20u, 70u, 400u, 3000u}) {
    const auto& p = path[k];
    const double h = 1e-5;
    auto xdot_at = [&](double dt) {
      const double psi = p.psi + p.psi_dot * dt + 0.5 * p.psi_ddot * dt * dt;
      ptt::Vec5 x, xd, xdd;
      platform_state(m, tool_state(mc.surface, mc.law, evaluate_law(mc.law, p.t + dt, psi), mc.axes), x, xd, xdd);
      return xd;
    };
    ptt::Vec5 x, xd, xdd;
    platform_state(m, tool_state(mc.surface, mc.law, p, mc.axes), x, xd, xdd);
    EXPECT_TRUE(test::near_rel(ptt::Vec5((xdot_at(h) - xdot_at(-h)) / (2 * h)), xdd, 1e-4, 1e-3));
  }
}

// Power balance tau . q_dot + F . v_tip = d(T + U)/dt along the nominal case: the residual (finite
// differences of the energy over 10 ms) is tiny next to the peak actuator power.
TEST(MachiningSimulation, PowerBalanceNominal) {
  const auto& s = nominal();
  const Summary sum = summarize(s);
  ASSERT_GT(sum.peak_power, 0);
  EXPECT_LT(sum.residual_max_abs, 1e-3 * sum.peak_power) << "peak power " << sum.peak_power << " N*mm/s";
  EXPECT_NEAR(s.back().path.r, 100.0, 1e-9);
}

// The residual shrinks like dt^2 with the sample spacing (second-order differences of the energy).
TEST(MachiningSimulation, PowerBalanceResidualShrinksWithStep) {
  MachiningCase mc = named_case("fast");
  mc.law.r_end = 20.0;
  mc.law.dt = 0.02;
  const double r1 = summarize(simulate(ptt::Model::defaults(), mc)).residual_rms;
  mc.law.dt = 0.01;
  const double r2 = summarize(simulate(ptt::Model::defaults(), mc)).residual_rms;
  EXPECT_GT(r1 / r2, 3.0) << r1 << " vs " << r2;
}

// Effort split adds up and the cutting part is the tool force mapped by the tip Jacobian.
TEST(MachiningSimulation, EffortSplitAddsUp) {
  const auto& s = nominal();
  for (std::size_t k = 0; k < s.size(); k += 1009) {
    const auto& t = s[k].tau;
    EXPECT_TRUE(test::near_rel(t.total, ptt::Vec5(t.gravity + t.inertial + t.coriolis + t.external), 1e-12, 1e-9));
    // Power of the cutting part equals minus the tool-force power.
    EXPECT_NEAR(t.external.dot(s[k].q_dot), -s[k].power_tool, 1e-9 * (1 + std::abs(s[k].power_tool)));
  }
}

// The magnitudes the note reports for an independent model of the same machine (tests/data).
TEST(MachiningSimulation, NominalMatchesIndependentModelMagnitudes) {
  const auto ref = test::load_reference("seed001_machining_note.json");
  const auto& n = ref["nominal"];
  const Summary s = summarize(nominal());
  EXPECT_NEAR(s.effort_min.head<3>().minCoeff(), n["screw_force_min_N"].get<double>(), 0.02 * 116);
  EXPECT_NEAR(s.effort_max.head<3>().maxCoeff(), n["screw_force_max_N"].get<double>(), 0.02 * 527);
  EXPECT_NEAR(s.gravity_max_abs.head<3>().maxCoeff(), n["gravity_part_max_N"].get<double>(), 0.02 * 560);
  EXPECT_NEAR(s.cutting_max_abs.head<3>().maxCoeff(), n["cutting_part_max_N"].get<double>(), 0.03 * 38);
  EXPECT_NEAR(s.coupling_max_offdiag, n["coupling_max_normalized"].get<double>(), 0.02 * 0.41);
  const double cor = n["coriolis_share_of_nongravity"].get<double>();
  EXPECT_LT(s.coriolis_share, cor);
  EXPECT_GT(s.coriolis_share_peak, cor);
  const Summary f = summarize(simulate(ptt::Model::defaults(), named_case("fast")));
  const double cor_fast = ref["fast"]["coriolis_share_of_nongravity"].get<double>();
  EXPECT_LT(f.coriolis_share, cor_fast);
  EXPECT_GT(f.coriolis_share_peak, cor_fast);
}
