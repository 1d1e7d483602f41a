#include "pkm/machining/tool_state.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "pkm/core/error.hpp"

namespace pkm::machining {

ToolState tool_state(const EvenAsphere& surface, const SpiralLaw& law, const PathPoint& pt, ToolAxes axes) {
  if (pt.r > surface.aperture * (1 + 1e-12))
    throw InvalidInput(
        fmt::format("tool path radius {} mm is outside the surface aperture {} mm", pt.r, surface.aperture));
  const SagDerivs d = sag(surface, pt.r);
  const double c = std::cos(pt.psi), s = std::sin(pt.psi);
  const double r = pt.r, rd = pt.r_dot, rdd = pt.r_ddot;
  const double w = pt.psi_dot, al = pt.psi_ddot;
  ToolState ts;
  ts.p_tip = Vec3(r * c, r * s, surface.z0 - d.s);
  ts.v_tip = Vec3(rd * c - r * s * w, rd * s + r * c * w, -d.s1 * rd);
  ts.a_tip = Vec3(rdd * c - 2.0 * rd * s * w - r * c * w * w - r * s * al,
                  rdd * s + 2.0 * rd * c * w - r * s * w * w + r * c * al, -d.s2 * rd * rd - d.s1 * rdd);
  ts.n = Vec3(d.s1 * c, d.s1 * s, 1.0).normalized();
  const double b = law.b();
  ts.tangent = Vec3(b * c - r * s, b * s + r * c, -d.s1 * b).normalized();
  if (axes == ToolAxes::five_axis) {
    const double q = 1.0 + d.s1 * d.s1;
    ts.th = Eigen::Vector2d(pt.psi + std::numbers::pi / 2, std::atan(d.s1));
    ts.th_dot = Eigen::Vector2d(w, d.s2 * rd / q);
    ts.th_ddot = Eigen::Vector2d(al, (d.s3 * rd * rd + d.s2 * rdd) / q - 2.0 * d.s1 * d.s2 * d.s2 * rd * rd / (q * q));
  }
  return ts;
}

}  // namespace pkm::machining
