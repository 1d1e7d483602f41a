#include "machining_output.hpp"

#include "pkm/machining/any_machine.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "common.hpp"
#include "pkm/core/error.hpp"
#include "machine_args.hpp"
#include "pkm/plot/lines.hpp"

namespace pkm::cli {

namespace mc_ = pkm::machining;
namespace ptt = pkm::machines::ptt3_2r;

bool has_seed001_layout(const mechanism::Machine& m) {
  if (m.task.size() != 5 || m.head.joints.size() != 2) return false;
  for (int i = 0; i < 3; ++i)
    if (m.task[static_cast<std::size_t>(i)].pose_index != i) return false;
  for (int i = 0; i < 2; ++i)
    if (m.task[static_cast<std::size_t>(3 + i)].head_joint != i || m.head.joints[static_cast<std::size_t>(i)].type != mechanism::JointType::R)
      return false;
  return m.actuator_count() == 3;
}

MachiningRun run_machining(const mechanism::Machine& m, const std::string& machine_label, const mc_::MachiningCase& mc,
                           bool progress) {
  require(has_seed001_layout(m), "the seed-001 machining outputs need a machine with the 3PTT-2R's layout");
  MachiningRun run;
  run.machine = machine_label;
  run.mc = mc;
  const bool tty = progress && stderr_is_tty();
  std::function<void(double)> cb;
  if (tty)
    cb = [&](double f) {
      fmt::print(stderr, "\rpkm machining {}: {:3.0f} %", mc.name, 100 * f);
      std::fflush(stderr);
    };
  const auto any = mc_::simulate_any(m, mc, Vec3::Zero(), true, cb);
  if (tty) fmt::print(stderr, "\n");
  // the seed-001 layout: x = [p, th1, th2], q = [s1 s2 s3 th1 th2], efforts [F1 F2 F3 T_C T_A]
  run.samples.resize(any.size());
  for (std::size_t i = 0; i < any.size(); ++i) {
    const auto& a = any[i];
    auto& s = run.samples[i];
    s.path = a.path;
    s.tool = a.tool_state;
    s.force = a.force;
    for (int c = 0; c < 5; ++c) s.x(c) = a.x[static_cast<std::size_t>(c)];
    s.x_dot = a.x_dot;
    s.x_ddot = a.x_ddot;
    s.q = a.q;
    s.q_dot = a.q_dot;
    s.q_ddot = a.q_ddot;
    s.tau.total = a.tau.total;
    s.tau.gravity = a.tau.gravity;
    s.tau.inertial = a.tau.inertial;
    s.tau.coriolis = a.tau.velocity;
    s.tau.external = a.tau.tool;
    s.coupling = a.coupling_matrix;
    s.cross_force = a.cross_force;
    s.energy = a.energy;
    s.power_actuators = a.power_actuators;
    s.power_tool = a.power_tool;
    s.energy_rate = a.energy_rate;
    s.power_residual = a.power_residual;
  }
  run.summary = ptt::summarize(run.samples);
  return run;
}

namespace {

constexpr double kNmm_to_Nm = 1e-3;  // N*mm -> N*m
constexpr double kmW_to_W = 1e-3;    // N*mm/s -> W
constexpr double kNmm_to_J = 1e-3;   // N*mm -> J

// Effort i in output units (N for screws, N m for the head).
double out_effort(int i, double v) {
  return i < 3 ? v : v * kNmm_to_Nm;
}
std::string effort_key(int i) {
  return std::string(ptt::effort_name(i)) + (i < 3 ? "_N" : "_Nm");
}

const char* kParts[4] = {"grav", "inert", "cor", "cut"};
const ptt::Vec5& part(const ptt::Effort& e, int p) {
  switch (p) {
    case 0:
      return e.gravity;
    case 1:
      return e.inertial;
    case 2:
      return e.coriolis;
    default:
      return e.external;
  }
}

std::string pair_name(int i, int j) {
  return fmt::format("{}_{}", ptt::axis_name(i), ptt::axis_name(j));
}

/// The unit of a trajectory column, from its name (HDF5 attribute).
std::string column_unit(const std::string& n) {
  auto starts = [&](const char* p) { return n.rfind(p, 0) == 0; };
  auto effort_unit = [&] { return n.find("_T_") != std::string::npos || n.back() == 'm' ? "N*m" : "N"; };
  if (n == "t") return "s";
  if (starts("tcp_") || n == "x" || n == "y" || n == "z" || starts("s")) return n == "sigma" ? "1" : "mm";
  if (starts("th") || n == "psi") return "rad";
  if (starts("v")) return "mm/s";
  if (starts("w_")) return "rad/s";
  if (starts("Ftool") || starts("F")) return "N";
  if (starts("T_")) return "N*m";
  if (starts("kM_")) return "1";
  if (starts("grav_") || starts("inert_") || starts("cor_") || starts("cut_") || starts("cross_")) return effort_unit();
  if (n.size() > 2 && n.compare(n.size() - 2, 2, "_W") == 0) return "W";
  if (n == "E_J") return "J";
  return "1";
}

/// The trajectory as a table: its columns and, row-major, its values (file units).
std::pair<std::vector<io::TableColumn>, std::vector<double>> trajectory_table(const MachiningRun& run) {
  std::vector<std::string> names = {"t",  "tcp_x", "tcp_y", "tcp_z", "x",   "y",   "z",   "th1",     "th2",
                                    "s1", "s2",    "s3",    "F1",    "F2",  "F3",  "T_C", "T_A",     "v1",
                                    "v2", "v3",    "w_C",   "w_A",   "Ftool_x", "Ftool_y", "Ftool_z"};
  for (int p = 0; p < 4; ++p)
    for (int i = 0; i < 5; ++i) names.push_back(fmt::format("{}_{}", kParts[p], ptt::effort_name(i)));
  for (int i = 0; i < 5; ++i)
    for (int j = i + 1; j < 5; ++j) names.push_back("kM_" + pair_name(i, j));
  for (int i = 0; i < 5; ++i) names.push_back(fmt::format("cross_{}", ptt::effort_name(i)));
  for (const char* c : {"P_act_W", "P_tool_W", "dE_dt_W", "P_residual_W", "E_J", "psi", "sigma"}) names.push_back(c);
  std::vector<io::TableColumn> cols;
  for (const auto& n : names) cols.push_back({n, column_unit(n)});
  std::vector<double> v;
  v.reserve(run.samples.size() * names.size());
  auto num = [&](double x) { v.push_back(x); };
  for (const auto& s : run.samples) {
    num(s.path.t);
    for (int i = 0; i < 3; ++i) num(s.tool.p_tip(i));
    for (int i = 0; i < 5; ++i) num(s.x(i));
    for (int i = 0; i < 3; ++i) num(s.q(i));
    for (int i = 0; i < 5; ++i) num(out_effort(i, s.tau.total(i)));
    for (int i = 0; i < 5; ++i) num(s.q_dot(i));
    for (int i = 0; i < 3; ++i) num(s.force.total(i));
    for (int p = 0; p < 4; ++p)
      for (int i = 0; i < 5; ++i) num(out_effort(i, part(s.tau, p)(i)));
    for (int i = 0; i < 5; ++i)
      for (int j = i + 1; j < 5; ++j) num(s.coupling(i, j));
    for (int i = 0; i < 5; ++i) num(out_effort(i, s.cross_force(i)));
    num(s.power_actuators * kmW_to_W);
    num(s.power_tool * kmW_to_W);
    num(s.energy_rate * kmW_to_W);
    num(s.power_residual * kmW_to_W);
    num(s.energy * kNmm_to_J);
    num(s.path.psi);
    num(s.path.sigma);
  }
  return {cols, v};
}

nlohmann::json per_effort(const ptt::Vec5& v) {
  nlohmann::json j = nlohmann::json::object();
  for (int i = 0; i < 5; ++i) j[effort_key(i)] = out_effort(i, v(i));
  return j;
}

}  // namespace

std::string trajectory_file(io::TableFormat f) {
  return f == io::TableFormat::npy ? "trajectory.npy" : f == io::TableFormat::hdf5 ? "trajectory.h5" : "trajectory.csv";
}

nlohmann::json machining_summary_json(const MachiningRun& run) {
  const auto& s = run.summary;
  const auto& mc = run.mc;
  nlohmann::json j;
  j["machine"] = run.machine;
  j["case"] = mc.name;
  j["case_parameters"] = {{"feed_mm_per_s", mc.law.feed},
                          {"feed_m_per_min", mc.law.feed * 60.0 / 1000.0},
                          {"c_rate_max_rad_per_s", mc.law.c_rate_max},
                          {"pitch_mm", mc.law.pitch},
                          {"r_end_mm", mc.law.r_end},
                          {"ramp_s", mc.law.ramp_time},
                          {"dt_s", mc.law.dt},
                          {"axes", mc.axes == mc_::ToolAxes::five_axis ? "5axis" : "3axis"},
                          {"cutting_force_N", mc.force.total},
                          {"tangential_force_N", mc.force.tangential},
                          {"normal_force_N", mc.force.normal()},
                          {"spindle_rpm", mc.force.spindle_rpm},
                          {"teeth", mc.force.teeth},
                          {"ripple", mc.force.ripple}};
  j["samples"] = s.samples;
  j["duration_s"] = s.duration;
  nlohmann::json ranges;
  for (int i = 0; i < 5; ++i) ranges[effort_key(i)] = {out_effort(i, s.effort_min(i)), out_effort(i, s.effort_max(i))};
  for (int i = 0; i < 3; ++i) ranges[fmt::format("s{}_mm", i + 1)] = {s.q_min(i), s.q_max(i)};
  ranges["th1_rad"] = {s.q_min(3), s.q_max(3)};
  ranges["th2_rad"] = {s.q_min(4), s.q_max(4)};
  const char* xyz[3] = {"x_mm", "y_mm", "z_mm"};
  for (int i = 0; i < 3; ++i) ranges[xyz[i]] = {s.p_min(i), s.p_max(i)};
  j["ranges"] = ranges;
  j["max_abs_rates"] = {{"v1_mm_per_s", s.q_dot_max_abs(0)},
                        {"v2_mm_per_s", s.q_dot_max_abs(1)},
                        {"v3_mm_per_s", s.q_dot_max_abs(2)},
                        {"w_C_rad_per_s", s.q_dot_max_abs(3)},
                        {"w_A_rad_per_s", s.q_dot_max_abs(4)}};
  j["parts_max_abs"] = {{"gravity", per_effort(s.gravity_max_abs)},
                        {"inertial", per_effort(s.inertial_max_abs)},
                        {"coriolis", per_effort(s.coriolis_max_abs)},
                        {"cutting", per_effort(s.cutting_max_abs)}};
  j["shares"] = {{"inertial", s.inertial_share},
                 {"coriolis", s.coriolis_share},
                 {"cutting", s.cutting_share},
                 {"coriolis_peak", s.coriolis_share_peak},
                 {"definition",
                  "screw rows only: sum over time and screws of |part| / sum of |tau - G| (non-gravity effort); "
                  "coriolis_peak = max_t |C q_dot|_1 / max_t |tau - G|_1"}};
  nlohmann::json pairs;
  for (int a = 0; a < 5; ++a)
    for (int b = a + 1; b < 5; ++b) pairs[pair_name(a, b)] = s.coupling_max(a, b);
  j["coupling"] = {{"max_normalized", s.coupling_max_offdiag},
                   {"max_pair", pair_name(s.coupling_max_i, s.coupling_max_j)},
                   {"max_normalized_by_pair", pairs},
                   {"cross_force_max_abs", per_effort(s.cross_force_max_abs)},
                   {"definition",
                    "|M_ij| / sqrt(M_ii M_jj) of the joint-space inertia in q = [s1 s2 s3 C A]; "
                    "cross force: sum_{j != i} M_ij q_ddot_j"}};
  j["peak_power_W"] = s.peak_power * kmW_to_W;
  j["peak_axis_power_W"] = s.peak_axis_power * kmW_to_W;
  j["power_balance_residual_W"] = s.residual_max_abs * kmW_to_W;
  j["power_balance_residual_rms_W"] = s.residual_rms * kmW_to_W;
  j["power_balance_residual_relative"] = s.peak_power > 0 ? s.residual_max_abs / s.peak_power : 0.0;
  j["tool_work_J"] = s.tool_energy * kNmm_to_J;
  j["units"] = {{"efforts", "F1..F3 in N (screws), T_C, T_A in N m (head motors)"},
                {"power", "W"},
                {"power_balance",
                 "residual = tau . q_dot + F_tool . v_tip - d(T + U)/dt, W; d/dt by 3-point differences of the "
                 "sampled energy"},
                {"lengths", "mm"},
                {"angles", "rad"}};
  return j;
}

namespace {

// What every figure of a machining run draws from: its samples as columns, its time axis, the
// title's case, and where the figure goes (dir/prefix).
struct Figures {
  io::StagedDir& dir;
  const std::string& prefix;
  const MachiningRun& run;
  std::vector<double> t;
  std::string title_case;

