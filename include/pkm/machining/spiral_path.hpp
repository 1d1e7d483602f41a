#pragma once
/// \file The Archimedean spiral tool path of the seed-001 benchmark and its time law
/// (docs/machining.md, "The benchmark").
///
/// Plan path r = b psi, b = pitch / (2 pi), from the pole outwards. Time law
///   psi_dot = sigma(t) v_f / sqrt(r^2 + (v_f / w_max)^2),
///   sigma(t) = 10 s^3 - 15 s^4 + 6 s^5, s = min(t / t_ramp, 1)  (quintic ramp),
/// so the plan feed tends to v_f away from the pole and psi_dot <= w_max everywhere. psi(t) is
/// integrated with classical RK4 on fine sub-steps; psi_dot and psi_ddot are then evaluated from the
/// law itself (analytic in psi and t), so positions, velocities and accelerations are consistent.
#include <vector>

namespace pkm::machining {

/// Parameters of the spiral and its time law. Lengths mm, time s, rates rad/s.
struct SpiralLaw {
  double pitch = 5.0;       ///< radial step-over per turn, mm
  double feed = 50.0;       ///< v_f, mm/s (3 m/min = 50 mm/s)
  double c_rate_max = 1.0;  ///< w_max, rad/s
  double ramp_time = 1.0;   ///< length of the quintic ramp, s
  double r_end = 100.0;     ///< the path ends when r reaches r_end, mm
  double dt = 0.01;         ///< sample spacing, s
  int substeps = 20;        ///< RK4 steps per sample

  /// Throws InvalidInput unless every value is finite and positive (substeps >= 1, dt <= ramp_time
  /// is not required) and the path has at most 10^7 samples.
  void validate() const;
  /// b = pitch / (2 pi), mm/rad.
  double b() const;
};

/// One sample of the time law.
struct PathPoint {
  double t = 0;          ///< time, s
  double sigma = 0;      ///< ramp factor, 1
  double sigma_dot = 0;  ///< d sigma / dt, 1/s
  double psi = 0;        ///< spiral angle, rad
  double psi_dot = 0;    ///< rad/s
  double psi_ddot = 0;   ///< rad/s^2
  double r = 0;          ///< b psi, mm
  double r_dot = 0;      ///< mm/s
  double r_ddot = 0;     ///< mm/s^2
};

/// sigma(t) and d sigma / dt of the quintic ramp 10 s^3 - 15 s^4 + 6 s^5, s = t / t_ramp clamped to [0, 1].
void ramp(double t, double ramp_time, double& sigma, double& sigma_dot);

/// The law's derivatives at (t, psi): fills sigma, psi_dot, psi_ddot, r, r_dot, r_ddot.
PathPoint evaluate_law(const SpiralLaw& law, double t, double psi);

/// Samples every law.dt from t = 0 (psi = 0) until r = law.r_end; the last sample is the exact end
/// time (found by bisection on the RK4 integral), so it may be closer than dt to the one before.
std::vector<PathPoint> sample_spiral(const SpiralLaw& law);

}  // namespace pkm::machining
