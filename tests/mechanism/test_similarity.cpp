// The similarity law (issue 17, class 4): a machine with every length scaled by s (geometry and
// section dimensions; E, G unchanged) is the same machine. At corresponding poses (lengths times
// s, angles the same) its loops close to the same configuration scaled by s, with the same
// status, and its compliance at o follows the beam formulas (axial L/(EA), bending L^3/(EI),
// L^2/(EI), L/(EI), torsion L/(GJ), with A ~ s^2, I, J ~ s^4):
//   C_tt (mm/N) ~ 1/s,   C_tr, C_rt (1/N) ~ 1/s^2,   C_rr (rad/(N*mm)) ~ 1/s^3,
// and under the corresponding wrench (forces times s^2, moments times s^3: the same stresses)
// the VSI 1/(W^T C W) ~ 1/s^3, the deformation of o ~ s, the rotation the same, so that the
// small-displacement test and every other status agree too. For s = 1e-6 ... 1e6: before the
// tolerances were made relative, the 3-PRS scaled 1000x reported its poses singular (closure
// residual above an absolute 1e-11 mm), scaled 1e6x it failed the mobility check (a P joint's
// twist, 1/L in the rank test, fell below the rank tolerance), scaled 1e-6x it was ill-conditioned
// (the machine size floored at 1 mm).
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "pkm/core/units.hpp"
#include "pkm/io/machine_format1.hpp"
#include "pkm/mechanism/chain.hpp"
#include "pkm/mechanism/closure.hpp"
#include "pkm/mechanism/limbs.hpp"
#include "pkm/mechanism/mobility.hpp"
#include "pkm/mechanism/pose.hpp"
#include "pkm/mechanism/vsi.hpp"
#include "pkm/stiffness/assembly.hpp"
#include "support/tolerances.hpp"

using namespace pkm;
namespace mech = pkm::mechanism;

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void replace_once(std::string& text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
}

void replace_all(std::string& text, const std::string& from, const std::string& to) {
  std::size_t n = 0;
  for (auto at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()), ++n)
    text.replace(at, from.size(), to);
  ASSERT_GT(n, 0u) << from;
}

/// A gallery machine and how to scale it: its length parameters, and the lengths written as
/// numbers in its text (task ranges, slide limits).
struct Family {
  std::string name;
  std::vector<std::string> lengths;  // parameters in mm (geometry and section dimensions)
  void (*literals)(std::string& text, double s);
  std::vector<std::vector<double>> poses;  // task values in file units (mm, deg), Machine::task order
  std::vector<std::vector<double>> unlimited;  // more, on the machine without its joint limits
};

std::string g(double v) { return fmt::format("{:.17g}", v); }

void prs_literals(std::string& t, double s) {
  replace_once(t, "z: [700, 880]", fmt::format("z: [{}, {}]", g(700 * s), g(880 * s)));
  replace_all(t, "limits: [50, 600]", fmt::format("limits: [{}, {}]", g(50 * s), g(600 * s)));
}
void stewart_literals(std::string& t, double s) {
  replace_once(t, "x: [-100, 100], y: [-100, 100], z: [600, 800]",
               fmt::format("x: [{}, {}], y: [{}, {}], z: [{}, {}]", g(-100 * s), g(100 * s), g(-100 * s),
                           g(100 * s), g(600 * s), g(800 * s)));
  replace_all(t, "limits: [450, 1100]", fmt::format("limits: [{}, {}]", g(450 * s), g(1100 * s)));
}

const std::vector<Family>& families() {
  static const std::vector<Family> f = {
      // 3-PRS: P actuated, R, S; task z, a, b with x, y, c parasitic. The last pose is beyond the
      // legs' reach (status unreachable at every scale), the one before outside the R limits.
      {"3-prs", {"rb", "rp", "L", "s0", "leg_d", "leg_t"}, prs_literals,
       {{720, 5, -4}, {800, -10, 12}, {860, 20, 3}, {780, 0, 29}, {700, 28, 28}, {1400, 0, 0}},
       {{800, 60, 60}, {800, 85, 0}, {800, 0, 90}, {300, 0, 0}, {800, 120, 0}}},
      // Stewart-Gough 6-UPS: U, actuated P, S; all six coordinates set
      {"stewart", {"rb", "rp", "z0", "leg_d", "leg_t"}, stewart_literals,
       {{30, -40, 650, 5, -8, 10}, {-80, 60, 760, -12, 4, -15}, {0, 0, 700, 0, 0, 0}, {0, 0, 2000, 0, 0, 0}},
       {{0, 0, 0, 0, 0, 0}, {0, 0, 700, 0, 0, 170}, {0, 0, 700, 90, 0, 0}}},
  };
  return f;
}

