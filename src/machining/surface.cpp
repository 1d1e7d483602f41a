#include "pkm/machining/surface.hpp"

#include <fmt/format.h>

#include <cmath>

#include "pkm/core/error.hpp"

namespace pkm::machining {

void EvenAsphere::validate() const {
  require(std::isfinite(z0) && std::isfinite(radius_of_curvature) && std::isfinite(conic) && std::isfinite(a4) &&
              std::isfinite(aperture),
          "asphere: every parameter must be a finite number");
  require(radius_of_curvature > 0,
          fmt::format("asphere: the radius of curvature 1/c must be > 0 mm, got {}", radius_of_curvature));
  require(aperture > 0, fmt::format("asphere: the aperture must be > 0 mm, got {}", aperture));
  const double c = 1.0 / radius_of_curvature;
  const double u = 1.0 - (1.0 + conic) * c * c * aperture * aperture;
  require(u > 0, fmt::format("asphere: the conic part is undefined at the aperture r = {} mm "
                             "(1 - (1 + k) c^2 r^2 = {} <= 0); reduce k or the aperture",
                             aperture, u));
}

SagDerivs sag(const EvenAsphere& s, double r) {
  const double c = 1.0 / s.radius_of_curvature;
  const double K = 1.0 + s.conic;
  const double u = 1.0 - K * c * c * r * r;
  const double su = std::sqrt(u);
  SagDerivs d;
  d.s = c * r * r / (1.0 + su) + s.a4 * r * r * r * r;
  d.s1 = c * r / su + 4.0 * s.a4 * r * r * r;
  d.s2 = c / (u * su) + 12.0 * s.a4 * r * r;
  d.s3 = 3.0 * K * c * c * c * r / (u * u * su) + 24.0 * s.a4 * r;
  return d;
}

double height(const EvenAsphere& s, double x, double y) {
  return s.z0 - sag(s, std::hypot(x, y)).s;
}

Eigen::Vector2d slope(const EvenAsphere& s, double x, double y) {
  const double r = std::hypot(x, y);
  if (r == 0) return Eigen::Vector2d::Zero();
  const double s1 = sag(s, r).s1;
  return Eigen::Vector2d(-s1 * x / r, -s1 * y / r);
}

Vec3 normal(const EvenAsphere& s, double x, double y) {
  const Eigen::Vector2d g = slope(s, x, y);
  return Vec3(-g.x(), -g.y(), 1.0).normalized();
}

}  // namespace pkm::machining
