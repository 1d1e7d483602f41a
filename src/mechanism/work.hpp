#pragma once
// Private to src/mechanism: rigid motions, the walk along a limb (product of exponentials),
// the closure workspace PoseData::Work and the scaled rank tests shared by closure, limbs and
// mobility.
#include <Eigen/Core>
#include <array>
#include <vector>

#include "pkm/mechanism/pose.hpp"

namespace pkm::mechanism {

/// A rigid motion x -> R x + t of the base frame (mm).
struct Motion {
  Mat3 R = Mat3::Identity();
  Vec3 t = Vec3::Zero();
  Vec3 operator()(const Vec3& x) const { return R * x + t; }
  Motion operator*(const Motion& b) const { return {R * b.R, R * b.t + t}; }
};

/// exp of a rotation vector s (rad): rotation by |s| about s/|s|.
inline Mat3 exp_so3(const Vec3& s) {
  const double a = s.norm();
  if (!(a > 0)) return Mat3::Identity();
  return Eigen::AngleAxisd(a, s / a).toRotationMatrix();
}
/// log of a rotation matrix: the rotation vector (rad), angle in [0, pi].
inline Vec3 log_so3(const Mat3& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

/// Rotation by `angle` about the line through `point` along the unit `axis`.
inline Motion rotation_about(const Vec3& axis, const Vec3& point, double angle) {
  Motion M;
  M.R = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
  M.t = point - M.R * point;
  return M;
}

/// The motion exp([xi_1] v_1) ... of one joint's freedoms at home (values v, d.q layout).
Motion joint_motion(const Joint& J, const double* v);

/// Joint frame at the current configuration from the motion G of the joints before it.
JointFrame frame_of(const Joint& J, const Motion& G, const double* v);

/// Twists (about O, [v; w], unit) of the joint's freedoms, written to `out` (6 x freedoms).
template <typename Out>
void joint_twists(const Joint& J, const Motion& G, const JointFrame& f, Out&& out) {
  switch (J.type) {
    case JointType::R: out.col(0) << f.point.cross(f.axis), f.axis; break;
    case JointType::P: out.col(0) << f.axis, Vec3::Zero(); break;
    case JointType::U:
      out.col(0) << f.point.cross(f.axis), f.axis;
      out.col(1) << f.point.cross(f.axis2), f.axis2;
      break;
    case JointType::C:
      out.col(0) << f.point.cross(f.axis), f.axis;
      out.col(1) << f.axis, Vec3::Zero();
      break;
    case JointType::S:
      // rotations about the current point along the current frame's axes (the S value is
      // updated by left-multiplying its rotation, see closure.cpp)
      for (int k = 0; k < 3; ++k) {
        const Vec3 a = G.R.col(k);
        out.col(k) << f.point.cross(a), a;
      }
      break;
  }
}

/// Walks limb `L` from the base with its joint values v (d.q layout): calls
/// visit(joint index, joint, motion before the joint, frame, values of the joint) and returns
/// the motion of the last body (the platform as this limb carries it from home).
template <typename Visit>
Motion walk_limb(const Limb& L, const double* v, Visit&& visit) {
  Motion G;
  for (std::size_t j = 0; j < L.joints.size(); ++j) {
    const Joint& J = L.joints[j];
    const JointFrame f = frame_of(J, G, v);
    visit(static_cast<int>(j), J, G, f, v);
    G = G * joint_motion(J, v);
    v += freedoms(J.type);
  }
  return G;
}

/// Largest number of joint freedoms in one limb (fixed-size rank tests).
inline constexpr int kMaxLimbFreedoms = max_limb_freedoms;
using LimbTwists = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxLimbFreedoms>;

/// A length of the machine (mm): the largest distance of a joint point from the platform origin
/// at home, at least 1. Rotations are scaled by it in the closure residual and rank tests.
double machine_length(const Machine& m);

/// Scaled form of a twist about O for rank tests: [v_c / L; w], v_c its velocity at c.
inline Vec6 scaled_twist(const Vec6& T_O, const Vec3& c, double L) {
  Vec6 s;
  s << (T_O.head<3>() + T_O.tail<3>().cross(c)) / L, T_O.tail<3>();
  return s;
}
/// A wrench about O from its scaled form about c ([L f; m_c], reciprocal to scaled twists).
inline Vec6 unscaled_wrench(const Vec6& Ws_c, const Vec3& c, double L) {
  Vec6 W;
  W.head<3>() = Ws_c.head<3>() / L;
  W.tail<3>() = Ws_c.tail<3>() + c.cross(W.head<3>());
  return W;
}

/// Relative singular-value tolerance of every rank test on scaled twists.
inline constexpr double kRankTol = 1e-9;
/// Rank of the scaled twists (columns), allocation-free.
int twist_rank(const LimbTwists& S);

/// Per-limb layout and home ranks.
struct LimbLayout {
  int offset = 0;         ///< first freedom in the flat joint vector
  int freedoms = 0;       ///< number of freedoms
  int actuated_col = -1;  ///< freedom index (within the limb) of the actuated joint, or -1
  int rank_all = 0;       ///< rank of all joint twists at home
  int rank_passive = 0;   ///< rank of the passive twists at home
};

/// Ranks of limb i's twists (all, and without the actuated freedom) at the current
/// configuration; twists about O in T (6 x freedoms), scaled about c.
void limb_ranks(const Eigen::Ref<const Eigen::Matrix<double, 6, Eigen::Dynamic>>& T, int actuated_col, const Vec3& c,
                double L, int& rank_all, int& rank_passive);

}  // namespace pkm::mechanism

namespace pkm {
/// The closure workspace (see pose.hpp): sized once by reset_to_home().
struct mechanism::PoseData::Work {
  double L = 1;                      ///< machine length, mm
  int n_free = 0;                    ///< free (non-task) pose coordinates
  std::array<int, 6> free_index{};   ///< their indices 0..5
  int n_theta = 0;                   ///< joint freedoms of all limbs
  int n_unknown = 0, n_eq = 0;
  std::vector<LimbLayout> limbs;
  Vec3 p_home = Vec3::Zero();
  Mat3 R_home = Mat3::Identity();

  Eigen::VectorXd theta;                    ///< flat joint values (S: rotation vectors)
  Eigen::Matrix<double, 6, Eigen::Dynamic> T;  ///< current joint twists about O, 6 x n_theta
  Eigen::MatrixXd J, N;                     ///< Jacobian n_eq x n_unknown, normal matrix
  Eigen::VectorXd e, g, dx, colscale;       ///< residual, gradient, step, column scales
  Eigen::VectorXd limb_residual;            ///< per limb, mm
  Eigen::VectorXd unit_scale;               ///< per unknown: 1 (mm) or L (rad -> mm)
  // configurations: start of close_loops, last accepted continuation step
  Eigen::VectorXd theta_start, theta_acc;
  Vec6 pose_start = Vec6::Zero(), pose_acc = Vec6::Zero();
  Eigen::VectorXd task_start;               ///< task values of the start configuration
  // the last two converged configurations of close_loops (for the first-order predictor of a
  // warm start that continues along a line of task values, as along a map row)
  int n_converged = 0;                       ///< how many of them are valid (0..2)
  Eigen::VectorXd theta_last, theta_prev;
  Vec6 pose_last = Vec6::Zero(), pose_prev = Vec6::Zero();
  Eigen::VectorXd task_last, task_prev;      ///< their task values (pose task coordinates)
};
}  // namespace pkm
