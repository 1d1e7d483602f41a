// Sections with two bending axes in both finite-element models: a clamped cantilever of each
// section (rectangle, box, general {A, Iy, Iz, J}), inclined and facing a given way, against the
// closed forms (beam model) and against the analytic model (solid model, gmsh).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fmt/format.h>

#include "fe/cantilever.hpp"
#include "mechanism/machines.hpp"
#include "pkm/fe/check.hpp"
#include "pkm/mechanism/chain.hpp"
#include "pkm/mechanism/closure.hpp"
#include "pkm/mechanism/limbs.hpp"
#include "support/work_dir.hpp"

namespace fs = std::filesystem;
using namespace pkm;

namespace {

fs::path work_dir(const std::string& name) { return test::work_dir("fe_sections", name); }

// A clamped cantilever p0 -> p1 (tests/fe/cantilever.hpp), its section's y the normal part of
// y_given (the beam's x hint).
using test::cantilever;

struct Axes {
  Vec3 x, y, z;  // the spec's section frame
};
Axes axes(const Vec3& p0, const Vec3& p1, const Vec3& y_given) {
  Axes a;
  a.x = (p1 - p0).normalized();
  a.y = (y_given - y_given.dot(a.x) * a.x).normalized();
  a.z = a.x.cross(a.y);
  return a;
}
// u^T C u for a force (or a couple) along u at o
double along(const Mat6& C, const Vec3& u, bool couple) {
  Vec6 w = Vec6::Zero();
  (couple ? w.tail<3>() : w.head<3>()) = u;
  return w.dot(C * w);
}
// |u|^T |C| |u|: the size of the terms that sum to along() (ccx prints each entry of C to 7
// digits: a small compliance along u, the axial one, sums entries of the bending one's size)
double along_scale(const Mat6& C, const Vec3& u, bool couple) {
  Vec6 w = Vec6::Zero();
  (couple ? w.tail<3>() : w.head<3>()) = u.cwiseAbs();
  return w.dot(C.cwiseAbs() * w);
}

// ccx's 7 printed digits: measured 2.0e-7 (worst of the 18 entries), the bound just above
constexpr double kBeamClosedForm = 5e-7;

struct Case {
  const char* name;
  beam::Section s;
  double Iy, Iz, Asy, Asz;  // the spec's values
};
std::vector<Case> cases() {
  beam::Section gen;  // {A: 500, Iy: 3000, Iz: 7000, J: 2000, shear_area_y: 400, shear_area_z: 300}
  gen.A = 500, gen.Ix = 3000, gen.Iy = 7000, gen.J = 2000, gen.Asx = 400, gen.Asy = 300;
  return {{"rectangle 30 x 20", beam::Section::rectangle(30, 20), 20000, 45000, 600, 600},
          {"box 40 x 30 x 3", beam::Section::box(40, 30, 3), 50832, 81392, 384, 384},
          {"general", gen, 3000, 7000, 400, 300}};
}

}  // namespace

// Beam model (errors relative to the size of the entries summed, see along_scale): tip deflection P L^3/(3 E I) + P L/(G As) along the section's y (bending about z)
// and z (about y), axial P L/(E A), twist T L/(G J) (J < Ix + Iy: the twist spring of the deck),
// rotations M L/(E I).
TEST(FeSections, BeamCantileverOfEachSectionMatchesClosedForms) {
  const Vec3 p0(10, -20, 5), p1(150, 220, -310), y_given(0.3, 0.9, 0.8);
  const double L = (p1 - p0).norm(), E = 210000, G = 80000;
  const Axes a = axes(p0, p1, y_given);
  double worst = 0;
  int k = 0;
  for (const auto& c : cases()) {
    const auto limbs = cantilever(p0, p1, y_given, c.s);
    const auto r = fe::solve(limbs, p1, Vec6::Unit(0), {}, work_dir(fmt::format("beam{}", k++)));
    const double want[6] = {L / (E * c.s.A),
                            L * L * L / (3 * E * c.Iz) + L / (G * c.Asy),
                            L * L * L / (3 * E * c.Iy) + L / (G * c.Asz),
                            L / (G * c.s.J),
                            L / (E * c.Iy),
                            L / (E * c.Iz)};
    const double got[6] = {along(r.C_o, a.x, false), along(r.C_o, a.y, false), along(r.C_o, a.z, false),
                           along(r.C_o, a.x, true),  along(r.C_o, a.y, true),  along(r.C_o, a.z, true)};
    for (int i = 0; i < 6; ++i) {
      const double e = std::abs(got[i] - want[i]) / along_scale(r.C_o, i % 3 == 0 ? a.x : i % 3 == 1 ? a.y : a.z, i >= 3);
      worst = std::max(worst, e);
      EXPECT_LT(e, kBeamClosedForm) << c.name << " entry " << i << ": fe " << got[i] << ", closed form " << want[i];
    }
  }
  std::printf("[fe sections] beam cantilevers: worst relative error against the closed forms %.2e\n", worst);
}

