// pkm vsi-map: maps of the virtual-work stiffness index over two task coordinates of any
// machine, the others fixed (the 2-UPR-PRU's --beta/--gamma/--z heights keep working).
#include <cmath>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <chrono>
#include <set>

#include "command.hpp"
#include "common.hpp"
#include "machine_args.hpp"
#include "map_budget.hpp"
#include "pkm/core/interrupt.hpp"
#include "pkm/core/units.hpp"
#include "vsi_maps.hpp"

namespace pkm::cli {
namespace {

struct Options {
  MachineArgs machine;
  std::vector<std::string> grid;
  std::string z_list, beta, gamma, wrench, out;
  bool no_figures = false;
  bool force = false;
};

void run(const Options& o) {
  const bool legacy = !o.z_list.empty() || !o.beta.empty() || !o.gamma.empty();
  if (legacy && !o.grid.empty()) throw InvalidInput("give either --grid (twice) or the 2-UPR-PRU's --beta/--gamma/--z, not both");
  MachineArgs margs = o.machine;
  const auto r = resolve_machine(margs);
  const auto& m = r.machine;
  VsiMapRequest req;
  req.machine = &r;
  req.wrench = parse_wrench("--wrench", o.wrench);
  req.figures = !o.no_figures;
  std::vector<std::string> free;
  if (legacy) {
    if (o.z_list.empty() || o.beta.empty() || o.gamma.empty())
      throw InvalidInput("the 2-UPR-PRU form needs --beta FROM:TO:N, --gamma FROM:TO:N and --z heights");
    for (const char* n : {"beta", "gamma", "z"})
      if (m.task_index(n) < 0)
        throw InvalidInput(fmt::format("--beta/--gamma/--z: {} has no task coordinate '{}'; use --grid and --pose", m.name, n));
    req.outer = m.task_index("beta");
    req.inner = m.task_index("gamma");
    req.layer = m.task_index("z");
    for (double b : parse_range("--beta", o.beta)) {
      if (!(std::abs(b) < 90)) throw InvalidInput(fmt::format("--beta: angles must be inside (-90, 90) deg, got {}", b));
      req.outer_values.push_back(b * units::deg);
    }
    for (double x : parse_range("--gamma", o.gamma)) {
      if (!(std::abs(x) < 90)) throw InvalidInput(fmt::format("--gamma: angles must be inside (-90, 90) deg, got {}", x));
      req.inner_values.push_back(x * units::deg);
    }
    if (req.outer_values.size() < 2 || req.inner_values.size() < 2)
      throw InvalidInput("--beta and --gamma need N >= 2 (a map needs at least 2 x 2 poses)");
    std::set<double> seen;
    for (double z : parse_list("--z", o.z_list)) {
      if (!(z > 0)) throw InvalidInput(fmt::format("--z: heights must be positive (o below the base, z down), got {}", z));
      if (!seen.insert(z).second) throw InvalidInput(fmt::format("--z: height {} is given twice", z));
      req.layer_values.push_back(z);
    }
    free = {"beta", "gamma", "z"};
  } else {
    if (o.grid.size() != 2)
      throw InvalidInput(fmt::format("--grid: give exactly two, e.g. --grid {}=FROM:TO:N --grid {}=FROM:TO:N (got {})",
                                     m.task.empty() ? "a" : m.task[0].name, m.task.size() > 1 ? m.task[1].name : "b",
                                     o.grid.size()));
    auto [a, av] = parse_grid(m, o.grid[0], margs.strict_ranges);
    auto [b, bv] = parse_grid(m, o.grid[1], margs.strict_ranges);
    if (a == b) throw InvalidInput(fmt::format("--grid: '{}' is given twice", m.task[static_cast<std::size_t>(a)].name));
    req.outer = a;
    req.inner = b;
    req.outer_values = std::move(av);
    req.inner_values = std::move(bv);
    free = {m.task[static_cast<std::size_t>(a)].name, m.task[static_cast<std::size_t>(b)].name};
  }
  req.task = task_values(m, margs, free);
  const double poses = static_cast<double>(req.outer_values.size() * req.inner_values.size() *
                                           std::max<std::size_t>(1, req.layer_values.size()));
  // refused before anything is computed or written
  check_map_budget(estimate_vsi_maps(req), o.force, "vsi-map");
  install_interrupt_handlers();  // SIGINT/SIGTERM: the staging folder is removed, exit 130/143
  io::StagedDir out(o.out);
  const auto t0 = std::chrono::steady_clock::now();
  const auto summaries = write_vsi_maps(out, req);
  throw_if_interrupted();
  out.commit();
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto& X = m.task[static_cast<std::size_t>(req.outer)];
  const auto& Y = m.task[static_cast<std::size_t>(req.inner)];
  fmt::print("VSI maps (1/(N*mm)) of {} ({}{}) for W = [{}] (N, N*mm) at o over {} x {}, {} x {} poses per map:\n",
             m.name, r.origin, r.accelerator ? ", dedicated kernel" : "", o.wrench, X.name, Y.name,
             req.outer_values.size(), req.inner_values.size());
  fmt::print("  {:<16} {:>12} {:>12} {:>18} {:>6} {:>12} {:>9} {:>15} {:>6}\n", "file", "VSI min", "VSI max",
             fmt::format("max at {},{}", X.name, Y.name), "ok %", "unreachable", "singular", "ill-conditioned", "limit");
  for (const auto& s : summaries) {
    if (s.ok == 0) {  // no NaN: say what the poses were instead
      fmt::print("  {:<16} no ok pose: {} unreachable, {} singular, {} ill-conditioned, {} limit (of {})\n", s.csv,
                 s.unreachable, s.singular, s.ill_conditioned, s.limit, s.total());
      continue;
    }
    fmt::print("  {:<16} {:>12} {:>12} {:>18} {:>6.1f} {:>12} {:>9} {:>15} {:>6}\n", s.csv, fmt_num(s.vsi_min),
               fmt_num(s.vsi_max), fmt::format("{:.4g},{:.4g}", s.outer_at_max, s.inner_at_max),
               100.0 * static_cast<double>(s.ok) / static_cast<double>(s.total()), s.unreachable, s.singular,
               s.ill_conditioned, s.limit);
  }
  fmt::print("VSI min/max over the ok poses; ill-conditioned poses keep their VSI in the CSV, flagged by their status\n");
  fmt::print("wrote {} in {:.3f} s ({:.3g} poses/s end to end)\n", o.out, secs, poses / secs);
}

const Command reg([](CLI::App& app) {
  auto opt = std::make_shared<Options>();
  auto* sub = app.add_subcommand("vsi-map", "VSI maps of a machine over two task coordinates, the others fixed");
  add_machine_flags(sub, opt->machine, "", false);
  sub->add_option("--grid", opt->grid,
                  "NAME=FROM:TO:N (mm or deg), twice: the map's two task coordinates; NAME=N or NAME alone: over the "
                  "file's range of NAME, N (default 41) points");
  sub->add_option("--pose", opt->machine.pose, "the other task coordinates: name=value,... (mm and deg)");
  sub->add_flag("--strict-ranges", opt->machine.strict_ranges,
                "a --pose value or grid end outside the machine file's ranges is an error (exit 3), not a warning");
  sub->add_option("--z", opt->z_list, "2-UPR-PRU form: heights z_o, mm, comma-separated (one map each)");
  sub->add_option("--beta", opt->beta, "2-UPR-PRU form: beta grid FROM:TO:N, deg");
  sub->add_option("--gamma", opt->gamma, "2-UPR-PRU form: gamma grid FROM:TO:N, deg");
  sub->add_option("--wrench", opt->wrench, "Fx,Fy,Fz,Mx,My,Mz at o: N and N*mm")->required();
  sub->add_option("--out", opt->out, "output folder")->required();
  sub->add_flag("--no-figures", opt->no_figures, "CSV only");
  sub->add_flag("--force", opt->force,
                "run a grid estimated to take more than an hour (a grid needing more than 2 GB is always refused)");
  sub->callback([opt] { run(*opt); });
});

}  // namespace
}  // namespace pkm::cli
