#pragma once
/// \file The 2-UPR-PRU parallel manipulator of seed 000: constant model.
///
/// Frames (seed 000, Sec. 1.1): fixed O-xyz with O the centre of B1B2, x along B3O, y toward
/// B1, z down (right-handed); moving o-uvw with o the centre of A1A2, u along A3o, v toward
/// A1. Limbs 1, 2: UPR (U at B_i on the base, actuated P along B_iA_i, R at A_i about u);
/// limb 3: PRU (actuated P along x on the base, R at B3 about y, U at A3 about y and u).
#include <string>

#include "pkm/beam/section.hpp"

namespace pkm::machines::upr_pru {

/// Constant description: geometry (mm), limb sections and materials (MPa).
struct Model {
  double l1 = 135.0;   ///< |oA1| = |oA2|, mm
  double l2 = 400.0;   ///< |OB1| = |OB2|, mm
  double l3 = 172.5;   ///< |oA3|, mm
  double l = 550.0;    ///< |B3A3|, length of the PRU link, mm
  beam::Section upr_section = beam::Section::solid_circle(100.0);  ///< both UPR rods
  beam::Material upr_material{210000.0, 80000.0};
  beam::Section pru_section = beam::Section::solid_circle(100.0);
  beam::Material pru_material{210000.0, 80000.0};

  /// The parameters of seed 000, Table 1 (d = 100 mm, E = 210 GPa, G = 80 GPa).
  static Model table1() { return Model{}; }

  /// Throws InvalidInput listing every problem (non-positive or non-finite length, modulus...).
  void validate() const;
};

/// The built-in name of this machine in machine files and on the command line.
inline constexpr const char* kName = "2upr-pru";

}  // namespace pkm::machines::upr_pru
