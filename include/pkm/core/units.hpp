#pragma once
/// \file The one unit system inside pkm, and conversions from engineering units.
///
/// Inside the library every quantity is in: length mm, force N, moment N*mm, stress and
/// modulus MPa = N/mm^2, mass tonne (t), time s, angle rad. Derived: velocity mm/s, inertia
/// t*mm^2, energy N*mm (= mJ), power N*mm/s (= mW), gravity 9810 mm/s^2. This set is consistent:
/// 1 t * 1 mm/s^2 = 1 N. Files and the CLI use engineering units (mm, deg, N, N*mm or N*m, MPa,
/// kg, kg*m^2) and convert at the boundary with the constants below.
#include <numbers>

namespace pkm::units {

inline constexpr double deg = std::numbers::pi / 180.0;    ///< 1 degree in rad
inline constexpr double kg = 1e-3;                         ///< 1 kg in t
inline constexpr double kg_m2 = 1e3;                       ///< 1 kg*m^2 in t*mm^2
inline constexpr double N_m = 1e3;                         ///< 1 N*m in N*mm
inline constexpr double m = 1e3;                           ///< 1 m in mm
inline constexpr double W = 1e3;                           ///< 1 W in N*mm/s
inline constexpr double GPa = 1e3;                         ///< 1 GPa in MPa
inline constexpr double standard_gravity = 9810.0;         ///< g in mm/s^2

}  // namespace pkm::units