mech::Machine scaled_machine(const Family& f, double s, bool limits = true) {
  std::string text = read_text(std::string(PKM_SOURCE_DIR) + "/machines/" + f.name + ".yaml");
  f.literals(text, s);
  // the parameters' own values, scaled: read back from the unscaled machine file's parameters
  io::Parameters set;
  const auto base = io::load_format1(std::string(PKM_SOURCE_DIR) + "/machines/" + f.name + ".yaml");
  for (const auto& p : f.lengths) {
    const auto at = std::find_if(base.parameters.begin(), base.parameters.end(), [&](const auto& kv) { return kv.first == p; });
    if (at == base.parameters.end()) ADD_FAILURE() << f.name << ": no parameter " << p;
    else set[p] = at->second * s;
  }
  auto m = io::parse_format1(text, f.name + fmt::format(" x{:g}", s), set);
  if (!limits)
    for (auto& L : m.limbs)
      for (auto& J : L.joints) J.limits.present = false;
  return m;
}

/// Task values (internal units) of a pose given in file units, lengths scaled by s.
std::vector<double> task_at(const mech::Machine& m, const std::vector<double>& file_values, double s) {
  std::vector<double> t(file_values.size());
  for (std::size_t i = 0; i < t.size(); ++i)
    t[i] = m.task[i].angular ? file_values[i] * units::deg : file_values[i] * s;
  return t;
}

Vec6 wrench_at(double s) {
  Vec6 W;
  W << 0.3 * s * s, -0.5 * s * s, 1.0 * s * s, 40.0 * s * s * s, -60.0 * s * s * s, 25.0 * s * s * s;
  return W;
}

struct At {
  PoseStatus close = PoseStatus::ok, vsi = PoseStatus::ok, evaluate = PoseStatus::ok;
  Vec6 pose = Vec6::Zero();
  Mat6 C_o = Mat6::Zero();
  double kappa = 0, kappa_fast = 0, span = 0, size = 0;
};

At compute(const mech::Machine& m, const std::vector<double>& task, double s) {
  At r;
  r.size = mech::machine_size(m);
  mech::PoseData d;
  mech::reset_to_home(m, d);
  r.close = mech::close_loops(m, task, d);
  if (r.close != PoseStatus::ok) return r;
  r.pose = d.pose;
  const Vec6 W = wrench_at(s);
  r.vsi = mech::vsi(m, d, W, r.kappa_fast);
  stiffness::Result res;
  try {
    res = stiffness::evaluate(mech::stiffness_limbs(m, d), mech::reference_point(m, d), W);
  } catch (const PoseError& e) {
    r.evaluate = e.status();
    return r;
  }
  r.C_o = res.C_o;
  r.kappa = res.vsi;
  r.span = res.conditioning.span;
  r.evaluate = stiffness::conditioning_status(res.conditioning.span, res.D_o, r.size);
  return r;
}

}  // namespace

