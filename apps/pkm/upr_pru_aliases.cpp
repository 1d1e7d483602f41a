#include "upr_pru_aliases.hpp"

namespace pkm::cli {

void add_upr_pru_pose_aliases(CLI::App* sub, MachineArgs& a) {
  add_pose_alias(sub, a, "beta", "beta", "2-UPR-PRU: beta, deg (same as --pose beta=...)");
  add_pose_alias(sub, a, "gamma", "gamma", "2-UPR-PRU: gamma, deg (same as --pose gamma=...)");
  add_pose_alias(sub, a, "z", "z", "2-UPR-PRU: height z of o, mm (same as --pose z=...)");
}

}  // namespace pkm::cli
