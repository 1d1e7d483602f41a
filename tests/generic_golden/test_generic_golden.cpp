// Golden values of the generic path on every gallery machine (machines/*.yaml): for a few dozen
// poses across each machine's ranges (cold from home, warm-started along a map row, and some
// beyond the ranges) the closure status, the allocation-free VSI (mechanism::vsi) for a wrench,
// and the single-pose result (stiffness::evaluate over stiffness_limbs: its VSI and the 6x6
// compliance at o), plus a small vsi_map_generic grid. The values in
// tests/data/generic_golden/<machine>.json were written (17 significant digits) by the code
// before the generic-path speed-ups of issue 14; this test recomputes them with today's code
// and compares at 1e-12 relative to the scale of each quantity, unit-consistently: with the
// rotations scaled by the machine's size Lm (a rotation theta counts as Lm theta mm, a moment m
// as m / Lm N), the compliance Cs = S C_o S (S = diag(1, 1, 1, Lm, Lm, Lm), all entries mm/N)
// against its largest entry, and 1/kappa = Ws^T Cs Ws (Ws = S^-1 W) against |Ws|^2 max|Cs|.
// The plain relative deviations are printed too. (The scale matters on the 2-UPR-PRU and the
// 3PTT-2R: there the code before the speed-ups itself gives kappa at one configuration by its two
// paths, vsi() and evaluate(), 6.6e-12 and 5.2e-12 apart relative to kappa, and any change of
// rounding moves the whole compliance by some 1e-12: there the tolerance is twice that noise of
// the old code, read off the golden file; 1e-12 on the other six machines.)
// Null-space bases are not unique: only basis-independent quantities are stored.
//
// Regenerate (only when the mathematics is meant to change):
//   PKM_WRITE_GOLDEN=1 build/bin/test_generic_golden
// writes tests/data/generic_golden/*.json in the source tree from the code as built.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "pkm/io/machine_format1.hpp"
#include "pkm/mechanism/chain.hpp"
#include "pkm/mechanism/closure.hpp"
#include "pkm/mechanism/limbs.hpp"
#include "pkm/mechanism/pose.hpp"
#include "pkm/mechanism/vsi.hpp"
#include "pkm/stiffness/assembly.hpp"
#include "pkm/workspace/vsi_map.hpp"
#include "support/allocation_counter.hpp"

using namespace pkm;
namespace mech = pkm::mechanism;

namespace {

const std::vector<std::string> kGallery = {"2upr-pru", "3-prs", "3-rrr", "3ptt-2r",
                                           "exechon", "hexaglide", "stewart", "tricept"};

std::string golden_path(const std::string& name) {
  return std::string(PKM_TEST_DATA_DIR) + "/generic_golden/" + name + ".json";
}
mech::Machine gallery(const std::string& n) {
  return io::load_format1(std::string(PKM_SOURCE_DIR) + "/machines/" + n + ".yaml");
}

Vec6 wrench() { return (Vec6() << 0.3, -0.5, 1.0, 40.0, -60.0, 25.0).finished(); }

/// Task range [lo, hi] of coordinate k (home when the file gives none).
std::pair<double, double> range(const mech::Machine& m, std::size_t k) {
  const auto& t = m.task[k];
  const double home = t.pose_index >= 0 ? m.home(t.pose_index) : 0.0;
  if (t.has_range) return {t.min, t.max};
  return {home, home};
}

// ---- what one pose gives ------------------------------------------------------------------
struct PoseResult {
  std::string kind;  // cold, row, outside
  std::vector<double> task;
  std::string close, vsi, evaluate;  // statuses ("-" when not computed)
  double kappa = 0, eval_kappa = 0;
  std::vector<double> C_o;  // 36, row-major
};

void compute(const mech::Machine& m, mech::PoseData& d, PoseResult& r) {
  const PoseStatus s = mech::close_loops(m, r.task, d);
  r.close = to_string(s);
  r.vsi = r.evaluate = "-";
  r.C_o.clear();
  if (s != PoseStatus::ok) return;
  double kappa = 0;
  const PoseStatus sv = mech::vsi(m, d, wrench(), kappa);
  r.vsi = to_string(sv);
  r.kappa = sv == PoseStatus::ok || sv == PoseStatus::ill_conditioned ? kappa : 0.0;
  try {
    const auto res = stiffness::evaluate(mech::stiffness_limbs(m, d), mech::reference_point(m, d), wrench());
    r.evaluate = "ok";
    r.eval_kappa = res.vsi;
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) r.C_o.push_back(res.C_o(i, j));
  } catch (const PoseError& e) {
    r.evaluate = to_string(e.status());
  } catch (const InvalidInput&) {
    r.evaluate = "invalid";
  }
}

