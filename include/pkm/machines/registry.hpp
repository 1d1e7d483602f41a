#pragma once
/// \file The one dispatch point of `--machine`: a built-in name, a dedicated file
/// (`machine: 2upr-pru`, `machine: 3ptt-2r`) or a format-1 file (`format: pkm-machine/1`)
/// becomes one generic machine description and, where the machine has one, an accelerator (a
/// dedicated kernel giving the generic path's numbers faster: the 2-UPR-PRU's VSI maps).
///
/// The built-in names are the gallery files machines/<name>.yaml, compiled into the binary.
/// A dedicated file is read by its own loader and translated by its table (dedicated.hpp) into
/// the parameters of the built-in format-1 description of the same machine, so the geometry is
/// written once, in that file. The studies that reproduce a paper construct the paper's
/// dedicated model themselves (upr_pru::Model::table1(), ptt3_2r::Model::defaults()).
#include <memory>
#include <string>
#include <vector>

#include "pkm/io/expression.hpp"
#include "pkm/mechanism/model.hpp"
#include "pkm/workspace/vsi_map.hpp"

namespace pkm::machines {

/// What `--machine` resolved to.
struct Resolved {
  mechanism::Machine machine;  ///< the generic description: every stiffness command runs on it
  std::string origin;          ///< for messages: "built-in 2upr-pru", "format-1 file m.yaml", ...
  /// Optional accelerator of VSI maps (a dedicated kernel giving the generic path's numbers
  /// faster); only for built-in names and dedicated files, never for a format-1 file.
  std::shared_ptr<const workspace::VsiMapAccelerator> accelerator;
};

/// Resolves `name_or_path` (a built-in name, or a path to a YAML file of either kind) with the
/// parameter overrides `set` (--set; names of the format-1 description's parameters). Runs the
/// mobility check. Throws InvalidInput (unknown name, unreadable or invalid file, bad --set).
/// The accelerator follows `set` when it names only parameters of the dedicated model (the
/// 2-UPR-PRU's geometry and sections); otherwise there is none (the generic path computes).
Resolved resolve(const std::string& name_or_path, const io::Parameters& set = {});

/// The built-in machine names, sorted.
std::vector<std::string> builtin_names();
/// The format-1 YAML text of a built-in machine; InvalidInput for an unknown name.
const std::string& builtin_text(const std::string& name);

}  // namespace pkm::machines
