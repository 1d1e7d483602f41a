// The one dispatch point of --machine (see include/pkm/machines/registry.hpp).
#include "pkm/machines/registry.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <filesystem>

#include "builtin_machines.hpp"
#include "pkm/io/machine_format1.hpp"
#include "pkm/machines/dedicated.hpp"
#include "pkm/machines/ptt3_2r/file.hpp"
#include "pkm/machines/upr_pru/accelerator.hpp"
#include "pkm/machines/upr_pru/file.hpp"
#include "pkm/mechanism/chain.hpp"
#include "pkm/mechanism/limbs.hpp"
#include "pkm/mechanism/mobility.hpp"
#include "pkm/mechanism/pose.hpp"

namespace pkm::machines {

namespace {

/// A dedicated file's values, then the user's --set on top.
io::Parameters merged(io::Parameters base, const io::Parameters& set) {
  for (const auto& [k, v] : set) base[k] = v;
  return base;
}

void check_machine(const Resolved& r) {
  const auto mob = mechanism::mobility(r.machine);
  if (!mob.ok())
    throw InvalidInput(fmt::format(
        "{}: the mobility check fails: 6 - rank of the constraint wrenches at home = {} (rank {}), but the file "
        "has {} task coordinates of the parallel part and {} actuated joints; the three must be equal",
        r.origin, mob.mobility, mob.constraint_rank, mob.task, mob.actuators));
  // a limb whose compliance is singular by construction (e.g. constraint wrenches but no segment)
  mechanism::PoseData d;
  mechanism::reset_to_home(r.machine, d);
  std::vector<stiffness::Limb> limbs;
  try {
    limbs = mechanism::stiffness_limbs(r.machine, d);
  } catch (const PoseError&) {
    return;  // a machine singular at home is a pose problem, reported by the commands that evaluate it
  } catch (const InvalidInput& e) {
    throw InvalidInput(fmt::format("{}: {}", r.origin, e.what()));
  }
  mechanism::check_task_coordinates(r.machine, d, limbs, r.origin);
}

bool looks_like_path(const std::string& s) {
  return s.find('/') != std::string::npos || s.find('.') != std::string::npos || std::filesystem::exists(s);
}

}  // namespace

std::vector<std::string> builtin_names() {
  std::vector<std::string> n;
  for (const auto& [name, text] : detail::builtin_files()) n.push_back(name);
  std::sort(n.begin(), n.end());
  return n;
}

const std::string& builtin_text(const std::string& name) {
  for (const auto& [n, text] : detail::builtin_files())
    if (n == name) return text;
  throw InvalidInput(fmt::format("no built-in machine named '{}' (built-in: {})", name, fmt::join(builtin_names(), ", ")));
}

Resolved resolve(const std::string& name_or_path, const io::Parameters& set) {
  Resolved r;
  const bool builtin = !looks_like_path(name_or_path) &&
                       std::any_of(detail::builtin_files().begin(), detail::builtin_files().end(),
                                   [&](const auto& f) { return f.first == name_or_path; });
  const DedicatedFormat* dedicated = nullptr;  // the dedicated format behind the machine, if any
  if (builtin) {
    r.origin = "built-in " + name_or_path;
    dedicated = find_dedicated_format(name_or_path);
    r.machine = io::parse_format1(builtin_text(name_or_path), "machines/" + name_or_path + ".yaml (built-in)", set);
  } else {
    if (!std::filesystem::exists(name_or_path))
      throw InvalidInput(fmt::format("--machine: '{}' does not exist, and is not a built-in machine ({})", name_or_path,
                                     fmt::join(builtin_names(), ", ")));
    if (!std::filesystem::is_regular_file(name_or_path))
      throw InvalidInput(fmt::format("--machine: '{}' is not a regular file", name_or_path));
    const std::string kind = io::machine_file_kind(name_or_path);  // "pkm-machine/1" or a dedicated name
    dedicated = find_dedicated_format(kind);
    if (kind == io::kFormat1) {
      r.origin = "format-1 file " + name_or_path;
      r.machine = io::load_format1(name_or_path, set);
    } else if (dedicated) {
      // the file's values as the parameters of the built-in description of the same machine,
      // then the user's --set on top
      r.origin = fmt::format("dedicated file {} (machine: {})", name_or_path, kind);
      r.machine = io::parse_format1(builtin_text(kind), fmt::format("{} (as machines/dedicated/{}.yaml)", name_or_path, kind),
                                    merged(dedicated->read(name_or_path), set));
      r.machine.file = name_or_path;
    } else if (kind.empty()) {
      throw InvalidInput(fmt::format("{}: not a machine file: it has neither 'format: pkm-machine/1' nor a 'machine:' "
                                     "key naming a dedicated machine ({})",
                                     name_or_path, fmt::join(dedicated_format_names(), ", ")));
    } else {
      throw InvalidInput(fmt::format("{}: unknown machine file kind '{}': expected 'format: pkm-machine/1' or "
                                     "'machine: NAME' with NAME one of {}",
                                     name_or_path, kind, fmt::join(dedicated_format_names(), ", ")));
    }
  }
  if (dedicated && dedicated->accelerator) r.accelerator = dedicated->accelerator(r.machine, set);
  check_machine(r);
  return r;
}

}  // namespace pkm::machines
