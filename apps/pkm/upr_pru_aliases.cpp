#include "upr_pru_aliases.hpp"

#include <cmath>
#include <fmt/format.h>
#include <set>

#include "common.hpp"
#include "pkm/core/error.hpp"
#include "pkm/core/units.hpp"

namespace pkm::cli {

void add_upr_pru_pose_aliases(CLI::App* sub, MachineArgs& a) {
  add_pose_alias(sub, a, "beta", "beta", "2-UPR-PRU: beta, deg (same as --pose beta=...)");
  add_pose_alias(sub, a, "gamma", "gamma", "2-UPR-PRU: gamma, deg (same as --pose gamma=...)");
  add_pose_alias(sub, a, "z", "z", "2-UPR-PRU: height z of o, mm (same as --pose z=...)");
}

void add_upr_pru_map_flags(CLI::App* sub, UprPruMapFlags& f) {
  sub->add_option("--z", f.z_list, "2-UPR-PRU form: heights z_o, mm, comma-separated (one map each)");
  sub->add_option("--beta", f.beta, "2-UPR-PRU form: beta grid FROM:TO:N, deg");
  sub->add_option("--gamma", f.gamma, "2-UPR-PRU form: gamma grid FROM:TO:N, deg");
}

void upr_pru_map_grid(const mechanism::Machine& m, const UprPruMapFlags& f, VsiMapRequest& req,
                      std::vector<std::string>& free) {
  if (f.z_list.empty() || f.beta.empty() || f.gamma.empty())
    throw InvalidInput("the 2-UPR-PRU form needs --beta FROM:TO:N, --gamma FROM:TO:N and --z heights");
  for (const char* n : {"beta", "gamma", "z"})
    if (m.task_index(n) < 0)
      throw InvalidInput(fmt::format("--beta/--gamma/--z: {} has no task coordinate '{}'; use --grid and --pose", m.name, n));
  req.outer = m.task_index("beta");
  req.inner = m.task_index("gamma");
  req.layer = m.task_index("z");
  for (double b : parse_range("--beta", f.beta)) {
    if (!(std::abs(b) < 90)) throw InvalidInput(fmt::format("--beta: angles must be inside (-90, 90) deg, got {}", b));
    req.outer_values.push_back(b * units::deg);
  }
  for (double x : parse_range("--gamma", f.gamma)) {
    if (!(std::abs(x) < 90)) throw InvalidInput(fmt::format("--gamma: angles must be inside (-90, 90) deg, got {}", x));
    req.inner_values.push_back(x * units::deg);
  }
  if (req.outer_values.size() < 2 || req.inner_values.size() < 2)
    throw InvalidInput("--beta and --gamma need N >= 2 (a map needs at least 2 x 2 poses)");
  std::set<double> seen;
  for (double z : parse_list("--z", f.z_list)) {
    if (!(z > 0)) throw InvalidInput(fmt::format("--z: heights must be positive (o below the base, z down), got {}", z));
    if (!seen.insert(z).second) throw InvalidInput(fmt::format("--z: height {} is given twice", z));
    req.layer_values.push_back(z);
  }
  free = {"beta", "gamma", "z"};
}

}  // namespace pkm::cli
