#include "pkm/beam/section.hpp"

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
  s.d = d;
  s.A = pi * d * d / 4.0;
  s.Asx = s.Asy = shear_factor * s.A;
  s.Ix = s.Iy = pi * std::pow(d, 4) / 64.0;
  s.J = pi * std::pow(d, 4) / 32.0;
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
