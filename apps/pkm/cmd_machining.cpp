// pkm machining: the seed-001 machining benchmark (aspheric surface, spiral path): on the 3PTT-2R
// (built-in or a dedicated file) its seed-001 study outputs; on any other machine with masses the
// generic tool-pose inverse and dynamics (machining/any_machine.hpp): trajectory.csv, summary.json
// and an efforts figure.
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <iterator>

#include "command.hpp"
#include "machine_args.hpp"
#include "machining_output.hpp"
#include "common.hpp"
#include "pkm/core/units.hpp"
#include "pkm/io/output.hpp"
#include "pkm/machining/any_machine.hpp"
#include "pkm/plot/lines.hpp"

namespace pkm::cli {
namespace {

struct Options {
  MachineArgs machine;
  std::string case_name;
  std::string out;
  double ripple = 0;
  int teeth = 2;
  std::string origin;
  bool tip_only = false;
  std::string format;
};

/// Any machine with masses: the generic path.
/// long-function: the generic machining run's steps in order (machine checks, the path, simulation,
/// table, summary, figures) over one staging folder; left whole in issue 15.
void run_any(const Options& o, const machines::Resolved& r, const machining::MachiningCase& mc) {
  const auto& m = r.machine;
  const Vec3 origin = o.origin.empty() ? Vec3::Zero() : Vec3(parse_list("--origin", o.origin, 3).data());
  const dynamics::MachineModel model = dynamics::dynamics_model(m);
  warn_gravity(m);
  const bool tty = stderr_is_tty();
  std::function<void(double)> cb;
  if (tty) cb = [](double f) { fmt::print(stderr, "\rmachining [{:<40}] {:3d}%", std::string(static_cast<std::size_t>(40 * f), '#'), static_cast<int>(100 * f)); };
  const auto samples = machining::simulate_any(m, mc, origin, !o.tip_only, cb);
  if (tty) fmt::print(stderr, "\n");
  const int k = model.k;
  auto eu = [&](int a) { return model.actuators[static_cast<std::size_t>(a)].angular ? units::N_m : 1.0; };
  auto vu = [&](int a) { return model.actuators[static_cast<std::size_t>(a)].angular ? units::deg : 1.0; };
  const io::TableFormat format = io::table_format(o.format, "");
  std::vector<io::TableColumn> cols{{"t", "s"}, {"tcp_x", "mm"}, {"tcp_y", "mm"}, {"tcp_z", "mm"}};
  // the pose task coordinates (the head joints are actuators, their columns come with the efforts)
  for (std::size_t j = 0; j < m.task.size(); ++j)
    if (m.task[j].pose_index >= 0) cols.push_back({m.task[j].name, task_unit(m, j)});
  for (const auto& a : model.actuators) {
    cols.push_back({a.name, a.angular ? "deg" : "mm"});
    cols.push_back({a.name + "_effort", a.angular ? "N*m" : "N"});
  }
  for (const char* part : {"gravity", "inertial", "velocity", "tool"})
    for (const auto& a : model.actuators) cols.push_back({fmt::format("{}_{}", a.name, part), a.angular ? "N*m" : "N"});
  for (const char* c : {"Fx", "Fy", "Fz"}) cols.push_back({c, "N"});
  cols.push_back({"coupling", "1"});
  cols.push_back({"power_W", "W"});
  cols.push_back({"power_residual_W", "W"});
  std::vector<double> rows;
  rows.reserve(samples.size() * cols.size());
  Eigen::VectorXd lo = Eigen::VectorXd::Constant(k, INFINITY), hi = Eigen::VectorXd::Constant(k, -INFINITY);
  double peak_power = 0, residual = 0, coupling = 0;
  for (const auto& s : samples) {
    for (double v : {s.path.t, s.tool.p.x(), s.tool.p.y(), s.tool.p.z()}) rows.push_back(v);
    for (std::size_t j = 0; j < m.task.size(); ++j)
      if (m.task[j].pose_index >= 0) rows.push_back(s.x[j] / task_scale(m, j) + 0.0);
    for (int a = 0; a < k; ++a) {
      rows.push_back(s.q(a) / vu(a) + 0.0);
      rows.push_back(s.tau.total(a) / eu(a) + 0.0);
    }
    for (const Eigen::VectorXd* part : {&s.tau.gravity, &s.tau.inertial, &s.tau.velocity, &s.tau.tool})
      for (int a = 0; a < k; ++a) rows.push_back((*part)(a) / eu(a) + 0.0);
    for (double v : {s.force.total.x(), s.force.total.y(), s.force.total.z(), s.coupling, s.power_actuators / units::W + 0.0,
                     s.power_residual / units::W + 0.0})
      rows.push_back(v);
    lo = lo.cwiseMin(s.tau.total);
    hi = hi.cwiseMax(s.tau.total);
    peak_power = std::max(peak_power, std::abs(s.power_actuators));
    residual = std::max(residual, std::abs(s.power_residual));
    coupling = std::max(coupling, s.coupling);
  }
  nlohmann::json j;
  j["machine"] = m.name;
  j["case"] = mc.name;
  j["samples"] = samples.size();
  j["duration_s"] = samples.back().path.t;
  j["origin_mm"] = {origin.x(), origin.y(), origin.z()};
  j["tool_direction"] = o.tip_only ? "free (tip only)" : "followed";
  nlohmann::json eff;
  for (int a = 0; a < k; ++a) {
    const auto& A = model.actuators[static_cast<std::size_t>(a)];
    eff[A.name] = {{"min", lo(a) / eu(a)}, {"max", hi(a) / eu(a)}, {"unit", A.angular ? "N m" : "N"}};
  }
  j["efforts"] = eff;
  j["coupling_max"] = coupling;
  j["peak_power_W"] = peak_power / units::W;
  j["power_balance_residual_W"] = residual / units::W;
  io::StagedDir dir(o.out);
  {
    io::TableWriter t(dir.path(trajectory_file(format)), cols, format,
                      {{"machine", m.name}, {"machine_source", r.origin}, {"case", mc.name}, {"software", "pkm " PKM_VERSION}});
    t.append(rows.data(), samples.size());
    t.commit();
  }
  dir.write("summary.json", j.dump(2) + "\n");
  // efforts against time, prismatic and revolute actuators in their own panels
  std::vector<plot::Panel> panels;
  for (bool angular : {false, true}) {
    plot::Panel p;
    p.title = fmt::format("{}: {} case, actuator efforts", m.name, mc.name);
    p.x_label = "t (s)";
    p.y_label = angular ? "torque (N m)" : "force (N)";
    for (int a = 0; a < k; ++a) {
      if (model.actuators[static_cast<std::size_t>(a)].angular != angular) continue;
      plot::Series sr;
      sr.label = model.actuators[static_cast<std::size_t>(a)].name;
      for (const auto& s : samples) {
        sr.x.push_back(s.path.t);
        sr.y.push_back(s.tau.total(a) / eu(a));
      }
      p.series.push_back(std::move(sr));
    }
    if (!p.series.empty()) panels.push_back(std::move(p));
  }
  plot::line_figure(dir.path("efforts.png"), panels);
  remove_stale_outputs(o.out, dir.folder(), {"trajectory.csv", "trajectory.npy", "trajectory.h5"});
  dir.commit();
  fmt::print("machining case {} on {} ({}): {} samples, {:.2f} s, tool direction {}\n", mc.name, m.name, r.origin,
             samples.size(), samples.back().path.t, o.tip_only ? "free (tip only)" : "followed");
  for (int a = 0; a < k; ++a)
    fmt::print("  {:<8} effort {:.4g} .. {:.4g} {}\n", model.actuators[static_cast<std::size_t>(a)].name, lo(a) / eu(a),
               hi(a) / eu(a), model.actuators[static_cast<std::size_t>(a)].angular ? "N m" : "N");
  fmt::print("max coupling {:.3f}, peak power {:.4g} W, power-balance residual {:.3g} W\n", coupling, peak_power / units::W,
             residual / units::W);
  fmt::print("wrote {}/{}, summary.json, efforts.png\n", o.out, trajectory_file(format));
}

void run(const Options& o) {
  (void)io::table_format(o.format, "");  // a bad --format is refused before anything is computed
  require_folder_name(o.out);
  machining::MachiningCase mc = machining::named_case(o.case_name);
  mc.force.ripple = o.ripple;
  mc.force.teeth = o.teeth;
  mc.force.validate();
  const auto resolved = resolve_machine(o.machine);
  if (!has_seed001_layout(resolved.machine) || !o.origin.empty() || o.tip_only) {
    run_any(o, resolved, mc);
    return;
  }
  io::StagedDir dir(o.out);
  const io::TableFormat format = io::table_format(o.format, "");
  const MachiningRun r = run_machining(resolved.machine, o.machine.machine, mc, true);
  stage_machining_outputs(dir, "", r, format);
  remove_stale_outputs(o.out, dir.folder(), {"trajectory.csv", "trajectory.npy", "trajectory.h5"});
  dir.commit();
  const auto& s = r.summary;
  fmt::print("machining case {} on {}: {} samples, {:.2f} s\n", mc.name, o.machine.machine, s.samples, s.duration);
  fmt::print("screw forces {:.1f} .. {:.1f} N, head torques C {:.3f} .. {:.3f} N m, A {:.3f} .. {:.3f} N m\n",
             s.effort_min.head<3>().minCoeff(), s.effort_max.head<3>().maxCoeff(), s.effort_min(3) * 1e-3,
             s.effort_max(3) * 1e-3, s.effort_min(4) * 1e-3, s.effort_max(4) * 1e-3);
  fmt::print("max coupling {:.3f}, Coriolis share {:.2f} %, peak power {:.3f} W, power-balance residual {:.3g} W\n",
             s.coupling_max_offdiag, 100 * s.coriolis_share, s.peak_power * 1e-3, s.residual_max_abs * 1e-3);
  fmt::print("wrote {}/{}, summary.json and 6 figures\n", o.out, trajectory_file(format));
}

const Command reg([](CLI::App& app) {
  auto opt = std::make_shared<Options>();
  auto* sub = app.add_subcommand("machining",
                                 "Machining benchmark of seed 001 (surface, spiral path, inverse dynamics, coupling, "
                                 "figures) on the 3PTT-2R or any machine with masses");
  add_machine_flags(sub, opt->machine, false);
  sub->add_option("--origin", opt->origin,
                  "x,y,z (mm, B): move the part (the benchmark's tool path) by this offset; any other machine than the "
                  "3PTT-2R runs the generic path");
  sub->add_flag("--tip-only", opt->tip_only,
                "follow the tool tip only, not the tool direction (a machine with fewer than 5 task coordinates)");
  sub->add_option("--case", opt->case_name, "nominal (3 m/min, 1 rad/s), fast (12 m/min, 3 rad/s) or 3axis (3 m/min)")
      ->required();
  sub->add_option("--out", opt->out, "output folder (created; nothing is left there on error)")->required();
  sub->add_option("--format", opt->format,
                  "trajectory table as csv (default, trajectory.csv), npy (trajectory.npy, a structured array: "
                  "np.load(f)['t']) or hdf5 (trajectory.h5, one dataset per column)");
  sub->add_option("--ripple", opt->ripple, "relative spindle force ripple at the tooth-passing frequency (0 = off)")
      ->capture_default_str();
  sub->add_option("--teeth", opt->teeth, "cutting edges (tooth-passing frequency = 800 rpm / 60 * teeth)")
      ->capture_default_str();
  sub->callback([opt] { run(*opt); });
});

}  // namespace
}  // namespace pkm::cli
