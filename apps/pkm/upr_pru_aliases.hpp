#pragma once
// The 2-UPR-PRU's older flags of seed 000, kept working:
// - on the commands that take a pose, --beta (deg), --gamma (deg), --z (mm of o below O) stand
//   for --pose beta=...,gamma=...,z=... (on a machine without those task coordinates they are an
//   error naming its coordinates);
// - on `pkm vsi-map`, --beta FROM:TO:N and --gamma FROM:TO:N (deg) with --z heights (mm) stand
//   for a beta x gamma map at each height.
#include <string>
#include <vector>

#include "machine_args.hpp"
#include "vsi_maps.hpp"

namespace pkm::cli {

/// Registers --beta, --gamma and --z on `sub` as pose aliases of `a`.
void add_upr_pru_pose_aliases(CLI::App* sub, MachineArgs& a);

/// The 2-UPR-PRU's map flags of `pkm vsi-map` (texts as given).
struct UprPruMapFlags {
  std::string z_list, beta, gamma;
  bool given() const { return !z_list.empty() || !beta.empty() || !gamma.empty(); }
};

/// Registers --z, --beta and --gamma on `sub` (vsi-map's 2-UPR-PRU form).
void add_upr_pru_map_flags(CLI::App* sub, UprPruMapFlags& f);

/// Sets the grid of `req` (beta outer, gamma inner, one map per height z) from the flags, on a
/// machine with the task coordinates beta, gamma and z; `free` gets their names. InvalidInput
/// for an incomplete form, a machine without those coordinates, or out-of-range values.
void upr_pru_map_grid(const mechanism::Machine& m, const UprPruMapFlags& f, VsiMapRequest& req,
                      std::vector<std::string>& free);

}  // namespace pkm::cli
