#pragma once
/// \file Beam cross-sections and materials.
#include <string>

namespace pkm::beam {

/// Cross-section properties of a straight beam in its local frame (z along the beam axis,
/// x and y the principal axes of the section).
struct Section {
  double A = 0;    ///< area, mm^2
  double Asx = 0;  ///< shear area for a force along local x, mm^2
  double Asy = 0;  ///< shear area for a force along local y, mm^2
  double Ix = 0;   ///< second moment of area about local x, mm^4
  double Iy = 0;   ///< second moment of area about local y, mm^4
  double J = 0;    ///< torsion constant (polar moment for a circle), mm^4
  double d = 0;    ///< diameter of a solid circle, mm (0 for a general section)

  /// Solid circle of diameter d (mm). `shear_factor` multiplies A to give the shear areas;
  /// the default 1 (shear area = A) is the choice that reproduces seed 000 (its eq. 7 uses A).
  static Section solid_circle(double d, double shear_factor = 1.0);

  /// Throws InvalidInput naming `where` if a property is not finite or not positive.
  void validate(const std::string& where) const;
};

/// Linear elastic isotropic material.
struct Material {
  double E = 0;  ///< Young's modulus, MPa (N/mm^2)
  double G = 0;  ///< shear modulus, MPa
  /// Throws InvalidInput naming `where` if E or G is not finite and positive.
  void validate(const std::string& where) const;
  /// Poisson's ratio E / (2 G) - 1 (for solvers that take E and nu).
  double poisson() const { return E / (2.0 * G) - 1.0; }
};

}  // namespace pkm::beam
