// Sections with two bending axes (rectangle, box, general {A, Iy, Iz, J}): derived values and
// cantilevers against their closed forms through the analytic segment compliance.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "pkm/beam/segment.hpp"
#include "pkm/core/error.hpp"

using namespace pkm;

namespace {
constexpr double eps = std::numeric_limits<double>::epsilon();

// The spec's section frame: x along the segment, y the given direction's normal part, z = x cross y.
struct SpecFrame {
  Vec3 x, y, z;
};
SpecFrame spec_frame(const Vec3& p0, const Vec3& p1, const Vec3& y_given) {
  SpecFrame f;
  f.x = (p1 - p0).normalized();
  f.y = (y_given - y_given.dot(f.x) * f.x).normalized();
  f.z = f.x.cross(f.y);
  return f;
}

// Tip compliance of a clamped cantilever p0 -> p1 for the basis of wrenches at the tip p1:
// C = W^T G W with W the unit wrenches along the spec's section axes (about O).
struct Tip {
  double fy, fz, mx, my, mz, fx;  // deflection under a unit force / rotation under a unit couple
};
Tip tip_compliance(const beam::Segment& s, const SpecFrame& f) {
  Eigen::Matrix<double, 6, 6> W;
  const auto force = [&](const Vec3& u) { return (Vec6() << u, s.p1.cross(u)).finished(); };
  const auto couple = [&](const Vec3& u) { return (Vec6() << Vec3::Zero(), u).finished(); };
  W << force(f.x), force(f.y), force(f.z), couple(f.x), couple(f.y), couple(f.z);
  const auto C = beam::segment_compliance(s, W);
  return {C(1, 1), C(2, 2), C(3, 3), C(4, 4), C(5, 5), C(0, 0)};
}
}  // namespace

TEST(OrientedSections, RectangleAndBoxDerivedValues) {
  // rectangle 30 x 20 (b along the section's y, h along its z): Iy = b h^3/12, Iz = h b^3/12;
  // J = l s^3 (1/3 - 0.21 (s/l)(1 - (s/l)^4/12)), s = 20, l = 30: 46953.086... (by hand:
  // r = 2/3, r^4/12 = 0.0164609, 0.21 r (1 - 0.0164609) = 0.1376955, 1/3 - that = 0.1956379)
  const auto r = beam::Section::rectangle(30, 20);
  EXPECT_EQ(r.shape, beam::Section::Shape::rectangle);
  EXPECT_EQ(r.A, 600.0);
  EXPECT_EQ(r.Ix, 20000.0);  // beam x = the section's y: 30 * 20^3 / 12
  EXPECT_EQ(r.Iy, 45000.0);  // beam y = the section's z: 20 * 30^3 / 12
  EXPECT_NEAR(r.J, 240000.0 * 0.1956379, 240000.0 * 1e-7);
  EXPECT_EQ(r.Asx, 600.0);
  EXPECT_EQ(r.Asy, 600.0);
  // a square: J = 0.1406 b^4 (Roark's 2.25 a^4 with a = b/2: 0.140625 b^4, the formula gives 0.14083)
  EXPECT_NEAR(beam::Section::rectangle(10, 10).J / 1e4, 0.1408333, 1e-7);
  // the formula takes the shorter side whichever of b, h it is
  EXPECT_EQ(beam::Section::rectangle(20, 30).J, r.J);

  // box 40 x 30, wall 3: inner 34 x 24
  const auto b = beam::Section::box(40, 30, 3);
  EXPECT_EQ(b.shape, beam::Section::Shape::box);
  EXPECT_EQ(b.A, 384.0);                        // 1200 - 816
  EXPECT_EQ(b.Ix, 50832.0);                     // (40 * 30^3 - 34 * 24^3) / 12
  EXPECT_EQ(b.Iy, 81392.0);                     // (30 * 40^3 - 24 * 34^3) / 12
  EXPECT_NEAR(b.J, 93562.59375, 1e-9);          // 2 * 3 * 37^2 * 27^2 / (37 + 27), Bredt
  EXPECT_LT(b.J, b.Ix + b.Iy);                  // the FE beam model's twist spring handles J < Ix + Iy

  EXPECT_THROW(beam::Section::box(40, 30, 15), InvalidInput);  // 2t = min(b, h)
  EXPECT_THROW(beam::Section::rectangle(0, 30), InvalidInput);
  EXPECT_THROW(beam::Section::tube(40, 20), InvalidInput);
}

// A cantilever of each section, inclined, with y not normal to it: loaded at the tip along the
// section's y and z (both bending planes), along x, and by couples about x, y, z.
//   deflection = P L^3 / (3 E I) + P L / (G As), axial P L / (E A), rotation M L / (E I), twist T L / (G J),
// with the bending stiffness of a force along y the one about z (Iz) and along z about y (Iy).
TEST(OrientedSections, CantileverOfEachSectionMatchesClosedForms) {
  const beam::Material mat{210000.0, 80000.0};
  const Vec3 p0(10, -20, 5), p1(150, 220, -310);
  const Vec3 y_given(0.3, 0.9, 0.8);  // not normal to the segment: its x part is removed
  const double L = (p1 - p0).norm();
  struct Case {
    const char* name;
    beam::Section s;
    double Iy, Iz, Asy, Asz;  // the spec's values, for the closed forms
  };
  beam::Section gen;  // {A, Iy, Iz, J} with shear_area_y 400, shear_area_z 300
  gen.A = 500, gen.Ix = 3000, gen.Iy = 7000, gen.J = 2000, gen.Asx = 400, gen.Asy = 300;
  const auto rect = beam::Section::rectangle(30, 20), box = beam::Section::box(40, 30, 3);
  const Case cases[] = {
      {"rectangle 30 x 20", rect, 30.0 * 8000 / 12, 20.0 * 27000 / 12, 600, 600},
      {"box 40 x 30 x 3", box, 50832, 81392, 384, 384},
      {"general", gen, 3000, 7000, 400, 300},
  };
  for (const auto& c : cases) {
    beam::Segment seg;
    seg.p0 = p0;
    seg.p1 = p1;
    seg.x_hint = y_given;  // the spec's y is the beam's x hint
    seg.section = c.s;
    seg.material = mat;
    const SpecFrame f = spec_frame(p0, p1, y_given);
    const Tip t = tip_compliance(seg, f);
    const double E = mat.E, G = mat.G, L3 = L * L * L;
    const double want_fy = L3 / (3 * E * c.Iz) + L / (G * c.Asy);
    const double want_fz = L3 / (3 * E * c.Iy) + L / (G * c.Asz);
    // round-off of a few products and sums of terms of the size of the result
    const double bound = 64 * eps;
    EXPECT_NEAR(t.fy, want_fy, bound * want_fy) << c.name;
    EXPECT_NEAR(t.fz, want_fz, bound * want_fz) << c.name;
    EXPECT_NEAR(t.fx, L / (E * c.s.A), bound * L / (E * c.s.A)) << c.name;
    EXPECT_NEAR(t.mx, L / (G * c.s.J), bound * L / (G * c.s.J)) << c.name;
    EXPECT_NEAR(t.my, L / (E * c.Iy), bound * L / (E * c.Iy)) << c.name;
    EXPECT_NEAR(t.mz, L / (E * c.Iz), bound * L / (E * c.Iz)) << c.name;
    // the two bending directions differ (the test would not see a swap of y and z otherwise)
    EXPECT_GT(std::abs(want_fy - want_fz), 0.05 * want_fy) << c.name;
  }
}
