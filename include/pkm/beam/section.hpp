#pragma once
/// \file Beam cross-sections and materials.
#include <string>

namespace pkm::beam {

/// Cross-section properties of a straight beam in its local frame (z along the beam axis,
/// x and y the principal axes of the section).
struct Section {
  /// What the section looks like (for a solid mesh); `general` has only the properties.
  enum class Shape { general, circle, tube, rectangle, box };
  double A = 0;    ///< area, mm^2
  double Asx = 0;  ///< shear area for a force along local x, mm^2
  double Asy = 0;  ///< shear area for a force along local y, mm^2
  double Ix = 0;   ///< second moment of area about local x, mm^4
  double Iy = 0;   ///< second moment of area about local y, mm^4
  double J = 0;    ///< torsion constant (polar moment for a circle), mm^4
  double d = 0;    ///< diameter of a solid circle, mm (0 for any other section)
  Shape shape = Shape::general;
  /// Dimensions of the shape, mm: tube outer diameter D and wall t; rectangle width b along
  /// local x and height h along local y; box b, h and wall t (0 where the shape has none).
  double D = 0, b = 0, h = 0, t = 0;

  /// Solid circle of diameter d (mm). `shear_factor` multiplies A to give the shear areas;
  /// the default 1 (shear area = A) is the choice that reproduces seed 000 (its eq. 7 uses A).
  static Section solid_circle(double d, double shear_factor = 1.0);
  /// Circular tube, outer diameter D, wall t (0 < t < D/2): A = pi/4 (D^2 - Di^2),
  /// Ix = Iy = pi/64 (D^4 - Di^4), J = Ix + Iy (exact for a circular tube), Di = D - 2t;
  /// shear areas A.
  static Section tube(double D, double t);
  /// Solid rectangle, width b along local x, height h along local y: A = b h,
  /// Ix = b h^3/12, Iy = h b^3/12, J = l s^3 (1/3 - 0.21 (s/l)(1 - (s/l)^4/12)) with s, l the
  /// shorter and longer side (Roark); shear areas A.
  static Section rectangle(double b, double h);
  /// Rectangular box, outer b x h as rectangle(), wall t (0 < 2t < min(b, h)):
  /// A = b h - bi hi, Ix = (b h^3 - bi hi^3)/12, Iy = (h b^3 - hi bi^3)/12 (bi = b - 2t,
  /// hi = h - 2t), J = 2 t (b - t)^2 (h - t)^2 / ((b - t) + (h - t)) (Bredt, wall midline);
  /// shear areas A.
  static Section box(double b, double h, double t);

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
