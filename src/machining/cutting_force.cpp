#include "pkm/machining/cutting_force.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "pkm/core/error.hpp"

namespace pkm::machining {

void CuttingForceModel::validate() const {
  require(std::isfinite(total) && std::isfinite(tangential) && std::isfinite(spindle_rpm) && std::isfinite(ripple),
          "cutting force: every value must be a finite number");
  require(
      total >= 0 && tangential >= 0 && tangential <= total,
      fmt::format("cutting force: need 0 <= tangential <= total, got tangential {} N, total {} N", tangential, total));
  require(spindle_rpm >= 0, fmt::format("cutting force: spindle speed must be >= 0 rpm, got {}", spindle_rpm));
  require(teeth >= 1, fmt::format("cutting force: teeth must be >= 1, got {}", teeth));
  require(ripple >= 0 && ripple < 1, fmt::format("cutting force: ripple amplitude must be in [0, 1), got {}", ripple));
}

double CuttingForceModel::normal() const {
  return std::sqrt(total * total - tangential * tangential);
}

CuttingForce cutting_force(const CuttingForceModel& m, double t, double sigma, const ToolState& ts) {
  CuttingForce f;
  f.scale = sigma;
  if (m.ripple != 0) f.scale *= 1.0 + m.ripple * std::sin(2.0 * std::numbers::pi * m.tooth_frequency() * t);
  // Path direction projected on the tangent plane (it already lies in it; the projection guards round-off).
  Vec3 e = ts.tangent - ts.tangent.dot(ts.n) * ts.n;
  e.normalize();
  f.tangential = -f.scale * m.tangential * e;
  f.normal = f.scale * m.normal() * ts.n;
  f.total = f.tangential + f.normal;
  return f;
}

}  // namespace pkm::machining
