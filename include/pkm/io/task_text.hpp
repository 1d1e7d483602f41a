#pragma once
/// \file Task coordinates in file units (mm or deg) for messages and outputs: the one place a pose
/// is written from task values, the range check's message, and the loop closure with a message
/// that names the pose. Shared by the CLI (apps/pkm) and the Python module (python/).
/// io layer: outputs (above mechanism; README layer table)
#include <cstddef>
#include <string>
#include <vector>

#include "pkm/mechanism/model.hpp"
#include "pkm/mechanism/pose.hpp"

namespace pkm::io {

/// "deg" or "mm" of task coordinate i; the factor from file units to internal units (rad or mm).
const char* task_unit(const mechanism::Machine& m, std::size_t i);
double task_scale(const mechanism::Machine& m, std::size_t i);

/// "beta = 30 deg, gamma = 0 deg, z = 400 mm" for the task values (internal units), in file units
/// with 6 significant digits. The coordinates in `skip` (task indices) are left out.
std::string describe_task(const mechanism::Machine& m, const std::vector<double>& task,
                          const std::vector<std::size_t>& skip = {});

/// Empty when task coordinate i at `value` (internal units) is inside the machine file's range of
/// it (or the file gives none); otherwise "WHAT: name = v unit is outside the range of name in the
/// machine file, [from, to] unit" (the caller warns or throws, and says how to change that).
std::string range_violation(const mechanism::Machine& m, std::size_t i, double value, const std::string& what);

/// Closes the loops at `task` from home (mechanism::close_loops(), closure.hpp), throwing PoseError
/// (exit 3) unless ok: "NAME: outside the workspace: ..." for an unreachable pose, the closure's
/// own message where it has one, else the status at the pose in file units.
mechanism::PoseData solve_pose_checked(const mechanism::Machine& m, const std::vector<double>& task);

}  // namespace pkm::io
