// Beam model of the finite-element check against the analytic (strain-energy) model.
#include <gtest/gtest.h>

#include <filesystem>
#include <cstdlib>
#include <fstream>
#include <cstdio>
#include <random>

#include "pkm/core/error.hpp"
#include "pkm/core/units.hpp"
#include "pkm/fe/check.hpp"
#include "pkm/machines/upr_pru/limbs.hpp"
#include "pkm/machines/upr_pru/seed000.hpp"
#include "fe/cantilever.hpp"
#include "support/work_dir.hpp"
#include "support/near.hpp"
#include "support/tolerances.hpp"
#include "support/reference.hpp"

namespace fs = std::filesystem;
using namespace pkm;
namespace tol = pkm::test::tol::fe;

namespace {

fs::path work_dir(const std::string& name) { return test::work_dir("fe", name); }

// A clamped cantilever with its x hint off every axis (tests/fe/cantilever.hpp).
std::vector<stiffness::Limb> cantilever(const Vec3& p0, const Vec3& p1, const beam::Section& s) {
  return test::cantilever(p0, p1, Vec3(0.3, -0.2, 0.9), s);
}

}  // namespace

TEST(FeBeam, InclinedCantileverRectangularSectionMatchesStrainEnergy) {
  beam::Section s;
  s.A = 40.0 * 60.0;
  s.Asx = s.Asy = s.A * 5.0 / 6.0;
  s.Asy = 0.7 * s.A;  // anisotropic shear on purpose
  s.Ix = 40.0 * std::pow(60.0, 3) / 12.0;
  s.Iy = 60.0 * std::pow(40.0, 3) / 12.0;
  s.J = 0.229 * 60.0 * std::pow(40.0, 3);
  const Vec3 p0(10, -20, 5), p1(150, 220, -310);
  const auto limbs = cantilever(p0, p1, s);
  const Vec3 o = p1 + Vec3(30, 0, -40);  // reference point off the beam
  const Vec6 W = (Vec6() << 1, -2, 3, 100, 200, -300).finished();
  const auto c = fe::compare(limbs, o, W, {}, work_dir("cantilever"));
  std::printf("[fe beam] cantilever: worst C entry %.2e, worst D %.2e\n", c.max_C_rel, c.max_D_rel);
  EXPECT_TRUE(test::near_rel(c.fe.C_o, c.analytic.C_o, tol::beam_cantilever, tol::beam_cantilever * c.analytic.C_o.cwiseAbs().maxCoeff()));
  EXPECT_LT(c.max_D_rel, tol::beam_cantilever);
}


namespace {
struct Pose3 {
  double beta_deg, gamma_deg, z;
};
fe::Comparison check_pose(const Pose3& p, const Vec6& W, const std::string& name) {
  const auto m = machines::upr_pru::Model::table1();
  const auto kin = machines::upr_pru::inverse_kinematics_checked(
      m, {p.beta_deg * units::deg, p.gamma_deg * units::deg, p.z});
  return fe::compare(machines::upr_pru::limbs(m, kin), kin.o, W, {}, work_dir(name));
}
}  // namespace

// The beam model has the analytic model's section assumptions, so it agrees to about the
// 7 printed digits of ccx (tol::beam_machine).
TEST(FeBeam, Seed000Table3CasesAgreeWithAnalyticModel) {
  const auto ref = test::load_reference("seed000_2upr_pru.json");
  double worst_C = 0, worst_D = 0;
  for (const auto& c : ref.at("cases")) {
    const Vec6 W = test::matrix_from_json<Vec6>(c.at("wrench"));
    const auto r = check_pose({c.at("beta").get<double>() / units::deg, c.at("gamma").get<double>() / units::deg,
                               c.at("z_o").get<double>()},
                              W, "case" + std::to_string(c.at("case").get<int>()));
    worst_C = std::max(worst_C, r.max_C_rel);
    worst_D = std::max(worst_D, r.max_D_rel);
    EXPECT_LT(r.max_C_rel, tol::beam_machine) << "case " << c.at("case");
    EXPECT_LT(r.max_D_rel, tol::beam_machine) << "case " << c.at("case");
    EXPECT_LT(r.fe.constraint_residual, fe::residual_tolerance);
    // and therefore Table 3's theory row (cases 1, 2 to the printed digits; case 3 within 0.2 %)
    const Vec6 theory = test::matrix_from_json<Vec6>(c.at("theory"));
    for (int k = 0; k < 6; ++k)
      if (theory(k) != 0) {
        EXPECT_NEAR(r.fe.D_o(k), theory(k), tol::table3_theory * std::abs(theory(k))) << "case " << c.at("case") << " k " << k;
      }
  }
  std::printf("[fe beam] Table 3 cases: worst C entry %.2e, worst D %.2e\n", worst_C, worst_D);
}