  /// One value of every sample, in time order.
  template <typename F>
  std::vector<double> col(F fn) const {
    std::vector<double> v(run.samples.size());
    for (std::size_t k = 0; k < v.size(); ++k) v[k] = fn(run.samples[k]);
    return v;
  }
  std::string path(const std::string& name) const { return dir.path(prefix + name); }
};

// (a)+(b) surface with the tool path, 3-D: rings and spokes of the asphere, path on top.
std::string surface_path_figure(const Figures& f) {
  plot::View3D v;
  v.title = "Workpiece surface and tool path (" + f.title_case + ")";
  v.x_label = "x (mm)";
  v.y_label = "y (mm)";
  v.z_label = "z (mm)";
  const auto& surf = f.run.mc.surface;
  const double R = surf.aperture;
  for (int ring = 1; ring <= 10; ++ring) {
    plot::Polyline3 l;
    const double r = R * ring / 10.0;
    for (int k = 0; k <= 120; ++k) {
      const double a = 2 * std::numbers::pi * k / 120.0;
      l.x.push_back(r * std::cos(a));
      l.y.push_back(r * std::sin(a));
      l.z.push_back(mc_::height(surf, l.x.back(), l.y.back()));
    }
    v.lines.push_back(std::move(l));
  }
  for (int sp = 0; sp < 24; ++sp) {
    plot::Polyline3 l;
    const double a = 2 * std::numbers::pi * sp / 24.0;
    for (int k = 0; k <= 40; ++k) {
      const double r = R * k / 40.0;
      l.x.push_back(r * std::cos(a));
      l.y.push_back(r * std::sin(a));
      l.z.push_back(mc_::height(surf, l.x.back(), l.y.back()));
    }
    v.lines.push_back(std::move(l));
  }
  plot::Polyline3 path;
  path.highlight = true;
  path.x = f.col([](const ptt::Sample& s) { return s.tool.p_tip.x(); });
  path.y = f.col([](const ptt::Sample& s) { return s.tool.p_tip.y(); });
  path.z = f.col([](const ptt::Sample& s) { return s.tool.p_tip.z(); });
  v.lines.push_back(std::move(path));
  plot::view3d_figure(f.path("surface_path.png"), v);
  return "surface_path.png";
}

// (c) plan projection of the tool tip and the platform centre.
std::string path_plan_figure(const Figures& f) {
  plot::Panel p;
  p.title = "Plan projection (" + f.title_case + ")";
  p.x_label = "x (mm)";
  p.y_label = "y (mm)";
  p.equal_aspect = true;
  p.series.push_back({"tool tip", f.col([](const ptt::Sample& s) { return s.tool.p_tip.x(); }),
                      f.col([](const ptt::Sample& s) { return s.tool.p_tip.y(); })});
  p.series.push_back({"platform centre", f.col([](const ptt::Sample& s) { return s.x(0); }),
                      f.col([](const ptt::Sample& s) { return s.x(1); })});
  plot::line_figure(f.path("path_plan.png"), {p}, 900, 900);
  return "path_plan.png";
}

// (d) z against time.
std::string z_time_figure(const Figures& f) {
  plot::Panel a, b;
  a.title = "Tool-tip height (" + f.title_case + ")";
  a.x_label = "t (s)";
  a.y_label = "tcp z (mm)";
  a.series.push_back({"tool tip z", f.t, f.col([](const ptt::Sample& s) { return s.tool.p_tip.z(); })});
  b.title = "Platform height";
  b.x_label = "t (s)";
  b.y_label = "platform z (mm)";
  b.series.push_back({"platform z", f.t, f.col([](const ptt::Sample& s) { return s.x(2); })});
  plot::line_figure(f.path("z_time.png"), {a, b});
  return "z_time.png";
}

// Actuator efforts.
std::string efforts_figure(const Figures& f) {
  plot::Panel a, b;
  a.title = "Screw forces (" + f.title_case + ")";
  a.x_label = "t (s)";
  a.y_label = "force (N)";
  for (int i = 0; i < 3; ++i)
    a.series.push_back({ptt::effort_name(i), f.t, f.col([i](const ptt::Sample& s) { return s.tau.total(i); })});
  b.title = "Head motor torques";
  b.x_label = "t (s)";
  b.y_label = "torque (N m)";
  for (int i = 3; i < 5; ++i)
    b.series.push_back(
        {ptt::effort_name(i), f.t, f.col([i](const ptt::Sample& s) { return s.tau.total(i) * kNmm_to_Nm; })});
  plot::line_figure(f.path("efforts.png"), {a, b});
  return "efforts.png";
}

// Split of the screw-1 force and of the A torque.
std::string effort_split_figure(const Figures& f) {
  std::vector<plot::Panel> panels;
  const char* part_label[4] = {"gravity", "inertial", "Coriolis", "cutting"};
  for (int i : {0, 4}) {
    plot::Panel p;
    p.title = fmt::format("Parts of {} ({})", ptt::effort_name(i), f.title_case);
    p.x_label = "t (s)";
    p.y_label = i < 3 ? "force (N)" : "torque (N m)";
    for (int q = 0; q < 4; ++q)
      p.series.push_back(
          {part_label[q], f.t, f.col([&, i, q](const ptt::Sample& s) { return out_effort(i, part(s.tau, q)(i)); })});
    panels.push_back(std::move(p));
  }
  plot::line_figure(f.path("effort_split.png"), panels);
  return "effort_split.png";
}

// Coupling against time: screw-screw, screw-head and C-A entries, and the coupling force.
std::string coupling_figure(const Figures& f) {
  plot::Panel a, b, c;
  a.title = "Normalised inertia coupling |M_ij|/sqrt(M_ii M_jj), screw-screw (" + f.title_case + ")";
  b.title = "Normalised inertia coupling, screw-head and C-A";
  for (auto* p : {&a, &b}) {
    p->x_label = "t (s)";
    p->y_label = "coupling (1)";
  }
  c.title = "Coupling force sum_(j!=i) M_ij q''_j on the screws";
  c.x_label = "t (s)";
  c.y_label = "force (N)";
  for (int i = 0; i < 5; ++i)
    for (int j = i + 1; j < 5; ++j)
      (j < 3 ? a : b).series.push_back({pair_name(i, j), f.t, f.col([i, j](const ptt::Sample& s) {
                                          return s.coupling(i, j);
                                        })});
  for (int i = 0; i < 3; ++i)
    c.series.push_back({ptt::effort_name(i), f.t, f.col([i](const ptt::Sample& s) { return s.cross_force(i); })});
  plot::line_figure(f.path("coupling.png"), {a, b, c});
  return "coupling.png";
}

}  // namespace

std::vector<std::string> stage_machining_outputs(io::StagedDir& dir, const std::string& prefix,
                                                 const MachiningRun& run, io::TableFormat format) {
  {
    const auto [cols, rows] = trajectory_table(run);
    io::TableWriter t(dir.path(prefix + trajectory_file(format)), cols, format,
                      {{"machine", run.machine}, {"case", run.mc.name}, {"software", "pkm " PKM_VERSION}});
    t.append(rows.data(), rows.size() / cols.size());
    t.commit();
  }
  dir.write(prefix + "summary.json", machining_summary_json(run).dump(2) + "\n");

  Figures f{dir, prefix, run, {}, fmt::format("3PTT-2R, case {}", run.mc.name)};
  f.t = f.col([](const ptt::Sample& s) { return s.path.t; });
  return {surface_path_figure(f), path_plan_figure(f), z_time_figure(f),
          efforts_figure(f),      effort_split_figure(f), coupling_figure(f)};
}

}  // namespace pkm::cli