TEST(Similarity, ComplianceScalesAsTheBeamFormulasOverTwelveDecades) {
  const double eps = test::tol::eps;
  double worst_C = 0, worst_kappa = 0, worst_pose = 0, worst_span = 0, worst_ratio = 0;
  std::set<std::string> statuses;  // of the poses at s = 1 (close_loops / evaluate)
  for (const auto& f : families()) {
    for (const bool limits : {true, false})
    for (const auto& p : limits ? f.poses : f.unlimited) {
      const auto m1 = scaled_machine(f, 1.0, limits);
      const At ref = compute(m1, task_at(m1, p, 1.0), 1.0);
      statuses.insert(std::string(to_string(ref.close)) + "/" + to_string(ref.evaluate));
      // the unit-consistent metric of the reference: rotations scaled by its size Lm (a rotation
      // theta counts as Lm theta mm, a moment m as m / Lm N), every entry of S C S in mm/N
      Vec6 S;
      S << 1, 1, 1, ref.size, ref.size, ref.size;
      const Mat6 Cs1 = S.asDiagonal() * ref.C_o * S.asDiagonal();
      for (const double s : {1e-6, 1e-3, 1e3, 1e6}) {
        const auto ms = scaled_machine(f, s, limits);
        const At at = compute(ms, task_at(ms, p, s), s);
        const std::string where = fmt::format("{} at ({}) scaled by {:g}", f.name, fmt::join(p, ", "), s);
        EXPECT_NEAR(at.size / s, ref.size, 1e3 * eps * ref.size) << where;
        ASSERT_EQ(at.close, ref.close) << where;
        if (ref.close != PoseStatus::ok) continue;
        EXPECT_EQ(at.vsi, ref.vsi) << where;
        ASSERT_EQ(at.evaluate, ref.evaluate) << where;
        if (ref.evaluate == PoseStatus::singular) continue;
        // the configuration: translations times s (the parasitic ones too), angles the same
        Vec6 back = at.pose;
        back.head<3>() /= s;
        Vec6 dp = back - ref.pose;
        dp.head<3>() /= ref.size;
        worst_pose = std::max(worst_pose, dp.cwiseAbs().maxCoeff());
        // the compliance blocks brought back with their exponents
        Mat6 C = at.C_o;
        C.block<3, 3>(0, 0) *= s;
        C.block<3, 3>(0, 3) *= s * s;
        C.block<3, 3>(3, 0) *= s * s;
        C.block<3, 3>(3, 3) *= s * s * s;
        const Mat6 Cs = S.asDiagonal() * C * S.asDiagonal();
        const double dC = (Cs - Cs1).cwiseAbs().maxCoeff() / Cs1.cwiseAbs().maxCoeff();
        const double dk = std::abs(at.kappa * s * s * s - ref.kappa) / ref.kappa;
        const double dkf = std::abs(at.kappa_fast * s * s * s - ref.kappa_fast) / ref.kappa_fast;
        worst_C = std::max(worst_C, dC);
        worst_kappa = std::max({worst_kappa, dk, dkf});
        worst_span = std::max(worst_span, std::abs(at.span - ref.span) / ref.span);
        worst_ratio = std::max(worst_ratio, std::max({dC, dk, dkf}) / (eps * ref.span));
        // Round-off: each scale rounds its own way through a solve of condition ~span (the
        // eigenvalue span of the scaled K at o: 10^2.4 at the 3-PRS's poses in range, more at
        // the tilted poses without limits); the closure converges far below its relative
        // tolerance (measured pose deviation 5.4e-15 of the machine's size). Bound: 100 eps
        // span. Measured (g++ 12 -O3 -march=native): at most 47 eps span (compliance and kappa
        // 3.5e-12, on a pose without limits; 2.5e-13 over the poses in range).
        const double bound = test::tol::roundoff * ref.span;
        EXPECT_LE(dC, bound) << where << "\nC_o scaled back:\n" << C << "\nC_o at s = 1:\n" << ref.C_o;
        EXPECT_LE(dk, bound) << where;
        EXPECT_LE(dkf, bound) << where;
        EXPECT_LE(dp.cwiseAbs().maxCoeff(), bound) << where;
      }
    }
  }
  // the poses cover ok, limit and singular (the statuses must agree, not just be ok)
  EXPECT_EQ(fmt::format("{}", fmt::join(statuses, " ")), "limit/ok ok/ok ok/singular");
  fmt::print("similarity law, worst relative deviations over s = 1e-6 ... 1e6: compliance {:.2g}, kappa {:.2g}, "
             "pose {:.2g}, eigenvalue span {:.2g}; largest deviation / (eps span) {:.3g}\n",
             worst_C, worst_kappa, worst_pose, worst_span, worst_ratio);
}

TEST(Similarity, MobilityCheckAndMachineSizeAtEveryScale) {
  for (const auto& f : families())
    for (const double s : {1e-6, 1e-3, 1.0, 1e3, 1e6}) {
      const auto m = scaled_machine(f, s);
      const auto mob = mech::mobility(m);
      EXPECT_TRUE(mob.ok()) << f.name << " scaled by " << s << ": mobility " << mob.mobility << " rank "
                            << mob.constraint_rank;
    }
}
