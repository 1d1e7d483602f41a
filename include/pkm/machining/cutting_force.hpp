#pragma once
/// \file The cutting force of the seed-001 benchmark (docs/machining.md, "The benchmark"; Table 2 of seed 001:
/// 30 N, spindle 800 rpm).
///
/// Force the workpiece exerts on the tool tip, N:
///   F = sigma(t) (1 + a sin(2 pi f_tooth t)) (-F_t e_t + F_n n),  F_n = sqrt(F^2 - F_t^2),
/// e_t the unit tool-tip velocity projected on the tangent plane (the path direction), n the upward
/// normal, f_tooth = rpm / 60 * teeth. The ripple amplitude a is 0 (off) by default.
#include "pkm/machining/tool_state.hpp"

namespace pkm::machining {

/// Parameters of the cutting force.
struct CuttingForceModel {
  double total = 30.0;         ///< |F| at sigma = 1 without ripple, N
  double tangential = 12.0;    ///< F_t, N (0 <= F_t <= total)
  double spindle_rpm = 800.0;  ///< spindle speed, rev/min
  int teeth = 2;               ///< cutting edges per revolution
  double ripple = 0.0;         ///< relative ripple amplitude a (0 = off, 0 <= a < 1)

  /// Throws InvalidInput for non-finite values, F_t > F, negative values, teeth < 1 or a outside [0, 1).
  void validate() const;
  /// F_n = sqrt(F^2 - F_t^2), N.
  double normal() const;
  /// Tooth-passing frequency, Hz.
  double tooth_frequency() const { return spindle_rpm / 60.0 * teeth; }
};

/// The force and its two parts (N, world frame).
struct CuttingForce {
  Vec3 tangential = Vec3::Zero();  ///< -scale F_t e_t
  Vec3 normal = Vec3::Zero();      ///< scale F_n n
  Vec3 total = Vec3::Zero();       ///< sum
  double scale = 0;                ///< sigma (1 + ripple term)
};

/// Cutting force at time t (s) with ramp factor sigma, for the tool state ts.
CuttingForce cutting_force(const CuttingForceModel& m, double t, double sigma, const ToolState& ts);

}  // namespace pkm::machining
