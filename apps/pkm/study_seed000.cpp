// The seed-000 study: 2-UPR-PRU elastostatic stiffness (Table 3, eq. 23, Figs. 6 and 7).
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "common.hpp"
#include "pkm/core/units.hpp"
#include "pkm/machines/registry.hpp"
#include "study_seed000_fe.hpp"
#include "pkm/io/json.hpp"
#include "pkm/machines/upr_pru/limbs.hpp"
#include "pkm/machines/upr_pru/seed000.hpp"
#include "pkm/stiffness/assembly.hpp"
#include "vsi_maps.hpp"

namespace pkm::cli {
namespace {

namespace up = machines::upr_pru;

double rel(double a, double b) { return b == 0 ? (a == 0 ? 0.0 : INFINITY) : (a - b) / std::abs(b); }

std::string pct(double r) {
  if (!std::isfinite(r)) return "n/a";
  return fmt::format("{:+.3f} %", 100 * r);
}

// Significant digits the paper printed for v (the fewest that give back the stored value;
// trailing zeros of the print cannot be recovered, so they are not counted).
int printed_digits(double v) {
  for (int n = 1; n < 17; ++n)
    if (std::stod(fmt::format("{:.{}e}", v, n - 1)) == v) return n;
  return 17;
}

// pkm's value agrees with the printed one in every printed digit: rounded to as many
// significant digits, it is the printed number.
bool matches_printed(double pkm_value, double printed) {
  const int n = printed_digits(printed);
  return std::stod(fmt::format("{:.{}e}", pkm_value, n - 1)) == printed;
}

// Facts about a map that the paper states in words.
struct MapFacts {
  double max_vsi = 0, beta_max = 0, gamma_max = 0, median = 0, gamma_asymmetry = 0;
  double min_vsi = INFINITY, beta_min = 0, gamma_min = 0;  ///< the smallest reachable VSI and where (deg)
};

MapFacts facts(const workspace::Map2D& m) {
  MapFacts f;
  std::vector<double> ok;
  const std::size_t nc = m.inner.size();
  for (std::size_t k = 0; k < m.size(); ++k)
    if (m.status[k] == PoseStatus::ok) {
      ok.push_back(m.value[k]);
      if (m.value[k] > f.max_vsi) {
        f.max_vsi = m.value[k];
        f.beta_max = m.outer[k / nc] / units::deg;
        f.gamma_max = m.inner[k % nc] / units::deg;
      }
      if (m.value[k] < f.min_vsi) {
        f.min_vsi = m.value[k];
        f.beta_min = m.outer[k / nc] / units::deg;
        f.gamma_min = m.inner[k % nc] / units::deg;
      }
      // mirror cell (gamma -> -gamma) when the grid is symmetric
      const std::size_t j = k % nc, i = k / nc, jm = nc - 1 - j;
      if (std::abs(m.inner[jm] + m.inner[j]) < 1e-12 && m.status[i * nc + jm] == PoseStatus::ok)
        f.gamma_asymmetry = std::max(f.gamma_asymmetry, std::abs(m.value[k] - m.value[i * nc + jm]) / m.value[k]);
    }
  if (!ok.empty()) {
    std::nth_element(ok.begin(), ok.begin() + static_cast<long>(ok.size() / 2), ok.end());
    f.median = ok[ok.size() / 2];
  }
  return f;
}

std::string vec_row(const Vec6& v) {
  std::string s;
  for (int i = 0; i < 6; ++i) s += " | " + fmt_num(v(i));
  return s;
}

// What the Table 3 section tells the later ones: the worst relative errors against the paper's
// theory (cases 1-2, case 3) and the sentence on the printed digits.
struct Table3Result {
  double worst12 = 0, worst3 = 0;
  std::string digits_sentence;
};

// Table 3: the deformation of o in the paper's three cases, pkm against the paper's theory and
// ANSYS rows (and cases 1-2 against every printed digit).
Table3Result reproduce_table3(const up::Model& model, std::string& md, nlohmann::json& J) {
  Table3Result res;
  md += "## Table 3: deformation of o\n\n";
  md += "| case | row | dx (mm) | dy (mm) | dz (mm) | rx (rad) | ry (rad) | rz (rad) |\n|---|---|---|---|---|---|---|---|\n";
  nlohmann::json jt = nlohmann::json::array();
  double& worst12 = res.worst12;
  double& worst3 = res.worst3;
  // cases 1-2 against the printed digits: non-zero entries that match every printed digit,
  // and the largest printed-zero entry relative to its row's largest entry
  int digits_match = 0, digits_total = 0;
  double zero_worst12 = 0;
  for (const auto& c : up::seed000::cases()) {
    const auto k = up::inverse_kinematics_checked(model, c.pose);
    const auto r = stiffness::evaluate(up::limbs(model, k), k.o, c.wrench);
    Vec6 e_th, e_an;
    for (int i = 0; i < 6; ++i) {
      // printed zeros: compare against the largest printed translation/rotation of the row
      e_th(i) = c.theory(i) == 0 ? std::abs(r.D_o(i)) / c.theory.segment(i < 3 ? 0 : 3, 3).cwiseAbs().maxCoeff()
                                 : rel(r.D_o(i), c.theory(i));
      e_an(i) = rel(r.D_o(i), c.ansys(i));
      if (c.number < 3) {
        worst12 = std::max(worst12, std::abs(e_th(i)));
        if (c.theory(i) == 0) {
          zero_worst12 = std::max(zero_worst12, std::abs(e_th(i)));
        } else {
          ++digits_total;
          if (matches_printed(r.D_o(i), c.theory(i))) ++digits_match;
        }
      } else {
        worst3 = std::max(worst3, std::abs(e_th(i)));
      }
    }
    md += fmt::format("| {} | paper theory{} |\n", c.number, vec_row(c.theory));
    md += fmt::format("| {} | paper ANSYS{} |\n", c.number, vec_row(c.ansys));
    md += fmt::format("| {} | **pkm**{} |\n", c.number, vec_row(r.D_o));
    std::string et, ea;
    for (int i = 0; i < 6; ++i) {
      et += " | " + (c.theory(i) == 0 ? fmt::format("{:.1e} (abs)", e_th(i)) : pct(e_th(i)));
      ea += " | " + (std::abs(c.ansys(i)) < 1e-15 ? std::string("(~0)") : pct(e_an(i)));
    }
    md += fmt::format("| {} | pkm vs theory{} |\n", c.number, et);
    md += fmt::format("| {} | pkm vs ANSYS{} |\n", c.number, ea);
    jt.push_back({{"case", c.number},
                  {"pose", {{"beta_deg", c.pose.beta / units::deg}, {"gamma_deg", c.pose.gamma / units::deg}, {"z_mm", c.pose.z}}},
                  {"wrench", io::to_json_vector(c.wrench)},
                  {"paper_theory", io::to_json_vector(c.theory)},
                  {"paper_ansys", io::to_json_vector(c.ansys)},
                  {"pkm", io::to_json_vector(r.D_o)},
                  {"rel_error_vs_theory", io::to_json_vector(e_th)},
                  {"rel_error_vs_ansys", io::to_json_vector(e_an)},
                  {"vsi", r.vsi}});
  }
  J["table3"] = jt;
  md += fmt::format("\nWorst relative error against the paper's theory: cases 1-2 {:.4f} %, case 3 {:.4f} %.\n\n",
                    100 * worst12, 100 * worst3);
  res.digits_sentence =
      digits_match == digits_total
          ? fmt::format("cases 1 and 2 match every printed digit ({} non-zero entries; the printed zeros are at most "
                        "{:.1e} of their row's largest entry)",
                        digits_total, zero_worst12)
          : fmt::format("cases 1 and 2: {} of {} non-zero entries match every printed digit, worst relative "
                        "difference {:.4f} %",
                        digits_match, digits_total, 100 * worst12);
  md += "Cases 1 and 2 to the printed digits: " + res.digits_sentence + ".\n\n";
  J["table3_cases12_printed_digits"] = {{"entries", digits_total},
                                        {"matching", digits_match},
                                        {"printed_zero_max_rel", zero_worst12}};

  return res;
}

// The finite-element check (CalculiX, issue 4) of the three cases: beam model, and the solid
// model with --solid; decks and solver output under fe/.
void reproduce_fe_check(const up::Model& model, io::StagedDir& out, bool with_solid, std::string& md,
                        nlohmann::json& J) {
  fmt::print(stderr, "seed000: finite-element check of the three cases with CalculiX ({})...\n",
             with_solid ? "beam and solid models" : "beam model");
  const auto fe_rows = seed000_table3_rows(model, out.path("fe"), with_solid);
  md += "## Finite-element check (CalculiX)\n\nThe same three cases solved by `ccx` (`pkm fe-check`): limbs as "
        "Timoshenko beams (each span a pair of ccx U1 Euler-Bernoulli elements, one per principal plane, with shear "
        "and torsion springs between the halves: the analytic model's section assumptions) or as solid rods meshed with gmsh, "
        "platforms rigid, every joint a kinematic coupling freeing exactly its rotations. Decks, meshes and solver "
        "output are in `fe/`. Relative differences are against the pkm analytic model.\n\n";
  md += "| case | FE model | dx (mm) | dy (mm) | dz (mm) | rx (rad) | ry (rad) | rz (rad) | worst D vs analytic | worst C "
        "entry vs analytic | nodes | solver (s) | constraint residual |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  nlohmann::json jfe = nlohmann::json::array();
  for (const auto& r : fe_rows) {
    md += fmt::format("| {} | {}{} | {:.3f} % | {:.3f} % | {} | {:.2f} | {:.1e} |\n", r.case_id, r.model, vec_row(r.D_fe),
                      100 * r.D_rel.cwiseAbs().maxCoeff(), 100 * r.max_C_rel, r.nodes, r.solver_seconds,
                      r.constraint_residual);
    jfe.push_back({{"case", r.case_id},
                   {"model", r.model},
                   {"deformation_fe", io::to_json_vector(r.D_fe)},
                   {"deformation_analytic", io::to_json_vector(r.D_analytic)},
                   {"rel_error_deformation", io::to_json_vector(r.D_rel)},
                   {"compliance_fe", io::to_json(r.C_fe)},
                   {"max_rel_error_compliance", r.max_C_rel},
                   {"nodes", r.nodes},
                   {"elements", r.elements},
                   {"solver_seconds", r.solver_seconds},
                   {"constraint_residual", r.constraint_residual}});
  }
  md += with_solid ? "\n" : "\nThe solid model runs with `pkm reproduce seed000 --solid` (minutes).\n\n";
  J["finite_element"] = jfe;
}

// Eq. 23 (and 24): the case-3 compliance at o against the paper's theory and ANSYS matrices,
// and the paper's eq. 23 against its own Table 3. Returns the worst relative entry against eq. 23.
double reproduce_eq23(const up::Model& model, const std::string& digits_sentence, std::string& md, nlohmann::json& J) {
  const auto c3 = up::seed000::cases()[2];
  const auto k3 = up::inverse_kinematics_checked(model, c3.pose);
  const auto r3 = stiffness::evaluate(up::limbs(model, k3), k3.o, c3.wrench);
  const Mat6 C23 = up::seed000::eq23_compliance(), C24 = up::seed000::eq24_compliance();
  Mat6 E23, E24;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      E23(i, j) = rel(r3.C_o(i, j), C23(i, j));
      E24(i, j) = rel(r3.C_o(i, j), C24(i, j));
    }
  md += "## Eq. 23: case-3 compliance at o\n\npkm (mm/N, 1/N, rad/(N*mm)):\n\n";
  auto mat_md = [&](const Mat6& M, bool percent) {
    std::string s = "| | x | y | z | rx | ry | rz |\n|---|---|---|---|---|---|---|\n";
    const char* n[6] = {"x", "y", "z", "rx", "ry", "rz"};
    for (int i = 0; i < 6; ++i) {
      s += fmt::format("| {} ", n[i]);
      for (int j = 0; j < 6; ++j) s += "| " + (percent ? fmt::format("{:+.2f}", 100 * M(i, j)) : fmt_num(M(i, j))) + " ";
      s += "|\n";
    }
    return s + "\n";
  };
  md += mat_md(r3.C_o, false);
  md += "Relative difference from eq. 23 (paper theory), %:\n\n" + mat_md(E23, true);
  md += "Relative difference from eq. 24 (paper ANSYS), %:\n\n" + mat_md(E24, true);
  md += fmt::format("Worst entry: {:.3f} % against eq. 23, {:.3f} % against eq. 24. The case-3 gap to the paper's "
                    "theory is unexplained by the paper's equations (seed-000 note 6); {}.\n\n",
                    100 * E23.cwiseAbs().maxCoeff(), 100 * E24.cwiseAbs().maxCoeff(), digits_sentence);
  // the paper's own data: eq. 23 times the case-3 wrench against Table 3's case-3 row (dz with
  // the exponent read as e-4)
  const Vec6 D23 = C23 * c3.wrench;
  double eq23_vs_table3 = 0;
  for (int i = 0; i < 6; ++i) eq23_vs_table3 = std::max(eq23_vs_table3, std::abs(rel(D23(i), c3.theory(i))));
  md += fmt::format("The paper's eq. 23 times the case-3 wrench gives its Table 3 case-3 row within {:.3f} % in every "
                    "entry with dz read as {} mm (dz = {} mm from eq. 23).\n\n",
                    100 * eq23_vs_table3, fmt_num(c3.theory(2)), fmt_num(D23(2)));
  J["eq23_times_wrench_vs_table3_case3_max_rel"] = eq23_vs_table3;
  J["eq23"] = {{"pkm", io::to_json(r3.C_o)},
               {"paper_theory", io::to_json(C23)},
               {"paper_ansys", io::to_json(C24)},
               {"rel_error_vs_eq23", io::to_json(E23)},
               {"rel_error_vs_eq24", io::to_json(E24)},
               {"max_abs_rel_error_vs_eq23", E23.cwiseAbs().maxCoeff()}};

