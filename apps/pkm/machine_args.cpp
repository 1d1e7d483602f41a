#include <algorithm>
#include <cctype>

#include "machine_args.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <set>

#include "common.hpp"
#include "pkm/core/units.hpp"
#include "pkm/io/text.hpp"
#include "pkm/machines/dedicated.hpp"
#include "pkm/mechanism/chain.hpp"
#include "pkm/mechanism/closure.hpp"
#include "pkm/mechanism/pose.hpp"

namespace pkm::cli {

namespace {
std::string task_names(const mechanism::Machine& m) {
  std::vector<std::string> n;
  for (std::size_t i = 0; i < m.task.size(); ++i) n.push_back(fmt::format("{} ({})", m.task[i].name, task_unit(m, i)));
  return fmt::format("{}", fmt::join(n, ", "));
}
}  // namespace


void add_machine_flags(CLI::App* sub, MachineArgs& a, bool pose) {
  sub->add_option("--machine", a.machine,
                  fmt::format("(required) built-in name ({}), a format-1 machine file or a dedicated file (machine: {})",
                              fmt::join(machines::builtin_names(), ", "),
                              fmt::join(machines::dedicated_format_names(), " / ")));
  sub->add_option("--set", a.set, "parameter values of the machine file: name=value,... (file units)");
  if (!pose) return;
  sub->add_option("--pose", a.pose, "task coordinates: name=value,... (mm and deg), e.g. z=320,a=5,b=-4");
  sub->add_flag("--strict-ranges", a.strict_ranges,
                "a task value outside the machine file's ranges is an error (exit 3), not a warning");
}

void add_pose_alias(CLI::App* sub, MachineArgs& a, const std::string& flag, const std::string& coordinate,
                    const std::string& help) {
  a.aliases.push_back({flag, coordinate, std::nullopt});
  sub->add_option("--" + flag, a.aliases.back().value, help);
}

std::vector<std::pair<std::string, double>> parse_assignments(const std::string& flag, const std::string& text) {
  std::vector<std::pair<std::string, double>> out;
  std::set<std::string> seen;
  if (text.empty()) return out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = text.find(',', start);
    const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos)
      throw InvalidInput(fmt::format("{}: expected name=value, got '{}' in '{}'", flag, item, text));
    std::string name = item.substr(0, eq);
    while (!name.empty() && std::isspace(static_cast<unsigned char>(name.back()))) name.pop_back();
    while (!name.empty() && std::isspace(static_cast<unsigned char>(name.front()))) name.erase(name.begin());
    if (name.empty()) throw InvalidInput(fmt::format("{}: a name is missing before '=' in '{}'", flag, item));
    const double v = parse_list(fmt::format("{} {}", flag, name), item.substr(eq + 1), 1)[0];
    if (!seen.insert(name).second) throw InvalidInput(fmt::format("{}: '{}' is given twice", flag, name));
    out.emplace_back(name, v);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

machines::Resolved resolve_machine(const MachineArgs& a) {
  if (a.machine.empty())
    throw InvalidInput(fmt::format("--machine is required: a built-in name ({}) or a machine file (docs/machine-format.md)",
                                   fmt::join(machines::builtin_names(), ", ")));
  io::Parameters set;
  for (const auto& [k, v] : parse_assignments("--set", a.set)) set[k] = v;
  return machines::resolve(a.machine, set);
}

std::vector<double> task_values(const mechanism::Machine& m, const MachineArgs& a,
                                const std::vector<std::string>& free) {
  auto given = parse_assignments("--pose", a.pose);
  for (const auto& al : a.aliases) {
    if (!al.value) continue;
    const std::string& name = al.coordinate;
    if (m.task_index(name) < 0)
      throw InvalidInput(fmt::format("--{}: {} has no task coordinate '{}'; its task coordinates are {} (use --pose)",
                                     al.flag, m.name, name, task_names(m)));
    for (const auto& g : given)
      if (g.first == name) throw InvalidInput(fmt::format("--{} and --pose {}=... both given", al.flag, name));
    given.emplace_back(name, require_finite("--" + al.flag, *al.value));
  }
  std::vector<double> task(m.task.size(), 0.0);
  std::vector<bool> set(m.task.size(), false);
  for (const auto& [name, v] : given) {
    const int i = m.task_index(name);
    if (i < 0) {
      const int c = m.coordinate_index(name);
      throw InvalidInput(fmt::format("--pose: '{}' is not a task coordinate of {}{}; give {}", name, m.name,
                                     c >= 0 ? " (it follows from the limbs: parasitic motion)" : "", task_names(m)));
    }
    for (const auto& f : free)
      if (f == name) throw InvalidInput(fmt::format("--pose: '{}' is a grid coordinate here; leave it out of --pose", name));
    const auto k = static_cast<std::size_t>(i);
    task[k] = v * task_scale(m, k);
    set[k] = true;
    check_range(m, k, task[k], a.strict_ranges, "--pose");
  }
  std::vector<std::string> missing;
  for (std::size_t i = 0; i < m.task.size(); ++i) {
    if (set[i]) continue;
    const bool is_free = std::find(free.begin(), free.end(), m.task[i].name) != free.end();
    const auto& t = m.task[i];
    const double home = t.pose_index >= 0 ? m.home(t.pose_index) : 0.0;
    if (is_free) {
      task[i] = home;
      continue;
    }
    missing.push_back(fmt::format("{} ({}, home {:g})", t.name, task_unit(m, i), home / task_scale(m, i)));
  }
  if (!missing.empty())
    throw InvalidInput(fmt::format("--pose: missing {} of {}; its task coordinates are {}", fmt::join(missing, ", "),
                                   m.name, task_names(m)));
  return task;
}

void check_range(const mechanism::Machine& m, std::size_t i, double value, bool strict, const std::string& what) {
  const std::string msg = io::range_violation(m, i, value, what);
  if (msg.empty()) return;
  if (strict) throw PoseError(PoseStatus::limit, msg + " (--strict-ranges)");
  fmt::print(stderr, "pkm: warning: {} (the ranges are the default extent of maps and the range a pose is checked "
                     "against; --strict-ranges makes this an error)\n", msg);
}

/// Grid points along a coordinate given without FROM:TO: over the file's range.
inline constexpr int kDefaultGridPoints = 41;

/// "name=FROM:TO:N", "name=N" or "name" (the file's range, N or 41 points) -> (task index,
/// values in internal units).
std::pair<int, std::vector<double>> parse_grid(const mechanism::Machine& m, const std::string& text, bool strict) {
  const auto eq = text.find('=');
  const std::string name = text.substr(0, eq);
  const int i = m.task_index(name);
  if (i < 0) {
    std::vector<std::string> n;
    for (const auto& t : m.task) n.push_back(t.name);
    // "a:-10:10:5" (a colon for the '='): name the form it meant
    const auto colon = name.find(':');
    const std::string head = colon == std::string::npos ? "" : name.substr(0, colon);
    const std::string hint = !head.empty() && m.task_index(head) >= 0
                                 ? fmt::format("; did you mean --grid {}={}?", head, name.substr(colon + 1))
                                 : "";
    throw InvalidInput(fmt::format("--grid: '{}' is not a task coordinate of {} (task coordinates: {}; the form is "
                                   "NAME=FROM:TO:N, NAME=N or NAME){}",
                                   io::printable(name, 40), m.name, fmt::join(n, ", "), hint));
  }
  const auto k = static_cast<std::size_t>(i);
  const std::string spec = eq == std::string::npos ? "" : text.substr(eq + 1);
  std::vector<double> v;
  if (spec.find(':') == std::string::npos) {  // over the file's range
    const auto& t = m.task[k];
    if (!t.has_range)
      throw InvalidInput(fmt::format("--grid {}: the machine file gives no range for {}; write --grid {}=FROM:TO:N", name,
                                     name, name));
    const double n = spec.empty() ? kDefaultGridPoints : parse_list("--grid " + name + " (points)", spec, 1).front();
    if (!(n >= 2 && n <= 1e6 && n == std::floor(n)))
      throw InvalidInput(fmt::format("--grid {}={}: the number of points must be a whole number from 2 to 1000000", name, spec));
    const double s = task_scale(m, k);
    for (int j = 0; j < static_cast<int>(n); ++j) v.push_back((t.min + (t.max - t.min) * j / (n - 1)) / s);
  } else {
    v = parse_range("--grid " + name, spec);
  }
  if (v.size() < 2) throw InvalidInput(fmt::format("--grid {}: a map needs N >= 2", name));
  for (double& x : v) x *= task_scale(m, k);
  for (double x : {v.front(), v.back()}) check_range(m, k, x, strict, "--grid");
  return {i, v};
}


void warn_gravity(const mechanism::Machine& m) {
  const double g = m.gravity.norm() / units::m;  // m/s^2
  if (g != 0 && (g < 0.1 || g > 100))
    fmt::print(stderr, "pkm: warning: {}: gravity |g| = {:g} m/s^2 (the file's unit is m/s^2: Earth's is 9.81)\n", m.name, g);
}

ConditioningNote warn_conditioning(const mechanism::Machine& m, const std::vector<double>& task,
                                   const stiffness::Result& res) {
  const double size = mechanism::machine_size(m);
  ConditioningNote n;
  n.status = stiffness::conditioning_status(res.conditioning.span, res.D_o, size);
  n.reason = stiffness::ill_conditioned_reason(res.conditioning, res.D_o, size);
  if (n.status == PoseStatus::ill_conditioned)
    fmt::print(stderr, "pkm: warning (ill-conditioned): {}: {}; the linear results below need care\n",
               describe_task(m, task), n.reason);
  return n;
}

}  // namespace pkm::cli
