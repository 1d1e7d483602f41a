// pkm machine check FILE: loads a machine (any kind), reports mobility, home pose, actuators,
// wrench systems and the stiffness at home, and draws the machine at home, so that a user sees
// at once whether the file says what they meant. pkm machine list: the built-in machines.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "command.hpp"
#include "common.hpp"
#include "machine_args.hpp"
#include "pkm/core/units.hpp"
#include "pkm/io/json.hpp"
#include "pkm/io/output.hpp"
#include "pkm/mechanism/chain.hpp"
#include "pkm/mechanism/closure.hpp"
#include "pkm/mechanism/limbs.hpp"
#include "pkm/mechanism/mobility.hpp"
#include "pkm/mechanism/pose.hpp"
#include "pkm/plot/machine_scene.hpp"
#include "pkm/stiffness/assembly.hpp"
#include "pkm/stiffness/indices.hpp"

namespace pkm::cli {
namespace {

struct Options {
  MachineArgs machine;
  std::string png;
  bool no_figure = false;
};

std::string vec_text(const Vec3& v) { return fmt::format("({}, {}, {})", fmt_num(v.x()), fmt_num(v.y()), fmt_num(v.z())); }

/// The joint limits of the file and the joint values at home against them.
void report_limits(const mechanism::Machine& m) {
  using mechanism::JointType;
  std::vector<std::string> lines;
  bool outside = false;
  auto one = [&](const mechanism::Joint& J, const std::string& owner, bool head) {
    const auto& l = J.limits;
    if (!l.present) return;
    auto deg = [](double v) { return v / units::deg; };
    std::string lim, home;
    bool in = true;
    switch (J.type) {
      case JointType::R:
      case JointType::P: {
        const bool ang = J.type == JointType::R;
        const double v = J.actuated && !head ? J.offset : 0.0;  // head joints: their task value, 0 at home
        lim = ang ? fmt::format("[{:g}, {:g}] deg", deg(l.min[0]), deg(l.max[0]))
                  : fmt::format("[{:g}, {:g}] mm", l.min[0], l.max[0]);
        home = ang ? fmt::format("{:.6g} deg", deg(v)) : fmt::format("{:.6g} mm", v);
        in = v >= l.min[0] && v <= l.max[0];
        break;
      }
      case JointType::U:
        lim = fmt::format("[[{:g}, {:g}], [{:g}, {:g}]] deg", deg(l.min[0]), deg(l.max[0]), deg(l.min[1]), deg(l.max[1]));
        home = "0, 0 deg";
        in = l.min[0] <= 0 && l.max[0] >= 0 && l.min[1] <= 0 && l.max[1] >= 0;
        break;
      case JointType::C:
        lim = fmt::format("angle [{:g}, {:g}] deg, slide [{:g}, {:g}] mm", deg(l.min[0]), deg(l.max[0]), l.min[1], l.max[1]);
        home = "0 deg, 0 mm";
        in = l.min[0] <= 0 && l.max[0] >= 0 && l.min[1] <= 0 && l.max[1] >= 0;
        break;
      case JointType::S:
        lim = fmt::format("cone {:g} deg about {}", deg(l.cone), vec_text(l.axis));
        home = "0 deg";
        break;
    }
    outside = outside || !in;
    lines.push_back(fmt::format("  {:<10} {:<6} {} {}: at home {} ({})", owner, J.name, mechanism::to_string(J.type), lim,
                                home, in ? "inside" : "OUTSIDE"));
  };
  for (const auto& L : m.limbs)
    for (const auto& J : L.joints) one(J, L.name, false);
  for (const auto& J : m.head.joints) one(J, "head", true);
  if (lines.empty()) {
    fmt::print("joint limits: none\n");
    return;
  }
  fmt::print("joint limits (values at home against them):\n");
  for (const auto& l : lines) fmt::print("{}\n", l);
  if (outside) fmt::print(stderr, "pkm: warning (limit): {}: a joint is outside its limits at home\n", m.name);
}

/// The bodies and drives the dynamics commands will use (or that there are none).
void report_masses(const mechanism::Machine& m) {
  int bodies = 0, drives = 0;
  double mass = 0;
  auto count = [&](const std::optional<mechanism::Body>& b) {
    if (b && (b->mass > 0 || !b->inertia.isZero(0.0))) {
      ++bodies;
      mass += b->mass;
    }
  };
  for (const auto& l : m.limbs)
    for (const auto& J : l.joints) {
      count(J.body);
      drives += J.drive_inertia > 0;
    }
  count(m.platform_body);
  for (const auto& J : m.head.joints) {
    count(J.body);
    drives += J.drive_inertia > 0;
  }
  if (bodies == 0) {
    fmt::print("masses: none (no dynamics: inverse-dynamics, inertia-map and machining need `body` keys)\n");
    return;
  }
  const Vec3 g = m.gravity / units::m;
  fmt::print("masses: {} bodies, {:.6g} kg in all; {} drive inertia{}; gravity [{:g}, {:g}, {:g}] m/s^2\n", bodies,
             mass / units::kg, drives, drives == 1 ? "" : "s", g.x(), g.y(), g.z());
}

/// The corners of the task ranges and their centre, each closed from home: how many close (and
/// the statuses of those that do not), and the range of every pose coordinate that is not a task
/// coordinate over the poses that close. A platform meant to translate shows whether its angles
/// stay at home (a U joint's axes in the wrong order tilt it, and the mobility test cannot see it);
/// parasitic motions show their size.
void report_ranges(const mechanism::Machine& m) {
  std::vector<std::size_t> ranged;
  std::vector<double> centre;
  for (std::size_t i = 0; i < m.task.size(); ++i) {
    const auto& t = m.task[i];
    const bool r = t.has_range && t.max > t.min;
    if (r) ranged.push_back(i);
    centre.push_back(r ? 0.5 * (t.min + t.max) : t.pose_index >= 0 ? m.home(t.pose_index) : 0.0);
  }
  if (ranged.empty()) return;
  std::array<bool, 6> is_task{};
  for (const auto& t : m.task)
    if (t.pose_index >= 0) is_task[static_cast<std::size_t>(t.pose_index)] = true;
  std::array<double, 6> lo, hi;
  lo.fill(INFINITY);
  hi.fill(-INFINITY);
  std::size_t counts[5] = {0, 0, 0, 0, 0};
  std::string first_failed;
  const std::size_t corners = std::size_t{1} << ranged.size();
  mechanism::PoseData home, d;
  mechanism::reset_to_home(m, home);  // (once: each corner starts from a copy)
  for (std::size_t c = 0; c <= corners; ++c) {  // (c == corners: the centre)
    std::vector<double> task = centre;
    if (c < corners)
      for (std::size_t b = 0; b < ranged.size(); ++b) {
        const auto& t = m.task[ranged[b]];
        task[ranged[b]] = (c >> b) & 1 ? t.max : t.min;
      }
    d = home;
    const PoseStatus s = mechanism::close_loops(m, task, d);
    ++counts[static_cast<std::size_t>(s) < 5 ? static_cast<std::size_t>(s) : 1];
    if (s != PoseStatus::ok && first_failed.empty())
      first_failed = fmt::format("{} at {}", to_string(s), describe_task(m, task));
    if (s != PoseStatus::ok && s != PoseStatus::limit) continue;
    for (std::size_t k = 0; k < 6; ++k) {
      lo[k] = std::min(lo[k], d.pose(static_cast<Eigen::Index>(k)));
      hi[k] = std::max(hi[k], d.pose(static_cast<Eigen::Index>(k)));
    }
  }
  std::vector<std::string> st;
  const char* names[5] = {"ok", "unreachable", "singular", "ill-conditioned", "limit"};
  for (std::size_t k = 0; k < 5; ++k)
    if (counts[k]) st.push_back(fmt::format("{} {}", counts[k], names[k]));
  fmt::print("over the ranges ({} corners and the centre, each closed from home): {}{}\n", corners, fmt::join(st, ", "),
             first_failed.empty() ? "" : fmt::format(" (the first not ok: {})", first_failed));
  std::vector<std::string> moved;
  for (std::size_t k = 0; k < 6; ++k) {
    if (is_task[k] || !(lo[k] <= hi[k])) continue;
    const bool angle = k >= 3;
    const double scale = angle ? units::deg : 1.0, tiny = 1e-9 * (angle ? 1.0 : mechanism::machine_size(m));
    auto v = [&](double x) { return std::abs(x) < tiny ? std::string("0") : fmt::format("{:.6g}", x / scale); };
    moved.push_back(
        lo[k] == hi[k] || hi[k] - lo[k] < tiny
            ? fmt::format("{} {} {}", m.coordinate_names[k], v(lo[k]), angle ? "deg" : "mm")
            : fmt::format("{} [{}, {}] {}", m.coordinate_names[k], v(lo[k]), v(hi[k]), angle ? "deg" : "mm"));
  }
  if (!moved.empty()) fmt::print("  the other pose coordinates there: {}\n", fmt::join(moved, ", "));
}

// long-function: the check report of one machine, printed in order (name, parameters, coordinates,
// task, mobility, home, limbs, stiffness at home, drawing); left whole in issue 15, whose item 3
// changes how it prints actuator values.
void run(const Options& o) {
  const auto r = resolve_machine(o.machine);
  const auto& m = r.machine;
  fmt::print("{} ({})\n", m.name, r.origin);
  if (!m.description.empty()) fmt::print("  {}\n", m.description);
  if (!m.source.empty()) fmt::print("  source: {}\n", m.source);
  if (!m.parameters.empty()) {
    std::vector<std::string> p;
    for (const auto& [k, v] : m.parameters) p.push_back(fmt::format("{} = {:g}", k, v));
    fmt::print("parameters: {}\n", fmt::join(p, ", "));
  }
  const char axis[3] = {'x', 'y', 'z'};
  fmt::print("pose coordinates: x, y, z (mm), {} (deg): R = R_{}({}) R_{}({}) R_{}({})\n",
             fmt::join(std::vector<std::string>(m.coordinate_names.begin() + 3, m.coordinate_names.end()), ", "),
             axis[m.rotation_axes[0]], m.coordinate_names[3], axis[m.rotation_axes[1]], m.coordinate_names[4],
             axis[m.rotation_axes[2]], m.coordinate_names[5]);
  std::vector<std::string> t;
  for (std::size_t i = 0; i < m.task.size(); ++i) {
    const auto& c = m.task[i];
    t.push_back(c.has_range ? fmt::format("{} [{:g}, {:g}] {}", c.name, c.min / task_scale(m, i), c.max / task_scale(m, i),
                                          task_unit(m, i))
                            : fmt::format("{} ({})", c.name, task_unit(m, i)));
  }
  fmt::print("task coordinates: {}\n", fmt::join(t, ", "));
  const auto mob = mechanism::mobility(m);
  fmt::print("mobility: 6 - rank of the constraint wrenches at home ({}) = {} = {} task coordinates of the parallel part "
             "= {} actuated joints: ok\n",
             mob.constraint_rank, mob.mobility, mob.task, mob.actuators);

  mechanism::PoseData d;
  mechanism::reset_to_home(m, d);
  fmt::print("home: {}\n", io::readings_text(io::pose_readings(m, d, false), "{:g}"));
  const Vec3 o_B = mechanism::reference_point(m, d);
  fmt::print("reference point o: {} mm in the platform frame, {} mm in the base frame at home\n", vec_text(m.point),
             vec_text(o_B));
  fmt::print("actuators at home: {}\n", io::readings_text(io::actuator_readings(m, d), "{:.4f}", true));

  fmt::print("limbs:\n");
  std::vector<stiffness::Limb> limbs;
  std::string singular;
  try {
    limbs = mechanism::stiffness_limbs(m, d);
  } catch (const PoseError& e) {
    singular = e.what();
  }
  for (std::size_t i = 0; i < m.limbs.size(); ++i) {
    const auto& L = m.limbs[i];
    std::vector<std::string> j;
    int f = 0;
    for (const auto& J : L.joints) {
      j.push_back(fmt::format("{}{} {}", mechanism::to_string(J.type), J.actuated ? "*" : "", J.name));
      f += mechanism::freedoms(J.type);
    }
    std::string w;
    if (!limbs.empty()) {
      const auto k = limbs[i].W_O.cols();
      const int act = L.actuated >= 0 ? 1 : 0;
      w = fmt::format("; wrenches: {} actuation + {} constraint", act, k - act);
    }
    fmt::print("  {:<10} {} ({} freedoms; {} segment{}{})\n", L.name, fmt::join(j, " - "), f, L.segments.size(),
               L.segments.size() == 1 ? "" : "s", w);
  }
  if (m.head.present()) {
    std::vector<std::string> h;
    for (const auto& J : m.head.joints) h.push_back(fmt::format("{} {}", mechanism::to_string(J.type), J.name));
    fmt::print("head: {}; tool tip at home {} mm\n", fmt::join(h, " - "), vec_text(m.head.tool));
  }
  report_masses(m);
  report_limits(m);
  report_ranges(m);
  std::optional<stiffness::Result> res_home;
  if (singular.empty()) {
    Vec6 W = Vec6::Zero();
    W(2) = 1.0;
    try {
      res_home = stiffness::evaluate(limbs, o_B, W);
    } catch (const PoseError& e) {
      singular = e.what();
    }
  }
  if (!singular.empty()) {
    fmt::print("stiffness at home: not available, the home pose is singular: {}\n", singular);
    fmt::print(stderr,
               "pkm: warning (singular): {} is singular at home, although the mobility check passes (an architecture "
               "singularity if every pose is): {}\n",
               m.name, singular);
  } else {
    const auto& res = *res_home;
    const double span = res.conditioning.span;
    fmt::print("stiffness at home: eigenvalues at o span {:.1f} decades ({}; softest: {})\n", std::log10(span),
               span > stiffness::ill_conditioned_span ? "ill-conditioned, beyond 8 decades" : "ok",
               stiffness::soft_direction_text(res.conditioning));
    if (span > stiffness::ill_conditioned_span)
      fmt::print(stderr, "pkm: warning (ill-conditioned): {} at home: {}\n", m.name,
                 stiffness::ill_conditioned_reason(res.conditioning, Vec6::Zero(), mechanism::machine_size(m)));
    fmt::print("stiffness at home, at o (base axes):\n");
    print_matrix("  K (N/mm, N, N*mm/rad):", res.K_o);
    const auto ci = stiffness::classic_indices(res.K_o);
    fmt::print("  eig(K_tt) = {}, {}, {} N/mm; eig(K_rr) = {}, {}, {} N*mm/rad\n",
               fmt_num(ci.translational_eigenvalues(0)), fmt_num(ci.translational_eigenvalues(1)),
               fmt_num(ci.translational_eigenvalues(2)), fmt_num(ci.rotational_eigenvalues(0)),
               fmt_num(ci.rotational_eigenvalues(1)), fmt_num(ci.rotational_eigenvalues(2)));
    fmt::print("  compliance diagonal: dx/Fx {} dy/Fy {} dz/Fz {} mm/N, rx/Mx {} ry/My {} rz/Mz {} rad/(N*mm)\n",
               fmt_num(res.C_o(0, 0)), fmt_num(res.C_o(1, 1)), fmt_num(res.C_o(2, 2)), fmt_num(res.C_o(3, 3)),
               fmt_num(res.C_o(4, 4)), fmt_num(res.C_o(5, 5)));
  }
  if (o.no_figure) return;
  std::string png = o.png;
  if (png.empty()) {
    std::string stem = m.name;
    for (char& c : stem)
      if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    png = stem + "_home.png";
  }
  require(std::filesystem::path(png).extension() == ".png", fmt::format("--png: expected a .png file name, got '{}'", png));
  auto sc = plot::machine_scene(m, d, fmt::format("{} at home", m.name));
  sc.notes.insert(sc.notes.begin(), {r.origin, "home: " + io::readings_text(io::pose_readings(m, d, false), "{:g}")});
  // stage beside the target and rename: no half-written figure is ever left behind
  const std::filesystem::path target = std::filesystem::absolute(png);
  io::StagedDir staged(target.parent_path());
  plot::draw_scene(staged.path(target.filename().string()).string(), sc);
  staged.commit();
  fmt::print("drawing at home: {}\n", png);
}

const Command reg([](CLI::App& app) {
  auto* top = app.add_subcommand("machine", "Machine files: check one, list the built-in machines");
  top->require_subcommand(1);
  auto opt = std::make_shared<Options>();
  auto* check = top->add_subcommand(
      "check", "Load a machine, report mobility, home pose, actuators, limbs and the stiffness at home, and draw it");
  check->add_option("machine", opt->machine.machine, "built-in name or machine file")->required();
  check->add_option("--set", opt->machine.set, "parameter values: name=value,... (file units)");
  check->add_option("--png", opt->png, "drawing of the machine at home (default: <name>_home.png here)");
  check->add_flag("--no-figure", opt->no_figure, "no drawing");
  check->callback([opt] { run(*opt); });
  auto* list = top->add_subcommand("list", "The built-in machines (the gallery machines/*.yaml)");
  list->callback([] {
    for (const auto& n : machines::builtin_names()) {
      const auto r = machines::resolve(n);
      std::vector<std::string> t;
      for (const auto& c : r.machine.task) t.push_back(c.name);
      fmt::print("{:<10} {} — task {}\n", n, r.machine.name, fmt::join(t, ", "));
    }
  });
});

}  // namespace
}  // namespace pkm::cli
