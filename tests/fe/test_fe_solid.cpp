// Solid model of the finite-element check (gmsh C3D10 rods) at seed-000 case 1.
#include <gtest/gtest.h>

#include <filesystem>

#include "pkm/core/error.hpp"
#include "pkm/fe/check.hpp"
#include "pkm/machines/upr_pru/limbs.hpp"
#include "support/reference.hpp"

namespace fs = std::filesystem;
using namespace pkm;

namespace {
fs::path dir_for(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("pkm_test_fe_solid_" + std::to_string(::getpid())) / name;
  fs::remove_all(p);
  return p;
}
struct Case1 {
  machines::upr_pru::Kinematics kin;
  std::vector<stiffness::Limb> limbs;
  Vec6 W;
};
Case1 case1() {
  const auto ref = test::load_reference("seed000_2upr_pru.json");
  const auto& c = ref.at("cases").at(0);
  const auto m = machines::upr_pru::Model::table1();
  Case1 r;
  r.kin = machines::upr_pru::inverse_kinematics_checked(m, {c.at("beta"), c.at("gamma"), c.at("z_o")});
  r.limbs = machines::upr_pru::limbs(m, r.kin);
  r.W = test::matrix_from_json<Vec6>(c.at("wrench"));
  return r;
}
}  // namespace

// Case 1 (Fz = 1 N at beta = gamma = 0): coarse mesh (about 1,700 nodes, a few seconds).
TEST(FeSolid, Case1DistributingFacesWithin2PercentOfAnalytic) {
  const auto c = case1();
  fe::Options opt;
  opt.model = fe::ModelKind::solid;
  opt.mesh = fe::Mesh::coarse;
  opt.coupling = fe::Coupling::distributing;
  const auto r = fe::compare(c.limbs, c.kin.o, c.W, opt, dir_for("dist"));
  for (int k : {0, 2, 4}) EXPECT_LT(r.D_rel(k), 0.02) << "component " << k;  // dx, dz, ry (the others are 0)
  for (int k = 0; k < 6; ++k) EXPECT_LT(r.C_rel(k, k), 0.02) << "diagonal " << k;
  EXPECT_LT(r.fe.constraint_residual, fe::residual_tolerance);
  EXPECT_GT(r.fe.nodes, 1000u);
}

// Rigid end faces stiffen the rods (fe-calculix note: 1.2-1.6 % on a single rod).
TEST(FeSolid, Case1RigidFacesAreStifferButWithin3Percent) {
  const auto c = case1();
  fe::Options opt;
  opt.model = fe::ModelKind::solid;
  opt.mesh = fe::Mesh::coarse;
  opt.coupling = fe::Coupling::rigid;
  const auto r = fe::compare(c.limbs, c.kin.o, c.W, opt, dir_for("rigid"));
  for (int k : {0, 2, 4}) {
    EXPECT_LT(r.D_rel(k), 0.03) << "component " << k;
    EXPECT_LT(std::abs(r.fe.D_o(k)), std::abs(r.analytic.D_o(k))) << "component " << k;
  }
}

TEST(FeSolid, NeedsCircularSectionsAndGmsh) {
  auto c = case1();
  fe::Options opt;
  opt.model = fe::ModelKind::solid;
  opt.gmsh = "/nonexistent/gmsh";
  try {
    fe::solve(c.limbs, c.kin.o, c.W, opt, dir_for("nogmsh"));
    FAIL() << "no error";
  } catch (const ToolError& e) {
    EXPECT_EQ(e.exit_code(), 2);
    EXPECT_NE(std::string(e.what()).find("gmsh"), std::string::npos);
  }
  opt.gmsh.clear();
  c.limbs[0].segments[0].section.shape = beam::Section::Shape::general;  // properties only, no shape
  EXPECT_THROW(fe::solve(c.limbs, c.kin.o, c.W, opt, dir_for("square")), InvalidInput);
}
