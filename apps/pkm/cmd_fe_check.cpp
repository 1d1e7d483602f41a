// pkm fe-check: an independent finite-element check (CalculiX) of the stiffness at one pose.
#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <vector>

#include "command.hpp"
#include "common.hpp"
#include "machine_args.hpp"
#include "pkm/core/units.hpp"
#include "pkm/fe/check.hpp"
#include "pkm/io/json.hpp"
#include "pkm/io/output.hpp"
#include "pkm/mechanism/chain.hpp"
#include "pkm/mechanism/limbs.hpp"
#include "upr_pru_aliases.hpp"

namespace pkm::cli {
namespace {

/// A failed solve's message names its log inside the staging folder, which goes with the error
/// (nothing is left in --out): quote the end of each such log instead of its soon-deleted path.
std::string without_staged_paths(std::string msg, const std::filesystem::path& staging) {
  const std::string tag = " (see ";
  for (std::size_t at = msg.find(tag); at != std::string::npos; at = msg.find(tag, at + 1)) {
    const std::size_t end = msg.find(')', at);
    if (end == std::string::npos) break;
    const std::filesystem::path p = msg.substr(at + tag.size(), end - at - tag.size());
    std::error_code ec;
    const auto rel = std::filesystem::relative(p, staging, ec);
    if (ec || rel.empty() || rel.native().rfind("..", 0) == 0) continue;
    std::ifstream f(p);
    std::vector<std::string> lines;
    for (std::string line; std::getline(f, line);)
      if (line.find_first_not_of(" \t\r") != std::string::npos) lines.push_back(line);
    std::string tail = fmt::format("; the last lines of {}:", rel.filename().string());
    for (std::size_t k = lines.size() > 6 ? lines.size() - 6 : 0; k < lines.size(); ++k) tail += "\n    " + lines[k];
    if (lines.empty()) tail = fmt::format("; {} is empty", rel.filename().string());
    msg.replace(at, end + 1 - at, tail);
  }
  // the deck's path too: its name only
  for (const std::string& dir : {staging.string() + "/./", staging.string() + "/"})
    for (std::size_t at = msg.find(dir); at != std::string::npos; at = msg.find(dir, at)) msg.erase(at, dir.size());
  return msg + "\n  (a failed solve leaves nothing in --out; the deck is written again by the same command)";
}

struct Options {
  MachineArgs machine;
  std::string wrench;
  std::string model = "beam", mesh = "medium", coupling = "distributing";
  std::string out;
  std::string ccx, gmsh;
  std::string tolerance;  ///< empty: fe::default_tolerance of the model
  int threads = 0;
  bool json = false;
};

nlohmann::json side(const Mat6& C, const Vec6& D) {
  return {{"compliance", io::to_json(C)}, {"deformation", io::to_json_vector(D)}};
}

/// The check's JSON (`--json`): the pose, both sides, the errors, the verdict and the analytic
/// side's conditioning.
nlohmann::json check_json(const mechanism::Machine& m, const std::string& origin, const mechanism::PoseData& d,
                          const Vec3& o_B, const Vec6& W, const fe::Options& fo, const fe::Comparison& c, double tol,
                          const ConditioningNote& note, const std::string& out) {
  const fe::WorstEntry worst = fe::worst_entry(c);
  const bool agrees = worst.scaled <= tol;
  nlohmann::json j;
  j["machine"] = m.name;
  j["origin"] = origin;
  j["pose"] = io::pose_json(m, d);
  j["actuators"] = io::actuators_json(m, d);
  j["point_mm"] = {o_B.x(), o_B.y(), o_B.z()};
  j["wrench_at_o"] = io::to_json_vector(W);
  j["model"] = fe::to_string(fo.model);
  if (fo.model == fe::ModelKind::solid) {
    j["mesh"] = fe::to_string(fo.mesh);
    j["coupling"] = fe::to_string(fo.coupling);
  }
  j["fe"] = side(c.fe.C_o, c.fe.D_o);
  j["analytic"] = side(c.analytic.C_o, c.analytic.D_o);
  j["relative_error"] = side(c.C_rel, c.D_rel);
  j["max_relative_error"] = {{"compliance", c.max_C_rel}, {"deformation", c.max_D_rel}};
  j["tolerance"] = tol;
  j["scaled_error"] = io::to_json(c.C_scaled);
  j["worst_entry"] = {{"name", worst.name()},
                      {"fe", worst.fe},
                      {"analytic", worst.analytic},
                      {"scaled_error", worst.scaled},
                      {"relative_error", worst.relative}};
  j["agrees"] = agrees;
  j["status"] = to_string(note.status);
  if (note.status != PoseStatus::ok) j["status_reason"] = note.reason;
  j["nodes"] = c.fe.nodes;
  j["elements"] = c.fe.elements;
  j["equations"] = c.fe.equations;
  j["solver_seconds"] = c.fe.solver_seconds;
  j["mesh_seconds"] = c.fe.mesh_seconds;
  j["constraint_residual"] = c.fe.constraint_residual;
  j["out_dir"] = out;
  j["units"] = {{"compliance", "at o, rows/cols x y z rx ry rz: mm/N, 1/N, rad/(N*mm)"},
                {"deformation", "dx dy dz (mm), rx ry rz (rad)"},
                {"wrench_at_o", "N, N*mm"},
                {"relative_error", "|fe - analytic| / |analytic| (zero entries: against their row/column scale)"},
                {"scaled_error", "|fe_ij - analytic_ij| / sqrt(analytic_ii analytic_jj): the verdict's measure"}};
  return j;
}

void run(const Options& o) {
  const auto resolved = resolve_machine(o.machine);
  const auto& m = resolved.machine;
  const auto task = task_values(m, o.machine);
  const Vec6 W = parse_wrench("--wrench", o.wrench);
  fe::Options fo;
  fo.model = fe::parse_model(o.model);
  fo.mesh = fe::parse_mesh(o.mesh);
  fo.coupling = fe::parse_coupling(o.coupling);
  fo.ccx.executable = o.ccx;
  require(o.threads >= 0, fmt::format("--threads: expected a count >= 0, got {}", o.threads));
  fo.ccx.threads = o.threads;
  fo.gmsh = o.gmsh;
  require(!o.out.empty(), "--out: give the folder for the deck, the mesh and the CalculiX output");
  const double tol = o.tolerance.empty() ? fe::default_tolerance(fo.model) : parse_list("--tolerance", o.tolerance, 1)[0];
  require(tol > 0, fmt::format("--tolerance: expected a relative error > 0, got {}", o.tolerance));
  const auto d = solve_pose_checked(m, task);
  const auto limbs = mechanism::stiffness_limbs(m, d);
  const Vec3 o_B = mechanism::reference_point(m, d);
  fe::find_ccx(fo.ccx);  // exit 2 before anything is written when ccx is missing
  io::StagedDir staged(o.out);
  const auto c = [&] {
    try {
      return fe::compare(limbs, o_B, W, fo, staged.path("."));
    } catch (const ToolError& e) {
      throw ToolError(e.exit_code(), without_staged_paths(e.what(), staged.folder()));
    } catch (const PoseError& e) {  // (a singular pose: before any file is written) name the pose
      throw PoseError(e.status(), fmt::format("{}: pose {}: {}", m.name, describe_task(m, task), e.what()));
    }
  }();
  staged.commit();
  // the analytic side's conditioning (compare() evaluated it), warned of as `pkm stiffness` does
  const ConditioningNote note = warn_conditioning(m, task, c.analytic);
  const fe::WorstEntry worst = fe::worst_entry(c);
  const bool agrees = worst.scaled <= tol;

  if (o.json) {
    const nlohmann::json j = check_json(m, resolved.origin, d, o_B, W, fo, c, tol, note, o.out);
    std::cout << j.dump(2) << "\n";
    std::cout.flush();
    fe::require_agreement(c, tol);  // exit 4 after the results
    return;
  }
  fmt::print("Finite-element check (CalculiX, {} model{}) of {} at {}\n",
             fe::to_string(fo.model),
             fo.model == fe::ModelKind::solid
                 ? fmt::format(", {} mesh, {} end faces", fe::to_string(fo.mesh), fe::to_string(fo.coupling))
                 : "",
             m.name, describe_task(m, task));
  fmt::print("{} nodes, {} elements, {} constraint equations; ccx {:.2f} s{}; worst constraint residual {:.2g}\n",
             c.fe.nodes, c.fe.elements, c.fe.equations, c.fe.solver_seconds,
             fo.model == fe::ModelKind::solid ? fmt::format(", gmsh {:.2f} s", c.fe.mesh_seconds) : "",
             c.fe.constraint_residual);
  fmt::print("deck, mesh and ccx output in {}\n", o.out);
  fmt::print("status: {}{}\n\n", to_string(note.status),
             note.status == PoseStatus::ok ? "" : " (" + note.reason + "; the linear model needs care here)");
  print_matrix("FE compliance at o (rows/cols x y z rx ry rz; mm/N, 1/N, rad/(N*mm)):", c.fe.C_o);
  print_matrix("analytic compliance at o:", c.analytic.C_o);
  print_matrix("relative error (%):", 100.0 * c.C_rel);
  const char* names[6] = {"dx (mm)", "dy (mm)", "dz (mm)", "rx (rad)", "ry (rad)", "rz (rad)"};
  fmt::print("\ndeformation at o under W = [{}] (N, N*mm):\n", fmt::join(std::vector<double>(W.data(), W.data() + 6), ", "));
  fmt::print("  {:<9} {:>13} {:>13} {:>10}\n", "", "FE", "analytic", "error %");
  for (int i = 0; i < 6; ++i)
    fmt::print("  {:<9} {:>13} {:>13} {:>10.4f}\n", names[i], fmt_num(c.fe.D_o(i)), fmt_num(c.analytic.D_o(i)),
               100.0 * c.D_rel(i));
  fmt::print("\nworst relative error: compliance {:.4f} %, deformation {:.4f} %\n", 100.0 * c.max_C_rel,
             100.0 * c.max_D_rel);
  fmt::print("verdict: {} (worst compliance entry {}: error {:.3g} of its row/column scale, tolerance {:.3g})\n",
             agrees ? "agree" : "DISAGREE", worst.name(), worst.scaled, tol);
  std::fflush(stdout);
  fe::require_agreement(c, tol);  // exit 4 after the results
}

const Command reg([](CLI::App& app) {
  auto opt = std::make_shared<Options>();
  auto* sub = app.add_subcommand("fe-check",
                                 "Independent finite-element check (CalculiX ccx) of the stiffness at one pose: FE "
                                 "compliance and deformation next to the analytic model's");
  add_machine_flags(sub, opt->machine, true);
  add_upr_pru_pose_aliases(sub, opt->machine);  // the 2-UPR-PRU's older --beta/--gamma/--z
  sub->add_option("--wrench", opt->wrench, "Fx,Fy,Fz,Mx,My,Mz at o: N and N*mm")->required();
  sub->add_option("--model", opt->model, "beam (Timoshenko beams, exact) or solid (gmsh-meshed rods)")
      ->capture_default_str();
  sub->add_option("--mesh", opt->mesh, "solid model mesh: coarse, medium or fine")->capture_default_str();
  sub->add_option("--coupling", opt->coupling, "solid model end faces: rigid or distributing (RBE3-type)")
      ->capture_default_str();
  sub->add_option("--out", opt->out, "folder for the deck (.inp), the mesh and the ccx output (.dat, .log)")
      ->required();
  sub->add_option("--ccx", opt->ccx, "CalculiX executable (default: $PKM_CCX, else ccx on PATH)");
  sub->add_option("--gmsh", opt->gmsh, "gmsh executable for the solid model (default: $PKM_GMSH, else gmsh on PATH)");
  sub->add_option("--tolerance", opt->tolerance,
                  "largest accepted error of a compliance entry over its row/column scale sqrt(C_ii C_jj); exit 4 "
                  "beyond it "
                  "(default 1e-3 for the beam model, 5e-2 for the solid one)");
  sub->add_option("--threads", opt->threads, "threads for ccx (default: $OMP_NUM_THREADS, else 2)");
  sub->add_flag("--json", opt->json, "one JSON object on stdout");
  sub->callback([opt] { run(*opt); });
});

}  // namespace
}  // namespace pkm::cli
