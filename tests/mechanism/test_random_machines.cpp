// Property tests over random format-1 machines (issue 8 item 5): random 3-RPS, 3-PRS and
// 6-UPS files are written as YAML, loaded, closed at random poses near home, and checked for
// - the closure itself against each family's geometry (leg lengths, planes of the R joints);
// - K about O symmetric (before the engine symmetrises it) and positive definite;
// - K independent of the wrench basis of each limb;
// - the velocity map of the wrench systems against finite differences of the closure;
// - paths into a singularity ending in a reported status, never in NaN or a huge silent K.
// A failure prints the seed and the whole file of the machine.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <cstdio>
#include <optional>

#include "support/tolerances.hpp"
#include "pkm/core/error.hpp"
#include "pkm/core/units.hpp"
#include "pkm/mechanism/chain.hpp"
#include "pkm/mechanism/closure.hpp"
#include "pkm/mechanism/limbs.hpp"
#include "pkm/mechanism/mobility.hpp"
#include "pkm/mechanism/pose.hpp"
#include "pkm/stiffness/assembly.hpp"
#include "random_machines.hpp"

using namespace pkm;
namespace mech = pkm::mechanism;

namespace {

/// Seeds: machine n of family f has seed kSeed + 100 f + n, so it can be rebuilt alone.
constexpr std::uint32_t kSeed = 8005;
constexpr int kMachinesPerFamily = 8;
constexpr int kPosesPerMachine = 5;

/// The bounds of this file, each just above the worst value measured over all the machines
/// and poses above (measured values in the comments; Release build, g++ 12).
struct Bound {
  /// |x_closure - x_geometry| / machine length (leg lengths, R planes); measured 1.3e-14.
  static constexpr double closure = 5e-14;
  /// max |K_ij - K_ji| / sqrt(K_ii K_jj) of sum W C^-1 W^T: round-off, 100 eps (measured
  /// 6.5e-16 with -march=native, 2.1e-15 on a plain build).
  static constexpr double symmetry = test::tol::roundoff;
  /// max |K(W T) - K(W)| / max |K|, T random with cond < 100; measured 1.7e-11 with the SVD
  /// wrench bases; with the QR bases of issue 14 (an actuation wrench scaled by 1 / R_kk, not
  /// unit) 2.5e-11 with -march=native and 6.4e-11 on the plain sanitizer build (3-RPS seed 8009,
  /// pose 3): round-off of cond(T)^2 eps times the spread of the basis columns' norms.
  static constexpr double basis = 8e-11;
  /// assemble_stiffness against 0.5 (K + K^T) of the raw sum, / max |K|: round-off, 100 eps
  /// (measured 3.7e-16).
  static constexpr double assembly = test::tol::roundoff;
  /// velocity map vs central differences (h = 1e-3 mm / 1e-5 rad), relative to the largest
  /// rate of the column; measured 5.6e-10 (truncation h^2 and closure noise 1e-11 / h).
  static constexpr double velocity = 2e-9;
};

struct Sample {
  test::RandomMachine file;
  mech::Machine m;
  std::vector<std::vector<double>> tasks;  ///< closed poses
  std::vector<mech::PoseData> poses;
  int not_ok = 0;  ///< drawn poses that did not close (counted, skipped)
};

Sample make_sample(test::Family f, std::uint32_t seed) {
  Sample s;
  s.file = test::random_machine(f, seed);
  s.m = s.file.load();
  std::mt19937 g(seed ^ 0x9e3779b9u);
  for (int n = 0; n < kPosesPerMachine; ++n) {
    const auto t = test::random_task(s.file, g);
    mech::PoseData d;
    mech::reset_to_home(s.m, d);
    if (mech::close_loops(s.m, t, d) != PoseStatus::ok) {
      ++s.not_ok;
      continue;
    }
    s.tasks.push_back(t);
    s.poses.push_back(d);
  }
  return s;
}

/// Every machine, loaded and closed once for all the tests of this file.
const std::vector<Sample>& samples() {
  static const std::vector<Sample> all = [] {
    std::vector<Sample> v;
    for (int f = 0; f < 3; ++f)
      for (int n = 0; n < kMachinesPerFamily; ++n)
        v.push_back(make_sample(static_cast<test::Family>(f), kSeed + static_cast<std::uint32_t>(100 * f + n)));
    return v;
  }();
  return all;
}

/// K about O = sum_i W_i C_i^-1 W_i^T, NOT symmetrised (assemble_stiffness symmetrises).
Mat6 raw_stiffness(const std::vector<stiffness::Limb>& limbs) {
  Mat6 K = Mat6::Zero();
  for (const auto& l : limbs) {
    const Eigen::MatrixXd W = l.W_O;
    K += W * stiffness::limb_compliance(l).inverse() * W.transpose();
  }
  return K;
}
double length_scale(const mech::Machine& m) { return std::max(m.home.head<3>().norm(), 1.0); }
/// Asymmetry against the diagonal scales (K mixes N/mm, N and N*mm/rad).
double symmetry_error(const Mat6& K) {
  double e = 0;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) e = std::max(e, std::abs(K(i, j) - K(j, i)) / std::sqrt(K(i, i) * K(j, j)));
  return e;
}
/// Smallest over largest eigenvalue of S K S, S = diag(1, 1, 1, 1/L, 1/L, 1/L) with L a machine
/// length (mm): unit-consistent. (A diagonal scaling diag(K)^-1/2 would hide a direction whose
/// diagonal itself vanishes, as at the 3-RPS base-plane singularity below.)
double min_eigenvalue_ratio(const Mat6& K, double L) {
  Vec6 s;
  s << 1, 1, 1, 1 / L, 1 / L, 1 / L;
  const Mat6 Ks = s.asDiagonal() * (0.5 * (K + K.transpose())) * s.asDiagonal();
  const Vec6 ev = Eigen::SelfAdjointEigenSolver<Mat6>(Ks, Eigen::EigenvaluesOnly).eigenvalues();
  return ev(0) / ev(5);
}
/// Random k x k matrix with condition number below 100.
Eigen::MatrixXd random_basis_change(Eigen::Index k, std::mt19937& g) {
  std::uniform_real_distribution<double> u(-1, 1);
  for (;;) {
    Eigen::MatrixXd T = Eigen::MatrixXd::NullaryExpr(k, k, [&] { return u(g); });
    const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(T).singularValues();
    if (sv(k - 1) > 0 && sv(0) / sv(k - 1) < 100) return T;
  }
}

