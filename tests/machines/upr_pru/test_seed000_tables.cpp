// Seed 000 reproduced: Table 3 (theory rows) and eq. 23 (case-3 compliance).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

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

namespace {
// Significant digits printed for v: the fewest that give back the stored number.
int printed_digits(double v) {
  for (int n = 1; n < 17; ++n) {
    char b[40];
    std::snprintf(b, sizeof b, "%.*e", n - 1, v);
    if (std::strtod(b, nullptr) == v) return n;
  }
  return 17;
}

// |pkm - printed| in units of the last printed digit of `printed`.
double last_digit_units(double pkm_value, double printed) {
  const int n = printed_digits(printed);
  const double unit = std::pow(10.0, std::floor(std::log10(std::abs(printed))) - (n - 1));
  return std::abs(pkm_value - printed) / unit;
}
}  // namespace

// Table 3 prints 4-5 significant digits. Cases 1 and 2 agree with every non-zero printed entry
// to within one unit of its last digit (measured: 9 of 10 entries round to the printed
// number; case 1 dx is -1.52221e-7 against the printed -1.5223e-7, 0.94 units); printed
// zeros are zero to round-off (1e-18 mm or rad against entries of 1e-10..1e-4).
TEST(Seed000, Table3Cases1And2ToOneUnitOfTheLastPrintedDigit) {
  const auto ref = test::load_reference("seed000_2upr_pru.json");
  double worst = 0;
  for (int i = 0; i < 2; ++i) {
    const auto& c = ref["cases"][i];
    const auto r = solve_case(c);
    const Vec6 theory = test::matrix_from_json<Vec6>(c["theory"]);
    for (int k = 0; k < 6; ++k) {
      if (theory(k) == 0) {
        EXPECT_LT(std::abs(r.D_o(k)), 1e-18) << "case " << c["case"] << " entry " << k;
      } else {
        const double u = last_digit_units(r.D_o(k), theory(k));
        std::printf("[seed000] case %d entry %d: pkm %.8e printed %.5e: %.3f units of the last digit\n",
                    c["case"].get<int>(), k, r.D_o(k), theory(k), u);
        worst = std::max(worst, u);
        EXPECT_LT(u, 1.0) << "case " << c["case"] << " entry " << k << ": pkm " << r.D_o(k);
      }
    }
  }
  EXPECT_GT(worst, 0.5);  // the paper's case 1 dx is not pkm's rounding: the report must say so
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

// (Eq. 23 times the case-3 wrench against Table 3's case-3 row is a fact about the paper's
// data, not about pkm: `pkm reproduce seed000` computes and reports it.)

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
