// The FE models follow the joints (issue 16, item 1): every passive joint of a limb, wherever it
// sits between segments, is a kinematic coupling at its own point; spring-only legs of any
// pattern are accepted; the verdict names the worst compliance entry. Against the analytic model
// (strain energy of the limb's wrench basis), beam model, ccx's 7 printed digits. Skipped when
// ccx cannot be found ($PKM_CCX or PATH).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <set>
#include <string>

#include "fe/elbow_machines.hpp"
#include "pkm/core/error.hpp"
#include "pkm/core/units.hpp"
#include "pkm/fe/check.hpp"
#include "pkm/machines/registry.hpp"
#include "pkm/mechanism/chain.hpp"
#include "pkm/mechanism/closure.hpp"
#include "pkm/mechanism/limbs.hpp"
#include "pkm/mechanism/mobility.hpp"
#include "pkm/mechanism/model.hpp"
#include "support/work_dir.hpp"

namespace fs = std::filesystem;
using namespace pkm;
namespace mech = pkm::mechanism;

namespace {

fs::path work_dir(const std::string& name) { return test::work_dir("fe_joints", name); }

bool have_ccx() {
  try {
    fe::find_ccx({});
    return true;
  } catch (const ToolError&) {
    return false;
  }
}

/// The issue's bound: the beam model reproduces the strain-energy compliance to the digits ccx
/// prints (7); the worst entries measured here are given with each test.
constexpr double kFeBeamAgreement = 1e-5;

const Vec6 kWrench = (Vec6() << 100, -200, 300, 2e4, -1e4, 3e4).finished();  // N, N*mm

mech::Machine test_machine(const std::string& file) {
  return machines::resolve(std::string(PKM_TEST_DATA_DIR) + "/" + file).machine;
}

}  // namespace

// The planar 3-RRR of tests/data: its limbs hand the FE model three junctions (no joint at the
// base: the drive; the elbow between the two links; the platform R), each R at its own point.
TEST(FeJoints, Planar3RrrLimbsCarryTheirElbows) {
  const auto m = test_machine("planar_3rrr.yaml");
  ASSERT_TRUE(mech::mobility(m).ok());
  const auto d = mech::solve_pose(m, {0, 0, 0});
  const auto limbs = mech::stiffness_limbs(m, d);
  ASSERT_EQ(limbs.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    const auto& l = limbs[i];
    ASSERT_EQ(l.segments.size(), 2u);
    ASSERT_EQ(l.junctions.size(), 3u);
    EXPECT_TRUE(l.junctions[0].empty());  // the drive is locked
    ASSERT_EQ(l.junctions[1].size(), 1u);
    ASSERT_EQ(l.junctions[2].size(), 1u);
    const auto& elbow = l.junctions[1][0];
    EXPECT_EQ(elbow.type, "R");
    ASSERT_EQ(elbow.axes.size(), 1u);
    EXPECT_NEAR(std::abs(elbow.axes[0].z()), 1.0, 1e-12);
    // the elbow is where the two links meet, the platform R where the rod ends (exact copies)
    EXPECT_EQ(elbow.point, l.segments[0].p1);
    EXPECT_EQ(elbow.point, l.segments[1].p0);
    EXPECT_EQ(l.junctions[2][0].point, l.segments[1].p1);
    // an RRR limb (two passive rotations about parallel axes) transmits four wrenches
    EXPECT_EQ(l.W_O.cols(), 4);
    EXPECT_LT((l.W_O.transpose() * l.passive_twists()).cwiseAbs().maxCoeff(), 1e-9);
  }
}

