// The generic path (any machine from a file: loop closure + wrench systems + strain energy +
// assembly) against the dedicated 2-UPR-PRU map kernel, in one run: per pose along a map row
// on every gallery machine, the parts of a 2-UPR-PRU pose, and 401 x 401 maps. Ratios: generic
// time / kernel time; the summary at the end also gives them per joint freedom (the kernel's
// machine, the 2-UPR-PRU, has 12), "relative to their size".
//
//   build/bin/bench_generic                       # everything (maps on all cores)
//   build/bin/bench_generic --benchmark_filter=Pose   # per pose only (the summary table)
//   build/bin/bench_generic --benchmark_filter=Pose --benchmark_repetitions=5   # medians in the table
//   bash bench/compare_generic.sh build           # pkm vsi-map 401 x 401 end to end, both ways
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "pkm/core/units.hpp"
#include "pkm/machines/registry.hpp"
#include "pkm/machines/upr_pru/vsi_kernel.hpp"
#include "pkm/mechanism/chain.hpp"
#include "pkm/mechanism/closure.hpp"
#include "pkm/mechanism/pose.hpp"
#include "pkm/mechanism/vsi.hpp"
#include "pkm/workspace/vsi_map.hpp"

using namespace pkm;
namespace up = pkm::machines::upr_pru;

namespace {

Vec6 wrench() { return (Vec6() << 0, 0, 1, 0, 0, 0).finished(); }

std::vector<double> grid(int n) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back((-40.0 + 80.0 * i / (n - 1)) * units::deg);
  return v;
}

const machines::Resolved& machine() {
  static const machines::Resolved r = machines::resolve("2upr-pru");
  return r;
}

// Per pose along one map row (beta fixed, gamma stepping by 0.2 deg at z = 400 mm): what a map
// does per pose. The kernel: row constants once, then the pose; the generic path: loop closure
// warm-started from the previous pose, then the allocation-free VSI.
constexpr int kRow = 401;

void BM_PoseKernel(benchmark::State& st) {
  const up::VsiKernel k(up::Model::table1(), wrench());
  const auto g = grid(kRow);
  up::VsiRow row;
  k.prepare_row(10 * units::deg, 400, row);
  std::size_t j = 0;
  double kappa = 0;
  for (auto _ : st) {
    k.vsi(row, g[j], kappa);
    benchmark::DoNotOptimize(kappa);
    j = (j + 1) % g.size();
    if (j == 0) k.prepare_row(10 * units::deg, 400, row);
  }
  st.SetItemsProcessed(static_cast<int64_t>(st.iterations()));
}
BENCHMARK(BM_PoseKernel);

void BM_PoseGeneric(benchmark::State& st) {
  const auto& m = machine().machine;
  const auto g = grid(kRow);
  mechanism::PoseData d;
  mechanism::reset_to_home(m, d);
  std::vector<double> task(3, 0.0);
  const auto ib = static_cast<std::size_t>(m.task_index("beta")), ig = static_cast<std::size_t>(m.task_index("gamma")),
             iz = static_cast<std::size_t>(m.task_index("z"));
  task[ib] = 10 * units::deg;
  task[iz] = 400;
  std::size_t j = 0;
  double kappa = 0;
  long iterations = 0, poses = 0;
  for (auto _ : st) {
    task[ig] = g[j];
    mechanism::close_loops(m, task, d);
    iterations += d.iterations;
    ++poses;
    mechanism::vsi(m, d, wrench(), kappa);
    benchmark::DoNotOptimize(kappa);
    j = (j + 1) % g.size();
  }
  st.SetItemsProcessed(static_cast<int64_t>(st.iterations()));
  st.counters["newton_per_pose"] = static_cast<double>(iterations) / static_cast<double>(poses);
}
BENCHMARK(BM_PoseGeneric);