  return E23.cwiseAbs().maxCoeff();
}

// The VSI maps of Figs. 6 and 7 (201 x 201 poses at three heights, each wrench): figures, CSV
// files and the facts of each map. Returns the facts per figure and height (results.json's
// "vsi_maps").
nlohmann::json reproduce_vsi_maps(io::StagedDir& out, std::string& md) {
  md += "## VSI maps (Figs. 6 and 7)\n\nkappa = 1/(W^T K^-1 W) in 1/(N*mm) over beta, gamma in [-40, 40] deg "
        "(201 x 201 poses, 0.4 deg steps) at z_o = 300, 350, 400 mm; colour on a log scale.\n\n";
  struct Fig {
    const char* name;
    const char* title;
    Vec6 W;
  };
  Vec6 Wz, W1;
  Wz << 0, 0, 1, 0, 0, 0;
  W1 << 1, 1, 1, 1000, 1000, 1000;
  const Fig figs[2] = {{"fig6_fz", "W = [0 0 1 0 0 0]", Wz}, {"fig7_ones", "W = [1 1 1 1 1 1] (N, N m)", W1}};
  nlohmann::json jm = nlohmann::json::object();
  const auto machine = machines::resolve(up::kName);  // built-in: the generic description + the map kernel
  for (const auto& f : figs) {
    VsiMapRequest req;
    req.machine = &machine;
    req.wrench = f.W;
    req.outer = machine.machine.task_index("beta");
    req.inner = machine.machine.task_index("gamma");
    req.layer = machine.machine.task_index("z");
    req.layer_values = {300, 350, 400};
    req.task.assign(machine.machine.task.size(), 0.0);
    for (int i = 0; i <= 200; ++i) {
      req.outer_values.push_back((-40 + 0.4 * i) * units::deg);
      req.inner_values.push_back((-40 + 0.4 * i) * units::deg);
    }
    req.prefix = f.name;
    std::vector<workspace::Map2D> maps;
    const auto sums = write_vsi_maps(out, req, &maps);
    md += fmt::format("### {}\n\n![{}]({}_all.png)\n\n", f.title, f.name, f.name);
    md += "| z_o (mm) | VSI max | at beta, gamma (deg) | median | min | gamma-asymmetry | unreachable | singular | CSV |\n"
          "|---|---|---|---|---|---|---|---|---|\n";
    nlohmann::json jz = nlohmann::json::array();
    for (std::size_t i = 0; i < sums.size(); ++i) {
      const auto fa = facts(maps[i]);
      const auto& s = sums[i];
      const std::string csv = s.csv;
      md += fmt::format("| {} | {} | {:.1f}, {:.1f} | {} | {} | {:.2e} | {} | {} | [{}]({}) |\n", z_label(s.layer),
                        fmt_num(s.vsi_max), fa.beta_max, fa.gamma_max, fmt_num(fa.median), fmt_num(s.vsi_min),
                        fa.gamma_asymmetry, s.unreachable, s.singular, csv, csv);
      jz.push_back({{"z_mm", s.layer},
                    {"vsi_max", s.vsi_max},
                    {"beta_deg_at_max", fa.beta_max},
                    {"gamma_deg_at_max", fa.gamma_max},
                    {"beta_deg_at_min", fa.beta_min},
                    {"gamma_deg_at_min", fa.gamma_min},
                    {"vsi_median", fa.median},
                    {"vsi_min", s.vsi_min},
                    {"gamma_asymmetry_max_rel", fa.gamma_asymmetry},
                    {"unreachable", s.unreachable},
                    {"singular", s.singular},
                    {"csv", csv}});
    }
    jm[f.name] = jz;
    md += "\n";
  }
  return jm;
}

// The paper's statements (Sec. 3), checked against the maps just computed (`jm`, as
// reproduce_vsi_maps returns it). Each line: the paper's claim, what the maps give, and whether
// they agree (computed).
void check_paper_statements(const nlohmann::json& jm, std::string& md) {
  auto at = [&](const char* fig, std::size_t z, const char* key) { return jm[fig][z][key].get<double>(); };
  auto verdict = [](bool ok) { return ok ? "agrees" : "does not agree"; };
  auto trend = [&](const char* fig, const char* key) {
    const double a = at(fig, 0, key), c = at(fig, 2, key);
    return fmt::format("{} from {} at 300 mm to {} at 400 mm", c > a ? "rises" : "falls", fmt_num(a), fmt_num(c));
  };
  auto rises = [&](const char* fig, const char* key) { return at(fig, 2, key) > at(fig, 0, key); };
  // mirror cells of a map computed twice agree to round-off; 1e-9 is far above it
  constexpr double kSymmetric = 1e-9;
  double asym6 = 0;
  bool gamma0_6 = true;
  for (std::size_t z = 0; z < 3; ++z) {
    asym6 = std::max(asym6, at("fig6_fz", z, "gamma_asymmetry_max_rel"));
    gamma0_6 = gamma0_6 && std::abs(at("fig6_fz", z, "gamma_deg_at_max")) < 1e-9;
  }
  const double asym7 = at("fig7_ones", 0, "gamma_asymmetry_max_rel");
  const double b7 = at("fig7_ones", 0, "beta_deg_at_max"), g7 = at("fig7_ones", 0, "gamma_deg_at_max");
  md += "### The paper's statements against these maps\n\n";
  md += fmt::format("- Fig. 6 (W = Fz) symmetric about gamma = 0: largest relative asymmetry over the three heights "
                    "{:.1e}: {}.\n",
                    asym6, verdict(asym6 < kSymmetric));
  md += fmt::format("- Fig. 6 best along gamma = 0: the maximum lies at gamma = {:.1f}, {:.1f}, {:.1f} deg (beta = {:.1f}, "
                    "{:.1f}, {:.1f} deg) at the three heights: {}.\n",
                    at("fig6_fz", 0, "gamma_deg_at_max"), at("fig6_fz", 1, "gamma_deg_at_max"),
                    at("fig6_fz", 2, "gamma_deg_at_max"), at("fig6_fz", 0, "beta_deg_at_max"),
                    at("fig6_fz", 1, "beta_deg_at_max"), at("fig6_fz", 2, "beta_deg_at_max"), verdict(gamma0_6));
  md += fmt::format("- Fig. 6 stiffer with height: the median VSI {}: {}.\n", trend("fig6_fz", "vsi_median"),
                    verdict(rises("fig6_fz", "vsi_median")));
  md += fmt::format("- Fig. 7 (W = ones) not symmetric: largest relative asymmetry at z_o = 300 mm {:.2g}: {}.\n", asym7,
                    verdict(asym7 > kSymmetric));
  md += fmt::format("- Fig. 7 softer with height: the maximum VSI {}; the median {}: {}.\n", trend("fig7_ones", "vsi_max"),
                    trend("fig7_ones", "vsi_median"),
                    !rises("fig7_ones", "vsi_max") && !rises("fig7_ones", "vsi_median")
                        ? "agrees"
                        : (!rises("fig7_ones", "vsi_max") || !rises("fig7_ones", "vsi_median") ? "agrees in part"
                                                                                                 : "does not agree"));
  md += fmt::format("- Fig. 7 best near beta 25..35 deg, gamma -40..-20 deg at z_o = 300 mm: maximum at beta = {:.1f}, "
                    "gamma = {:.1f} deg: {}.\n",
                    b7, g7, verdict(b7 >= 25 && b7 <= 35 && g7 >= -40 && g7 <= -20));
  const double decades6 = std::log10(at("fig6_fz", 2, "vsi_max") / at("fig6_fz", 2, "vsi_min"));
  md += fmt::format("- The index spans {:.1f} decades in the Fz map at z_o = 400 mm: from {} down to {} at beta = {:.1f}, "
                    "gamma = {:.1f} deg (the PRU link's reach limit lies toward |beta| = 40 deg, seed-000 notes 8-9).\n\n",
                    decades6, fmt_num(at("fig6_fz", 2, "vsi_max")), fmt_num(at("fig6_fz", 2, "vsi_min")),
                    at("fig6_fz", 2, "beta_deg_at_min"), at("fig6_fz", 2, "gamma_deg_at_min"));
}

void run_seed000(const std::string& out_dir, const std::vector<std::string>& options) {
  const auto t0 = std::chrono::steady_clock::now();
  io::StagedDir out(out_dir);
  const up::Model model = up::Model::table1();
  nlohmann::json J;
  J["source"] = "seed 000: Rao, Xu, Chen, Elastostatic stiffness modeling and performance analysis of 2-UPR-PRU parallel "
                "manipulator, Trans. CSAM 52(11), 2021";
  J["units"] = {{"deformation", "[dx dy dz] mm, [rx ry rz] rad, at the platform origin o, fixed frame O-xyz"},
                {"compliance", "6x6 at o: mm/N, 1/N, rad/(N*mm)"},
                {"vsi", "1/(N*mm)"},
                {"wrench", "[Fx Fy Fz] N, [Mx My Mz] N*mm at o"}};
  std::string md;
  md += "# Seed 000 reproduced: elastostatic stiffness of the 2-UPR-PRU\n\n";
  md += "Model: screw theory + strain energy (seed 000, eqs. 4-22), Table 1 parameters (l1 = 135, l2 = 400, l3 = 172.5, "
        "l = 550 mm; solid rods d = 100 mm; E = 210 GPa, G = 80 GPa; shear area = A). Units: mm, N, N*mm, rad; the "
        "paper's 1 N*m moments are 1000 N*mm. The PRU constraint force acts along y through A3 (seed-000 note 4); "
        "Table 3 prints the case-3 dz exponent as e-3; it is read as e-4, as eq. 23 gives (checked below).\n\n";

  const Table3Result t3 = reproduce_table3(model, md, J);
  const bool with_solid = std::find(options.begin(), options.end(), "solid") != options.end();
  reproduce_fe_check(model, out, with_solid, md, J);
  const double eq23_worst = reproduce_eq23(model, t3.digits_sentence, md, J);
  J["vsi_maps"] = reproduce_vsi_maps(out, md);
  check_paper_statements(J["vsi_maps"], md);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  md += fmt::format("Generated by `pkm reproduce seed000` in {:.1f} s. Numbers: `results.json`.\n", secs);
  out.write("report.md", md);
  out.write("results.json", J.dump(2) + "\n");
  out.commit();
  fmt::print("seed000: wrote {} (report.md, results.json, {} figures) in {:.1f} s; Table 3 worst error cases 1-2 "
             "{:.4f} %, case 3 {:.3f} %; eq. 23 worst entry {:.3f} %\n",
             out_dir, 8, secs, 100 * t3.worst12, 100 * t3.worst3, 100 * eq23_worst);
}


const StudyRegistrar reg({"seed000", "2-UPR-PRU elastostatic stiffness: Table 3, eq. 23, VSI maps (Figs. 6, 7)",
                          run_seed000});

}  // namespace
}  // namespace pkm::cli
