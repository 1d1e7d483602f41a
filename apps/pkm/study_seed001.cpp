// pkm reproduce seed001: the machining benchmark of seed 001 (Cai, Zhang, Yao 2015, Fig. 5) in
// its three cases on the built-in 3PTT-2R, with a report comparing them and the magnitudes the
// shared note reports for an independent model of the same machine.
#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "machining_output.hpp"
#include "pkm/machines/registry.hpp"
#include "pkm/io/output.hpp"

namespace pkm::cli {
namespace {

namespace ptt = pkm::machines::ptt3_2r;

// Magnitudes of the independent model, nominal case (docs/machining.md, "The benchmark").
struct NoteRef {
  double screw_force_min_N = 116, screw_force_max_N = 527;
  double gravity_share_max_N = 560, cutting_share_max_N = 38;
  double coriolis_share_nominal = 0.03, coriolis_share_fast = 0.17;
  double coupling_max = 0.41;
};

struct CaseNumbers {
  double f_min, f_max, tc_min, tc_max, ta_min, ta_max;
  double grav_max, inert_max, cor_max, cut_max;  // screw rows, N
};

CaseNumbers numbers(const ptt::Summary& s) {
  CaseNumbers n;
  n.f_min = s.effort_min.head<3>().minCoeff();
  n.f_max = s.effort_max.head<3>().maxCoeff();
  n.tc_min = s.effort_min(3) * 1e-3;
  n.tc_max = s.effort_max(3) * 1e-3;
  n.ta_min = s.effort_min(4) * 1e-3;
  n.ta_max = s.effort_max(4) * 1e-3;
  n.grav_max = s.gravity_max_abs.head<3>().maxCoeff();
  n.inert_max = s.inertial_max_abs.head<3>().maxCoeff();
  n.cor_max = s.coriolis_max_abs.head<3>().maxCoeff();
  n.cut_max = s.cutting_max_abs.head<3>().maxCoeff();
  return n;
}

std::string g(double v, int digits = 4) {
  return fmt::format("{:.{}g}", v, digits);
}

// long-function: one table of the report, a row a line (row(label, value of a run)), then the
// comparison with the reference note; splitting it would scatter one table; left whole in issue
// 15, whose items 2-3 edit this file.
void run_study(const std::string& out_dir, const std::vector<std::string>& options) {
  for (const auto& o : options)
    if (!o.empty()) fmt::print(stderr, "pkm reproduce seed001: option '{}' has no effect on this study\n", o);
  // the built-in 3PTT-2R's format-1 description through the generic dynamics (the hand-written
  // model is the tests' independent reference)
  const mechanism::Machine machine = machines::resolve(ptt::kName).machine;
  io::StagedDir dir(out_dir);
  std::vector<MachiningRun> runs;
  nlohmann::json cases = nlohmann::json::object();
  for (const auto& name : machining::case_names()) {
    runs.push_back(run_machining(machine, ptt::kName, machining::named_case(name), true));
    stage_machining_outputs(dir, name + "/", runs.back());
    cases[name] = machining_summary_json(runs.back());
  }
  const NoteRef ref;
  std::string md;
  md += "# Seed 001 reproduced: machining simulation of the 3PTT-2R (Cai, Zhang, Yao 2015, Fig. 5)\n\n";
  md +=
      "Machine: the built-in `3ptt-2r` (geometry reading and masses of `docs/3ptt-2r.md`). Benchmark: even "
      "asphere z = 100 mm - sag(r) (1/c = 400 mm, k = -1.5, A4 = 2 m^-3, r <= 100 mm), Archimedean spiral with "
      "5 mm pitch from the pole to r = 100 mm, C rate limited near the pole, 1 s quintic ramp, 10 ms samples; "
      "cutting force 30 N (12 N against the feed, 27.5 N along the upward normal). Tool tip on the surface; "
      "platform from the head kinematics; inverse kinematics and rigid-body inverse dynamics at every sample. "
      "Reproduce with `pkm reproduce seed001 --out DIR` or one case with "
      "`pkm machining --machine 3ptt-2r --case nominal --out DIR`.\n\n";
  md += "## The three cases\n\n";
  md += "| quantity | nominal | fast | 3axis |\n|---|---|---|---|\n";
  auto row = [&](const std::string& label, auto f) {
    md += "| " + label;
    for (const auto& r : runs) md += " | " + f(r);
    md += " |\n";
  };
  row("feed (m/min), C-rate limit (rad/s), head", [](const MachiningRun& r) {
    return fmt::format("{:g}, {:g}, {}", r.mc.law.feed * 0.06, r.mc.law.c_rate_max,
                       r.mc.axes == machining::ToolAxes::five_axis ? "5-axis" : "3-axis");
  });
  row("duration (s), samples",
      [](const MachiningRun& r) { return fmt::format("{:.2f}, {}", r.summary.duration, r.summary.samples); });
  row("screw forces F1..F3 (N)", [](const MachiningRun& r) {
    const auto n = numbers(r.summary);
    return fmt::format("{:.1f} .. {:.1f}", n.f_min, n.f_max);
  });
  row("C torque T_C (N m)", [](const MachiningRun& r) {
    const auto n = numbers(r.summary);
    return fmt::format("{:.3f} .. {:.3f}", n.tc_min, n.tc_max);
  });
  row("A torque T_A (N m)", [](const MachiningRun& r) {
    const auto n = numbers(r.summary);
    return fmt::format("{:.3f} .. {:.3f}", n.ta_min, n.ta_max);
  });
  row("max gravity part, screws (N)",
      [](const MachiningRun& r) { return fmt::format("{:.1f}", numbers(r.summary).grav_max); });
  row("max inertial part M q'', screws (N)",
      [](const MachiningRun& r) { return fmt::format("{:.2f}", numbers(r.summary).inert_max); });
  row("max Coriolis part C q', screws (N)",
      [](const MachiningRun& r) { return fmt::format("{:.2f}", numbers(r.summary).cor_max); });
  row("max cutting part, screws (N)",
      [](const MachiningRun& r) { return fmt::format("{:.1f}", numbers(r.summary).cut_max); });
  row("share of non-gravity screw effort: inertial / Coriolis / cutting", [](const MachiningRun& r) {
    return fmt::format("{:.1f} % / {:.1f} % / {:.1f} %", 100 * r.summary.inertial_share, 100 * r.summary.coriolis_share,
                       100 * r.summary.cutting_share);
  });
  row("Coriolis share, peak over peak",
      [](const MachiningRun& r) { return fmt::format("{:.1f} %", 100 * r.summary.coriolis_share_peak); });
  row("max normalised coupling (pair)", [](const MachiningRun& r) {
    return fmt::format("{:.3f} ({}-{})", r.summary.coupling_max_offdiag, ptt::axis_name(r.summary.coupling_max_i),
                       ptt::axis_name(r.summary.coupling_max_j));
  });
  row("max coupling force on a screw (N)",
      [](const MachiningRun& r) { return fmt::format("{:.2f}", r.summary.cross_force_max_abs.head<3>().maxCoeff()); });
  row("peak actuator power (W)",
      [](const MachiningRun& r) { return fmt::format("{:.3f}", r.summary.peak_power * 1e-3); });
  row("power-balance residual, max / rms (W)", [](const MachiningRun& r) {
    return fmt::format("{:.2e} / {:.2e}", r.summary.residual_max_abs * 1e-3, r.summary.residual_rms * 1e-3);
  });
  row("residual / peak power", [](const MachiningRun& r) {
    return fmt::format("{:.1e}", r.summary.peak_power > 0 ? r.summary.residual_max_abs / r.summary.peak_power : 0.0);
  });
  md +=
      "\nShares: sum over time and the three screws of |part| over the sum of |tau - G|; the parts partly "
      "cancel (inertial against cutting), so the three shares can add up to more than 100 %. Coupling: "
      "|M_ij| / sqrt(M_ii M_jj) of the joint-space inertia in q = [s1 s2 s3 C A]; coupling force "
      "sum_(j != i) M_ij q''_j. Power balance: actuator power + tool-force power - d(T + U)/dt along the path, "
      "d/dt by three-point differences of the sampled energy (so the residual includes their O(dt^2) error).\n\n";

  const CaseNumbers nom = numbers(runs[0].summary);
  md += "## Against the independent model of the note (nominal case unless stated)\n\n";
  md += "| quantity | note | pkm | pkm / note |\n|---|---|---|---|\n";
  auto cmp = [&](const std::string& label, double note, double ours, int digits) {
    md += fmt::format("| {} | {} | {} | {:.3f} |\n", label, g(note, digits), g(ours, digits), ours / note);
  };
  cmp("screw force min (N)", ref.screw_force_min_N, nom.f_min, 4);
  cmp("screw force max (N)", ref.screw_force_max_N, nom.f_max, 4);
  cmp("gravity part max (N)", ref.gravity_share_max_N, nom.grav_max, 4);
  cmp("cutting part max (N)", ref.cutting_share_max_N, nom.cut_max, 3);
  cmp("Coriolis share of non-gravity effort", ref.coriolis_share_nominal, runs[0].summary.coriolis_share, 2);
  cmp("Coriolis share, fast case", ref.coriolis_share_fast, runs[1].summary.coriolis_share, 2);
  cmp("normalised coupling max", ref.coupling_max, runs[0].summary.coupling_max_offdiag, 3);
  // Does pkm's pair (path-summed share, peak-over-peak share) bracket the note's round number?
  auto bracket = [&](const MachiningRun& r, double note) {
    const double lo = std::min(r.summary.coriolis_share, r.summary.coriolis_share_peak);
    const double hi = std::max(r.summary.coriolis_share, r.summary.coriolis_share_peak);
    return fmt::format("{:.1f} % .. {:.1f} % {} the note's {:.0f} %", 100 * lo, 100 * hi,
                       lo <= note && note <= hi ? "brackets" : "does not bracket", 100 * note);
  };
  md += fmt::format("\nThe note gives the Coriolis share as a round number without its exact definition. pkm's "
                    "path-summed share and its peak-over-peak share: nominal {}; fast {}.\n\n",
                    bracket(runs[0], ref.coriolis_share_nominal), bracket(runs[1], ref.coriolis_share_fast));
  md += "## Figures (like the paper's Fig. 5)\n\n";
  const char* captions[6][2] = {{"surface_path.png", "surface with the tool path (Fig. 5a/b)"},
                                {"path_plan.png", "plan projection (Fig. 5c)"},
                                {"z_time.png", "z against time (Fig. 5d)"},
                                {"efforts.png", "actuator efforts against time"},
                                {"effort_split.png", "gravity / inertial / Coriolis / cutting parts of F1 and T_A"},
                                {"coupling.png", "inertia coupling against time"}};
  for (const auto& r : runs) {
    md += fmt::format("### {}\n\n", r.mc.name);
    for (const auto& c : captions) md += fmt::format("- [{}]({}/{}): {}\n", c[0], r.mc.name, c[0], c[1]);
    md += fmt::format("\n![efforts, {0}]({0}/efforts.png)\n\n", r.mc.name);
  }
  md +=
      "Per-sample data: `<case>/trajectory.csv` (columns in docs/machining.md); per-case numbers: "
      "`<case>/summary.json`; all numbers of this report: `seed001.json`.\n";

  nlohmann::json j;
  j["study"] = "seed001";
  j["machine"] = ptt::kName;
  j["cases"] = cases;
  j["note_reference_nominal"] = {{"screw_force_N", {ref.screw_force_min_N, ref.screw_force_max_N}},
                                 {"gravity_part_max_N", ref.gravity_share_max_N},
                                 {"cutting_part_max_N", ref.cutting_share_max_N},
                                 {"coriolis_share", ref.coriolis_share_nominal},
                                 {"coriolis_share_fast", ref.coriolis_share_fast},
                                 {"coupling_max_normalized", ref.coupling_max}};
  j["pkm_nominal"] = {{"screw_force_N", {nom.f_min, nom.f_max}},
                      {"gravity_part_max_N", nom.grav_max},
                      {"cutting_part_max_N", nom.cut_max},
                      {"coriolis_share", runs[0].summary.coriolis_share},
                      {"coriolis_share_fast", runs[1].summary.coriolis_share},
                      {"coupling_max_normalized", runs[0].summary.coupling_max_offdiag}};
  dir.write("report.md", md);
  dir.write("seed001.json", j.dump(2) + "\n");
  dir.commit();
  fmt::print("seed001: 3 machining cases, report {}/report.md\n", out_dir);
  fmt::print(
      "nominal: screw forces {:.1f} .. {:.1f} N (note 116..527), gravity part {:.1f} N (560), cutting part "
      "{:.1f} N (38), Coriolis share {:.1f} % (3 %), fast {:.1f} % (17 %), coupling {:.3f} (0.41)\n",
      nom.f_min, nom.f_max, nom.grav_max, nom.cut_max, 100 * runs[0].summary.coriolis_share,
      100 * runs[1].summary.coriolis_share, runs[0].summary.coupling_max_offdiag);
}

const StudyRegistrar reg(Study{"seed001", "3PTT-2R machining benchmark (Fig. 5): nominal, fast and 3axis cases",
                               run_study});

}  // namespace
}  // namespace pkm::cli