// The parts of one generic pose, for the README's "where the time goes".
void BM_PoseGenericClosureOnly(benchmark::State& st) {
  const auto& m = machine().machine;
  const auto g = grid(kRow);
  mechanism::PoseData d;
  mechanism::reset_to_home(m, d);
  std::vector<double> task(3, 0.0);
  task[static_cast<std::size_t>(m.task_index("beta"))] = 10 * units::deg;
  task[static_cast<std::size_t>(m.task_index("z"))] = 400;
  const auto ig = static_cast<std::size_t>(m.task_index("gamma"));
  std::size_t j = 0;
  for (auto _ : st) {
    task[ig] = g[j];
    benchmark::DoNotOptimize(mechanism::close_loops(m, task, d));
    j = (j + 1) % g.size();
  }
  st.SetItemsProcessed(static_cast<int64_t>(st.iterations()));
}
BENCHMARK(BM_PoseGenericClosureOnly);

void BM_PoseGenericVsiOnly(benchmark::State& st) {
  const auto& m = machine().machine;
  mechanism::PoseData d;
  mechanism::reset_to_home(m, d);
  std::vector<double> task(3, 0.0);
  task[static_cast<std::size_t>(m.task_index("beta"))] = 10 * units::deg;
  task[static_cast<std::size_t>(m.task_index("gamma"))] = 5 * units::deg;
  task[static_cast<std::size_t>(m.task_index("z"))] = 400;
  mechanism::close_loops(m, task, d);
  double kappa = 0;
  for (auto _ : st) {
    mechanism::vsi(m, d, wrench(), kappa);
    benchmark::DoNotOptimize(kappa);
  }
  st.SetItemsProcessed(static_cast<int64_t>(st.iterations()));
}
BENCHMARK(BM_PoseGenericVsiOnly);

// A pose beyond the workspace, from home (as a map's row that starts outside it), cycling over
// 20 such poses; `walks` per pose as a counter. With the reach check (what a map pays) and
// without it, the continuation's halvings, each a failing Newton attempt (the baseline):
// - the 2-UPR-PRU's machine file, 20 poses out of its PRU link's reach (z 650 to 840 mm); its
//   rail bound (z above 722.5 mm) refuses 12 of them;
// - the gallery Hexaglide, 20 poses above its legs' reach from the rails (z 800 to 1180 mm,
//   tilted up to 9.5 deg), all refused by the bound.
std::vector<std::vector<double>> unreachable_poses(const mechanism::Machine& m, bool hexaglide) {
  std::vector<std::vector<double>> tasks;
  for (int i = 0; i < 20; ++i) {
    std::vector<double> t(m.task.size(), 0.0);
    auto set = [&](const char* name, double v) { t[static_cast<std::size_t>(m.task_index(name))] = v; };
    if (hexaglide) {
      set("z", 800 + 20.0 * i);
      set("a", (-9.5 + 1.0 * i) * units::deg);
      set("x", -100 + 10.0 * i);
    } else {
      set("beta", (-20 + 2.0 * i) * units::deg);
      set("gamma", (15 - 1.5 * i) * units::deg);
      set("z", 650 + 10.0 * i);
    }
    tasks.push_back(t);
  }
  return tasks;
}

void BM_PoseGenericUnreachable(benchmark::State& st, const std::string& name, bool reach_check) {
  const auto m = name == "2upr-pru" ? machine().machine : machines::resolve(name).machine;
  const auto tasks = unreachable_poses(m, name == "hexaglide");
  mechanism::ClosureOptions opt;
  opt.reach_check = reach_check;
  mechanism::PoseData d;
  mechanism::reset_to_home(m, d);
  const mechanism::PoseData home = d;
  std::size_t j = 0;
  long walks = 0, unreachable = 0;
  for (auto _ : st) {
    d = home;  // (same sizes: no allocation)
    unreachable += mechanism::close_loops(m, tasks[j], d, opt) == PoseStatus::unreachable ? 1 : 0;
    walks += d.walks;
    j = (j + 1) % tasks.size();
  }
  st.SetItemsProcessed(static_cast<int64_t>(st.iterations()));
  st.counters["walks_per_pose"] = static_cast<double>(walks) / static_cast<double>(st.iterations());
  st.counters["unreachable"] = static_cast<double>(unreachable) / static_cast<double>(st.iterations());
}
BENCHMARK_CAPTURE(BM_PoseGenericUnreachable, 2upr-pru, std::string("2upr-pru"), true);
BENCHMARK_CAPTURE(BM_PoseGenericUnreachable, 2upr-pru_continuation, std::string("2upr-pru"), false);
BENCHMARK_CAPTURE(BM_PoseGenericUnreachable, hexaglide, std::string("hexaglide"), true);
BENCHMARK_CAPTURE(BM_PoseGenericUnreachable, hexaglide_continuation, std::string("hexaglide"), false);