// The issue's case: the elbows were welded, FE 50-220 % too stiff. Home and a pose inside the
// ranges. Measured: C_o 6.5e-7, D_o 4.2e-7 (worst of both poses).
TEST(FeJoints, Planar3RrrBeamModelAgrees) {
  if (!have_ccx()) GTEST_SKIP() << "ccx not found";
  const auto m = test_machine("planar_3rrr.yaml");
  for (const auto& task : {std::vector<double>{0, 0, 0}, std::vector<double>{20, -15, 5 * units::deg}}) {
    const auto d = mech::solve_pose(m, task);
    const auto c = fe::compare(mech::stiffness_limbs(m, d), mech::reference_point(m, d), kWrench, {},
                               work_dir(fmt::format("rrr_{}", task[0])));
    EXPECT_LT(c.max_C_rel, kFeBeamAgreement) << "x = " << task[0] << "\nfe:\n" << c.fe.C_o << "\nanalytic:\n"
                                             << c.analytic.C_o;
    EXPECT_LT(c.max_D_rel, kFeBeamAgreement) << "x = " << task[0];
    EXPECT_NO_THROW(fe::require_agreement(c, fe::default_tolerance(fe::ModelKind::beam)));
    std::printf("planar 3-RRR x = %g: C_o %.2e, D_o %.2e\n", task[0], c.max_C_rel, c.max_D_rel);
  }
}

// The solid model chains the same junctions: a free rigid body between the two rods of each
// limb, then the elbow's rotation, coupled to the rods' end faces (coarse mesh, distributing
// faces; about 6 s). Measured: worst entry 5.9e-3 of its row/column scale (C[x,Fx]); the welded
// elbows of the beam model were 0.64 off.
TEST(FeJoints, Planar3RrrSolidModelFollowsTheElbows) {
  if (!have_ccx()) GTEST_SKIP() << "ccx not found";
  const auto m = test_machine("planar_3rrr.yaml");
  const auto d = mech::solve_pose(m, {10, -5, 3 * units::deg});
  fe::Options opt;
  opt.model = fe::ModelKind::solid;
  opt.mesh = fe::Mesh::coarse;
  fe::Comparison c;
  try {
    c = fe::compare(mech::stiffness_limbs(m, d), mech::reference_point(m, d), kWrench, opt, work_dir("rrr_solid"));
  } catch (const ToolError& e) {
    if (e.exit_code() == 2) GTEST_SKIP() << e.what();  // no gmsh
    throw;
  }
  EXPECT_LT(c.max_C_scaled, 0.01) << "fe:\n" << c.fe.C_o << "\nanalytic:\n" << c.analytic.C_o;
  EXPECT_NO_THROW(fe::require_agreement(c, fe::default_tolerance(fe::ModelKind::solid)));
  std::printf("planar 3-RRR, solid coarse: worst scaled entry %s %.2e\n", fe::worst_entry(c).name().c_str(),
              c.max_C_scaled);
}

// A welded elbow (the old deck) is what the verdict must catch: the same limbs with each elbow
// removed from its junction disagree far beyond the default tolerance, exit 4 naming the entry.
TEST(FeJoints, WeldedElbowFailsTheVerdict) {
  if (!have_ccx()) GTEST_SKIP() << "ccx not found";
  const auto m = test_machine("planar_3rrr.yaml");
  const auto d = mech::solve_pose(m, {0, 0, 0});
  auto limbs = mech::stiffness_limbs(m, d);
  for (auto& l : limbs) l.junctions[1].clear();  // weld the elbows (W_O unchanged)
  const auto c = fe::compare(limbs, mech::reference_point(m, d), kWrench, {}, work_dir("welded"));
  EXPECT_GT(c.max_C_rel, 0.3);  // the issue measured 50-220 %
  std::printf("planar 3-RRR with welded elbows: worst compliance entry %s, relative error %.3g\n",
              fe::worst_entry(c).name().c_str(), c.max_C_rel);
  try {
    fe::require_agreement(c, 1e-3);
    FAIL() << "no verdict";
  } catch (const ToolError& e) {
    EXPECT_EQ(e.exit_code(), 4);
    const std::string w = e.what();
    const auto worst = fe::worst_entry(c);
    EXPECT_NE(w.find(worst.name()), std::string::npos) << w;
    EXPECT_NE(w.find("relative error"), std::string::npos) << w;
    EXPECT_NE(w.find("tolerance 0.001"), std::string::npos) << w;
    EXPECT_EQ(worst.scaled, c.max_C_scaled);
    EXPECT_GT(worst.scaled, 0.3);
  }
  EXPECT_THROW(fe::require_agreement(c, 0.0), InvalidInput);
  EXPECT_THROW(fe::require_agreement(c, std::nan("")), InvalidInput);
}

