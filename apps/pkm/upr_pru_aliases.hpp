#pragma once
// The 2-UPR-PRU's older pose flags of seed 000, kept working on the commands that take a pose:
// --beta (deg), --gamma (deg), --z (mm of o below O) stand for --pose beta=...,gamma=...,z=...
// (on a machine without those task coordinates they are an error naming its coordinates).
#include "machine_args.hpp"

namespace pkm::cli {

/// Registers --beta, --gamma and --z on `sub` as pose aliases of `a`.
void add_upr_pru_pose_aliases(CLI::App* sub, MachineArgs& a);

}  // namespace pkm::cli
