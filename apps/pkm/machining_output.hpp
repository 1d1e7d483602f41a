#pragma once
// Shared by `pkm machining` and `pkm reproduce seed001`: run one machining case and stage its
// trajectory.csv, summary.json and figures (units and columns: docs/machining.md).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "pkm/io/output.hpp"
#include "pkm/io/table.hpp"
#include "pkm/machines/ptt3_2r/machining.hpp"
#include "pkm/mechanism/model.hpp"

namespace pkm::cli {

/// True when `m` has the 3PTT-2R's layout of the seed-001 outputs: task x, y, z and two head R
/// joints, actuators three limb joints and the two head joints.
bool has_seed001_layout(const mechanism::Machine& m);

struct MachiningRun {
  std::string machine;  ///< as given on the command line
  machining::MachiningCase mc;
  std::vector<machines::ptt3_2r::Sample> samples;
  machines::ptt3_2r::Summary summary;
};

/// Runs the case on `m` (has_seed001_layout) through the generic tool-pose inverse and dynamics
/// (machining/any_machine.hpp); with `progress`, a progress line on stderr (only when stderr is a
/// terminal). Throws InvalidInput when `m` has another layout.
MachiningRun run_machining(const mechanism::Machine& m, const std::string& machine_label,
                           const machining::MachiningCase& mc, bool progress);

/// The summary.json object (keys carry units).
nlohmann::json machining_summary_json(const MachiningRun& run);

/// trajectory.csv, trajectory.npy (a structured array) or trajectory.h5.
std::string trajectory_file(io::TableFormat f);

/// Stages `<prefix>trajectory.csv` (or .npy, .h5: `format`), `<prefix>summary.json` and the PNG figures
/// `<prefix>surface_path.png`, `path_plan.png`, `z_time.png`, `efforts.png`, `effort_split.png`,
/// `coupling.png`. Returns the figure file names (without prefix).
std::vector<std::string> stage_machining_outputs(io::StagedDir& dir, const std::string& prefix,
                                                 const MachiningRun& run,
                                                 io::TableFormat format = io::TableFormat::csv);

}  // namespace pkm::cli
