// The generic strain-energy integration against the paper's hand-derived limb compliances,
// and the invariants of the assembled stiffness, over identity, random and near-singular poses.
#include <gtest/gtest.h>

#include <limits>

#include <Eigen/Eigenvalues>
#include <random>

#include "pkm/beam/segment.hpp"
#include "pkm/core/units.hpp"
#include "pkm/machines/upr_pru/limbs.hpp"
#include "pkm/stiffness/assembly.hpp"
#include "support/near.hpp"
#include "support/tolerances.hpp"

using namespace pkm;
namespace up = pkm::machines::upr_pru;

namespace {
std::vector<up::Pose> test_poses() {
  std::vector<up::Pose> poses = {{0, 0, 400}, {0.5235987755982988, 0.5235987755982988, 400}, {-0.6, 0.69, 300}};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ang(-40 * units::deg, 40 * units::deg), z(300, 420);
  for (int i = 0; i < 20; ++i) poses.push_back({ang(rng), ang(rng), z(rng)});
  // near the reach limit of the PRU link (z + l3 sin b -> l)
  poses.push_back({0.69, 0.3, 430});
  return poses;
}
}  // namespace

TEST(UprPruLimbs, GenericIntegrationEqualsEq10AndEq15) {
  const auto m = up::Model::table1();
  for (const auto& p : test_poses()) {
    const auto k = up::inverse_kinematics(m, p);
    ASSERT_EQ(k.status, PoseStatus::ok);
    const auto limbs = up::limbs(m, k);
    for (int i = 0; i < 3; ++i) {
      const Eigen::MatrixXd C = stiffness::limb_compliance(limbs[static_cast<std::size_t>(i)]);
      const Mat3 paper = up::paper_limb_compliance(m, k, i);
      SCOPED_TRACE(testing::Message() << "limb " << i << " beta " << p.beta << " gamma " << p.gamma << " z " << p.z);
      // two exact formulas of one compliance: round-off, 100 eps relative to each entry or to the
      // largest (1e-12 before it was written as a multiple of eps); measured 4.1e-15 (18 eps)
      constexpr double eps = std::numeric_limits<double>::epsilon();
      EXPECT_TRUE(test::near_rel(C, paper, 100 * eps, 100 * eps * paper.cwiseAbs().maxCoeff()));
    }
  }
}

TEST(UprPruLimbs, ClosedFormEqualsGaussQuadrature) {
  const auto m = up::Model::table1();
  const auto k = up::inverse_kinematics(m, {0.3, -0.2, 350});
  for (const auto& limb : up::limbs(m, k)) {
    const Eigen::MatrixXd W = limb.W_O;
    const Eigen::MatrixXd C = stiffness::limb_compliance(limb);
    EXPECT_TRUE(test::near_rel(beam::segment_compliance_quadrature(limb.segments[0], W, 3), C, 1e-11, 1e-14 * C.cwiseAbs().maxCoeff()));
    // one point is not exact for a quadratic integrand: the check can fail
    EXPECT_FALSE(test::near_rel(beam::segment_compliance_quadrature(limb.segments[0], W, 1), C, 1e-6, 1e-25));
  }
}

TEST(UprPruStiffness, SymmetricPositiveDefinite) {
  const auto m = up::Model::table1();
  for (const auto& p : test_poses()) {
    const auto k = up::inverse_kinematics(m, p);
    const auto limbs = up::limbs(m, k);
    const Mat6 K = stiffness::assemble_stiffness(limbs);
    // assemble_stiffness returns (K + K^T) / 2, symmetric by construction: check the raw sum
    // sum_i W_i C_i^-1 W_i^T instead (symmetric only if every limb compliance is), and that K is it
    Mat6 K_raw = Mat6::Zero();
    for (const auto& L : limbs) {
      const Eigen::MatrixXd W = L.W_O;
      K_raw += W * stiffness::limb_compliance(L).inverse() * W.transpose();
    }
    const double scale = K_raw.cwiseAbs().maxCoeff();
    EXPECT_TRUE(test::near_rel(K_raw, Mat6(K_raw.transpose()), test::tol::upr_pru::k_symmetry, test::tol::upr_pru::k_symmetry * scale));
    EXPECT_TRUE(test::near_rel(K, K_raw, test::tol::upr_pru::k_symmetry, test::tol::upr_pru::k_symmetry * scale));
    Eigen::SelfAdjointEigenSolver<Mat6> es(K);
    EXPECT_GT(es.eigenvalues().minCoeff(), 0.0) << "beta " << p.beta << " gamma " << p.gamma << " z " << p.z;
  }
}