TEST(FeBeam, RandomReachablePosesAgreeWithAnalyticModel) {
  std::mt19937 rng(20211102);
  std::uniform_real_distribution<double> ang(-40.0, 40.0), z(300.0, 450.0), w(-1.0, 1.0);
  const auto m = machines::upr_pru::Model::table1();
  int done = 0;
  double worst_C = 0, worst_D = 0;
  for (int trial = 0; trial < 60 && done < 8; ++trial) {
    const Pose3 p{ang(rng), ang(rng), z(rng)};
    const auto kin = machines::upr_pru::inverse_kinematics(m, {p.beta_deg * units::deg, p.gamma_deg * units::deg, p.z});
    if (kin.status != PoseStatus::ok) continue;
    Vec6 W;
    W << w(rng), w(rng), w(rng), 1000 * w(rng), 1000 * w(rng), 1000 * w(rng);
    fe::Comparison r;
    try {
      r = check_pose(p, W, "random" + std::to_string(done));
    } catch (const PoseError&) {
      continue;  // singular pose: no analytic model to compare with
    }
    worst_C = std::max(worst_C, r.max_C_rel);
    worst_D = std::max(worst_D, r.max_D_rel);
    EXPECT_LT(r.max_C_rel, tol::beam_machine) << "beta " << p.beta_deg << " gamma " << p.gamma_deg << " z " << p.z;
    EXPECT_LT(r.max_D_rel, tol::beam_machine) << "beta " << p.beta_deg << " gamma " << p.gamma_deg << " z " << p.z;
    ++done;
  }
  std::printf("[fe beam] random poses: worst C entry %.2e, worst D %.2e\n", worst_C, worst_D);
  EXPECT_GE(done, 8);
}

TEST(FeBeam, ResidualCheckCatchesABrokenEquation) {
  const auto m = machines::upr_pru::Model::table1();
  const auto kin = machines::upr_pru::inverse_kinematics_checked(m, {0.3, -0.2, 400});
  const auto limbs = machines::upr_pru::limbs(m, kin);
  const Vec6 W = (Vec6() << 1, 1, 1, 1000, 1000, 1000).finished();
  const fs::path dir = work_dir("broken");
  fe::Options opt;
  fe::Deck d = fe::build_deck(limbs, kin.o, W, opt, dir);
  fs::create_directories(dir);
  std::ofstream(dir / "pkm_fe.inp") << fe::to_inp(d);
  fe::run_ccx(dir, "pkm_fe");
  const auto u = fe::read_dat(dir / "pkm_fe.dat", d.steps.size());
  const auto ok = fe::constraint_residual(d, u);
  EXPECT_LT(ok.max_relative, fe::residual_tolerance);
  EXPECT_NO_THROW(fe::require_constraints(d, ok));
  // break one equation (as a dropped or mangled coefficient would): scale its largest
  // independent term, measured on the solution of the user's wrench
  std::size_t e = 0, term = 0;
  double best = 0;
  for (std::size_t i = 0; i < d.equations.size(); ++i)
    for (std::size_t k = 1; k < d.equations[i].terms.size(); ++k) {
      const auto& t = d.equations[i].terms[k];
      const double v = std::abs(t.coef * u.back().at(t.node, t.dof));
      if (v > best) {
        best = v;
        e = i;
        term = k;
      }
    }
  ASSERT_GT(best, 0);
  d.equations[e].terms[term].coef *= 1.5;
  const auto bad = fe::constraint_residual(d, u);
  EXPECT_GT(bad.max_relative, 1e-2);
  EXPECT_EQ(bad.equation, e);
  EXPECT_THROW(fe::require_constraints(d, bad), ToolError);
}