/// The poses of one machine: 30 cold poses uniform over the ranges, 12 beyond them (1.6 and 3
/// times the range about its middle), a warm-started row of 25 poses over the first coordinate
/// whose range is not a point (others at 0.3 of their ranges).
std::vector<PoseResult> poses(const mech::Machine& m) {
  std::mt19937 rng(14);
  std::vector<PoseResult> out;
  const std::size_t n = m.task.size();
  auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * (static_cast<double>(rng()) / 4294967296.0); };
  for (int i = 0; i < 42; ++i) {
    PoseResult r;
    r.kind = i < 30 ? "cold" : "outside";
    for (std::size_t k = 0; k < n; ++k) {
      auto [lo, hi] = range(m, k);
      if (i >= 30) {
        const double mid = 0.5 * (lo + hi), half = (i < 36 ? 0.8 : 1.5) * (hi - lo);
        lo = mid - half;
        hi = mid + half;
      }
      r.task.push_back(uniform(lo, hi));
    }
    out.push_back(r);
  }
  std::size_t inner = 0;
  while (inner + 1 < n && range(m, inner).first == range(m, inner).second) ++inner;
  for (int j = 0; j < 25; ++j) {
    PoseResult r;
    r.kind = "row";
    for (std::size_t k = 0; k < n; ++k) {
      const auto [lo, hi] = range(m, k);
      r.task.push_back(k == inner ? lo + (hi - lo) * j / 24.0 : lo + 0.3 * (hi - lo));
    }
    out.push_back(r);
  }
  return out;
}

/// Runs the poses as the golden file orders them: cold and outside poses from home, the row
/// warm-started from its previous pose (from home at its first).
void run(const mech::Machine& m, std::vector<PoseResult>& rs) {
  mech::PoseData d;
  bool in_row = false;
  for (auto& r : rs) {
    const bool row = r.kind == "row";
    if (!row || !in_row) mech::reset_to_home(m, d);
    in_row = row;
    compute(m, d, r);
  }
}

workspace::VsiMapRequest map_request(const mech::Machine& m) {
  workspace::VsiMapRequest req;
  const std::size_t n = m.task.size();
  std::vector<int> axes;
  for (std::size_t k = 0; k < n && axes.size() < 2; ++k)
    if (range(m, k).first != range(m, k).second) axes.push_back(static_cast<int>(k));
  req.outer = axes.at(0);
  req.inner = axes.at(1);
  auto values = [&](int k, int count) {
    const auto [lo, hi] = range(m, static_cast<std::size_t>(k));
    const double mid = 0.5 * (lo + hi), half = 0.575 * (hi - lo);  // 15 % beyond the range
    std::vector<double> v;
    for (int i = 0; i < count; ++i) v.push_back(mid - half + 2 * half * i / (count - 1));
    return v;
  };
  req.outer_values = values(req.outer, 7);
  req.inner_values = values(req.inner, 9);
  for (std::size_t k = 0; k < n; ++k) {
    const auto [lo, hi] = range(m, k);
    req.task.push_back(lo + 0.6 * (hi - lo));
  }
  req.W_o = wrench();
  return req;
}

// ---- the file -----------------------------------------------------------------------------
std::string num(double v) { return fmt::format("{:.17g}", v); }
std::string nums(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + num(v[i]);
  return s + "]";
}