// The verdict's measure: |fe_ij - ref_ij| / sqrt(ref_ii ref_jj), the relative error on the
// diagonal; a symmetry zero of the reference is measured against its row and column.
TEST(FeJoints, ScaledErrorIsAgainstTheRowAndColumnScale) {
  Mat6 ref = Mat6::Zero();
  ref.diagonal() << 4, 9, 16, 1e-6, 4e-6, 9e-6;
  ref(0, 1) = ref(1, 0) = 3;  // a coupling entry
  Mat6 fe = ref;
  fe(0, 0) = 4.4;        // 10 % on a diagonal entry
  fe(2, 3) = 4e-6;       // noise on a zero: 4e-6 / sqrt(16 * 1e-6) = 1e-3
  fe(1, 0) = 3.06;       // 2 % of the entry, 0.06 / sqrt(4 * 9) = 1e-2 of its scale
  const Mat6 e = fe::scaled_error(fe, ref);
  EXPECT_NEAR(e(0, 0), 0.1, 1e-14);
  EXPECT_NEAR(e(2, 3), 1e-3, 1e-15);
  EXPECT_NEAR(e(1, 0), 1e-2, 1e-14);
  EXPECT_EQ(e(4, 5), 0.0);
  // the verdict picks the worst of them, with both values
  fe::Comparison c;
  c.fe.C_o = fe;
  c.analytic.C_o = ref;
  c.C_rel = fe::relative_error(fe, ref);
  c.C_scaled = e;
  const auto w = fe::worst_entry(c);
  EXPECT_EQ(w.name(), "C[x,Fx]");
  EXPECT_EQ(w.fe, 4.4);
  EXPECT_EQ(w.analytic, 4.0);
  EXPECT_NO_THROW(fe::require_agreement(c, 0.11));
  EXPECT_THROW(fe::require_agreement(c, 0.09), ToolError);
  c.C_scaled(3, 4) = std::nan("");  // a NaN is never an agreement
  EXPECT_EQ(fe::worst_entry(c).name(), "C[rx,My]");
  EXPECT_THROW(fe::require_agreement(c, 1e6), ToolError);
}

// The spring-only 6-PUS (Hexaglide-like, parallel rails): P actuated with a spring, U, S, no
// segment. The U and the S have different points: both are in the limb's one junction, so the
// rigid link frees exactly the spring and five joint rotations. Measured: C_o 4.6e-7, D_o 1.8e-7.
TEST(FeJoints, SpringOnlyHexaglideAgrees) {
  const auto m = test_machine("hexaglide_6pus.yaml");
  ASSERT_TRUE(mech::mobility(m).ok());
  const auto d = mech::solve_pose(m, {10, -20, 360, 2 * units::deg, -1 * units::deg, 3 * units::deg});
  const auto limbs = mech::stiffness_limbs(m, d);
  ASSERT_EQ(limbs.size(), 6u);
  for (const auto& l : limbs) {
    ASSERT_TRUE(l.segments.empty());
    ASSERT_EQ(l.springs.size(), 1u);
    ASSERT_EQ(l.junctions.size(), 1u);
    ASSERT_EQ(l.junctions[0].size(), 2u);
  }
  EXPECT_NO_THROW((void)fe::build_deck(limbs, mech::reference_point(m, d), kWrench, {}, work_dir("pus_deck")));
  if (!have_ccx()) GTEST_SKIP() << "ccx not found";
  const auto c = fe::compare(limbs, mech::reference_point(m, d), kWrench, {}, work_dir("pus"));
  EXPECT_LT(c.max_C_rel, kFeBeamAgreement) << "fe:\n" << c.fe.C_o << "\nanalytic:\n" << c.analytic.C_o;
  EXPECT_LT(c.max_D_rel, kFeBeamAgreement);
  std::printf("spring-only 6-PUS: C_o %.2e, D_o %.2e\n", c.max_C_rel, c.max_D_rel);
}

