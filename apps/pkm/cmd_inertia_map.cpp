// pkm inertia-map: maps over two task coordinates of the dynamic coupling of a machine with
// masses: the largest normalised off-diagonal entry of M(x), the extreme eigenvalues of M and the
// inertia each drive feels (the diagonal of the actuator-space M_q).
#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <atomic>
#include <chrono>
#include <cmath>
#include <iterator>

#include "command.hpp"
#include "common.hpp"
#include "machine_args.hpp"
#include "map_budget.hpp"
#include "pkm/core/interrupt.hpp"
#include "pkm/core/units.hpp"
#include "pkm/dynamics/machine.hpp"
#include "pkm/io/grid.hpp"
#include "pkm/io/output.hpp"
#include "pkm/mechanism/chain.hpp"
#include "pkm/mechanism/closure.hpp"
#include "pkm/mechanism/pose.hpp"
#include "pkm/plot/heatmap.hpp"

namespace pkm::cli {
namespace {

namespace mech = pkm::mechanism;
namespace dyn = pkm::dynamics;

struct Options {
  MachineArgs machine;
  std::vector<std::string> grid;
  std::string out, format = "csv";
  bool no_figures = false;
  bool force = false;
};

/// Per pose: coupling, eigenvalues (kg), drive inertias (kg or kg m^2), status.
struct Cell {
  double coupling = 0, eig_min = 0, eig_max = 0;
  int coupling_i = 0, coupling_j = 0;
  PoseStatus status = PoseStatus::ok;
};

/// The map's grid: the machine, its two coordinates (task indices and values, internal units)
/// and the values of every task coordinate (the two mapped ones overwritten per pose).
struct Grid {
  const mech::Machine& m;
  const dyn::MachineModel& model;
  std::size_t ia, ib;
  const std::vector<double>& av;
  const std::vector<double>& bv;
  const std::vector<double>& task;
};

const char* drive_unit(const dyn::MachineModel& model, int q) {
  return model.actuators[static_cast<std::size_t>(q)].angular ? "kg_m2" : "kg";
}
double drive_scale(const dyn::MachineModel& model, int q) {
  return model.actuators[static_cast<std::size_t>(q)].angular ? units::kg_m2 : units::kg;
}

/// The parallel sweep (rows over threads, warm-started along each row): a cell a pose, row-major
/// (av outer), and na drive inertias a cell (internal units). Throws Interrupted on SIGINT/SIGTERM.
void sweep(const Grid& G, std::vector<Cell>& cells, std::vector<double>& drive) {
  const mech::Machine& m = G.m;
  const dyn::MachineModel& model = G.model;
  const std::size_t ia = G.ia, ib = G.ib;
  const std::vector<double>& av = G.av;
  const std::vector<double>& bv = G.bv;
  const std::vector<double>& task = G.task;
  const int k = model.k, na = static_cast<int>(model.actuators.size());
  const std::size_t nr = av.size(), nc = bv.size(), n = nr * nc;
  cells.assign(n, Cell{});
  drive.assign(n * static_cast<std::size_t>(na), 0.0);  // internal units
  const double L = mech::machine_size(m);
  const bool tty = stderr_is_tty();
  std::atomic<std::size_t> done{0};
#pragma omp parallel
  {
    mech::PoseData d;
    mech::reset_to_home(m, d);
    dyn::Workspace ws;
    dyn::reset(m, model, d, ws);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(k);
    Eigen::VectorXd scale(k);
    for (int j = 0; j < k; ++j) scale(j) = m.task[static_cast<std::size_t>(j)].angular ? 1.0 / L : 1.0;
    std::vector<double> x = task;
    Eigen::MatrixXd Ms(k, k);
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(k);
#pragma omp for schedule(dynamic, 2)
    for (long il = 0; il < static_cast<long>(nr); ++il) {
      if (interrupt_requested()) continue;
      const auto i = static_cast<std::size_t>(il);
      x[ia] = av[i];
      mech::reset_to_home(m, d);
      for (std::size_t j = 0; j < nc; ++j) {
        x[ib] = bv[j];
        Cell& c = cells[i * nc + j];
        PoseStatus st = mech::close_loops(m, x, d);
        if (st == PoseStatus::unreachable || st == PoseStatus::singular) {  // again from home
          mech::reset_to_home(m, d);
          st = mech::close_loops(m, x, d);
        }
        if (st == PoseStatus::ill_conditioned) st = PoseStatus::ok;
        if (st == PoseStatus::ok) {
          d.status = PoseStatus::ok;
          st = dyn::task_terms(m, model, d, zero.data(), zero.data(), Vec6::Zero(), ws);
        }
        c.status = st;
        if (st != PoseStatus::ok) {
          mech::reset_to_home(m, d);
          continue;
        }
        const Eigen::MatrixXd& M = ws.terms.M;
        for (int p = 0; p < k; ++p)
          for (int q = p + 1; q < k; ++q) {
              const double v = std::abs(M(p, q)) / std::sqrt(M(p, p) * M(q, q));
              if (v > c.coupling) {
                c.coupling = v;
                c.coupling_i = p;
                c.coupling_j = q;
              }
            }
        Ms = scale.asDiagonal() * M * scale.asDiagonal();
        es.compute(Ms, Eigen::EigenvaluesOnly);
        c.eig_min = es.eigenvalues()(0);
        c.eig_max = es.eigenvalues()(k - 1);
        dyn::actuator_inertia(ws);  // M_q into ws.Mq, no allocation per pose
        for (int q = 0; q < na; ++q) drive[(i * nc + j) * static_cast<std::size_t>(na) + static_cast<std::size_t>(q)] = ws.Mq(q, q);
      }
      const std::size_t dn = ++done;
      if (tty && (dn % 4 == 0 || dn == nr)) {
#pragma omp critical(pkm_progress)
        fmt::print(stderr, "\rinertia-map [{:<40}] {:3d}%", std::string(40 * dn / nr, '#'), static_cast<int>(100 * dn / nr));
      }
    }
  }
  if (tty) fmt::print(stderr, "\n");
  throw_if_interrupted();
}

/// Refuses a map whose mass matrix overflowed at an ok pose (masses far too large).
void check_finite(const Grid& G, const std::vector<Cell>& cells, const std::vector<double>& drive) {
  const mech::Machine& m = G.m;
  const dyn::MachineModel& model = G.model;
  const std::size_t ia = G.ia, ib = G.ib;
  const std::vector<double>& av = G.av;
  const std::vector<double>& bv = G.bv;
  const std::size_t nc = bv.size(), n = av.size() * nc;
  const int na = static_cast<int>(model.actuators.size());
  for (std::size_t p = 0; p < n; ++p) {
    const Cell& c = cells[p];
    if (c.status != PoseStatus::ok) continue;
    bool finite = std::isfinite(c.coupling) && std::isfinite(c.eig_min) && std::isfinite(c.eig_max);
    for (int q = 0; q < na; ++q) finite = finite && std::isfinite(drive[p * static_cast<std::size_t>(na) + static_cast<std::size_t>(q)]);
    if (!finite)
      throw InvalidInput(fmt::format("inertia-map: the mass matrix of {} overflows (not finite numbers) at {} = {:g} {}, {} = {:g} {}: "
                                     "the masses or drive inertias are far too large",
                                     m.name, m.task[ia].name, av[p / nc] / task_scale(m, ia), task_unit(m, ia), m.task[ib].name,
                                     bv[p % nc] / task_scale(m, ib), task_unit(m, ib)));
  }
}

/// What the map holds fixed (the other task coordinates), for the figure titles and the summary:
/// ", name = value unit" each.
std::string fixed_text(const Grid& G) {
  const mech::Machine& m = G.m;
  const std::vector<double>& task = G.task;
  const std::string others = describe_task(m, task, {G.ia, G.ib});
  return others.empty() ? "" : ", " + others;
}

/// The grid in every requested form: coordinates, coupling, eigenvalues, drive inertias, status.
io::GridData inertia_grid(const Grid& G, const std::vector<Cell>& cells, const std::vector<double>& drive,
                          const std::string& fixed, const std::string& origin) {
  const mech::Machine& m = G.m;
  const dyn::MachineModel& model = G.model;
  const std::size_t ia = G.ia, ib = G.ib;
  const std::vector<double>& av = G.av;
  const std::vector<double>& bv = G.bv;
  const std::size_t n = av.size() * bv.size();
  const int na = static_cast<int>(model.actuators.size());
  io::GridData g;
  auto grid_axis = [&](std::size_t t, const std::vector<double>& v) {
    io::GridAxis x{m.task[t].name, task_unit(m, t), {}};
    for (double e : v) x.values.push_back(io::round_significant(e / task_scale(m, t)));
    return x;
  };
  g.axes = {grid_axis(ia, av), grid_axis(ib, bv)};
  g.fields.push_back({"coupling", "1", "largest normalised off-diagonal entry |M_ij|/sqrt(M_ii M_jj) of M(x)", {}});
  g.fields.push_back({"M_min_kg", "kg", "smallest eigenvalue of M(x), angular coordinates per machine size", {}});
  g.fields.push_back({"M_max_kg", "kg", "largest eigenvalue of M(x), angular coordinates per machine size", {}});
  for (int q = 0; q < na; ++q)
    g.fields.push_back({fmt::format("{}_inertia_{}", model.actuators[static_cast<std::size_t>(q)].name, drive_unit(model, q)),
                        drive_unit(model, q) == std::string("kg") ? "kg" : "kg*m^2",
                        "inertia felt by the drive: diagonal entry of the actuator-space M_q", {}});
  for (auto& f : g.fields) f.values.assign(n, std::nan(""));
  g.status.resize(n);
  for (std::size_t p = 0; p < n; ++p) {
    const Cell& c = cells[p];
    g.status[p] = static_cast<std::uint8_t>(c.status);
    if (c.status != PoseStatus::ok) continue;
    g.fields[0].values[p] = c.coupling;
    g.fields[1].values[p] = c.eig_min / units::kg;
    g.fields[2].values[p] = c.eig_max / units::kg;
    for (int q = 0; q < na; ++q)
      g.fields[3 + static_cast<std::size_t>(q)].values[p] =
          drive[p * static_cast<std::size_t>(na) + static_cast<std::size_t>(q)] / drive_scale(model, q);
  }
  g.attributes = {{"machine", m.name},
                  {"machine_source", origin},
                  {"pose", fixed.empty() ? "(none fixed)" : fixed.substr(2)},
                  {"quantity", "dynamic coupling of M(x) (1), its extreme eigenvalues (kg), the inertia each drive "
                               "feels (kg or kg*m^2), at rest"},
                  {"software", "pkm " PKM_VERSION}};
  return g;
}

/// coupling.png (the largest normalised coupling) and drive_inertia.png (the drives of the first
/// actuator's kind, side by side on one scale).
void draw_figures(const Grid& G, const std::vector<Cell>& cells, const std::vector<double>& drive,
                  const std::string& fixed, io::StagedDir& out) {
  const mech::Machine& m = G.m;
  const dyn::MachineModel& model = G.model;
  const std::size_t ia = G.ia, ib = G.ib;
  const std::vector<double>& av = G.av;
  const std::vector<double>& bv = G.bv;
  const std::size_t n = av.size() * bv.size();
  const int na = static_cast<int>(model.actuators.size());
  const double sa = task_scale(m, ia), sb = task_scale(m, ib);
  plot::HeatmapStyle st;
  st.x_label = fmt::format("{} ({})", m.task[ia].name, task_unit(m, ia));
  st.y_label = fmt::format("{} ({})", m.task[ib].name, task_unit(m, ib));
  st.log_scale = false;
  auto panel = [&](const std::string& title, auto value_of) {
    plot::HeatmapPanel p;
    p.title = title;
    for (double v : av) p.x.push_back(v / sa);
    for (double v : bv) p.y.push_back(v / sb);
    for (std::size_t q = 0; q < n; ++q) {
      p.value.push_back(cells[q].status == PoseStatus::ok ? value_of(q) : std::nan(""));
      p.status.push_back(static_cast<std::uint8_t>(cells[q].status));
    }
    return p;
  };
  st.value_label = "largest normalised coupling |M_ij|/sqrt(M_ii M_jj)";
  plot::heatmaps(out.path("coupling.png").string(), {panel(m.name + fixed, [&](std::size_t q) { return cells[q].coupling; })}, st);
  // the drives of the first actuator's kind, side by side on one scale
  std::vector<plot::HeatmapPanel> panels;
  const bool angular = model.actuators.front().angular;
  for (int q = 0; q < na; ++q) {
    if (model.actuators[static_cast<std::size_t>(q)].angular != angular) continue;
    panels.push_back(panel(model.actuators[static_cast<std::size_t>(q)].name, [&](std::size_t c) {
      return drive[c * static_cast<std::size_t>(na) + static_cast<std::size_t>(q)] / drive_scale(model, q);
    }));
  }
  st.value_label = angular ? "inertia felt by the drive (kg m^2)" : "mass felt by the drive (kg)";
  plot::heatmaps(out.path("drive_inertia.png").string(), panels, st);
}

/// The summary on stdout: the largest coupling and where, each drive's felt-inertia range, the
/// statuses.
void print_summary(const Grid& G, const std::string& origin, const std::vector<Cell>& cells,
                   const std::vector<double>& drive, const std::string& fixed) {
  const mech::Machine& m = G.m;
  const dyn::MachineModel& model = G.model;
  const std::size_t ia = G.ia, ib = G.ib;
  const std::vector<double>& av = G.av;
  const std::vector<double>& bv = G.bv;
  const std::size_t nr = av.size(), nc = bv.size(), n = nr * nc;
  const int na = static_cast<int>(model.actuators.size());
  const double sa = task_scale(m, ia), sb = task_scale(m, ib);
  std::size_t n_ok = 0;
  double cmax = -1, cmin = 2;
  std::size_t at_max = 0;
  for (std::size_t p = 0; p < n; ++p) {
    const Cell& c = cells[p];
    if (c.status != PoseStatus::ok) continue;
    ++n_ok;
    if (c.coupling > cmax) {
      cmax = c.coupling;
      at_max = p;
    }
    cmin = std::min(cmin, c.coupling);
  }
  fmt::print("inertia map of {} ({}) over {} x {}, {} x {} poses{}:\n", m.name, origin, m.task[ia].name, m.task[ib].name,
             nr, nc, fixed);
  std::size_t counts[5] = {0, 0, 0, 0, 0};
  for (const auto& c : cells) ++counts[static_cast<int>(c.status)];
  const std::string statuses = fmt::format("{} unreachable, {} singular, {} limit", counts[static_cast<int>(PoseStatus::unreachable)],
                                           counts[static_cast<int>(PoseStatus::singular)], counts[static_cast<int>(PoseStatus::limit)]);
  if (n_ok == 0) {
    fmt::print("  no ok pose: {} (of {})\n", statuses, n);
  } else {
    const Cell& c = cells[at_max];
    fmt::print("  largest normalised coupling {:.4g} (between {} and {}) at {} = {:g} {}, {} = {:g} {}; smallest {:.4g}\n", cmax,
               m.task[static_cast<std::size_t>(c.coupling_i)].name, m.task[static_cast<std::size_t>(c.coupling_j)].name,
               m.task[ia].name, av[at_max / nc] / sa, task_unit(m, ia), m.task[ib].name, bv[at_max % nc] / sb,
               task_unit(m, ib), cmin);
    for (int q = 0; q < na; ++q) {
      double lo = INFINITY, hi = -INFINITY;
      for (std::size_t p = 0; p < n; ++p)
        if (cells[p].status == PoseStatus::ok) {
          lo = std::min(lo, drive[p * static_cast<std::size_t>(na) + static_cast<std::size_t>(q)]);
          hi = std::max(hi, drive[p * static_cast<std::size_t>(na) + static_cast<std::size_t>(q)]);
        }
      fmt::print("  {:<10} felt inertia {:.4g} .. {:.4g} {}\n", model.actuators[static_cast<std::size_t>(q)].name,
                 lo / drive_scale(model, q), hi / drive_scale(model, q), drive_unit(model, q) == std::string("kg") ? "kg" : "kg m^2");
    }
    fmt::print("  {} of {} poses ok; {}\n", n_ok, n, statuses);
  }
}

void run(const Options& o) {
  require_folder_name(o.out);
  MachineArgs margs = o.machine;
  const auto r = resolve_machine(margs);
  const mech::Machine& m = r.machine;
  const dyn::MachineModel model = dyn::dynamics_model(m);
  warn_gravity(m);
  if (o.grid.size() != 2)
    throw InvalidInput(fmt::format("--grid: give exactly two, e.g. --grid {}=FROM:TO:N --grid {}=FROM:TO:N (got {})",
                                   m.task[0].name, m.task.size() > 1 ? m.task[1].name : "b", o.grid.size()));
  auto [a, av] = parse_grid(m, o.grid[0], margs.strict_ranges);
  auto [b, bv] = parse_grid(m, o.grid[1], margs.strict_ranges);
  if (a == b) throw InvalidInput(fmt::format("--grid: '{}' is given twice", m.task[static_cast<std::size_t>(a)].name));
  const auto ia = static_cast<std::size_t>(a), ib = static_cast<std::size_t>(b);
  const std::vector<double> task = task_values(m, margs, {m.task[ia].name, m.task[ib].name});
  // the same closure per pose as a generic VSI map, and the mass matrix: its estimate
  machines::Resolved generic = r;
  generic.accelerator.reset();
  VsiMapRequest est;
  est.machine = &generic;
  est.outer_values = av;
  est.inner_values = bv;
  est.figures = !o.no_figures;
  const io::Formats formats = io::parse_formats(o.format);
  est.formats = formats;
  check_map_budget(estimate_vsi_maps(est, kInertiaSecondsPerPoseLimb), o.force, "inertia-map");
  install_interrupt_handlers();
  io::StagedDir out(o.out);
  const auto t0 = std::chrono::steady_clock::now();

  const Grid G{m, model, ia, ib, av, bv, task};
  std::vector<Cell> cells;
  std::vector<double> drive;
  sweep(G, cells, drive);
  check_finite(G, cells, drive);
  const std::string fixed = fixed_text(G);
  io::write_grid(out.folder(), inertia_grid(G, cells, drive, fixed, r.origin), formats, "inertia", "inertia");
  if (!o.no_figures) draw_figures(G, cells, drive, fixed, out);
  std::vector<std::string> ours = {"inertia.csv", "inertia.h5", "coupling.png", "drive_inertia.png", "coupling.npy",
                                   "M_min_kg.npy", "M_max_kg.npy", "status.npy", "*_inertia_kg.npy", "*_inertia_kg_m2.npy"};
  for (const auto& t : m.task) ours.push_back(t.name + ".npy");
  remove_stale_outputs(o.out, out.folder(), ours);
  out.commit();
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  print_summary(G, r.origin, cells, drive, fixed);
  fmt::print("wrote {} in {:.3f} s\n", o.out, secs);
}

const Command reg([](CLI::App& app) {
  auto opt = std::make_shared<Options>();
  auto* sub = app.add_subcommand(
      "inertia-map",
      "Maps of the dynamic coupling of a machine with masses over two task coordinates: the largest normalised "
      "coupling of M(x), its extreme eigenvalues and the inertia each drive feels");
  add_machine_flags(sub, opt->machine, false);
  sub->add_option("--grid", opt->grid,
                  "NAME=FROM:TO:N (mm or deg), twice: the map's two task coordinates; NAME=N or NAME alone: over the "
                  "file's range of NAME, N (default 41) points")
      ->required();
  sub->add_option("--pose", opt->machine.pose, "the other task coordinates: name=value,... (mm and deg)");
  sub->add_flag("--strict-ranges", opt->machine.strict_ranges,
                "a --pose value or grid end outside the machine file's ranges is an error (exit 3), not a warning");
  sub->add_option("--out", opt->out,
                  "output folder: inertia.csv (grid columns; coupling; M_min_kg, M_max_kg: the extreme eigenvalues of M "
                  "with angular coordinates per machine size; <actuator>_inertia_kg or _kg_m2: the diagonal of the "
                  "actuator-space M_q; status), coupling.png, drive_inertia.png")
      ->required();
  sub->add_flag("--no-figures", opt->no_figures, "no PNG figures (the data files only)");
  sub->add_option("--format", opt->format,
                  "csv (default), npy, hdf5, or a list such as csv,npy: inertia.csv; one <field>.npy per column "
                  "(coupling.npy, M_min_kg.npy, ...) + status.npy + one <axis>.npy per coordinate; inertia.h5");
  sub->add_flag("--force", opt->force, "run a grid estimated to take more than an hour");
  sub->callback([opt] { run(*opt); });
});

}  // namespace
}  // namespace pkm::cli
