// Beam model of the finite-element check on generic limbs: passive slides (P or C joints),
// actuator springs in series with the drive, limbs fixed to the platform and rigid legs.
// Every machine here is hand-built; W_O comes from the joints (stiffness::basis_from_joints).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "pkm/core/error.hpp"
#include "pkm/fe/check.hpp"
#include "pkm/spatial/screw.hpp"
#include "support/work_dir.hpp"

namespace fs = std::filesystem;
using namespace pkm;

namespace {

fs::path work_dir(const std::string& name) { return test::work_dir("fe_generic", name); }

const beam::Material steel{210000.0, 80000.0};

beam::Segment segment(const Vec3& p0, const Vec3& p1, double d) {
  beam::Segment s;
  s.p0 = p0;
  s.p1 = p1;
  s.x_hint = Vec3(0.3, -0.7, 0.2);
  s.section = beam::Section::solid_circle(d, 0.9);
  s.material = steel;
  return s;
}

// Two unit axes perpendicular to u (a universal joint whose cross is normal to the leg).
std::vector<Vec3> u_joint_axes(const Vec3& u) {
  const Vec3 a1 = u.cross(std::abs(u.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).normalized();
  return {a1, u.cross(a1).normalized()};
}

const std::vector<Vec3> spherical = {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};

// A U-P-S leg from base point B to platform point P: the locked actuator is rigid; a cylinder
// segment and a rod segment with rigid gaps at both joints and between them. With k > 0 the
// drive is a spring along the leg (prismatic twist [u; 0]).
stiffness::Limb ups_leg(const std::string& name, const Vec3& B, const Vec3& P, double k, bool with_segments = true) {
  stiffness::Limb L;
  L.name = name;
  const Vec3 u = (P - B).normalized();
  const double len = (P - B).norm();
  if (with_segments)
    L.segments = {segment(B + 40.0 * u, B + 0.55 * len * u, 60.0), segment(B + 0.6 * len * u, P - 25.0 * u, 35.0)};
  L.base_joint = {"U", B, u_joint_axes(u), {}};
  L.tip_joint = {"S", P, spherical, {}};
  if (k > 0) L.springs = {{spatial::prismatic_twist(u), k}};
  L.W_O = stiffness::basis_from_joints(L);
  return L;
}

// Points on a circle of radius r about c in a plane tilted by (rx, ry) rad, at angles a_i.
Vec3 on_circle(const Vec3& c, double r, double a, double rx, double ry) {
  const Mat3 R = (Eigen::AngleAxisd(ry, Vec3::UnitY()) * Eigen::AngleAxisd(rx, Vec3::UnitX())).toRotationMatrix();
  return c + R * Vec3(r * std::cos(a), r * std::sin(a), 0.0);
}

// Tricept-like machine at a tilted, off-centre pose: three U-P-S legs plus the passive central
// leg (U at the base centre, passive P along the leg, the leg fixed to the platform at o).
std::vector<stiffness::Limb> tricept(const Vec3& o, double k) {
  std::vector<stiffness::Limb> limbs;
  for (int i = 0; i < 3; ++i) {
    const double a = 2.0 * M_PI * i / 3.0;
    limbs.push_back(ups_leg("leg" + std::to_string(i + 1), on_circle(Vec3::Zero(), 350.0, a, 0, 0),
                            on_circle(o, 120.0, a + 0.2, 0.15, -0.1), k));
  }
  stiffness::Limb c;
  c.name = "central";
  const Vec3 u = o.normalized();
  c.base_joint = {"UP", Vec3::Zero(), u_joint_axes(u), {u}};
  c.tip_joint = {"fixed", o, {}, {}};
  c.segments = {segment(120.0 * u, o - 30.0 * u, 80.0)};  // the tube past the U, to the platform
  c.W_O = stiffness::basis_from_joints(c);
  limbs.push_back(c);
  return limbs;
}

// 6-UPS Stewart platform (base radius 400, platform radius 150, legs in pairs).
std::vector<stiffness::Limb> stewart(const Vec3& o, double k, bool with_segments) {
  std::vector<stiffness::Limb> limbs;
  for (int i = 0; i < 6; ++i) {
    const double pair = 2.0 * M_PI * (i / 2) / 3.0, side = (i % 2 ? 1.0 : -1.0);
    const Vec3 B = on_circle(Vec3::Zero(), 400.0, pair + side * 0.25, 0, 0);
    const Vec3 P = on_circle(o, 150.0, pair + M_PI / 3.0 - side * 0.35, -0.08, 0.12);
    limbs.push_back(ups_leg("leg" + std::to_string(i + 1), B, P, k, with_segments));
  }
  return limbs;
}

const Vec6 kWrench = (Vec6() << 2, -1, 3, 500, -200, 100).finished();

}  // namespace

// Passive slide at the base and a limb fixed to the platform: the central leg carries the
// three wrenches reciprocal to U + P (two forces normal to the leg through the U centre and a
// torque about the leg axis), through its one segment, which bends and twists.
TEST(FeGeneric, TriceptWithPassiveCentralLegMatchesAnalyticModel) {
  const Vec3 o(40, -25, 650);
  const auto limbs = tricept(o, 0.0);
  ASSERT_EQ(limbs.back().W_O.cols(), 3);
  const auto c = fe::compare(limbs, o, kWrench, {}, work_dir("tricept"));
  // measured: max_C_rel 2.9e-7, max_D_rel 3.1e-7 (ccx prints 7 digits)
  EXPECT_LT(c.max_C_rel, 1e-6);
  EXPECT_LT(c.max_D_rel, 1e-6);
  EXPECT_LT(c.fe.constraint_residual, fe::residual_tolerance);
}

// Actuator springs in series with the segments (and the Tricept's legs with springs too).
TEST(FeGeneric, StewartWithActuatorSpringsAndSegmentsMatchesAnalyticModel) {
  const Vec3 o(30, 20, 600);
  const double k = 2.0e4;  // N/mm, of the order of the legs' own axial stiffness
  const auto limbs = stewart(o, k, true);
  const auto c = fe::compare(limbs, o, kWrench, {}, work_dir("stewart_springs"));
  // measured: max_C_rel 2.9e-6 (entry C(0,5) = -5.7e-8 mm/(N*mm), a small off-diagonal entry
  // read from 7 printed digits), max_D_rel 2.0e-6
  EXPECT_LT(c.max_C_rel, 5e-6);
  EXPECT_LT(c.max_D_rel, 4e-6);
  // the springs matter: without them the machine is stiffer by far more than the tolerance
  const auto stiff = stiffness::evaluate(stewart(o, 0.0, true), o, kWrench);
  EXPECT_GT(std::abs(c.fe.C_o(2, 2) / stiff.C_o(2, 2) - 1.0), 0.1);

  const Vec3 ot(40, -25, 650);
  const auto t = fe::compare(tricept(ot, k), ot, kWrench, {}, work_dir("tricept_springs"));
  // measured: max_C_rel 2.7e-6, max_D_rel 9.2e-7
  EXPECT_LT(t.max_C_rel, 5e-6);
  EXPECT_LT(t.max_D_rel, 2e-6);
}

// A revolute drive with a spring: 6-RUS (crank on an actuated R at the base, rod U-S). The
// crank is rigid, so the limb's base joint is the U at the crank tip and the spring's twist is
// the rotation about the R axis [p x a; a].
TEST(FeGeneric, RevoluteActuatorSpringMatchesAnalyticModel) {
  const Vec3 o(15, -10, 450);
  std::vector<stiffness::Limb> limbs;
  for (int i = 0; i < 6; ++i) {
    const double pair = 2.0 * M_PI * (i / 2) / 3.0, side = (i % 2 ? 1.0 : -1.0);
    const Vec3 R = on_circle(Vec3::Zero(), 300.0, pair + side * 0.3, 0, 0);
    const Vec3 axis = Vec3(std::cos(pair), std::sin(pair), 0.0);  // crank axis, tangent to the base radius
    const Vec3 crank = axis.cross(Vec3::UnitZ()).normalized() * 120.0 * side + Vec3(0, 0, 40);
    const Vec3 U = R + crank;
    const Vec3 P = on_circle(o, 140.0, pair + M_PI / 3.0 - side * 0.4, 0.1, 0.05);
    stiffness::Limb L;
    L.name = "rus" + std::to_string(i + 1);
    const Vec3 u = (P - U).normalized();
    L.segments = {segment(U + 20.0 * u, P - 20.0 * u, 30.0)};
    L.base_joint = {"U", U, u_joint_axes(u), {}};
    L.tip_joint = {"S", P, spherical, {}};
    L.springs = {{spatial::revolute_twist(axis, R), 5.0e7}};  // N*mm/rad
    L.W_O = stiffness::basis_from_joints(L);
    limbs.push_back(L);
  }
  const auto c = fe::compare(limbs, o, kWrench, {}, work_dir("rus"));
  // measured: max_C_rel 5.1e-6 (entry C(2,1) = -1.93e-5 mm/N, 1e-10 mm off: 7-digit printing
  // of a column whose largest entry is 150 times larger), max_D_rel 8.2e-7
  EXPECT_LT(c.max_C_rel, 8e-6);
  EXPECT_LT(c.max_D_rel, 2e-6);
}

// Rigid legs whose only elasticity is the drive: no segments at all.
TEST(FeGeneric, RigidLegsWithSpringsOnlyMatchAnalyticModel) {
  const Vec3 o(30, 20, 600);
  const auto limbs = stewart(o, 1.5e4, false);
  const auto c = fe::compare(limbs, o, kWrench, {}, work_dir("stewart_rigid"));
  // measured: max_C_rel 3.2e-7, max_D_rel 1.7e-7
  EXPECT_LT(c.max_C_rel, 1e-6);
  EXPECT_LT(c.max_D_rel, 1e-6);
}

// Limb shapes the FE deck cannot model are InvalidInput naming the limb (no ccx run).
TEST(FeGeneric, UnsupportedLimbShapesAreInvalidInputNamingTheLimb) {
  const Vec3 o(30, 20, 600);
  auto expect_invalid = [&](std::vector<stiffness::Limb> limbs, const std::string& needle) {
    try {
      fe::build_deck(limbs, o, kWrench, {}, work_dir("invalid"));
      FAIL() << "no error for " << needle;
    } catch (const InvalidInput& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  auto limbs = stewart(o, 0.0, false);  // neither segments nor springs
  expect_invalid(limbs, "limb leg1 has neither an elastic segment nor an actuator spring");
  limbs = stewart(o, 1.0e4, false);
  limbs[2].tip_joint.axes.pop_back();  // a rigid leg with only five freedoms
  expect_invalid(limbs, "limb leg3: a limb without elastic segments must be a rigid link");
  limbs = stewart(o, 1.0e4, false);
  limbs[4].springs[0].twist_O = spatial::revolute_twist(Vec3::UnitX(), limbs[4].tip_joint.point);  // the S frees it
  expect_invalid(limbs, "limb leg5: a limb without elastic segments");
  limbs = stewart(o, 1.0e4, true);
  limbs[1].springs[0].k = -1.0;
  expect_invalid(limbs, "limb leg2 actuator spring 1: stiffness k = -1 must be positive");
  limbs = stewart(o, 0.0, true);
  limbs[0].base_joint.slides = {Vec3::UnitZ(), Vec3(0, 0, 2)};
  expect_invalid(limbs, "the slide directions of joint U are not independent");
}

// The solid model takes the same joints and springs (coarse mesh, distributing faces): the
// Tricept with springs on its three drives, within the solid-versus-beam difference (about
// 10 s, the one slow test of this file).
TEST(FeGeneric, SolidModelHonoursSlidesAndSprings) {
  const Vec3 o(40, -25, 650);
  fe::Options opt;
  opt.model = fe::ModelKind::solid;
  opt.mesh = fe::Mesh::coarse;
  opt.coupling = fe::Coupling::distributing;
  const auto c = fe::compare(tricept(o, 2.0e4), o, kWrench, opt, work_dir("tricept_solid"));
  // measured (4752 nodes, ccx 7.4 s): compliance diagonal within 0.20 %, deformation within
  // 0.67 % (ry) of the analytic model, the usual solid-versus-beam difference
  for (int k = 0; k < 6; ++k) EXPECT_LT(c.C_rel(k, k), 0.004) << "diagonal " << k;
  for (int k = 0; k < 6; ++k) EXPECT_LT(c.D_rel(k), 0.01) << "component " << k;
  EXPECT_LT(c.fe.constraint_residual, fe::residual_tolerance);
}
