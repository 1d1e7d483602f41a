// Task coordinates in file units for messages (see include/pkm/io/task_text.hpp).
// io layer: outputs
#include "pkm/io/task_text.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

#include "pkm/core/error.hpp"
#include "pkm/core/units.hpp"
#include "pkm/mechanism/chain.hpp"
#include "pkm/mechanism/closure.hpp"

namespace pkm::io {

const char* task_unit(const mechanism::Machine& m, std::size_t i) { return m.task.at(i).angular ? "deg" : "mm"; }
double task_scale(const mechanism::Machine& m, std::size_t i) { return m.task.at(i).angular ? units::deg : 1.0; }

std::string describe_task(const mechanism::Machine& m, const std::vector<double>& task,
                          const std::vector<std::size_t>& skip) {
  std::vector<std::string> s;
  for (std::size_t i = 0; i < m.task.size() && i < task.size(); ++i)
    if (std::find(skip.begin(), skip.end(), i) == skip.end())
      s.push_back(fmt::format("{} = {:.6g} {}", m.task[i].name, task[i] / task_scale(m, i), task_unit(m, i)));
  return fmt::format("{}", fmt::join(s, ", "));
}

std::string range_violation(const mechanism::Machine& m, std::size_t i, double value, const std::string& what) {
  const auto& t = m.task.at(i);
  if (!t.has_range || (value >= t.min && value <= t.max)) return {};
  const double sc = task_scale(m, i);
  return fmt::format("{}: {} = {:g} {} is outside the range of {} in the machine file, [{:g}, {:g}] {}", what, t.name,
                     value / sc, task_unit(m, i), t.name, t.min / sc, t.max / sc, task_unit(m, i));
}

mechanism::PoseData solve_pose_checked(const mechanism::Machine& m, const std::vector<double>& task) {
  mechanism::PoseData d;
  mechanism::reset_to_home(m, d);
  const PoseStatus s = mechanism::close_loops(m, task, d);
  if (s != PoseStatus::ok)
    throw PoseError(s, fmt::format("{}: {}{}", m.name, s == PoseStatus::unreachable ? "outside the workspace: " : "",
                                   d.message.empty() ? fmt::format("{} at {}", to_string(s), describe_task(m, task))
                                                     : d.message));
  return d;
}

}  // namespace pkm::io