// Every gallery machine: per pose along a map row over its first two task coordinates with a
// range (the outer at 30 % of its range, the inner stepping over its range in 401 columns, every
// other coordinate at the middle of its range), closure warm-started from the previous pose
// plus the VSI, as a map computes a pose. A pose that does not close is counted (`failed`).
struct GalleryRow {
  mechanism::Machine m;
  std::vector<std::vector<double>> tasks;  // the row's 401 task vectors
  int freedoms = 0;
};

GalleryRow gallery_row(const std::string& name) {
  GalleryRow g;
  g.m = machines::resolve(name).machine;
  const auto& m = g.m;
  std::vector<int> axes;
  std::vector<double> task;
  for (std::size_t k = 0; k < m.task.size(); ++k) {
    const auto& t = m.task[k];
    const double home = t.pose_index >= 0 ? m.home(t.pose_index) : 0.0;
    if (t.has_range && t.max > t.min && axes.size() < 2) axes.push_back(static_cast<int>(k));
    task.push_back(t.has_range ? 0.5 * (t.min + t.max) : home);
  }
  const auto& outer = m.task[static_cast<std::size_t>(axes.at(0))];
  const auto& inner = m.task[static_cast<std::size_t>(axes.at(1))];
  task[static_cast<std::size_t>(axes[0])] = outer.min + 0.3 * (outer.max - outer.min);
  for (int j = 0; j < kRow; ++j) {
    task[static_cast<std::size_t>(axes[1])] = inner.min + (inner.max - inner.min) * j / (kRow - 1);
    g.tasks.push_back(task);
  }
  for (const auto& l : m.limbs)
    for (const auto& J : l.joints) g.freedoms += mechanism::freedoms(J.type);
  return g;
}

void BM_PoseGallery(benchmark::State& st, const std::string& name) {
  const GalleryRow g = gallery_row(name);
  mechanism::PoseData d;
  mechanism::reset_to_home(g.m, d);
  std::size_t j = 0;
  double kappa = 0;
  long iterations = 0, walks = 0, poses = 0, failed = 0;
  for (auto _ : st) {
    if (j == 0) mechanism::reset_to_home(g.m, d);  // a map row starts from home
    const PoseStatus s = mechanism::close_loops(g.m, g.tasks[j], d);
    iterations += d.iterations;
    walks += d.walks;
    ++poses;
    const PoseStatus sv = mechanism::vsi(g.m, d, wrench(), kappa);
    failed += s == PoseStatus::ok && (sv == PoseStatus::ok || sv == PoseStatus::ill_conditioned) ? 0 : 1;
    benchmark::DoNotOptimize(kappa);
    j = (j + 1) % g.tasks.size();
  }
  st.SetItemsProcessed(static_cast<int64_t>(st.iterations()));
  st.counters["newton_per_pose"] = static_cast<double>(iterations) / static_cast<double>(poses);
  st.counters["walks_per_pose"] = static_cast<double>(walks) / static_cast<double>(poses);
  st.counters["failed"] = static_cast<double>(failed) / static_cast<double>(poses);
  st.counters["limbs"] = static_cast<double>(g.m.limbs.size());
  st.counters["freedoms"] = g.freedoms;
}

const std::vector<std::string>& gallery_names() {
  static const std::vector<std::string> n = machines::builtin_names();
  return n;
}

// 401 x 401 maps over (beta, gamma) at z = 400 mm on all cores: the kernel behind the
// interface (built-in name) and the generic path (what a format-1 file runs).
workspace::VsiMapRequest map_request(int n) {
  const auto& m = machine().machine;
  workspace::VsiMapRequest req;
  req.outer = m.task_index("beta");
  req.inner = m.task_index("gamma");
  req.outer_values = grid(n);
  req.inner_values = grid(n);
  req.task.assign(3, 0.0);
  req.task[static_cast<std::size_t>(m.task_index("z"))] = 400;
  req.W_o = wrench();
  return req;
}

