// The CalculiX beam model against the analytic model on random format-1 machines (issue 8
// item 5): one random 3-RPS, 3-PRS and 6-UPS, each loaded from its YAML text and closed at one
// random pose near home. Skipped when ccx cannot be found ($PKM_CCX or PATH).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <regex>

#include "mechanism/random_machines.hpp"
#include "pkm/core/error.hpp"
#include "pkm/fe/check.hpp"
#include "pkm/mechanism/chain.hpp"
#include "pkm/mechanism/closure.hpp"
#include "pkm/mechanism/limbs.hpp"
#include "pkm/mechanism/mobility.hpp"
#include "support/work_dir.hpp"

namespace fs = std::filesystem;
using namespace pkm;
namespace mech = pkm::mechanism;

namespace {

fs::path work_dir(const std::string& name) { return test::work_dir("fe_random", name); }

/// The beam model has the analytic model's section assumptions; ccx prints 7 significant
/// digits. Measured worst: C_o 8.6e-7, D_o 3.7e-7 (relative, fe::relative_error).
constexpr double kFeBound = 2e-6;

}  // namespace

TEST(FeRandom, BeamModelMatchesAnalyticOnRandomMachines) {
  try {
    fe::find_ccx({});
  } catch (const ToolError& e) {
    GTEST_SKIP() << "ccx not found: " << e.what();
  }
  double worst_C = 0, worst_D = 0;
  for (int f = 0; f < 3; ++f) {
    auto file = test::random_machine(static_cast<test::Family>(f), 8700u + static_cast<std::uint32_t>(f));
    const auto m = file.load();
    ASSERT_TRUE(mech::mobility(m).ok()) << file.describe();
    std::mt19937 g(file.seed);
    const auto d = mech::solve_pose(m, test::random_task(file, g));
    const Vec6 W = (Vec6() << 100, -200, 300, 2e4, -1e4, 3e4).finished();  // N, N*mm
    const auto c = fe::compare(mech::stiffness_limbs(m, d), mech::reference_point(m, d), W, {},
                               work_dir(test::to_string(file.family)));
    EXPECT_LT(c.max_C_rel, kFeBound) << "C_o\nfe:\n" << c.fe.C_o << "\nanalytic:\n" << c.analytic.C_o << "\n"
                                     << file.describe();
    EXPECT_LT(c.max_D_rel, kFeBound) << "D_o fe " << c.fe.D_o.transpose() << " analytic "
                                     << c.analytic.D_o.transpose() << "\n" << file.describe();
    EXPECT_LT(c.fe.constraint_residual, fe::residual_tolerance) << file.describe();
    worst_C = std::max(worst_C, c.max_C_rel);
    worst_D = std::max(worst_D, c.max_D_rel);
    std::printf("FE beam vs analytic, %s seed %u: C_o %.2e, D_o %.2e, ccx %.2f s\n", test::to_string(file.family),
                file.seed, c.max_C_rel, c.max_D_rel, c.fe.solver_seconds);
  }
  std::printf("FE beam vs analytic on random machines: worst C_o %.2e, D_o %.2e\n", worst_C, worst_D);
}
