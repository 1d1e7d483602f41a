#pragma once
/// \file Machine files (YAML). Every machine file has a top-level key `machine:` naming its
/// type; the rest is that machine's parameters in engineering units (mm, deg, kg, kg*m^2, MPa).
#include <string>

#include "pkm/machines/upr_pru/model.hpp"

namespace pkm::io {

/// The `machine:` key of a machine file. Throws InvalidInput if unreadable.
std::string machine_type(const std::string& path);

/// Loads a 2-UPR-PRU machine file (keys: machine, geometry{l1,l2,l3,l}, limbs{upr{d,E,G},
/// pru{d,E,G}}; all required; mm and N/mm^2). Throws InvalidInput listing every problem with
/// its line and column, and validates the model.
machines::upr_pru::Model load_upr_pru(const std::string& path);

/// `--machine` resolution for the 2-UPR-PRU: the built-in name "2upr-pru" (seed 000, Table 1)
/// or the path of a machine file of that type.
machines::upr_pru::Model resolve_upr_pru(const std::string& name_or_path);

}  // namespace pkm::io