// Solid model (gmsh C3D10, coarse, distributing end faces; about a minute) of a slender rectangular and a box
// cantilever against the analytic (Timoshenko, shear area A) model: bending in both planes, axial
// and torsion agree to a few per cent (solid vs beam theory: shear factor, end faces, mesh).
TEST(FeSections, SolidRectangleAndBoxCantileversAgreeWithTheAnalytic) {
  const Vec3 p0(0, 0, 0), p1(100, 300, 200), y_given(0, 0, 1);
  const Axes a = axes(p0, p1, y_given);
  fe::Options opt;
  opt.model = fe::ModelKind::solid;
  opt.mesh = fe::Mesh::coarse;
  const beam::Section sections[2] = {beam::Section::rectangle(30, 20), beam::Section::box(40, 30, 5)};
  // measured (coarse mesh): rectangle 1.17 % (torsion; bending 0.08-0.12 %), box 4.16 % (torsion:
  // Bredt's midline J is 4 % soft for a 5 mm wall in 40 x 30; bending 0.8-1.1 %); bounds just above
  const double bound[2] = {0.015, 0.05};
  for (int k = 0; k < 2; ++k) {
    const auto limbs = cantilever(p0, p1, y_given, sections[k]);
    const auto c = fe::compare(limbs, p1, Vec6::Unit(0), opt, work_dir(fmt::format("solid{}", k)));
    const Mat6& F = c.fe.C_o;
    const Mat6& A = c.analytic.C_o;
    double worst = 0;
    const Vec3 dirs[3] = {a.x, a.y, a.z};
    for (int couple = 0; couple < 2; ++couple)
      for (const auto& u : dirs) {
        const double f = along(F, u, couple), an = along(A, u, couple);
        worst = std::max(worst, std::abs(f - an) / an);
        std::printf("  %s %s: solid %.6e, analytic %.6e, %+.2f %%\n", k ? "box" : "rectangle", couple ? "couple" : "force",
                    f, an, 100 * (f - an) / an);
        EXPECT_NEAR(f, an, bound[k] * an) << (k ? "box" : "rectangle") << (couple ? " couple" : " force");
      }
    // the two bending directions are told apart (b along y: a force along z bends about y, the
    // smaller I), in the solid as in the analytic model
    EXPECT_GT(along(A, a.z, false), 1.3 * along(A, a.y, false));
    EXPECT_GT(along(F, a.z, false), 1.3 * along(F, a.y, false));
    std::printf("[fe sections] solid %s: %zu nodes, worst relative difference to the analytic %.2e\n",
                k ? "box" : "rectangle", c.fe.nodes, worst);
  }
}

// A machine whose oriented legs turn with the links after their U joints (the 6-UPS with a
// rectangle, a box and a general section in turn, and actuator springs): the beam deck faces its
// beams as the analytic model does, away from home.
TEST(FeSections, OrientedStewartBeamModelMatchesAnalyticAwayFromHome) {
  const auto m = test::oriented(test::stewart(test::stewart_geometry()), true);
  const auto d = mechanism::solve_pose(m, {25, -15, 420, 0.12, -0.08, 0.15});
  const Vec6 W = (Vec6() << 10, 20, -30, 1000, -500, 2000).finished();
  const auto c = fe::compare(mechanism::stiffness_limbs(m, d), mechanism::reference_point(m, d), W, {},
                             work_dir("stewart"));
  std::printf("[fe sections] oriented 6-UPS: compliance %.2e, deformation %.2e\n", c.max_C_rel, c.max_D_rel);
  // ccx's 7 printed digits: measured 2.5e-7 (compliance), 1.2e-7 (deformation)
  EXPECT_LT(c.max_C_rel, 1e-6);
  EXPECT_LT(c.max_D_rel, 1e-6);
}
