#pragma once
/// \file The even-asphere workpiece surface of the seed-001 benchmark (docs/machining.md, "The benchmark").
///
/// z(x, y) = z0 - sag(r), r = sqrt(x^2 + y^2),
/// sag(r) = c r^2 / (1 + sqrt(1 - (1 + k) c^2 r^2)) + A4 r^4.
/// All lengths in mm; A4 in mm^-3 (the note's 2 m^-3 is 2e-9 mm^-3).
#include "pkm/spatial/types.hpp"

namespace pkm::machining {

/// sag and its first three derivatives with respect to r at one radius.
struct SagDerivs {
  double s = 0;   ///< sag, mm
  double s1 = 0;  ///< d sag / dr, 1
  double s2 = 0;  ///< d2 sag / dr2, 1/mm
  double s3 = 0;  ///< d3 sag / dr3, 1/mm^2
};

/// Constant description of an even asphere (rotationally symmetric about the world z axis).
struct EvenAsphere {
  double z0 = 100.0;                   ///< height of the vertex, mm
  double radius_of_curvature = 400.0;  ///< 1/c at the vertex, mm (> 0)
  double conic = -1.5;                 ///< conic constant k
  double a4 = 2e-9;                    ///< fourth-order coefficient A4, mm^-3
  double aperture = 100.0;             ///< largest radius of the part, mm

  /// The benchmark surface of the note: z0 = 100 mm, 1/c = 400 mm, k = -1.5, A4 = 2 m^-3, r <= 100 mm.
  static EvenAsphere benchmark() { return {}; }

  /// Throws InvalidInput when a parameter is not finite, 1/c or the aperture is not positive, or the
  /// conic part is undefined inside the aperture (1 - (1 + k) c^2 r^2 <= 0).
  void validate() const;
};

/// sag, sag', sag'', sag''' at radius r (mm, 0 <= r). Closed form: sag' = c r / sqrt(u) + 4 A4 r^3,
/// sag'' = c / u^(3/2) + 12 A4 r^2, sag''' = 3 (1 + k) c^3 r / u^(5/2) + 24 A4 r, u = 1 - (1 + k) c^2 r^2.
SagDerivs sag(const EvenAsphere& s, double r);

/// Surface height z(x, y), mm.
double height(const EvenAsphere& s, double x, double y);

/// Slope of the surface: (dz/dx, dz/dy) = -sag'(r) (x, y) / r (zero at the vertex).
Eigen::Vector2d slope(const EvenAsphere& s, double x, double y);

/// Upward unit normal (-dz/dx, -dz/dy, 1) / |.| at (x, y).
Vec3 normal(const EvenAsphere& s, double x, double y);

}  // namespace pkm::machining
