#pragma once
/// \file The rate of a sampled quantity (the energy T + U along a machining run) by second-order
/// three-point differences on an uneven time grid: the derivative at t_k of the parabola through
/// three neighbouring samples (one-sided at the ends). Shared by every machining simulation's
/// power balance tau . q_dot + F . v_tip = d(T + U)/dt.
#include <cstddef>
#include <vector>

namespace pkm::machining {

/// dE/dt at every sample of (t, E) (n >= 3; empty for fewer).
inline std::vector<double> three_point_rates(const std::vector<double>& t, const std::vector<double>& E) {
  const std::size_t n = t.size();
  std::vector<double> r;
  if (n < 3 || E.size() != n) return r;
  r.resize(n);
  auto deriv = [&](std::size_t a, std::size_t b, std::size_t c, std::size_t at) {
    const double ta = t[a], tb = t[b], tc = t[c], x = t[at];
    return E[a] * ((x - tb) + (x - tc)) / ((ta - tb) * (ta - tc)) + E[b] * ((x - ta) + (x - tc)) / ((tb - ta) * (tb - tc)) +
           E[c] * ((x - ta) + (x - tb)) / ((tc - ta) * (tc - tb));
  };
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t a = k == 0 ? 0 : (k == n - 1 ? n - 3 : k - 1);
    r[k] = deriv(a, a + 1, a + 2, k);
  }
  return r;
}

/// Sets every sample's energy_rate (d(T + U)/dt) and power_residual (power_actuators +
/// power_tool - energy_rate) from the samples' path.t and energy (any sample type with those fields).
template <class Sample>
void set_power_balance(std::vector<Sample>& samples) {
  std::vector<double> times, energies;
  for (const auto& s : samples) {
    times.push_back(s.path.t);
    energies.push_back(s.energy);
  }
  const std::vector<double> rates = three_point_rates(times, energies);
  for (std::size_t i = 0; i < rates.size(); ++i) {
    samples[i].energy_rate = rates[i];
    samples[i].power_residual = samples[i].power_actuators + samples[i].power_tool - samples[i].energy_rate;
  }
}

}  // namespace pkm::machining
