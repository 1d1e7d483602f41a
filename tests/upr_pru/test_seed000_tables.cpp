// Seed 000 reproduced: Table 3 (theory rows) and eq. 23 (case-3 compliance).
#include <gtest/gtest.h>

#include "pkm/machines/upr_pru/limbs.hpp"
#include "pkm/stiffness/assembly.hpp"
#include "support/near.hpp"
#include "support/reference.hpp"

using namespace pkm;
namespace up = pkm::machines::upr_pru;

namespace {
stiffness::Result solve_case(const nlohmann::json& c) {
  const up::Model m = up::Model::table1();
  const up::Pose p{c["beta"].get<double>(), c["gamma"].get<double>(), c["z_o"].get<double>()};
  const auto k = up::inverse_kinematics_checked(m, p);
  return stiffness::evaluate(up::limbs(m, k), k.o, test::matrix_from_json<Vec6>(c["wrench"]));
}
}  // namespace

// Table 3 prints 5 significant digits: cases 1 and 2 must match every printed digit
// (<= 0.05 % per non-zero component); printed zeros must be zero to round-off.
TEST(Seed000, Table3Cases1And2ToPrintedDigits) {
  const auto ref = test::load_reference("seed000_2upr_pru.json");
  for (int i = 0; i < 2; ++i) {
    const auto& c = ref["cases"][i];
    const auto r = solve_case(c);
    const Vec6 theory = test::matrix_from_json<Vec6>(c["theory"]);
    SCOPED_TRACE(testing::Message() << "case " << c["case"]);
    EXPECT_TRUE(test::near_rel(r.D_o, theory, 5e-4, 1e-18));
  }
}

TEST(Seed000, Table3Case3Within0p3Percent) {
  const auto ref = test::load_reference("seed000_2upr_pru.json");
  const auto& c = ref["cases"][2];
  const auto r = solve_case(c);
  EXPECT_TRUE(test::near_rel(r.D_o, test::matrix_from_json<Vec6>(c["theory"]), 3e-3));
}

TEST(Seed000, Eq23Case3ComplianceWithin1p5Percent) {
  const auto ref = test::load_reference("seed000_2upr_pru.json");
  const auto r = solve_case(ref["cases"][2]);
  EXPECT_TRUE(test::near_rel(r.C_o, test::matrix_from_json<Mat6>(ref["case3_compliance_theory_eq23"]), 1.5e-2));
}

// Eq. 23 times the case-3 wrench is Table 3's case-3 row: the printed dz exponent is a typo.
TEST(Seed000, Eq23TimesWrenchIsTable3Case3) {
  const auto ref = test::load_reference("seed000_2upr_pru.json");
  const Mat6 C = test::matrix_from_json<Mat6>(ref["case3_compliance_theory_eq23"]);
  const Vec6 W = test::matrix_from_json<Vec6>(ref["cases"][2]["wrench"]);
  EXPECT_TRUE(test::near_rel(Vec6(C * W), test::matrix_from_json<Vec6>(ref["cases"][2]["theory"]), 2e-3));
}

// The numbers compiled into the library (used by `pkm reproduce seed000`) are the ones in
// tests/data.
#include "pkm/machines/upr_pru/seed000.hpp"
TEST(Seed000, LibraryCopyOfTheTablesEqualsTestData) {
  const auto ref = test::load_reference("seed000_2upr_pru.json");
  const auto cases = up::seed000::cases();
  for (int i = 0; i < 3; ++i) {
    const auto& c = ref["cases"][i];
    EXPECT_EQ(cases[i].pose.beta, c["beta"].get<double>());
    EXPECT_EQ(cases[i].pose.gamma, c["gamma"].get<double>());
    EXPECT_EQ(cases[i].pose.z, c["z_o"].get<double>());
    EXPECT_TRUE(test::near_rel(cases[i].wrench, test::matrix_from_json<Vec6>(c["wrench"]), 0));
    EXPECT_TRUE(test::near_rel(cases[i].theory, test::matrix_from_json<Vec6>(c["theory"]), 0));
    EXPECT_TRUE(test::near_rel(cases[i].ansys, test::matrix_from_json<Vec6>(c["simulation"]), 0));
  }
  EXPECT_TRUE(test::near_rel(up::seed000::eq23_compliance(), test::matrix_from_json<Mat6>(ref["case3_compliance_theory_eq23"]), 0));
  EXPECT_TRUE(test::near_rel(up::seed000::eq24_compliance(), test::matrix_from_json<Mat6>(ref["case3_compliance_simulation_eq24"]), 0));
}