void write_golden(const std::string& name) {
  const auto m = gallery(name);
  auto rs = poses(m);
  run(m, rs);
  const auto req = map_request(m);
  const auto map = workspace::vsi_map_generic(m, req);
  std::string s = "{\n";
  s += fmt::format("  \"machine\": \"{}\",\n  \"wrench\": {},\n  \"poses\": [\n", name,
                   nums({wrench().data(), wrench().data() + 6}));
  for (std::size_t i = 0; i < rs.size(); ++i) {
    const auto& r = rs[i];
    s += fmt::format(
        "    {{\"kind\": \"{}\", \"task\": {}, \"close\": \"{}\", \"vsi\": \"{}\", \"kappa\": {}, \"evaluate\": \"{}\", "
        "\"eval_kappa\": {}, \"C_o\": {}}}{}\n",
        r.kind, nums(r.task), r.close, r.vsi, num(r.kappa), r.evaluate, num(r.eval_kappa), nums(r.C_o),
        i + 1 < rs.size() ? "," : "");
  }
  s += "  ],\n  \"map\": {\n";
  s += fmt::format("    \"outer\": {}, \"inner\": {},\n    \"outer_values\": {},\n    \"inner_values\": {},\n",
                   req.outer, req.inner, nums(req.outer_values), nums(req.inner_values));
  s += fmt::format("    \"task\": {},\n", nums(req.task));
  std::vector<double> status;
  for (auto st : map.status) status.push_back(static_cast<double>(static_cast<int>(st)));
  s += fmt::format("    \"status\": {},\n    \"value\": {}\n  }}\n}}\n", nums(status), nums(map.value));
  std::ofstream(golden_path(name)) << s;
}

/// Relative deviation of a against b, b's scale `scale`.
double rel(double a, double b, double scale) {
  const double d = std::abs(a - b);
  return d == 0 ? 0.0 : d / scale;
}

class GenericGolden : public testing::TestWithParam<std::string> {};

