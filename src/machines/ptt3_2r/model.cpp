#include "pkm/machines/ptt3_2r/model.hpp"

#include <cmath>
#include <fmt/format.h>
#include <string>
#include <vector>

#include "pkm/core/error.hpp"

namespace pkm::machines::ptt3_2r {

Vec3 Model::u(int i) const {
  const double a = screw_angle[static_cast<std::size_t>(i)];
  return {std::cos(a), std::sin(a), 0.0};
}

Vec3 Model::t(int i) const {
  const double a = screw_angle[static_cast<std::size_t>(i)];
  return {-std::sin(a), std::cos(a), 0.0};
}

void Model::validate() const {
  std::vector<std::string> problems;
  auto positive = [&](double v, const char* name, const char* unit) {
    if (!std::isfinite(v) || v <= 0) problems.push_back(fmt::format("{} must be positive ({}), got {}", name, unit, v));
  };
  auto nonneg = [&](double v, const char* name, const char* unit) {
    if (!std::isfinite(v) || v < 0) problems.push_back(fmt::format("{} must be >= 0 ({}), got {}", name, unit, v));
  };
  auto finite3 = [&](const Vec3& v, const char* name) {
    if (!v.allFinite()) problems.push_back(fmt::format("{} must be finite, got [{}, {}, {}]", name, v.x(), v.y(), v.z()));
  };
  for (std::size_t i = 0; i < 3; ++i)
    if (!std::isfinite(screw_angle[i])) problems.push_back(fmt::format("screw angle {} must be finite", i + 1));
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = i + 1; j < 3; ++j)
      if (std::abs(std::sin(0.5 * (screw_angle[i] - screw_angle[j]))) < 1e-6)
        problems.push_back(fmt::format("screw angles {} and {} coincide", i + 1, j + 1));
  positive(screw_radius, "screw_radius", "mm");
  nonneg(saddle_offset, "saddle_offset", "mm");
  positive(platform_radius, "platform_radius", "mm");
  positive(link_length, "link_length", "mm");
  nonneg(link_spacing, "link_spacing", "mm");
  positive(link_radius, "link_radius", "mm");
  positive(saddle_mass, "saddle_mass", "t");
  positive(link_mass, "link_mass", "t");
  positive(platform_mass, "platform_mass", "t");
  positive(h1_mass, "h1_mass", "t");
  positive(h2_mass, "h2_mass", "t");
  finite3(h1_com, "h1_com");
  finite3(h2_com, "h2_com");
  finite3(d2, "d2");
  finite3(d_tip, "d_tip");
  finite3(gravity, "gravity");
  for (int k = 0; k < 3; ++k) {
    if (!std::isfinite(h1_inertia(k)) || h1_inertia(k) < 0)
      problems.push_back(fmt::format("h1_inertia[{}] must be >= 0 (t*mm^2), got {}", k, h1_inertia(k)));
    if (!std::isfinite(h2_inertia(k)) || h2_inertia(k) < 0)
      problems.push_back(fmt::format("h2_inertia[{}] must be >= 0 (t*mm^2), got {}", k, h2_inertia(k)));
  }
  auto triangle = [&](const Vec3& I, const char* name) {
    if (I.allFinite() && (I(0) + I(1) < I(2) - 1e-12 || I(1) + I(2) < I(0) - 1e-12 || I(0) + I(2) < I(1) - 1e-12))
      problems.push_back(fmt::format("{} violates the triangle inequality of principal moments", name));
  };
  triangle(h1_inertia, "h1_inertia");
  triangle(h2_inertia, "h2_inertia");
  nonneg(screw_reflected_mass, "screw_reflected_mass", "t");
  nonneg(rotor_inertia_C, "rotor_inertia_C", "t*mm^2");
  nonneg(rotor_inertia_A, "rotor_inertia_A", "t*mm^2");
  if (!std::isfinite(hooke_limit) || hooke_limit <= 0 || hooke_limit >= 180 * units::deg)
    problems.push_back(fmt::format("hooke_limit must lie in (0, 180) deg, got {} deg", hooke_limit / units::deg));
  positive(workspace_radius, "workspace_radius", "mm");
  positive(stroke_length, "stroke_length", "mm");
  if (has_stroke && (!std::isfinite(stroke_min) || !std::isfinite(stroke_max) || stroke_min >= stroke_max))
    problems.push_back(fmt::format("stroke_min ({}) must be below stroke_max ({}) mm", stroke_min, stroke_max));
  if (std::isfinite(screw_radius) && std::isfinite(saddle_offset) && std::isfinite(platform_radius) &&
      plan_offset() <= 0)
    problems.push_back(fmt::format("screw_radius - saddle_offset - platform_radius = {} mm must be positive (plan offset R_eff)",
                                   plan_offset()));
  if (std::isfinite(link_length) && std::isfinite(plan_offset()) && plan_offset() >= link_length)
    problems.push_back(fmt::format("plan offset R_eff = {} mm must be shorter than the link length {} mm, or the "
                                   "machine cannot be assembled", plan_offset(), link_length));
  if (problems.empty()) return;
  std::string msg = "invalid 3PTT-2R machine:";
  for (const auto& p : problems) msg += "\n  - " + p;
  throw InvalidInput(msg);
}

}  // namespace pkm::machines::ptt3_2r
