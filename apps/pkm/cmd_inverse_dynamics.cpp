// pkm inverse-dynamics: actuator efforts of any format-1 machine with masses along a list of
// task states (columns found by name), and the 3PTT-2R states format of seed 001 for machines
// whose task is x, y, z and two head joints.
#include <fmt/format.h>

#include <algorithm>
#include <iterator>
#include <optional>
#include <string>
#include <vector>

#include "command.hpp"
#include "machine_args.hpp"
#include "pkm/core/interrupt.hpp"
#include "pkm/core/units.hpp"
#include "pkm/dynamics/machine.hpp"
#include "pkm/io/output.hpp"
#include "pkm/io/text.hpp"
#include "pkm/io/table.hpp"
#include "pkm/mechanism/chain.hpp"
#include "pkm/mechanism/closure.hpp"
#include "pkm/mechanism/pose.hpp"
#include "states_csv.hpp"
#include "table_csv.hpp"

namespace pkm::cli {
namespace {

namespace mech = pkm::mechanism;
namespace dyn = pkm::dynamics;

// States per chunk: read, solved in parallel, written, then the next. Memory is bounded by the
// chunk, not the file (docs/bounded-resources.md).
constexpr std::size_t kChunkRows = 65536;
constexpr const char* kWrenchNames[6] = {"Fx", "Fy", "Fz", "Mx", "My", "Mz"};

struct Options {
  MachineArgs machine;
  std::string states, out, format;
};

/// Where each input of a state is in a row of the table, and its factor to internal units.
struct Layout {
  bool legacy = false;  ///< the 3PTT-2R format (kStatesHeader)
  int t = -1;
  std::vector<int> x, xd, xdd;      ///< per task coordinate
  std::vector<double> scale;        ///< per task coordinate: file unit -> internal (deg -> rad or 1)
  std::array<int, 6> wrench{-1, -1, -1, -1, -1, -1};
};

Layout legacy_layout(const mech::Machine& m, const std::string& path) {
  const bool ok = m.task.size() == 5 && m.task[0].name == "x" && m.task[1].name == "y" && m.task[2].name == "z" &&
                  m.task[3].head_joint >= 0 && m.task[4].head_joint >= 0;
  if (!ok)
    throw InvalidInput(fmt::format(
        "{}:1: the header '{}' is the 3PTT-2R states format, for a machine whose task is x, y, z and two head joints; "
        "machine {} has the task coordinates {}: give the columns by name (t, then each coordinate c with c_vel and "
        "c_acc; see pkm inverse-dynamics --help)",
        path, kStatesHeader, m.name, [&] {
          std::string s;
          for (const auto& c : m.task) s += (s.empty() ? "" : ", ") + c.name;
          return s;
        }()));
  Layout L;
  L.legacy = true;
  L.t = 0;
  for (int c = 0; c < 5; ++c) {
    L.x.push_back(1 + c);
    L.xd.push_back(6 + c);
    L.xdd.push_back(11 + c);
    L.scale.push_back(1.0);  // mm and rad already
  }
  for (int c = 0; c < 3; ++c) L.wrench[static_cast<std::size_t>(c)] = 16 + c;
  return L;
}

Layout named_layout(const mech::Machine& m, const TableReader& table) {
  Layout L;
  std::vector<std::string> missing;
  auto need = [&](const std::string& name) {
    const int c = table.column(name);
    if (c < 0) missing.push_back(name);
    return c;
  };
  L.t = need("t");
  std::vector<bool> used(table.columns().size(), false);
  for (std::size_t i = 0; i < m.task.size(); ++i) {
    const std::string& n = m.task[i].name;
    L.x.push_back(need(n));
    L.xd.push_back(need(n + "_vel"));
    L.xdd.push_back(need(n + "_acc"));
    L.scale.push_back(task_scale(m, i));
  }
  if (!missing.empty()) {
    std::string list;
    for (std::size_t i = 0; i < missing.size() && i < 12; ++i) list += (i ? ", " : "") + missing[i];
    if (missing.size() > 12) list += fmt::format(" and {} more", missing.size() - 12);
    std::string units;
    for (std::size_t i = 0; i < m.task.size(); ++i) units += fmt::format("{}{} ({})", i ? ", " : "", m.task[i].name, task_unit(m, i));
    throw InvalidInput(fmt::format(
        "{}:1: missing column{} {}\n  a states file of machine {} has t (s), then for each task coordinate c "
        "the columns c, c_vel, c_acc (per s, per s^2): {}; optionally Fx, Fy, Fz (N), Mx, My, Mz (N mm)",
        table.path(), missing.size() > 1 ? "s" : "", list, m.name, units));
  }
  for (int k = 0; k < 6; ++k) L.wrench[static_cast<std::size_t>(k)] = table.column(kWrenchNames[k]);
  // columns pkm does not read: a warning (a typo would otherwise go unnoticed)
  for (int c : L.x) used[static_cast<std::size_t>(c)] = true;
  for (int c : L.xd) used[static_cast<std::size_t>(c)] = true;
  for (int c : L.xdd) used[static_cast<std::size_t>(c)] = true;
  used[static_cast<std::size_t>(L.t)] = true;
  for (int c : L.wrench)
    if (c >= 0) used[static_cast<std::size_t>(c)] = true;
  std::string unused;
  int n_unused = 0;
  for (std::size_t c = 0; c < used.size(); ++c)
    if (!used[c] && n_unused++ < 8) unused += (unused.empty() ? "" : ", ") + table.columns()[c];
  if (n_unused > 0)
    fmt::print(stderr, "pkm: warning: {}: column{} {}{} not used by machine {}\n", table.path(), n_unused > 1 ? "s" : "", unused,
               n_unused > 8 ? fmt::format(" and {} more", n_unused - 8) : "", m.name);
  return L;
}

/// The output columns (names as the CSV header; units for HDF5).
std::vector<io::TableColumn> out_columns(const dyn::MachineModel& model, bool legacy) {
  if (legacy)
    return {{"t", "s"},  {"s1", "mm"}, {"s2", "mm"}, {"s3", "mm"},  {"F1", "N"},
            {"F2", "N"}, {"F3", "N"},  {"T_C", "N*m"}, {"T_A", "N*m"}};
  std::vector<io::TableColumn> c{{"t", "s"}};
  for (const auto& a : model.actuators) {
    c.push_back({a.name, a.angular ? "deg" : "mm"});
    c.push_back({a.name + "_effort", a.angular ? "N*m" : "N"});
  }
  for (const char* part : {"gravity", "inertial", "velocity", "tool"})
    for (const auto& a : model.actuators) c.push_back({fmt::format("{}_{}", a.name, part), a.angular ? "N*m" : "N"});
  return c;
}

/// Per-state results kept until the chunk is written.
struct Result {
  PoseStatus status = PoseStatus::ok;
  std::string message;
};

// long-function: a command's steps in the order they run (the states file checked, chunked
// parallel evaluation, the table in every format), sharing the validated flags and the output
// writer; left whole in issue 15.
void run(const Options& o) {
  const auto resolved = resolve_machine(o.machine);
  const mech::Machine& m = resolved.machine;
  const dyn::MachineModel model = dyn::dynamics_model(m);
  warn_gravity(m);
  install_interrupt_handlers();
  TableReader table(o.states, "--states");
  std::string compact = table.header();
  compact.erase(std::remove(compact.begin(), compact.end(), ' '), compact.end());
  if (compact != kStatesHeader && table.column("th1") >= 0 && m.task_index("th1") < 0)
    throw InvalidInput(fmt::format("{}:1: wrong header '{}'\n  expected the 3PTT-2R states header '{}' (mm, rad, mm/s, "
                                   "rad/s, mm/s^2, rad/s^2, N), or columns named by the task coordinates (see --help)",
                                   o.states, io::printable(table.header(), 200), kStatesHeader));
  const Layout lay = compact == kStatesHeader ? legacy_layout(m, o.states) : named_layout(m, table);
  const int k = model.k;
  const std::size_t ncol = table.columns().size();

  std::vector<double> values;
  std::vector<int> lines;
  std::vector<Result> res;
  std::vector<double> out_values;  // per state: actuator values (k), total, gravity, inertial, velocity, tool (5k)
  std::vector<double> rows;           // the chunk's output rows, file units
  const io::TableFormat format = io::table_format(o.format, o.out);
  const auto columns = out_columns(model, lay.legacy);
  std::optional<io::TableWriter> out;  // opened with the first good chunk: a bad file writes nothing
  double t_prev = 0, t_first = 0;
  bool have_prev = false;
  int prev_line = 0;
  // states outside the file's ranges: a warning per coordinate at the end (as --pose warns)
  std::vector<std::size_t> outside(static_cast<std::size_t>(k), 0);
  std::vector<int> first_outside(static_cast<std::size_t>(k), 0);
  Eigen::VectorXd eff_lo = Eigen::VectorXd::Constant(k, INFINITY), eff_hi = Eigen::VectorXd::Constant(k, -INFINITY);
  while (table.next(values, lines, kChunkRows)) {
    const auto n = static_cast<long>(lines.size());
    // time must increase (a states file is a trajectory)
    for (long i = 0; i < n; ++i) {
      const double t = values[static_cast<std::size_t>(i) * ncol + static_cast<std::size_t>(lay.t)];
      if (have_prev && !(t > t_prev))
        throw InvalidInput(fmt::format("{}:{}: column {} (t): time {} s does not increase (line {} has {} s)", o.states,
                                       lines[static_cast<std::size_t>(i)], lay.t + 1, t, prev_line, t_prev));
      if (!have_prev) t_first = t;
      t_prev = t;
      prev_line = lines[static_cast<std::size_t>(i)];
      have_prev = true;
      for (int c = 0; c < k; ++c) {
        const auto& tc = m.task[static_cast<std::size_t>(c)];
        if (!tc.has_range) continue;
        const double v = values[static_cast<std::size_t>(i) * ncol + static_cast<std::size_t>(lay.x[static_cast<std::size_t>(c)])] *
                         lay.scale[static_cast<std::size_t>(c)];
        const double tol = 1e-9 * std::max(1.0, std::abs(tc.max - tc.min));
        if (v < tc.min - tol || v > tc.max + tol) {
          if (outside[static_cast<std::size_t>(c)]++ == 0) first_outside[static_cast<std::size_t>(c)] = lines[static_cast<std::size_t>(i)];
        }
      }
    }
    res.assign(lines.size(), Result{});
    out_values.assign(lines.size() * static_cast<std::size_t>(6 * k), 0.0);
#pragma omp parallel
    {
      mech::PoseData pd;  // per thread, warm-started along the states
      mech::reset_to_home(m, pd);
      dyn::Workspace ws;
      dyn::reset(m, model, pd, ws);
      dyn::Efforts e;
      Eigen::VectorXd q;
      std::vector<double> x(static_cast<std::size_t>(k)), xd(static_cast<std::size_t>(k)), xdd(static_cast<std::size_t>(k));
#pragma omp for schedule(static)
      for (long i = 0; i < n; ++i) {
        const auto si = static_cast<std::size_t>(i);
        const double* row = &values[si * ncol];
        for (int c = 0; c < k; ++c) {
          const auto cc = static_cast<std::size_t>(c);
          x[cc] = row[lay.x[cc]] * lay.scale[cc];
          xd[cc] = row[lay.xd[cc]] * lay.scale[cc];
          xdd[cc] = row[lay.xdd[cc]] * lay.scale[cc];
        }
        Vec6 W = Vec6::Zero();
        for (int c = 0; c < 6; ++c)
          if (lay.wrench[static_cast<std::size_t>(c)] >= 0) W(c) = row[lay.wrench[static_cast<std::size_t>(c)]];
        double* o6 = &out_values[si * static_cast<std::size_t>(6 * k)];
        res[si].status = dyn::state_efforts(m, model, pd, ws, x, xd.data(), xdd.data(), W, e, q, o6, res[si].message);
        if (res[si].status != PoseStatus::ok) continue;
        if (!std::all_of(o6, o6 + 6 * k, [](double v) { return std::isfinite(v); })) {
          res[si].status = PoseStatus::ok;  // reported as invalid input below
          res[si].message = "overflow";
        }
      }
    }
    throw_if_interrupted();
    rows.clear();
    for (std::size_t i = 0; i < lines.size(); ++i) {
      const double t = values[i * ncol + static_cast<std::size_t>(lay.t)];
      if (res[i].status == PoseStatus::ok && res[i].message == "overflow") {
        InvalidInput err(fmt::format("{}:{}: state at t = {} s: the efforts overflow (not finite numbers): the rates, "
                                     "accelerations, wrench or masses are far too large",
                                     o.states, lines[i], t));
        while (table.next(values, lines, kChunkRows)) throw_if_interrupted();
        throw err;
      }
      if (res[i].status != PoseStatus::ok) {
        // a malformed line later in the file is still reported first (exit 2): read the rest first
        PoseError err(res[i].status, fmt::format("{}:{}: state at t = {} s: {}", o.states, lines[i], t, res[i].message));
        while (table.next(values, lines, kChunkRows)) throw_if_interrupted();
        throw err;
      }
      const double* o6 = &out_values[i * static_cast<std::size_t>(6 * k)];
      for (int a = 0; a < k; ++a) {
        eff_lo(a) = std::min(eff_lo(a), o6[k + a]);
        eff_hi(a) = std::max(eff_hi(a), o6[k + a]);
      }
      rows.push_back(t);
      auto effort_unit = [&](int a) { return model.actuators[static_cast<std::size_t>(a)].angular ? units::N_m : 1.0; };
      auto value_unit = [&](int a) { return model.actuators[static_cast<std::size_t>(a)].angular ? units::deg : 1.0; };
      if (lay.legacy) {  // s1 s2 s3 (mm), F1 F2 F3 (N), T_C T_A (N m)
        for (int a = 0; a < 3; ++a) rows.push_back(o6[a]);
        for (int a = 0; a < k; ++a) rows.push_back(o6[k + a] / effort_unit(a));
      } else {
        for (int a = 0; a < k; ++a) {
          rows.push_back(o6[a] / value_unit(a));
          rows.push_back(o6[k + a] / effort_unit(a));
        }
        for (int part = 2; part < 6; ++part)
          for (int a = 0; a < k; ++a) rows.push_back(o6[part * k + a] / effort_unit(a));
      }
    }
    if (!out)
      out.emplace(o.out, columns, format,
                  std::vector<std::pair<std::string, std::string>>{{"machine", m.name},
                                                                   {"machine_source", resolved.origin},
                                                                   {"states", o.states},
                                                                   {"software", "pkm " PKM_VERSION}});
    out->append(rows.data(), rows.size() / columns.size());
  }
  if (table.count() == 0) throw InvalidInput(fmt::format("{}: no states after the header", o.states));
  out->commit();
  for (int c = 0; c < k; ++c)
    if (outside[static_cast<std::size_t>(c)] > 0) {
      const auto& tc = m.task[static_cast<std::size_t>(c)];
      const double s = task_scale(m, static_cast<std::size_t>(c));
      fmt::print(stderr, "pkm: warning: {}: {} state{} with {} outside the machine file's range [{:g}, {:g}] {} (first at line {})\n",
                 o.states, outside[static_cast<std::size_t>(c)], outside[static_cast<std::size_t>(c)] > 1 ? "s" : "", tc.name,
                 tc.min / s, tc.max / s, task_unit(m, static_cast<std::size_t>(c)), first_outside[static_cast<std::size_t>(c)]);
    }
  fmt::print("inverse dynamics of {} ({}): {} states, t = {:g} .. {:g} s; wrote {}\n", m.name, resolved.origin, table.count(),
             t_first, t_prev, o.out);
  for (int a = 0; a < k; ++a) {
    const auto& A = model.actuators[static_cast<std::size_t>(a)];
    const double u = A.angular ? units::N_m : 1.0;
    fmt::print("  {:<10} effort {:.4g} .. {:.4g} {}\n", A.name, eff_lo(a) / u + 0.0, eff_hi(a) / u + 0.0, A.angular ? "N m" : "N");
  }
}

const Command reg([](CLI::App& app) {
  auto opt = std::make_shared<Options>();
  auto* sub = app.add_subcommand(
      "inverse-dynamics",
      "Actuator efforts of a machine with masses along task states: each actuator's value and effort (N for a "
      "prismatic drive, N m for a revolute one), split into gravity, inertial, velocity-product and tool parts");
  add_machine_flags(sub, opt->machine, false);
  sub->add_option("--states", opt->states,
                  "CSV of states, columns found by name: t (s); for each task coordinate c: c, c_vel, c_acc (mm or "
                  "deg, per s, per s^2); optionally Fx, Fy, Fz (N), Mx, My, Mz (N mm), the wrench the workpiece "
                  "exerts on the tool at the tool tip (at o without a head), B's axes. The 3PTT-2R header " +
                      std::string(kStatesHeader) + " (mm, rad) is read too")
      ->required();
  sub->add_option("--format", opt->format,
                  "csv, npy (a structured array: np.load(f)['t']) or hdf5 (one dataset per column); default: from "
                  "--out's extension (.npy, .h5 or .hdf5; otherwise CSV)");
  sub->add_option("--out", opt->out,
                  "output table (CSV, or see --format): t (s); per actuator <name> (mm or deg, offset applied) and <name>_effort (N or N m); then "
                  "<name>_gravity, <name>_inertial, <name>_velocity, <name>_tool (N or N m) per actuator. With the "
                  "3PTT-2R header: t,s1,s2,s3,F1,F2,F3,T_C,T_A (s, mm, N, N m)")
      ->required();
  sub->callback([opt] { run(*opt); });
});

}  // namespace
}  // namespace pkm::cli