/// The platform point of the last joint (S) of limb i, platform frame (R = I at home).
Vec3 platform_point(const mech::Machine& m, std::size_t i) {
  return m.limbs[i].joints.back().at - m.home.head<3>();
}

/// Closure residual of a pose against the family's geometry, relative to the machine length.
double geometry_residual(const Sample& s, const mech::PoseData& d) {
  const auto& m = s.m;
  const auto act = mech::actuator_values(m, d);
  double e = 0;
  for (std::size_t i = 0; i < m.limbs.size(); ++i) {
    const auto& J = m.limbs[i].joints;
    const Vec3 S = d.p + d.R * platform_point(m, i);
    switch (s.file.family) {
      case test::Family::rps3:  // leg length = actuator, S in the plane of the R joint
        e = std::max({e, std::abs((S - J[0].at).norm() - act[i]), std::abs((S - J[0].at).dot(J[0].axis))});
        break;
      case test::Family::prs3: {  // slider moved by act - offset; fixed leg; S in the R plane
        const Vec3 R = J[1].at + (act[i] - J[0].offset) * J[0].axis;
        e = std::max({e, std::abs((S - R).norm() - (J[2].at - J[1].at).norm()), std::abs((S - R).dot(J[1].axis))});
        break;
      }
      case test::Family::ups6:
        e = std::max(e, std::abs((S - J[0].at).norm() - act[i]));
        break;
    }
  }
  return e / length_scale(m);
}

}  // namespace

TEST(RandomMachines, LoadWithMobilityAndCloseOnTheirGeometry) {
  int machines = 0, poses = 0, not_ok = 0;
  double worst = 0;
  for (const auto& s : samples()) {
    const auto mob = mech::mobility(s.m);
    EXPECT_TRUE(mob.ok()) << "mobility " << mob.mobility << " task " << mob.task << " actuators " << mob.actuators
                          << "\n" << s.file.describe();
    ++machines;
    not_ok += s.not_ok;
    for (std::size_t n = 0; n < s.poses.size(); ++n) {
      const double e = geometry_residual(s, s.poses[n]);
      EXPECT_LT(e, Bound::closure) << "pose " << n << "\n" << s.file.describe();
      worst = std::max(worst, e);
      ++poses;
    }
  }
  // near home every drawn pose must close (the spans are modest): a non-closing one is a bug
  EXPECT_EQ(not_ok, 0);
  EXPECT_GE(poses, 3 * kMachinesPerFamily * kPosesPerMachine - not_ok);
  std::printf("random machines: %d machines, %d closed poses, %d not ok; closure residual %.2e\n", machines, poses,
              not_ok, worst);
}

