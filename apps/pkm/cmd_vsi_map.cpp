// pkm vsi-map: maps of the virtual-work stiffness index over (beta, gamma) at given heights.
#include <fmt/format.h>

#include <chrono>
#include <set>

#include "command.hpp"
#include "common.hpp"
#include "pkm/core/units.hpp"
#include "pkm/io/machine_file.hpp"
#include "vsi_maps.hpp"

namespace pkm::cli {
namespace {

struct Options {
  std::string machine = "2upr-pru";
  std::string z, beta, gamma, wrench, out;
  bool no_figures = false;
};

void run(const Options& o) {
  VsiMapRequest req;
  req.model = io::resolve_upr_pru(o.machine);
  req.z_mm = parse_list("--z", o.z);
  std::set<double> seen;
  for (double z : req.z_mm) {
    if (!(z > 0)) throw InvalidInput(fmt::format("--z: heights must be positive (o below the base, z down), got {}", z));
    if (!seen.insert(z).second) throw InvalidInput(fmt::format("--z: height {} is given twice", z));
  }
  for (double b : parse_range("--beta", o.beta)) {
    if (!(std::abs(b) < 90)) throw InvalidInput(fmt::format("--beta: angles must be inside (-90, 90) deg, got {}", b));
    req.beta.push_back(b * units::deg);
  }
  for (double g : parse_range("--gamma", o.gamma)) {
    if (!(std::abs(g) < 90)) throw InvalidInput(fmt::format("--gamma: angles must be inside (-90, 90) deg, got {}", g));
    req.gamma.push_back(g * units::deg);
  }
  if (req.beta.size() < 2 || req.gamma.size() < 2)
    throw InvalidInput("--beta and --gamma need N >= 2 (a map needs at least 2 x 2 poses)");
  req.wrench = parse_wrench("--wrench", o.wrench);
  req.figures = !o.no_figures;
  io::StagedDir out(o.out);
  const auto t0 = std::chrono::steady_clock::now();
  const auto summaries = write_vsi_maps(out, req);
  out.commit();
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double poses = static_cast<double>(req.beta.size() * req.gamma.size() * req.z_mm.size());
  fmt::print("VSI maps (1/(N*mm)) of {} for W = [{}] (N, N*mm) at o, {} x {} poses per height:\n", o.machine,
             o.wrench, req.beta.size(), req.gamma.size());
  fmt::print("  {:>8} {:>12} {:>12} {:>14} {:>6} {:>12} {:>9}\n", "z (mm)", "VSI min", "VSI max", "at beta,gamma",
             "ok %", "unreachable", "singular");
  for (const auto& s : summaries)
    fmt::print("  {:>8} {:>12} {:>12} {:>14} {:>6.1f} {:>12} {:>9}\n", z_label(s.z), fmt_num(s.vsi_min),
               fmt_num(s.vsi_max), fmt::format("{:.3g},{:.3g}", s.beta_at_max, s.gamma_at_max),
               100.0 * static_cast<double>(s.ok) / static_cast<double>(s.ok + s.unreachable + s.singular), s.unreachable,
               s.singular);
  fmt::print("wrote {} in {:.3f} s ({:.3g} poses/s end to end)\n", o.out, secs, poses / secs);
}

const Command reg([](CLI::App& app) {
  auto opt = std::make_shared<Options>();
  auto* sub = app.add_subcommand("vsi-map", "VSI maps of a 2-UPR-PRU over beta x gamma at given heights (seed 000, Figs. 6-7)");
  sub->add_option("--machine", opt->machine, "built-in name '2upr-pru' or a machine file (YAML)")->capture_default_str();
  sub->add_option("--z", opt->z, "heights z_o, mm, comma-separated (e.g. 300,350,400)")->required();
  sub->add_option("--beta", opt->beta, "beta grid FROM:TO:N, deg (e.g. -40:40:81)")->required();
  sub->add_option("--gamma", opt->gamma, "gamma grid FROM:TO:N, deg")->required();
  sub->add_option("--wrench", opt->wrench, "Fx,Fy,Fz,Mx,My,Mz at o: N and N*mm")->required();
  sub->add_option("--out", opt->out, "output folder")->required();
  sub->add_flag("--no-figures", opt->no_figures, "CSV only");
  sub->callback([opt] { run(*opt); });
});

}  // namespace
}  // namespace pkm::cli