void BM_Map401Kernel(benchmark::State& st) {
  const auto req = map_request(401);
  for (auto _ : st) {
    auto map = workspace::vsi_map(machine().machine, req, {}, machine().accelerator.get());
    benchmark::DoNotOptimize(map.value.data());
  }
  st.SetItemsProcessed(static_cast<int64_t>(st.iterations() * 401 * 401));
}
BENCHMARK(BM_Map401Kernel)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);

void BM_Map401Generic(benchmark::State& st) {
  const auto req = map_request(401);
  for (auto _ : st) {
    auto map = workspace::vsi_map_generic(machine().machine, req);
    benchmark::DoNotOptimize(map.value.data());
  }
  st.SetItemsProcessed(static_cast<int64_t>(st.iterations() * 401 * 401));
}
BENCHMARK(BM_Map401Generic)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

/// The console output, and each run's CPU time per iteration (ns) kept for the summary.
class Collect : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& r : runs) {
      // one run, or the median of --benchmark_repetitions
      const bool one = r.run_type == Run::RT_Iteration && r.repetitions <= 1;
      const bool median = r.run_type == Run::RT_Aggregate && r.aggregate_name == "median";
      if (!(one || median) || r.time_unit != benchmark::kNanosecond) continue;
      const std::string name = r.run_name.str();
      ns[name] = r.GetAdjustedCPUTime();
      newton[name] = r.counters.count("newton_per_pose") ? double(r.counters.at("newton_per_pose")) : 0;
      freedoms[name] = r.counters.count("freedoms") ? double(r.counters.at("freedoms")) : 0;
    }
    ConsoleReporter::ReportRuns(runs);
  }
  std::map<std::string, double> ns, newton, freedoms;
};

}  // namespace

int main(int argc, char** argv) {
  for (const auto& n : gallery_names())
    benchmark::RegisterBenchmark(("BM_PoseGallery/" + n).c_str(), [n](benchmark::State& st) { BM_PoseGallery(st, n); });
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  Collect rep;
  benchmark::RunSpecifiedBenchmarks(&rep);
  const auto kernel = rep.ns.find("BM_PoseKernel");
  const auto row = rep.ns.find("BM_PoseGallery/2upr-pru");
  for (const char* name : {"2upr-pru", "hexaglide"}) {
    const auto with = rep.ns.find(fmt::format("BM_PoseGenericUnreachable/{}", name));
    const auto without = rep.ns.find(fmt::format("BM_PoseGenericUnreachable/{}_continuation", name));
    if (with == rep.ns.end() || without == rep.ns.end()) continue;
    std::printf("\nAn unreachable pose of the %s file from home: %.0f ns with the reach check, %.0f ns without "
                "(the continuation alone): %.1fx",
                name, with->second, without->second, without->second / with->second);
    if (row != rep.ns.end() && std::string(name) == "2upr-pru")
      std::printf("; %.0fx a pose along a map row (%.0f ns)", with->second / row->second, row->second);
    std::printf("\n");
  }
  if (kernel != rep.ns.end()) {
    std::printf("\nPer pose along a map row, 1 thread, CPU time; baseline the dedicated 2-UPR-PRU kernel (%.0f ns, 12 "
                "freedoms)\n",
                kernel->second);
    std::printf("%-12s %9s %6s %12s %12s %16s\n", "machine", "freedoms", "newton", "generic ns", "/ kernel",
                "/ kernel / size");
    for (const auto& n : gallery_names()) {
      const std::string b = "BM_PoseGallery/" + n;
      if (!rep.ns.count(b)) continue;
      const double r = rep.ns[b] / kernel->second;
      std::printf("%-12s %9.0f %6.2f %12.0f %11.1fx %15.1fx\n", n.c_str(), rep.freedoms[b], rep.newton[b], rep.ns[b], r,
                  r * 12.0 / rep.freedoms[b]);
    }
  }
  benchmark::Shutdown();
  return 0;
}
