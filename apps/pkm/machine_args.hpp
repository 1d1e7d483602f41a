#pragma once
// The machine and pose flags every machine command shares, parsed once: --machine (built-in
// name, dedicated file or format-1 file; required), --set name=value,... (parameters), --pose
// name=value,... (task coordinates, mm and deg), and the pose aliases that a machine's own
// older flags register beside its study (add_pose_alias). No flag here names a machine.
#include <CLI/CLI.hpp>

#include <list>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "pkm/io/task_text.hpp"
#include "pkm/machines/registry.hpp"
#include "pkm/mechanism/model.hpp"
#include "pkm/mechanism/pose.hpp"
#include "pkm/stiffness/assembly.hpp"

namespace pkm::cli {

/// A flag --<flag> VALUE that stands for --pose <coordinate>=VALUE (file units).
struct PoseAlias {
  std::string flag;        ///< without the dashes
  std::string coordinate;  ///< the task coordinate it sets
  std::optional<double> value;
};

struct MachineArgs {
  std::string machine;
  std::string set;   ///< "name=value,..."
  std::string pose;  ///< "name=value,..."
  std::list<PoseAlias> aliases;  ///< registered by add_pose_alias (a list: CLI11 keeps references)
  bool strict_ranges = false;  ///< --strict-ranges: a task value outside the file's ranges is an error
};

/// Adds --machine (required: a command defaults to no machine; a missing one is reported by
/// resolve_machine() with the built-in names) and --set; with `pose`, --pose and --strict-ranges.
void add_machine_flags(CLI::App* sub, MachineArgs& a, bool pose);

/// Adds --<flag> VALUE as an alias of --pose <coordinate>=VALUE; `help` says whose flag it is.
void add_pose_alias(CLI::App* sub, MachineArgs& a, const std::string& flag, const std::string& coordinate,
                    const std::string& help);

/// "a=1,b=2" -> [(a, 1), (b, 2)]; finite numbers, names not repeated.
std::vector<std::pair<std::string, double>> parse_assignments(const std::string& flag, const std::string& text);

/// --machine with --set through the one dispatch point.
machines::Resolved resolve_machine(const MachineArgs& a);

/// The task values (internal units, Machine::task order) from --pose and the pose aliases.
/// Every task coordinate must be given except those in `free` (set to their home value, e.g. the
/// grid coordinates of a map); unknown or repeated names are errors naming the valid ones. A
/// given value outside the file's `ranges` is a warning on stderr (check_range()).
std::vector<double> task_values(const mechanism::Machine& m, const MachineArgs& a,
                                const std::vector<std::string>& free = {});

/// Task coordinate i at `value` (internal units) against its range in the file (if any): a
/// warning on stderr naming the coordinate and the range, or with `strict` a PoseError (status
/// limit, exit 3). `what` prefixes the message (e.g. "--pose").
void check_range(const mechanism::Machine& m, std::size_t i, double value, bool strict, const std::string& what);

/// The task coordinates in file units, the pose's message and the closure that names the pose:
/// io/task_text.hpp (the library's, shared with the Python module).
using io::describe_task;
using io::solve_pose_checked;
using io::task_scale;
using io::task_unit;

/// A map's grid along one task coordinate: "name=FROM:TO:N" (file units), "name=N" or "name" (the
/// file's range, N or 41 points) -> (task index, values in internal units). The ends are checked
/// against the file's range (check_range, strict as --strict-ranges).
std::pair<int, std::vector<double>> parse_grid(const mechanism::Machine& m, const std::string& text, bool strict);

/// The conditioning status of the stiffness evaluated at a pose (ok or ill_conditioned, as
/// stiffness::conditioning_status()) and its reason; when ill-conditioned, a warning on stderr
/// naming the pose and the criterion (`pkm stiffness` and `fe-check` print the same one).
struct ConditioningNote {
  PoseStatus status = PoseStatus::ok;
  std::string reason;
};
ConditioningNote warn_conditioning(const mechanism::Machine& m, const std::vector<double>& task,
                                   const stiffness::Result& res);

/// A warning on stderr when the file's gravity is not of the size of a planet's (0.1 .. 100 m/s^2,
/// or zero): a gravity written in mm/s^2 would make every weight 1000 times too large.
void warn_gravity(const mechanism::Machine& m);


}  // namespace pkm::cli