TEST(RandomMachines, StiffnessSymmetricPositiveDefiniteBeforeSymmetrisation) {
  double worst_sym = 0, worst_eig = 1, worst_assembly = 0;
  int n_eval = 0;
  for (const auto& s : samples())
    for (std::size_t n = 0; n < s.poses.size(); ++n) {
      const auto limbs = mech::stiffness_limbs(s.m, s.poses[n]);
      const Mat6 K = raw_stiffness(limbs);
      ASSERT_TRUE(K.allFinite()) << s.file.describe();
      const double sym = symmetry_error(K), eig = min_eigenvalue_ratio(K, length_scale(s.m));
      EXPECT_LT(sym, Bound::symmetry) << "pose " << n << "\n" << s.file.describe();
      EXPECT_GT(eig, 0) << "pose " << n << "\nK_O =\n" << K << "\n" << s.file.describe();
      // the engine's K is this one, symmetrised
      const Mat6 K_engine = stiffness::assemble_stiffness(limbs);
      const double a = (K_engine - 0.5 * (K + K.transpose())).cwiseAbs().maxCoeff() / K.cwiseAbs().maxCoeff();
      EXPECT_LT(a, Bound::assembly) << s.file.describe();
      worst_sym = std::max(worst_sym, sym);
      worst_eig = std::min(worst_eig, eig);
      worst_assembly = std::max(worst_assembly, a);
      ++n_eval;
    }
  std::printf("K_O over %d poses: asymmetry %.2e, smallest eigenvalue ratio %.3e, engine vs raw %.2e\n", n_eval,
              worst_sym, worst_eig, worst_assembly);
}

TEST(RandomMachines, StiffnessIndependentOfWrenchBasis) {
  std::mt19937 g(kSeed + 1);
  double worst = 0;
  for (const auto& s : samples())
    for (std::size_t n = 0; n < s.poses.size(); ++n) {
      auto limbs = mech::stiffness_limbs(s.m, s.poses[n]);
      const Mat6 K = raw_stiffness(limbs);
      for (auto& l : limbs) {
        const Eigen::MatrixXd W = l.W_O;
        l.W_O = W * random_basis_change(W.cols(), g);
      }
      const double e = (raw_stiffness(limbs) - K).cwiseAbs().maxCoeff() / K.cwiseAbs().maxCoeff();
      EXPECT_LT(e, Bound::basis) << "pose " << n << "\n" << s.file.describe();
      worst = std::max(worst, e);
    }
  std::printf("K_O in a random wrench basis (cond < 100): worst %.2e of max |K|\n", worst);
}

namespace {
/// Twist of the platform at O from the pose derivative: v_O = dp + w x (O - p), w = vee(dR R^T).
Vec6 platform_twist_O(const Vec3& p, const Mat3& R, const Vec3& dp, const Mat3& dR) {
  const Mat3 Wx = dR * R.transpose();
  const Vec3 w(0.5 * (Wx(2, 1) - Wx(1, 2)), 0.5 * (Wx(0, 2) - Wx(2, 0)), 0.5 * (Wx(1, 0) - Wx(0, 1)));
  Vec6 T;
  T << dp - w.cross(p), w;
  return T;
}
}  // namespace

