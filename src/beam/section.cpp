#include "pkm/beam/section.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

#include "pkm/core/error.hpp"

namespace pkm::beam {

Section Section::solid_circle(double d, double shear_factor) {
  require(std::isfinite(d) && d > 0, fmt::format("section diameter must be a positive length, got {} mm", d));
  require(std::isfinite(shear_factor) && shear_factor > 0 && shear_factor <= 1.0,
          fmt::format("shear factor must be in (0, 1], got {}", shear_factor));
  const double pi = std::numbers::pi;
  Section s;
  s.d = s.D = d;
  s.shape = Shape::circle;
  s.A = pi * d * d / 4.0;
  s.Asx = s.Asy = shear_factor * s.A;
  s.Ix = s.Iy = pi * std::pow(d, 4) / 64.0;
  s.J = pi * std::pow(d, 4) / 32.0;
  return s;
}

Section Section::tube(double D, double t) {
  require(std::isfinite(D) && D > 0, fmt::format("tube diameter must be a positive length, got {} mm", D));
  require(std::isfinite(t) && t > 0 && t < D / 2, fmt::format("tube wall must be in (0, D/2 = {} mm), got {} mm", D / 2, t));
  const double pi = std::numbers::pi, Di = D - 2 * t;
  Section s;
  s.shape = Shape::tube;
  s.D = D;
  s.t = t;
  s.A = pi / 4 * (D * D - Di * Di);
  s.Ix = s.Iy = pi / 64 * (std::pow(D, 4) - std::pow(Di, 4));
  s.J = 2 * s.Ix;
  s.Asx = s.Asy = s.A;
  return s;
}

Section Section::rectangle(double b, double h) {
  require(std::isfinite(b) && b > 0 && std::isfinite(h) && h > 0,
          fmt::format("rectangle sides must be positive lengths, got b = {} mm, h = {} mm", b, h));
  Section s;
  s.shape = Shape::rectangle;
  s.b = b;
  s.h = h;
  s.A = b * h;
  s.Ix = b * h * h * h / 12.0;
  s.Iy = h * b * b * b / 12.0;
  const double sh = std::min(b, h), l = std::max(b, h), r = sh / l;
  s.J = l * sh * sh * sh * (1.0 / 3.0 - 0.21 * r * (1.0 - std::pow(r, 4) / 12.0));
  s.Asx = s.Asy = s.A;
  return s;
}

Section Section::box(double b, double h, double t) {
  require(std::isfinite(b) && b > 0 && std::isfinite(h) && h > 0,
          fmt::format("box sides must be positive lengths, got b = {} mm, h = {} mm", b, h));
  require(std::isfinite(t) && t > 0 && 2 * t < std::min(b, h),
          fmt::format("box wall must be in (0, min(b, h)/2 = {} mm), got {} mm", std::min(b, h) / 2, t));
  Section s;
  s.shape = Shape::box;
  s.b = b;
  s.h = h;
  s.t = t;
  const double bi = b - 2 * t, hi = h - 2 * t;
  s.A = b * h - bi * hi;
  s.Ix = (b * h * h * h - bi * hi * hi * hi) / 12.0;
  s.Iy = (h * b * b * b - hi * bi * bi * bi) / 12.0;
  const double bm = b - t, hm = h - t;
  s.J = 2 * t * bm * bm * hm * hm / (bm + hm);
  s.Asx = s.Asy = s.A;
  return s;
}

namespace {
void positive(double v, const char* name, const char* unit, const std::string& where) {
  require(std::isfinite(v) && v > 0, fmt::format("{}: {} must be positive and finite, got {} {}", where, name, v, unit));
}
}  // namespace

void Section::validate(const std::string& where) const {
  positive(A, "area A", "mm^2", where);
  positive(Asx, "shear area Asx", "mm^2", where);
  positive(Asy, "shear area Asy", "mm^2", where);
  positive(Ix, "second moment Ix", "mm^4", where);
  positive(Iy, "second moment Iy", "mm^4", where);
  positive(J, "torsion constant J", "mm^4", where);
}

void Material::validate(const std::string& where) const {
  positive(E, "Young's modulus E", "MPa", where);
  positive(G, "shear modulus G", "MPa", where);
  const double nu = poisson();
  require(nu > -1.0 && nu < 0.5, fmt::format("{}: E = {} MPa and G = {} MPa give Poisson's ratio {:.3f}, outside (-1, 0.5)",
                                             where, E, G, nu));
}

}  // namespace pkm::beam