TEST(FeBeam, MissingCcxIsAClearToolErrorWithExitCode2) {
  fe::Options opt;
  opt.ccx.executable = "/nonexistent/ccx";
  const auto m = machines::upr_pru::Model::table1();
  const auto kin = machines::upr_pru::inverse_kinematics_checked(m, {0, 0, 400});
  const fs::path dir = work_dir("noccx");
  try {
    fe::solve(machines::upr_pru::limbs(m, kin), kin.o, Vec6::Unit(2), opt, dir);
    FAIL() << "no error";
  } catch (const ToolError& e) {
    EXPECT_EQ(e.exit_code(), 2);
    EXPECT_NE(std::string(e.what()).find("/nonexistent/ccx"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir / "pkm_fe.inp"));  // nothing written
  // a PATH without ccx
  const std::string old = std::getenv("PATH") ? std::getenv("PATH") : "";
  ::setenv("PATH", "/nonexistent", 1);
  try {
    fe::find_ccx({});
    FAIL() << "no error";
  } catch (const ToolError& e) {
    EXPECT_EQ(e.exit_code(), 2);
    EXPECT_NE(std::string(e.what()).find("PATH"), std::string::npos) << e.what();
  }
  ::setenv("PATH", old.c_str(), 1);
}

TEST(FeBeam, FailedSolveIsAToolErrorWithExitCode3) {
  const fs::path dir = work_dir("failed");
  fs::create_directories(dir);
  // a deck ccx rejects (a beam element without a section)
  std::ofstream(dir / "bad.inp") << "*NODE\n1,0,0,0\n2,0,0,1\n*ELEMENT,TYPE=U1,ELSET=E\n1,1,2\n*STEP\n*STATIC\n*END STEP\n";
  try {
    fe::run_ccx(dir, "bad");
    FAIL() << "no error";
  } catch (const ToolError& e) {
    EXPECT_EQ(e.exit_code(), 3);
    EXPECT_NE(std::string(e.what()).find("failed"), std::string::npos) << e.what();
  }
  // a ccx that crashes
  const fs::path fake = dir / "fake_ccx";
  std::ofstream(fake) << "#!/bin/sh\nkill -SEGV $$\n";
  fs::permissions(fake, fs::perms::owner_all);
  std::ofstream(dir / "job.inp") << "*HEADING\n";
  fe::CcxOptions opt;
  opt.executable = fake.string();
  EXPECT_THROW(fe::run_ccx(dir, "job", opt), ToolError);
  // a .dat with too few steps is no result
  std::ofstream(dir / "short.dat") << "\n displacements (vx,vy,vz) for set NALL and time  0.1000000E+01\n\n   1  1.0E+00 0.0E+00 0.0E+00\n";
  EXPECT_THROW(fe::read_dat(dir / "short.dat", 7), ToolError);
}

TEST(FeBeam, ReadsFortranThreeDigitExponents) {
  const fs::path dir = work_dir("dat");
  fs::create_directories(dir);
  std::ofstream(dir / "x.dat") << "\n displacements (vx,vy,vz) for set NALL and time  0.1000000E+01\n\n"
                                  "         5  1.234567E-05 -2.500000-101  3.000000E+00\n";
  const auto u = fe::read_dat(dir / "x.dat", 1);
  EXPECT_DOUBLE_EQ(u[0].at(5, 1), 1.234567e-5);
  EXPECT_DOUBLE_EQ(u[0].at(5, 2), -2.5e-101);
  EXPECT_DOUBLE_EQ(u[0].at(5, 3), 3.0);
}

// The pitfall of the fe-calculix note: round-off coefficients never reach ccx.
TEST(FeDeck, EquationsDropRoundOffCoefficientsAndMergeTerms) {
  fe::Deck d;
  for (int i = 0; i < 3; ++i) d.add_node(Vec3::Zero());
  d.add_equation({{1, 1, 1.0}, {2, 1, -1.0}, {3, 2, 250.0}, {3, 3, 2.5e-12}, {2, 1, -0.5}});
  ASSERT_EQ(d.equations.size(), 1u);
  const auto& t = d.equations[0].terms;
  ASSERT_EQ(t.size(), 3u);  // the 2.5e-12 lever arm (1e-14 of 250) is gone, u(2,1) merged
  EXPECT_DOUBLE_EQ(t[1].coef, -1.5);
  EXPECT_DOUBLE_EQ(t[2].coef, 250.0);
  d.add_equation({{2, 2, 1.0}, {3, 1, 1e-13}});  // left with one term: a fixed DOF
  ASSERT_EQ(d.fixed.size(), 1u);
  EXPECT_EQ(d.fixed[0], std::make_pair(2, 2));
  const std::string inp = fe::to_inp(d);
  EXPECT_EQ(inp.find("e-12"), std::string::npos);
  EXPECT_EQ(inp.find("e-13"), std::string::npos);
  EXPECT_THROW(d.add_equation({{1, 2, 2.0}}), InvalidInput);  // dependent coefficient must be 1
}

// Limbs of several segments: the gaps between segments and to the joints are rigid in both
// models; a spherical joint at the base, a revolute joint at the tip, and a second limb.
TEST(FeBeam, MultiSegmentLimbsWithRigidGapsAndJoints) {
  const auto s = beam::Section::solid_circle(40.0, 0.9);
  auto make = [&](const Vec3& base, const Vec3& tip, const std::string& name) {
    stiffness::Limb L;
    L.name = name;
    beam::Segment a, b;
    a.p0 = base + Vec3(0, 0, 5);  // 5 mm rigid offset from the joint centre
    a.p1 = 0.5 * (base + tip);
    b.p0 = a.p1 + Vec3(3, -2, 1);  // rigid gap between the segments
    b.p1 = tip - Vec3(0, 4, 0);
    a.section = b.section = s;
    a.material = b.material = {210000.0, 80000.0};
    L.segments = {a, b};
    L.base_joint = {"U", base, {Vec3::UnitX(), Vec3::UnitY()}, {}};
    L.tip_joint = {"none", tip, {}, {}};
    L.W_O = stiffness::basis_from_joints(L);
    return L;
  };
  std::vector<stiffness::Limb> limbs = {make({0, 0, 0}, {100, 50, 400}, "a"), make({300, 0, 0}, {200, 60, 420}, "b"),
                                        make({150, 250, 0}, {160, 120, 410}, "c")};
  const Vec3 o(150, 70, 420);
  const Vec6 W = (Vec6() << 2, -1, 3, 500, -200, 100).finished();
  const auto c = fe::compare(limbs, o, W, {}, work_dir("multiseg"));
  std::printf("[fe beam] multi-segment: worst C entry %.2e, worst D %.2e\n", c.max_C_rel, c.max_D_rel);
  EXPECT_LT(c.max_C_rel, tol::beam_multisegment);
  EXPECT_LT(c.max_D_rel, tol::beam_multisegment);
}

TEST(FeBeam, Seed000StudyRowsForTable3) {
  const auto ref = test::load_reference("seed000_2upr_pru.json");
  // the three Table 2 cases as the seed-000 study solves them (apps/pkm/study_seed000_fe.cpp)
  const auto m = machines::upr_pru::Model::table1();
  const auto cases = machines::upr_pru::seed000::cases();
  for (const auto& c : cases) {
    const auto kin = machines::upr_pru::inverse_kinematics_checked(m, c.pose);
    const auto r = fe::compare(machines::upr_pru::limbs(m, kin), kin.o, c.wrench, {},
                               work_dir("study_case" + std::to_string(c.number)));
    const Vec6 theory = test::matrix_from_json<Vec6>(ref.at("cases").at(c.number - 1).at("theory"));
    for (int k = 0; k < 6; ++k)
      if (theory(k) != 0) {
        EXPECT_NEAR(r.fe.D_o(k), theory(k), tol::table3_theory * std::abs(theory(k))) << "case " << c.number;
      }
    EXPECT_LT(r.max_C_rel, tol::beam_machine);
  }
}