// dq_a / dtask by central differences of the closure, against the linearised closure: the
// actuation wrench w_a of each limb (w_a . xi_act = 1, reciprocal to the passive joints) gives
// dq_a = w_a . T_O, T_O the platform twist at O, itself from central differences of the pose.
TEST(RandomMachines, VelocityMapMatchesFiniteDifferencesOfTheClosure) {
  double worst = 0;
  int columns = 0, skipped = 0;
  for (const auto& s : samples())
    for (std::size_t n = 0; n < s.poses.size(); ++n) {
      const auto& d = s.poses[n];
      const auto limbs = mech::stiffness_limbs(s.m, d);
      const auto& t0 = s.tasks[n];
      for (std::size_t k = 0; k < t0.size(); ++k) {
        const double h = s.m.task[k].angular ? 1e-5 : 1e-3;  // rad, mm
        auto tp = t0, tm = t0;
        tp[k] += h;
        tm[k] -= h;
        mech::PoseData dp, dm;
        mech::reset_to_home(s.m, dp);
        mech::reset_to_home(s.m, dm);
        if (mech::close_loops(s.m, tp, dp) != PoseStatus::ok || mech::close_loops(s.m, tm, dm) != PoseStatus::ok) {
          ++skipped;
          continue;
        }
        const auto ap = mech::actuator_values(s.m, dp), am = mech::actuator_values(s.m, dm);
        const Vec6 T = platform_twist_O(d.p, d.R, (dp.p - dm.p) / (2 * h), (dp.R - dm.R) / (2 * h));
        Eigen::VectorXd fd(static_cast<Eigen::Index>(ap.size())), lin(fd.size());
        for (std::size_t i = 0; i < ap.size(); ++i) {
          fd(static_cast<Eigen::Index>(i)) = (ap[i] - am[i]) / (2 * h);
          lin(static_cast<Eigen::Index>(i)) = limbs[i].W_O.col(0).dot(T);
        }
        const double e = (fd - lin).cwiseAbs().maxCoeff() / std::max(fd.cwiseAbs().maxCoeff(), 1e-12);
        EXPECT_LT(e, Bound::velocity) << "pose " << n << " task " << s.m.task[k].name << "\nfd  " << fd.transpose()
                                      << "\nlin " << lin.transpose() << "\n" << s.file.describe();
        worst = std::max(worst, e);
        ++columns;
      }
    }
  EXPECT_EQ(skipped, 0);
  std::printf("velocity map vs finite differences: %d columns, worst %.2e\n", columns, worst);
}

namespace {

/// One step of a path into a singularity: the whole evaluation, closure to results at o.
struct Step {
  double s = 0;           ///< path parameter
  bool ok = false;
  std::string status;     ///< "ok", or the reported status / error kind and message
  double scaled_min_eig = 0;  ///< of K_O (ok steps)
  double compliance = 0;      ///< max |C_o| entry (ok steps)
};

Step evaluate_step(const mech::Machine& m, const std::vector<double>& task, double s) {
  Step st;
  st.s = s;
  mech::PoseData d;
  mech::reset_to_home(m, d);
  if (mech::close_loops(m, task, d) != PoseStatus::ok) {
    st.status = std::string(to_string(d.status)) + ": " + d.message;
    return st;
  }
  try {
    const auto limbs = mech::stiffness_limbs(m, d);
    const auto r = stiffness::evaluate(limbs, mech::reference_point(m, d), Vec6::Ones());
    // an ok result is finite everywhere
    EXPECT_TRUE(r.K_O.allFinite() && r.K_o.allFinite() && r.C_o.allFinite() && r.D_o.allFinite() &&
                std::isfinite(r.vsi) && std::isfinite(r.work))
        << "non-finite result reported ok at s = " << s;
    st.ok = true;
    st.status = "ok";
    // unit-consistent: rotations scaled by sqrt(tr K_rr / tr K_tt) (K_O: K_o, the inverse of an
    // ill-conditioned C_o, is itself inaccurate next to a singularity)
    st.scaled_min_eig = min_eigenvalue_ratio(
        r.K_O, std::sqrt(r.K_O.block<3, 3>(3, 3).trace() / r.K_O.block<3, 3>(0, 0).trace()));
    st.compliance = r.C_o.cwiseAbs().maxCoeff();
  } catch (const PoseError& e) {
    st.status = std::string(to_string(e.status())) + ": " + e.what();
  }
  return st;
}

/// An ok K has a unit-consistent eigenvalue ratio (K about O, rotations scaled by
/// sqrt(tr K_rr / tr K_tt)) above this, the engine's own threshold (stiffness::singular_tolerance,
/// src/stiffness/assembly.cpp), and the path must end singular. The old test (each Cholesky pivot
/// against its own diagonal) let ratios of 1e-28 through as ok.
constexpr double kOkConditionFloor = 1e-12;

/// Checks a path: every ok step has K positive definite above the engine's own threshold (so
/// an ok compliance is never "silently huge"), and the last `last_bad` steps are not ok.
void check_path(const std::vector<Step>& path, std::size_t last_bad, const std::string& what) {
  ASSERT_GE(path.size(), last_bad);
  for (const auto& st : path) {
    std::printf("  %s s = %-18.12g %s", what.c_str(), st.s, st.status.substr(0, 90).c_str());
    if (st.ok) std::printf("  eig min/max %.3e  max|C_o| %.3e", st.scaled_min_eig, st.compliance);
    std::printf("\n");
    if (st.ok) {
      EXPECT_GT(st.scaled_min_eig, kOkConditionFloor) << what << " s = " << st.s;
    }
  }
  for (std::size_t k = path.size() - last_bad; k < path.size(); ++k)
    EXPECT_FALSE(path[k].ok) << what << ": s = " << path[k].s << " reported ok next to the singularity";
  EXPECT_TRUE(path.front().ok) << what << ": the path does not start at a regular pose: " << path.front().status;
}

/// The six unit leg lines of a 6-UPS (Plucker, about O) at the pose p = (0, 0, z0), R = R_z(c).
Mat6 leg_lines(const test::UpsGeometry& G, double c) {
  const Mat3 R = Eigen::AngleAxisd(c, Vec3::UnitZ()).toRotationMatrix();
  Mat6 J;
  for (int i = 0; i < 6; ++i) J.col(i) = spatial::line_force(Vec3(0, 0, G.z0) + R * G.a_P[i] - G.b[i], G.b[i]);
  return J;
}

}  // namespace

