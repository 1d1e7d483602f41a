#include <gtest/gtest.h>

#include "pkm/machines/upr_pru/kinematics.hpp"
#include "support/near.hpp"

using namespace pkm;
namespace up = pkm::machines::upr_pru;

// Eq. 3 in closed form against the loop closure c_i = p + a_i - b_i.
TEST(UprPruKinematics, Eq3MatchesLoopClosure) {
  const auto m = up::Model::table1();
  for (double b : {-0.6, 0.0, 0.4})
    for (double g : {-0.5, 0.0, 0.6}) {
      const up::Pose p{b, g, 350};
      const auto k = up::inverse_kinematics(m, p);
      ASSERT_EQ(k.status, PoseStatus::ok);
      const double sb = std::sin(b), cb = std::cos(b), sg = std::sin(g), cg = std::cos(g);
      EXPECT_NEAR(k.q[0], std::hypot(p.z / cb + m.l1 * sg, m.l1 * cg - m.l2), 1e-9);
      EXPECT_NEAR(k.q[1], std::hypot(p.z / cb - m.l1 * sg, m.l2 - m.l1 * cg), 1e-9);
      EXPECT_NEAR((k.A[2] - k.B[2]).norm(), m.l, 1e-9);
      EXPECT_NEAR(k.q[2], std::sqrt(m.l * m.l - std::pow(p.z + m.l3 * sb, 2)) + m.l3 * cb - p.z * std::tan(b), 1e-9);
      EXPECT_NEAR(k.o.x(), p.z * std::tan(b), 1e-12);
      EXPECT_TRUE(test::near_rel(Mat3(k.R * k.R.transpose()), Mat3::Identity(), 1e-14, 1e-14));
    }
}

TEST(UprPruKinematics, UnreachablePoseIsReportedNotNaN) {
  const auto m = up::Model::table1();
  const auto k = up::inverse_kinematics(m, {0.7, 0.0, 450});  // z + l3 sin(b) > l
  EXPECT_EQ(k.status, PoseStatus::unreachable);
  EXPECT_THROW(up::inverse_kinematics_checked(m, {0.7, 0.0, 450}), PoseError);
  EXPECT_THROW(up::inverse_kinematics_checked(m, {std::nan(""), 0.0, 400}), InvalidInput);
  // the message gives the pose in degrees and the reach it would need: 450 + 172.5 sin(0.7)
  try {
    up::inverse_kinematics_checked(m, {0.7, -0.1, 450});
    FAIL();
  } catch (const PoseError& e) {
    const std::string s = e.what();
    EXPECT_NE(s.find("beta = 40.11 deg, gamma = -5.73 deg, z = 450 mm"), std::string::npos) << s;
    EXPECT_NE(s.find("|z + l3 sin(beta)| = 561.1 mm < l"), std::string::npos) << s;
  }
  // with l1 = l2 the UPR limbs shrink to nothing at z = 0, whatever beta: singular, said so
  auto m2 = m;
  m2.l1 = m2.l2;
  try {
    up::inverse_kinematics_checked(m2, {0.2, 0.0, 0.0});
    FAIL();
  } catch (const PoseError& e) {
    EXPECT_EQ(e.status(), PoseStatus::singular);
    const std::string s = e.what();
    EXPECT_NE(s.find("pose beta = 11.46 deg, gamma = 0 deg, z = 0 mm: a UPR limb has zero length"), std::string::npos) << s;
  }
}

TEST(UprPruModel, ValidateListsEveryProblem) {
  auto m = up::Model::table1();
  m.l = -5;
  m.upr_material.E = 0;
  try {
    m.validate();
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("geometry.l "), std::string::npos) << w;
    EXPECT_NE(w.find("Young's modulus"), std::string::npos) << w;
  }
}