TEST_P(GenericGolden, MatchesTheValuesOfTheCodeBeforeTheSpeedUps) {
  const std::string name = GetParam();
  if (std::getenv("PKM_WRITE_GOLDEN")) {
    write_golden(name);
    GTEST_SKIP() << "wrote " << golden_path(name);
  }
  std::ifstream in(golden_path(name));
  ASSERT_TRUE(in) << golden_path(name);
  const nlohmann::json g = nlohmann::json::parse(in);
  const auto m = gallery(name);
  std::vector<PoseResult> rs;
  for (const auto& p : g["poses"]) {
    PoseResult r;
    r.kind = p["kind"];
    r.task = p["task"].get<std::vector<double>>();
    rs.push_back(r);
  }
  run(m, rs);
  // 1e-12, or twice the old code's own rounding noise where that is larger: the largest relative
  // disagreement of its two kappas (vsi() and evaluate(), the same configuration) over the file
  double noise = 0;
  for (const auto& p : g["poses"])
    if (p["vsi"] == "ok" && p["evaluate"] == "ok")
      noise = std::max(noise, std::abs(p["kappa"].get<double>() - p["eval_kappa"].get<double>()) /
                                  std::abs(p["eval_kappa"].get<double>()));
  const double tol = std::max(1e-12, 2 * noise);
  const double Lm = mech::machine_size(m);
  const Vec6 S = (Vec6() << 1, 1, 1, Lm, Lm, Lm).finished();
  Vec6 Ws;
  for (int k = 0; k < 6; ++k) Ws(k) = wrench()(k) / S(k);
  double worst_kappa = 0, worst_C = 0, plain_kappa = 0, plain_C = 0;
  int n_ok = 0;
  for (std::size_t i = 0; i < rs.size(); ++i) {
    const auto& p = g["poses"][i];
    const auto& r = rs[i];
    SCOPED_TRACE(fmt::format("{} pose {} ({})", name, i, r.kind));
    ASSERT_EQ(r.close, p["close"].get<std::string>());
    ASSERT_EQ(r.vsi, p["vsi"].get<std::string>());
    ASSERT_EQ(r.evaluate, p["evaluate"].get<std::string>());
    if (r.evaluate != "ok") {
      EXPECT_TRUE(r.vsi != "ok" && r.vsi != "ill_conditioned") << "a kappa without its compliance";
      continue;
    }
    ++n_ok;
    const auto C0 = p["C_o"].get<std::vector<double>>();
    ASSERT_EQ(C0.size(), 36u);
    double scale = 0;  // largest entry of Cs, mm/N
    for (int a = 0; a < 6; ++a)
      for (int b = 0; b < 6; ++b) scale = std::max(scale, std::abs(S(a) * S(b) * C0[static_cast<std::size_t>(6 * a + b)]));
    for (int a = 0; a < 6; ++a)
      for (int b = 0; b < 6; ++b) {
        const auto ab = static_cast<std::size_t>(6 * a + b);
        const double ec = rel(S(a) * S(b) * r.C_o[ab], S(a) * S(b) * C0[ab], scale);
        worst_C = std::max(worst_C, ec);
        plain_C = std::max(plain_C, rel(r.C_o[ab], C0[ab], std::sqrt(std::abs(C0[6 * a + a] * C0[6 * b + b]))));
        EXPECT_LE(ec, tol) << "C_o(" << a << ", " << b << ") " << num(r.C_o[ab]) << " golden " << num(C0[ab]);
      }
    // 1/kappa = Ws^T Cs Ws against |Ws|^2 max|Cs|, for both kappas
    const double qscale = Ws.squaredNorm() * scale;
    auto check_kappa = [&](const char* what, double k, double k0) {
      const double e = rel(1 / k, 1 / k0, qscale);
      worst_kappa = std::max(worst_kappa, e);
      plain_kappa = std::max(plain_kappa, rel(k, k0, std::abs(k0)));
      EXPECT_LE(e, tol) << what << " " << num(k) << " golden " << num(k0);
    };
    if (r.vsi == "ok" || r.vsi == "ill_conditioned") check_kappa("kappa", r.kappa, p["kappa"]);
    check_kappa("evaluate kappa", r.eval_kappa, p["eval_kappa"]);
  }
  // the map
  const auto& gm = g["map"];
  workspace::VsiMapRequest req;
  req.outer = gm["outer"];
  req.inner = gm["inner"];
  req.outer_values = gm["outer_values"].get<std::vector<double>>();
  req.inner_values = gm["inner_values"].get<std::vector<double>>();
  req.task = gm["task"].get<std::vector<double>>();
  const auto w = g["wrench"].get<std::vector<double>>();
  for (int k = 0; k < 6; ++k) req.W_o(k) = w[static_cast<std::size_t>(k)];
  const auto map = workspace::vsi_map_generic(m, req);
  const auto status = gm["status"].get<std::vector<double>>();
  const auto value = gm["value"].get<std::vector<double>>();
  ASSERT_EQ(map.status.size(), status.size());
  double worst_map = 0, plain_map = 0;
  int map_ok = 0;
  for (std::size_t k = 0; k < status.size(); ++k) {
    EXPECT_EQ(static_cast<int>(map.status[k]), static_cast<int>(status[k])) << name << " map point " << k;
    if (map.status[k] == PoseStatus::ok || map.status[k] == PoseStatus::ill_conditioned) {
      ++map_ok;
      // the scale of 1/kappa there, as above (from a compliance computed now: a scale)
      std::vector<double> task = req.task;
      task[static_cast<std::size_t>(req.outer)] = req.outer_values[k / req.inner_values.size()];
      task[static_cast<std::size_t>(req.inner)] = req.inner_values[k % req.inner_values.size()];
      const auto d = mech::solve_pose(m, task);
      const Mat6 C = stiffness::evaluate(mech::stiffness_limbs(m, d), mech::reference_point(m, d), req.W_o).C_o;
      double scale = 0;
      for (int a = 0; a < 6; ++a)
        for (int b = 0; b < 6; ++b) scale = std::max(scale, std::abs(S(a) * S(b) * C(a, b)));
      const double e = rel(1 / map.value[k], 1 / value[k], Ws.squaredNorm() * scale);
      worst_map = std::max(worst_map, e);
      plain_map = std::max(plain_map, rel(map.value[k], value[k], std::abs(value[k])));
      EXPECT_LE(e, tol) << name << " map point " << k;
    }
  }
  std::printf("%-10s tolerance %.2g; ", name.c_str(), tol);
  std::printf("%d poses with a compliance, %d map points with kappa; worst deviation against the scale: kappa "
              "%.2e, C_o %.2e; plain relative: kappa %.2e, C_o(i, j) / sqrt(C_ii C_jj) %.2e; map kappa %.2e (plain %.2e)\n",
              n_ok, map_ok, worst_kappa, worst_C, plain_kappa, plain_C, worst_map, plain_map);
}