// A spring-only leg with an idle freedom (S-P*-S: the leg's spin about its own axis is free)
// is accepted by `pkm stiffness`; the rigid link then has seven own freedoms, six of which are
// tied to the platform and the seventh left to its joint node's carrier.
TEST(FeJoints, SpringOnlyLegWithAnIdleSpinAgrees) {
  if (!have_ccx()) GTEST_SKIP() << "ccx not found";
  auto m = test_machine("hexaglide_6pus.yaml");
  for (auto& l : m.limbs) {
    l.joints[1].type = mech::JointType::S;  // the U becomes an S
  }
  const auto d = mech::solve_pose(m, {0, 0, 350, 0, 0, 0});
  const auto limbs = mech::stiffness_limbs(m, d);
  for (const auto& l : limbs) {
    ASSERT_EQ(l.junctions.at(0).size(), 2u);
    EXPECT_EQ(l.junctions[0][0].type + l.junctions[0][1].type, "SS");
  }
  // measured: C_o 1.9e-7, D_o 9.1e-8
  const auto c = fe::compare(limbs, mech::reference_point(m, d), kWrench, {}, work_dir("sps"));
  EXPECT_LT(c.max_C_rel, kFeBeamAgreement) << "fe:\n" << c.fe.C_o << "\nanalytic:\n" << c.analytic.C_o;
  EXPECT_LT(c.max_D_rel, kFeBeamAgreement);
  std::printf("spring-only 6-SPS (idle spins): C_o %.2e, D_o %.2e\n", c.max_C_rel, c.max_D_rel);
}

// The property test: random machines whose limbs have passive R, U, S or C joints between two
// elastic segments (tests/fe/elbow_machines.hpp), one random pose each, random sections and
// drive springs; every elbow type appears. Measured worst over the 9 machines: C_o 6.4e-6 (3-RRS seed 16110), D_o 5.7e-6
// (planar 3-RRR seed 16102): small entries read from ccx's 7 digits.
TEST(FeJoints, RandomElbowMachinesBeamModelAgrees) {
  if (!have_ccx()) GTEST_SKIP() << "ccx not found";
  double worst_C = 0, worst_D = 0;
  std::set<std::string> elbow_types;
  for (int f = 0; f < 3; ++f)
    for (std::uint32_t k = 0; k < 3; ++k) {
      const auto file = test::random_elbow_machine(static_cast<test::ElbowFamily>(f), 16100u + 10u * f + k);
      const auto m = file.load();
      ASSERT_TRUE(mech::mobility(m).ok()) << file.describe();
      std::mt19937 g(file.seed);
      const auto d = mech::solve_pose(m, test::random_task(file, g));
      const auto limbs = mech::stiffness_limbs(m, d);
      std::size_t elbows = 0;
      for (const auto& l : limbs) {
        ASSERT_EQ(l.junctions.size(), 3u) << file.describe();
        elbows += l.junctions[1].size();
      }
      EXPECT_EQ(elbows, limbs.size()) << file.describe();
      for (const auto& l : limbs) elbow_types.insert(l.junctions[1][0].type);
      const auto c = fe::compare(limbs, mech::reference_point(m, d), kWrench, {},
                                 work_dir(fmt::format("random_{}_{}", f, k)));
      EXPECT_LT(c.max_C_rel, kFeBeamAgreement) << "C_o\nfe:\n" << c.fe.C_o << "\nanalytic:\n" << c.analytic.C_o << "\n"
                                               << file.describe();
      EXPECT_LT(c.max_D_rel, kFeBeamAgreement) << file.describe();
      EXPECT_LT(c.fe.constraint_residual, fe::residual_tolerance) << file.describe();
      worst_C = std::max(worst_C, c.max_C_rel);
      worst_D = std::max(worst_D, c.max_D_rel);
      std::printf("FE beam vs analytic, %s seed %u: C_o %.2e, D_o %.2e\n", test::to_string(file.family), file.seed,
                  c.max_C_rel, c.max_D_rel);
    }
  std::printf("random elbow machines: worst C_o %.2e, D_o %.2e\n", worst_C, worst_D);
  EXPECT_EQ(elbow_types, (std::set<std::string>{"R", "U", "S", "C"}));
}