// Note 10: the limbs built from their joints alone (constraint and actuation wrenches as the
// numeric reciprocal system of the passive joints, an orthonormal basis unrelated to eqs. 4
// and 12) give the same K.
TEST(UprPruStiffness, UnchangedUnderChangeOfLimbWrenchBasis) {
  const auto m = up::Model::table1();
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  for (const auto& p : test_poses()) {
    const auto k = up::inverse_kinematics(m, p);
    auto limbs = up::limbs(m, k);
    const Mat6 K = stiffness::assemble_stiffness(limbs);
    auto joints = limbs;
    for (auto& L : joints) {
      L.W_O = stiffness::basis_from_joints(L);
      ASSERT_EQ(L.W_O.cols(), 3);
    }
    const Mat6 K_joints = stiffness::assemble_stiffness(joints);
    // and a random non-singular mix of the paper's basis
    auto mixed = limbs;
    for (auto& L : mixed) {
      Mat3 A;
      for (int i = 0; i < 9; ++i) A(i) = g(rng);
      L.W_O = Mat6K<3>(L.W_O * A);
    }
    const Mat6 K_mixed = stiffness::assemble_stiffness(mixed);
    const double floor = 1e-9 * K.cwiseAbs().maxCoeff();
    EXPECT_TRUE(test::near_rel(K_joints, K, 1e-8, floor));
    EXPECT_TRUE(test::near_rel(K_mixed, K, 1e-8, floor));
  }
}

// The paper's wrenches are reciprocal to the passive joints of their limb.
TEST(UprPruLimbs, PaperWrenchesAreReciprocalToPassiveJoints) {
  const auto m = up::Model::table1();
  for (const auto& p : test_poses()) {
    const auto k = up::inverse_kinematics(m, p);
    for (const auto& L : up::limbs(m, k)) {
      const Eigen::MatrixXd P = L.W_O.transpose() * L.passive_twists();
      EXPECT_LT(P.cwiseAbs().maxCoeff(), 1e-9 * (1 + k.o.norm())) << L.name;
    }
  }
}

// Moving W and D to another reference point leaves the work W^T D unchanged.
TEST(UprPruStiffness, WorkInvariantUnderChangeOfReferencePoint) {
  const auto m = up::Model::table1();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (const auto& p : test_poses()) {
    const auto k = up::inverse_kinematics(m, p);
    Vec6 W;
    for (int i = 0; i < 6; ++i) W(i) = u(rng) * (i < 3 ? 1.0 : 1000.0);
    const auto r = stiffness::evaluate(up::limbs(m, k), k.o, W);
    const Vec3 P(u(rng) * 500, u(rng) * 500, u(rng) * 500);
    const Vec6 W_P = spatial::transport_wrench(r.W_o, k.o, P);
    const Vec6 D_P = spatial::transport_twist(r.D_o, k.o, P);
    EXPECT_NEAR(W_P.dot(D_P), r.work, 1e-10 * std::abs(r.work));
    EXPECT_NEAR(r.work, 1.0 / r.vsi, 1e-10 * r.work);
    // the compliance moved to P predicts the same D_P
    const Mat6 C_P = stiffness::compliance_at(spatial::twist_transport(k.o, Vec3::Zero()) * r.C_o *
                                                  spatial::twist_transport(k.o, Vec3::Zero()).transpose(),
                                              P);
    EXPECT_TRUE(test::near_rel(Vec6(C_P * W_P), D_P, 1e-8, 1e-12 * D_P.norm()));
  }
}

// Eq. 22: the limb wrench magnitudes balance the external wrench (eq. 17).
TEST(UprPruStiffness, LimbWrenchesBalanceTheExternalWrench) {
  const auto m = up::Model::table1();
  const auto k = up::inverse_kinematics(m, {0.2, -0.3, 380});
  Vec6 W;
  W << 10, -20, 30, 4000, -5000, 6000;
  const auto limbs = up::limbs(m, k);
  const auto r = stiffness::evaluate(limbs, k.o, W);
  Vec6 sum = Vec6::Zero();
  for (std::size_t i = 0; i < 3; ++i) sum += limbs[i].W_O * r.limb_wrench_magnitudes[i];
  EXPECT_TRUE(test::near_rel(sum, spatial::transport_wrench(W, k.o, Vec3::Zero()), 1e-8, 1e-9));
}

TEST(UprPruLimbs, SectionAxesAsThePaper) {
  // the paper's local axes (they matter for a section that is not a circle): the UPR limbs' y
  // axis along the R axis u, the PRU link's x axis along its R axis y (each normal to the limb)
  const auto m = up::Model::table1();
  for (const auto& p : test_poses()) {
    const auto k = up::inverse_kinematics(m, p);
    const auto L = up::limbs(m, k);
    for (int i = 0; i < 3; ++i) {
      const Mat3 F = L[static_cast<std::size_t>(i)].segments.at(0).local_frame();
      const Vec3 z = F.col(2);
      const Vec3 axis = i < 2 ? up::u_axis(k) : Vec3::UnitY();
      const Vec3 n = (axis - axis.dot(z) * z).normalized();
      EXPECT_NEAR(std::abs(F.col(i < 2 ? 1 : 0).dot(n)), 1.0, 1e-12) << "limb " << i << " beta " << p.beta;
    }
  }
}