TEST_P(GenericGolden, MapRowAllocatesNothing) {
  // closure warm-started along a row and the VSI, on every gallery machine, nothing allocated
  // once the PoseData is sized (the first pose of the row sizes it)
  const auto m = gallery(GetParam());
  auto rs = poses(m);
  mech::PoseData d;
  mech::reset_to_home(m, d);
  int closed = 0;
  long allocs = 0;
  for (const auto& r : rs) {
    if (r.kind != "row") continue;
    double kappa = 0;
    test::alloc::count = 0;
    test::alloc::armed = true;
    const PoseStatus s = mech::close_loops(m, r.task, d);
    const PoseStatus sv = mech::vsi(m, d, wrench(), kappa);
    test::alloc::armed = false;
    allocs += test::alloc::count.load();
    closed += s == PoseStatus::ok && sv == PoseStatus::ok ? 1 : 0;
  }
  EXPECT_EQ(allocs, 0);
  EXPECT_GT(closed, 20);
}

TEST_P(GenericGolden, FineRowsCloseWithOneWalkAsColdSolvesDo) {
  // rows as fine as a map's (401 poses) over each ranged coordinate, from twice its range below
  // the middle to twice above (the others at 0.3 of their ranges): the closure warm started
  // along the row (degree-4 predictor, one walk a pose when the step certainly closes the loops)
  // finds the cold solve's status and assembly at every pose (joint values to 1e-9 mm or rad;
  // both close to the closure tolerance), allocates nothing where it closes (a status message
  // allocates), and walks the limbs once at most poses within the ranges. Measured: every pose
  // equal; one walk at 99.9 to 100 % of the poses within the ranges (printed), but 86.9 % on the
  // 2-UPR-PRU, whose wide angle ranges make these rows' steps 0.4 deg: its steps are then often
  // above step_closes()' size limit (a map's row of 401 over the range: 98.9 %).
  const auto m = gallery(GetParam());
  std::vector<double> base;
  std::vector<std::size_t> axes;
  for (std::size_t k = 0; k < m.task.size(); ++k) {
    const auto [lo, hi] = range(m, k);
    base.push_back(lo + 0.3 * (hi - lo));
    if (hi > lo) axes.push_back(k);
  }
  constexpr int n = 401;
  int poses = 0, ok = 0, inside = 0, one_walk = 0;
  long allocs = 0;
  for (const std::size_t a : axes) {
    const auto [lo, hi] = range(m, a);
    std::vector<double> task = base;
    mech::PoseData d;
    mech::reset_to_home(m, d);
    for (int j = 0; j < n; ++j) {
      const double u = 2.0 * (-1 + 2.0 * j / (n - 1));  // in half ranges from the middle
      task[a] = 0.5 * (lo + hi) + u * 0.5 * (hi - lo);
      test::alloc::count = 0;
      test::alloc::armed = j > 0;  // (the first pose sizes the workspace)
      const PoseStatus s = mech::close_loops(m, task, d);
      test::alloc::armed = false;
      ++poses;
      mech::PoseData c;
      mech::reset_to_home(m, c);
      const PoseStatus sc = mech::close_loops(m, task, c);
      ASSERT_EQ(s, sc) << GetParam() << " row over " << m.task[a].name << ", pose " << j << ": " << d.message << " / "
                       << c.message;
      if (std::abs(u) <= 1) {
        ++inside;
        one_walk += d.walks == 1 ? 1 : 0;
      }
      if (s != PoseStatus::ok) continue;
      ++ok;
      allocs += test::alloc::count.load();
      for (std::size_t i = 0; i < d.q.size(); ++i)
        for (std::size_t k = 0; k < d.q[i].size(); ++k)
          ASSERT_NEAR(d.q[i][k], c.q[i][k], 1e-9) << GetParam() << " row over " << m.task[a].name << ", pose " << j;
    }
  }
  std::printf("%-10s %d poses on %zu rows, %d ok; within the ranges %d, %d closed with one walk (%.1f %%)\n",
              GetParam().c_str(), poses, axes.size(), ok, inside, one_walk, 100.0 * one_walk / inside);
  EXPECT_EQ(allocs, 0);
  EXPECT_GE(one_walk, 0.85 * inside);
}

INSTANTIATE_TEST_SUITE_P(Gallery, GenericGolden, testing::ValuesIn(kGallery),
                         [](const testing::TestParamInfo<std::string>& i) {
                           std::string s = i.param;
                           std::replace(s.begin(), s.end(), '-', '_');
                           return s;
                         });

}  // namespace
