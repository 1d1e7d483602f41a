// pkm vsi-map: maps of the virtual-work stiffness index over two task coordinates of any
// machine, the others fixed (the 2-UPR-PRU's --beta/--gamma/--z heights keep working: upr_pru_aliases).
#include <cmath>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <chrono>
#include <algorithm>
#include <set>

#include "command.hpp"
#include "common.hpp"
#include "machine_args.hpp"
#include "map_budget.hpp"
#include "pkm/core/interrupt.hpp"
#include "pkm/core/units.hpp"
#include "pkm/io/grid.hpp"
#include "upr_pru_aliases.hpp"
#include "vsi_maps.hpp"

namespace pkm::cli {
namespace {

struct Options {
  MachineArgs machine;
  std::vector<std::string> grid;
  UprPruMapFlags upr_pru;  // the 2-UPR-PRU's older grid flags (upr_pru_aliases)
  std::string wrench, out, format = "csv";
  bool no_figures = false;
  bool force = false;
};

/// The grid of `req` from --grid given twice (a map) or three times (a volume, the first the
/// slowest axis); `free` gets the gridded coordinates' names.
void grid_request(const mechanism::Machine& m, const std::vector<std::string>& grid, bool strict, VsiMapRequest& req,
                  std::vector<std::string>& free) {
  if (grid.size() != 2 && grid.size() != 3)
    throw InvalidInput(fmt::format("--grid: give two (a map) or three (a volume), e.g. --grid {}=FROM:TO:N --grid "
                                   "{}=FROM:TO:N (got {})",
                                   m.task.empty() ? "a" : m.task[0].name, m.task.size() > 1 ? m.task[1].name : "b",
                                   grid.size()));
  std::vector<std::pair<int, std::vector<double>>> g;
  for (const auto& text : grid) {
    g.push_back(parse_grid(m, text, strict));
    for (std::size_t k = 0; k + 1 < g.size(); ++k)
      if (g[k].first == g.back().first)
        throw InvalidInput(fmt::format("--grid: '{}' is given twice", m.task[static_cast<std::size_t>(g.back().first)].name));
    free.push_back(m.task[static_cast<std::size_t>(g.back().first)].name);
  }
  // a volume: the first --grid is the slowest axis (one map of the other two per value)
  const std::size_t f = g.size() == 3 ? 1 : 0;
  if (g.size() == 3) {
    req.volume = true;
    req.layer = g[0].first;
    req.layer_values = std::move(g[0].second);
  }
  req.outer = g[f].first;
  req.inner = g[f + 1].first;
  req.outer_values = std::move(g[f].second);
  req.inner_values = std::move(g[f + 1].second);
}

/// The summary of a volume (every layer's map together).
void print_volume_summary(const machines::Resolved& r, const std::string& wrench, const VsiMapRequest& req,
                          const std::vector<VsiMapSummary>& summaries) {
  const auto& m = r.machine;
  const auto& X = m.task[static_cast<std::size_t>(req.outer)];
  const auto& Y = m.task[static_cast<std::size_t>(req.inner)];
  const auto& Z = m.task[static_cast<std::size_t>(req.layer)];
  VsiMapSummary all;
  all.vsi_min = INFINITY;
  all.vsi_max = -INFINITY;
  double z_at_max = 0;
  for (const auto& s : summaries) {
    all.ok += s.ok;
    all.unreachable += s.unreachable;
    all.singular += s.singular;
    all.ill_conditioned += s.ill_conditioned;
    all.limit += s.limit;
    if (s.ok == 0) continue;
    all.vsi_min = std::min(all.vsi_min, s.vsi_min);
    if (s.vsi_max > all.vsi_max) {
      all.vsi_max = s.vsi_max;
      all.outer_at_max = s.outer_at_max;
      all.inner_at_max = s.inner_at_max;
      z_at_max = s.layer;
    }
  }
  fmt::print("VSI volume (1/(N*mm)) of {} ({}{}) for W = [{}] (N, N*mm) at o over ({}, {}, {}), {} x {} x {} poses:\n",
             m.name, r.origin, r.accelerator ? ", dedicated kernel" : "", wrench, Z.name, X.name, Y.name,
             req.layer_values.size(), req.outer_values.size(), req.inner_values.size());
  if (all.ok == 0)
    fmt::print("  no ok pose: {} unreachable, {} singular, {} ill-conditioned, {} limit (of {})\n", all.unreachable,
               all.singular, all.ill_conditioned, all.limit, all.total());
  else
    fmt::print("  VSI min {}, max {} at {},{},{} = {:.4g},{:.4g},{:.4g}; ok {:.1f} %, {} unreachable, {} singular, {} "
               "ill-conditioned, {} limit\n",
               fmt_num(all.vsi_min), fmt_num(all.vsi_max), Z.name, X.name, Y.name, z_at_max, all.outer_at_max,
               all.inner_at_max, 100.0 * static_cast<double>(all.ok) / static_cast<double>(all.total()),
               all.unreachable, all.singular, all.ill_conditioned, all.limit);
}

/// The command's steps in order: the grid (--grid, or the 2-UPR-PRU's older flags) as one
/// request, the budget, the maps, the summary.
void run(const Options& o) {
  require_folder_name(o.out);
  const bool legacy = o.upr_pru.given();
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
    upr_pru_map_grid(m, o.upr_pru, req, free);
  } else {
    grid_request(m, o.grid, margs.strict_ranges, req, free);
  }
  req.formats = io::parse_formats(o.format);
  req.task = task_values(m, margs, free);
  {  // what the HDF5 file says about itself
    std::string pose;
    for (std::size_t t = 0; t < m.task.size(); ++t)
      if (std::find(free.begin(), free.end(), m.task[t].name) == free.end())
        pose += fmt::format("{}{} = {} {}", pose.empty() ? "" : ", ", m.task[t].name,
                            io::round_significant(req.task[t] / task_scale(m, t)), task_unit(m, t));
    req.attributes = {{"machine", m.name},
                      {"machine_source", r.origin},
                      {"pose", pose.empty() ? "(none fixed)" : pose},
                      {"wrench", fmt::format("[{}] (Fx, Fy, Fz in N; Mx, My, Mz in N*mm; at o, base axes)", o.wrench)},
                      {"quantity", "VSI, 1/(N*mm)"},
                      {"software", "pkm " PKM_VERSION}};
  }
  const double poses = static_cast<double>(req.outer_values.size() * req.inner_values.size() *
                                           std::max<std::size_t>(1, req.layer_values.size()));
  // refused before anything is computed or written
  check_map_budget(estimate_vsi_maps(req), o.force, "vsi-map");
  install_interrupt_handlers();  // SIGINT/SIGTERM: the staging folder is removed, exit 130/143
  io::StagedDir out(o.out);
  const auto t0 = std::chrono::steady_clock::now();
  const auto summaries = write_vsi_maps(out, req);
  throw_if_interrupted();
  std::vector<std::string> ours = {"vsi*.csv", "vsi*.png", "vsi*.npy", "status*.npy", "vsi*.h5"};
  for (const auto& t : m.task) ours.push_back(t.name + ".npy");
  remove_stale_outputs(o.out, out.folder(), ours);
  out.commit();
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto& X = m.task[static_cast<std::size_t>(req.outer)];
  const auto& Y = m.task[static_cast<std::size_t>(req.inner)];
  if (req.volume) {
    print_volume_summary(r, o.wrench, req, summaries);
  } else {
    fmt::print("VSI maps (1/(N*mm)) of {} ({}{}) for W = [{}] (N, N*mm) at o over ({}, {}), {} x {} poses per map:\n",
               m.name, r.origin, r.accelerator ? ", dedicated kernel" : "", o.wrench, X.name, Y.name,
               req.outer_values.size(), req.inner_values.size());
    fmt::print("  {:<16} {:>12} {:>12} {:>18} {:>6} {:>12} {:>9} {:>15} {:>6}\n", "map", "VSI min", "VSI max",
               fmt::format("max at {},{}", X.name, Y.name), "ok %", "unreachable", "singular", "ill-conditioned", "limit");
    for (const auto& s : summaries) {
      const std::string label = !s.csv.empty() ? s.csv
                                : req.layer >= 0 ? fmt::format("{}={}", m.task[static_cast<std::size_t>(req.layer)].name, z_label(s.layer))
                                                 : std::string("vsi");
      if (s.ok == 0) {  // no NaN: say what the poses were instead
        fmt::print("  {:<16} no ok pose: {} unreachable, {} singular, {} ill-conditioned, {} limit (of {})\n", label,
                   s.unreachable, s.singular, s.ill_conditioned, s.limit, s.total());
        continue;
      }
      fmt::print("  {:<16} {:>12} {:>12} {:>18} {:>6.1f} {:>12} {:>9} {:>15} {:>6}\n", label, fmt_num(s.vsi_min),
                 fmt_num(s.vsi_max), fmt::format("{:.4g},{:.4g}", s.outer_at_max, s.inner_at_max),
                 100.0 * static_cast<double>(s.ok) / static_cast<double>(s.total()), s.unreachable, s.singular,
                 s.ill_conditioned, s.limit);
    }
  }
  fmt::print("VSI min/max over the ok poses; ill-conditioned poses keep their VSI in the CSV, flagged by their status\n");
  fmt::print("wrote {} in {:.3f} s ({:.3g} poses/s end to end)\n", o.out, secs, poses / secs);
}

const Command reg([](CLI::App& app) {
  auto opt = std::make_shared<Options>();
  auto* sub = app.add_subcommand(
      "vsi-map", "VSI maps of a machine over two task coordinates (or a volume over three), the others fixed");
  add_machine_flags(sub, opt->machine, false);
  sub->add_option("--grid", opt->grid,
                  "NAME=FROM:TO:N (mm or deg), twice: the map's two task coordinates (three times: a volume, the "
                  "first the slowest axis); NAME=N or NAME alone: over the file's range of NAME, N (default 41) points");
  sub->add_option("--pose", opt->machine.pose, "the other task coordinates: name=value,... (mm and deg)");
  sub->add_flag("--strict-ranges", opt->machine.strict_ranges,
                "a --pose value or grid end outside the machine file's ranges is an error (exit 3), not a warning");
  add_upr_pru_map_flags(sub, opt->upr_pru);
  sub->add_option("--wrench", opt->wrench, "Fx,Fy,Fz,Mx,My,Mz at o: N and N*mm")->required();
  sub->add_option("--out", opt->out, "output folder")->required();
  sub->add_flag("--no-figures", opt->no_figures, "no PNG figures (the data files only)");
  sub->add_option("--format", opt->format,
                  "csv (default), npy, hdf5, or a list such as csv,npy: vsi.csv; vsi.npy + status.npy + one <axis>.npy "
                  "per coordinate; vsi.h5 (docs/cli.md, 'Output formats')");
  sub->add_flag("--force", opt->force,
                "run a grid estimated to take more than an hour (a grid needing more than 2 GB is always refused)");
  sub->callback([opt] { run(*opt); });
});

}  // namespace
}  // namespace pkm::cli
