#pragma once
/// \file The dedicated 2-UPR-PRU machine file (`machine: 2upr-pru`), kept working beside
/// format 1: keys machine, geometry{l1,l2,l3,l}, limbs{upr{d,E,G}, pru{d,E,G}}; mm, N/mm^2.
#include <string>

#include "pkm/machines/dedicated.hpp"
#include "pkm/machines/upr_pru/model.hpp"

namespace pkm::machines::upr_pru {

/// Loads a dedicated 2-UPR-PRU file. All keys are required. Throws InvalidInput listing every
/// problem with its line and column, and validates the model.
Model load_file(const std::string& path);

/// The dedicated file in format-1 terms: each row a parameter of machines/2upr-pru.yaml, the key
/// of the dedicated file that gives it, and its unit (every field of Model).
const std::vector<Format1Field<Model>>& format1_fields();

}  // namespace pkm::machines::upr_pru
