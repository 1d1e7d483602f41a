// Every gallery machine (machines/*.yaml, the built-in names): the analytic compliance at o equals
// the CalculiX beam model at two poses (home and a pose inside the ranges), as issue 7 asks (0.1 %).
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>

#include "pkm/fe/check.hpp"
#include "pkm/machines/registry.hpp"
#include "pkm/mechanism/chain.hpp"
#include "pkm/mechanism/closure.hpp"
#include "pkm/mechanism/limbs.hpp"
#include "pkm/mechanism/pose.hpp"
#include "support/work_dir.hpp"

namespace fs = std::filesystem;
using namespace pkm;

namespace {

fs::path work_dir(const std::string& name) { return test::work_dir("fe_gallery", name); }

/// Home, then each task coordinate moved `f` of the way from home toward its range's end
/// (alternating ends), so no coordinate sits at its home value.
std::vector<double> pose_in_ranges(const mechanism::Machine& m, double f) {
  std::vector<double> t;
  for (std::size_t i = 0; i < m.task.size(); ++i) {
    const auto& c = m.task[i];
    const double home = c.pose_index >= 0 ? m.home(c.pose_index) : 0.0;
    if (f == 0 || !c.has_range) {
      t.push_back(home);
      continue;
    }
    const double end = i % 2 ? c.min : c.max;
    t.push_back(home + f * (end - home));
  }
  return t;
}

// The beam model reproduces the strain-energy compliance to ccx's printed digits (7): worst entry
// measured 8.1e-6 over the 12 cases (2upr-pru away from home, deformation) (relative to the entry, or to its row/column scale for entries
// that vanish); the 0.1 % bound would hide a real modelling error of 0.01 %.
constexpr double kFeBeamAgreement = 1e-5;

}  // namespace

class FeGallery : public ::testing::TestWithParam<std::string> {};

TEST_P(FeGallery, AnalyticEqualsBeamModelAtTwoPoses) {
  const auto r = machines::resolve(GetParam());
  const auto& m = r.machine;
  Vec6 W;
  W << 10, 20, -30, 1000, -500, 2000;
  for (double f : {0.0, 0.4}) {
    const auto task = pose_in_ranges(m, f);
    mechanism::PoseData d;
    mechanism::reset_to_home(m, d);
    ASSERT_EQ(mechanism::close_loops(m, task, d), PoseStatus::ok) << GetParam() << " f = " << f << ": " << d.message;
    const auto limbs = mechanism::stiffness_limbs(m, d);
    const auto c = fe::compare(limbs, mechanism::reference_point(m, d), W, {},
                               work_dir(GetParam() + (f == 0 ? "_home" : "_away")));
    EXPECT_LT(c.max_C_rel, kFeBeamAgreement) << GetParam() << " f = " << f;
    EXPECT_LT(c.max_D_rel, kFeBeamAgreement) << GetParam() << " f = " << f;
    RecordProperty(GetParam() + (f == 0 ? "_home" : "_away") + "_max_C_rel", std::to_string(c.max_C_rel));
    std::printf("%s f = %.1f: compliance %.2e, deformation %.2e\n", GetParam().c_str(), f, c.max_C_rel, c.max_D_rel);
  }
}

INSTANTIATE_TEST_SUITE_P(Gallery, FeGallery,
                         ::testing::Values("2upr-pru", "3-prs", "3ptt-2r", "exechon", "stewart", "tricept", "3-rrr", "hexaglide"),
                         [](const auto& param_info) {
                           std::string n = param_info.param;
                           for (char& ch : n)
                             if (ch == '-') ch = '_';
                           return n;
                         });
