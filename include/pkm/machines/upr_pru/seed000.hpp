#pragma once
/// \file The published numbers of seed 000 (Rao, Xu, Chen, Trans. CSAM 52(11), 2021):
/// Table 2 cases, Table 3 theory and ANSYS rows, eqs. 23 and 24. Units: mm, N, N*mm, rad.
/// The moments of "1 N*m" in Table 2 are 1000 N*mm. Table 3 prints the case-3 dz exponent as
/// e-3; eq. 23 times the wrench gives e-4 (typo corrected here). The same numbers are in
/// tests/data/seed000_2upr_pru.json, and a test checks that both copies agree.
#include <array>

#include "pkm/machines/upr_pru/kinematics.hpp"
#include "pkm/spatial/types.hpp"

namespace pkm::machines::upr_pru::seed000 {

struct Case {
  int number;
  Pose pose;      ///< beta, gamma (rad), z (mm)
  Vec6 wrench;    ///< at o: N, N*mm
  Vec6 theory;    ///< Table 3 theory row: dx dy dz (mm), rx ry rz (rad)
  Vec6 ansys;     ///< Table 3 simulation (ANSYS) row
};

/// The three cases of Table 2 with their Table 3 rows.
std::array<Case, 3> cases();
/// Eq. 23: case-3 theoretical compliance at o.
Mat6 eq23_compliance();
/// Eq. 24: case-3 ANSYS compliance at o.
Mat6 eq24_compliance();

}  // namespace pkm::machines::upr_pru::seed000