// A 3-RPS lowered into its base plane (a = b = 0, z -> 0): at z = 0 every leg and constraint
// line lies in the base plane (they span 3 < 6), K_zz vanishes like z^2.
// This test found a library bug: the pivot test compared each Cholesky pivot with its own
// diagonal entry, so a direction whose whole row vanishes passed (z = 0 reported ok with
// max |C_o| = 1.3e24). The test is now against the largest diagonal entry of the pivot's block
// (stiffness::pivot_ok).
TEST(RandomMachines, RpsLoweredIntoTheBasePlaneEndsSingular) {
  for (std::uint32_t n = 0; n < 3; ++n) {
    const auto f = test::random_rps3(kSeed + 900 + n);
    const auto m = f.load();
    const double h = f.task_home[0];
    std::vector<Step> path;
    for (int k = 0; k <= 12; ++k) path.push_back(evaluate_step(m, {h * std::pow(10.0, -k), 0, 0}, h * std::pow(10.0, -k)));
    path.push_back(evaluate_step(m, {0, 0, 0}, 0));
    SCOPED_TRACE(f.describe());
    check_path(path, 2, "3-RPS z");
  }
}

// A 6-UPS turned about z at its home height: the leg lines lose rank at an angle c* found here
// from the geometry alone (sign change of det of the six lines, then bisection).
TEST(RandomMachines, StewartTurnedAboutZEndsSingular) {
  for (std::uint32_t n = 0; n < 3; ++n) {
    std::mt19937 g(kSeed + 950 + n);
    const double rb = test::random_detail::uniform(g, 300, 500);
    const auto G = test::ups_geometry(rb, test::random_detail::uniform(g, 0.4, 0.8) * rb, test::random_detail::uniform(g, 8, 20),
                                      test::random_detail::uniform(g, 8, 20), test::random_detail::uniform(g, 0.8, 1.5) * rb);
    const auto f = test::random_ups6(kSeed + 950 + n, &G);
    const auto m = f.load();
    double lo = 0, hi = 0;
    const double d0 = leg_lines(G, 0).determinant();
    for (int k = 1; k <= 180 && hi == 0; ++k)
      if (leg_lines(G, k * units::deg).determinant() * d0 <= 0) {
        lo = (k - 1) * units::deg;
        hi = k * units::deg;
      }
    ASSERT_GT(hi, 0) << "no singular turn found\n" << f.describe();
    for (int it = 0; it < 200 && hi - lo > 1e-16; ++it) {
      const double mid = 0.5 * (lo + hi);
      (leg_lines(G, mid).determinant() * d0 > 0 ? lo : hi) = mid;
    }
    const double cs = lo;
    std::vector<Step> path;
    for (int k = 0; k <= 12; ++k) {
      const double c = cs * (1 - std::pow(10.0, -k));
      path.push_back(evaluate_step(m, {0, 0, G.z0, 0, 0, c}, c / units::deg));
    }
    path.push_back(evaluate_step(m, {0, 0, G.z0, 0, 0, cs}, cs / units::deg));
    SCOPED_TRACE(f.describe());
    check_path(path, 2, "6-UPS c(deg)");
  }
}
