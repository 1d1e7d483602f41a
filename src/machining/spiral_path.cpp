#include "pkm/machining/spiral_path.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "pkm/core/error.hpp"

namespace pkm::machining {

void SpiralLaw::validate() const {
  auto pos = [](double v) { return std::isfinite(v) && v > 0; };
  require(pos(pitch), fmt::format("spiral: pitch must be > 0 mm, got {}", pitch));
  require(pos(feed), fmt::format("spiral: feed must be > 0 mm/s, got {}", feed));
  require(pos(c_rate_max), fmt::format("spiral: the C-rate limit must be > 0 rad/s, got {}", c_rate_max));
  require(pos(ramp_time), fmt::format("spiral: the ramp time must be > 0 s, got {}", ramp_time));
  require(pos(r_end), fmt::format("spiral: the end radius must be > 0 mm, got {}", r_end));
  require(pos(dt), fmt::format("spiral: the sample spacing must be > 0 s, got {}", dt));
  require(substeps >= 1, fmt::format("spiral: substeps must be >= 1, got {}", substeps));
  // Duration bound: the plan path length over the slowest plan speed.
  const double psi_end = r_end / b();
  const double a = feed / c_rate_max;
  const double t_bound = ramp_time + psi_end * std::sqrt(r_end * r_end + a * a) / feed;
  require(t_bound / dt < 1e7, fmt::format("spiral: about {:.3g} samples; at most 1e7 (raise dt)", t_bound / dt));
}

double SpiralLaw::b() const {
  return pitch / (2.0 * std::numbers::pi);
}

void ramp(double t, double ramp_time, double& sigma, double& sigma_dot) {
  if (t <= 0) {
    sigma = sigma_dot = 0;
    return;
  }
  if (t >= ramp_time) {
    sigma = 1;
    sigma_dot = 0;
    return;
  }
  const double s = t / ramp_time;
  sigma = s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
  sigma_dot = 30.0 * s * s * (1.0 - s) * (1.0 - s) / ramp_time;
}

namespace {
// psi_dot = sigma v_f / D, D = sqrt(b^2 psi^2 + a^2).
double psi_rate(const SpiralLaw& law, double t, double psi) {
  double sg, sgd;
  ramp(t, law.ramp_time, sg, sgd);
  const double b = law.b(), a = law.feed / law.c_rate_max;
  return sg * law.feed / std::sqrt(b * b * psi * psi + a * a);
}
double rk4(const SpiralLaw& law, double t, double psi, double h, int n) {
  for (int i = 0; i < n; ++i) {
    const double k1 = psi_rate(law, t, psi);
    const double k2 = psi_rate(law, t + 0.5 * h, psi + 0.5 * h * k1);
    const double k3 = psi_rate(law, t + 0.5 * h, psi + 0.5 * h * k2);
    const double k4 = psi_rate(law, t + h, psi + h * k3);
    psi += h * (k1 + 2.0 * k2 + 2.0 * k3 + k4) / 6.0;
    t += h;
  }
  return psi;
}
}  // namespace

PathPoint evaluate_law(const SpiralLaw& law, double t, double psi) {
  PathPoint p;
  p.t = t;
  p.psi = psi;
  ramp(t, law.ramp_time, p.sigma, p.sigma_dot);
  const double b = law.b(), a = law.feed / law.c_rate_max;
  const double D = std::sqrt(b * b * psi * psi + a * a);
  p.psi_dot = p.sigma * law.feed / D;
  // d/dt (sigma v_f / D) = sigma_dot v_f / D - sigma v_f b^2 psi psi_dot / D^3
  p.psi_ddot = p.sigma_dot * law.feed / D - p.sigma * law.feed * b * b * psi * p.psi_dot / (D * D * D);
  p.r = b * psi;
  p.r_dot = b * p.psi_dot;
  p.r_ddot = b * p.psi_ddot;
  return p;
}

std::vector<PathPoint> sample_spiral(const SpiralLaw& law) {
  law.validate();
  const double psi_end = law.r_end / law.b();
  const double h = law.dt / law.substeps;
  std::vector<PathPoint> out;
  double psi = 0;
  for (long k = 0;; ++k) {
    const double t = static_cast<double>(k) * law.dt;
    out.push_back(evaluate_law(law, t, psi));
    const double next = rk4(law, t, psi, h, law.substeps);
    if (next >= psi_end) {
      // Bisection on the step length tau in (0, dt] for psi(t + tau) = psi_end.
      double lo = 0, hi = law.dt;
      for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (lo + hi);
        const int n = std::max(1, static_cast<int>(std::ceil(mid / h)));
        (rk4(law, t, psi, mid / n, n) < psi_end ? lo : hi) = mid;
      }
      const double tau = 0.5 * (lo + hi);
      if (tau > 1e-9 * law.dt)
        out.push_back(evaluate_law(law, t + tau, psi_end));
      else
        out.back() = evaluate_law(law, t, psi_end);
      return out;
    }
    psi = next;
  }
}

}  // namespace pkm::machining
