#pragma once
// Private to src/mechanism: rigid motions, the walk along a limb (product of exponentials),
// the closure workspace PoseData::Work and the scaled rank tests shared by closure, limbs and
// mobility.
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <type_traits>
#include <vector>

#include "pkm/mechanism/chain.hpp"
#include "pkm/mechanism/pose.hpp"
#include "pkm/spatial/screw.hpp"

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
/// The rotation by `angle` (rad) about the coordinate axis `axis` (0, 1, 2: x, y, z) of B: its
/// sine and cosine in place, the axis's row and column exact.
inline Mat3 axis_rotation(int axis, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;
  Mat3 R = Mat3::Zero();
  R(axis, axis) = 1;
  R(i, i) = c;
  R(j, j) = c;
  R(i, j) = -s;
  R(j, i) = s;
  return R;
}
/// log of a rotation matrix: the rotation vector (rad), angle in [0, pi].
/// Below 60 deg (the closure's residuals, the S joints' steps) from the skew part directly:
/// w = vee(R - R^T) = 2 sin(angle) axis, angle = atan2(|w| / 2, (tr R - 1) / 2), both to a few
/// eps relative (no cancellation: the two entries of each difference have opposite signs near
/// the identity); beyond, through Eigen's quaternion.
inline Vec3 log_so3(const Mat3& R) {
  const double c = 0.5 * (R.trace() - 1.0);
  if (c > 0.5) {
    const Vec3 w(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));
    const double s2 = w.norm();  // 2 sin(angle)
    if (!(s2 > 0)) return Vec3::Zero();
    return (std::atan2(0.5 * s2, c) / s2) * w;
  }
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

/// frame_of() and joint_motion() together, each sine and cosine once (the same numbers).
void frame_and_motion(const Joint& J, const Motion& G, const double* v, JointFrame& f, Motion& M);

/// Walks limb `L` from the base with its joint values v (d.q layout): calls
/// visit(joint index, joint, motion before the joint, frame, values of the joint) and returns
/// the motion of the last body (the platform as this limb carries it from home).
template <typename Visit>
Motion walk_limb(const Limb& L, const double* v, Visit&& visit) {
  Motion G;
  for (std::size_t j = 0; j < L.joints.size(); ++j) {
    const Joint& J = L.joints[j];
    JointFrame f;
    Motion M;
    frame_and_motion(J, G, v, f, M);
    visit(static_cast<int>(j), J, G, f, v);
    G = G * M;
    v += freedoms(J.type);
  }
  return G;
}

/// f(std::integral_constant<int, N>{}) with N = n when n is 1..6, else with N = Eigen::Dynamic:
/// the one dispatch of the per-limb kernels whose size (freedoms, twists, wrenches) is a template
/// argument, so that their small loops unroll on fixed-size blocks.
template <typename F>
decltype(auto) with_size(int n, F&& f) {
  switch (n) {
    case 1: return f(std::integral_constant<int, 1>{});
    case 2: return f(std::integral_constant<int, 2>{});
    case 3: return f(std::integral_constant<int, 3>{});
    case 4: return f(std::integral_constant<int, 4>{});
    case 5: return f(std::integral_constant<int, 5>{});
    case 6: return f(std::integral_constant<int, 6>{});
    default: return f(std::integral_constant<int, Eigen::Dynamic>{});
  }
}

/// Largest number of joint freedoms in one limb (fixed-size rank tests).
inline constexpr int kMaxLimbFreedoms = max_limb_freedoms;
using LimbTwists = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxLimbFreedoms>;

/// A length of the machine (mm): the largest distance of a joint point from the platform origin
/// at home (1 when every point is at that origin). Rotations are scaled by it in the closure
/// residual and rank tests; no floor, so that a machine scaled by s is solved as the same machine.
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
  W.head<3>() = Ws_c.head<3>() * (1.0 / L);
  W.tail<3>() = Ws_c.tail<3>() + c.cross(W.head<3>());
  return W;
}

/// The scaled twist as a column of a rank test: a slide (a twist without rotation: a P joint, the
/// slide of a C) counted per machine length of travel (within a factor 2), as a rotation counts
/// per radian, so that
/// every column has a size of order one at any scale of the machine (scaled_twist() alone gives
/// a slide the size 1/L: below the rank tolerance beside the rotations once L passes ~1e9 mm).
/// Scaling a column changes neither the rank nor the reciprocal (null) space; `k` is the factor
/// applied (for the actuation wrench's unit work): for a slide the power of two in (L/2, L], so
/// that the scaling is exact and the QR of the wrench basis rounds as without it (the results of
/// every machine that was solved before are the same to the last bit), else 1.
/// The slide factor of rank_column() for the machine length L: the power of two in (L/2, L].
inline double slide_factor(double L) { return std::ldexp(1.0, std::ilogb(L)); }
/// rank_column() with its slide factor computed once by the caller (slide_factor(L)).
inline Vec6 rank_column(const Vec6& T_O, const Vec3& c, double L, double slide, double& k) {
  k = T_O.tail<3>().isZero(0.0) ? slide : 1.0;
  return k == 1.0 ? scaled_twist(T_O, c, L) : Vec6(scaled_twist(T_O, c, L) * k);
}
inline Vec6 rank_column(const Vec6& T_O, const Vec3& c, double L, double& k) {
  return rank_column(T_O, c, L, slide_factor(L), k);
}
inline Vec6 rank_column(const Vec6& T_O, const Vec3& c, double L) {
  double k;
  return rank_column(T_O, c, L, k);
}

/// Relative singular-value tolerance of every rank test on scaled twists.
inline constexpr double kRankTol = 1e-9;
/// Rank of the scaled twists (columns), allocation-free.
int twist_rank(const LimbTwists& S);

/// A limb's wrench system at one configuration: [actuation wrench (unit work on the actuated
/// twist); constraint wrenches], about O, with the ranks of its twists.
struct WrenchBasis {
  spatial::ScrewSet W_O;
  int n_act = 0;             ///< 1 if W_O starts with an actuation wrench
  int rank_all = 0, rank_passive = 0;
  bool actuation_ok = true;  ///< false when the actuated twist lies in the span of the passive ones
};

/// A necessary condition for a limb to reach a pose, from its rigid links alone (a limb of R, U
/// and S joints, after any number of P joints at the base: each such joint's point is fixed in
/// both bodies beside it, so the distances between consecutive points are constant, and the
/// chain spans at most their sum and at least the longest minus the others; the slides before
/// it, their axes fixed in B, move its first point anywhere on a line or plane, their travel
/// taken as unbounded so that a pose beyond their limits keeps its status `limit`): computed once
/// by reset_to_home(). With every pose coordinate a task coordinate, the chain runs from the
/// first rotary joint's point to the last joint's (carried by the platform); otherwise to the
/// platform origin, along the task coordinates among x, y, z only (a projection spans no more
/// than the chain), and only the upper bound holds. With slides, the distance is from the line
/// or plane of the first point (projected likewise), and only the upper bound holds.
struct LimbReach {
  bool bounded = false;       ///< P joints then R, U, S joints only, and something to compare
  bool whole_pose = false;    ///< the end is the last joint's point (every pose coordinate known)
  int first = 0;              ///< the first joint of the rigid chain (the number of slides before it)
  Vec3 base = Vec3::Zero();   ///< that joint's point at home (mm, B)
  Vec3 end_home = Vec3::Zero();  ///< the chain's end at home (mm, B)
  std::array<bool, 3> axis{};    ///< the components of the end compared (x, y, z known)
  std::array<Vec3, 2> span{};    ///< orthonormal directions the base point slides along, as compared
  int n_span = 0;                ///< how many (0 without slides, or slides normal to what is compared)
  double longest = 0, sum = 0;   ///< the links' lengths (mm)
};

/// Per-limb layout and home ranks.
struct LimbLayout {
  int offset = 0;         ///< first freedom in the flat joint vector
  int joint_offset = 0;   ///< first joint in the flat per-joint arrays
  int segment_offset = 0; ///< first segment in the flat per-segment arrays
  int freedoms = 0;       ///< number of freedoms
  int actuated_col = -1;  ///< freedom index (within the limb) of the actuated joint, or -1
  int rank_all = 0;       ///< rank of all joint twists at home
  int rank_passive = 0;   ///< rank of the passive twists at home
  LimbReach reach;
};

/// Ranks of limb i's twists (all, and without the actuated freedom) at the current
/// configuration; twists about O in T (6 x freedoms), scaled about c.
void limb_ranks(const Eigen::Ref<const Eigen::Matrix<double, 6, Eigen::Dynamic>>& T, int actuated_col, const Vec3& c,
                double L, int& rank_all, int& rank_passive);

}  // namespace pkm::mechanism

namespace pkm {
/// The closure workspace (see pose.hpp): sized once by reset_to_home(). Every member is a value
/// (no pointer into another member), so the implicit copy is a deep copy (PoseData::Buffers).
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
  /// The closure Jacobian by blocks: limb i's rows (6) against its own freedoms are the
  /// columns lay.offset.. of Jt (every other entry of those columns is zero); against the free
  /// pose coordinates every limb has the same 6 x n_free block F. (solve_step() scales both
  /// in place to unit columns: they hold J only between linearise() and solve_step().)
  Eigen::Matrix<double, 6, Eigen::Dynamic> Jt;
  Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 6> F;
  Eigen::VectorXd e, g, dx, colscale;       ///< residual, gradient, step, column scales
  /// Per limb: the Cholesky factor of its diagonal block of the normal matrix (the reciprocals of
  /// its pivots on the diagonal, closure.cpp) and L^-1 of its
  /// coupling with the free coordinates (the Schur complement solve of solve_step()).
  using Block = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxLimbFreedoms, kMaxLimbFreedoms>;
  using Coupling = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxLimbFreedoms, 6>;
  std::vector<Block> Lb;
  std::vector<Coupling> Xb;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6> S;  ///< Schur complement (free)
  /// Per joint of every limb (LimbLayout::joint_offset), from the last linearise(): the joint's
  /// frame and the rotation from home of the link after it.
  std::vector<JointFrame> frames;
  std::vector<Mat3> link_R;
  /// Per segment of every limb (LimbLayout::segment_offset): its section compliance
  /// beam::section_compliance() (constant: computed once by reset_to_home()).
  std::vector<Vec6> segment_H;
  /// Per limb, from the rank test of the last successful close_loops(): its wrench system.
  std::vector<WrenchBasis> wrenches;
  /// The configuration those belong to (valid when solved): vsi() uses them when d is still
  /// at it (pose and the joint values equal to theta).
  bool solved = false;
  Vec6 solved_pose = Vec6::Zero();
  Vec3 solved_p = Vec3::Zero();
  Mat3 solved_R = Mat3::Identity();
  Eigen::VectorXd limb_residual;            ///< per limb, mm
  std::vector<Vec3> limb_p;                 ///< per limb, the platform point as it carries it (mm)
  /// linearise(): the platform's three angles (rad) of its last call and their rotations
  std::array<double, 3> angle{NAN, NAN, NAN};
  std::array<Mat3, 3> angle_R{};
  Eigen::VectorXd unit_scale;               ///< per unknown: 1 (mm) or L (rad -> mm)
  // configurations: start of close_loops, last accepted continuation step
  Eigen::VectorXd theta_start, theta_acc;
  Vec6 pose_start = Vec6::Zero(), pose_acc = Vec6::Zero();
  Eigen::VectorXd task_start;               ///< task values of the start configuration
  // the last converged configurations of close_loops, the last first (for the predictor of a
  // warm start that continues along a line of task values, as along a map row)
  static constexpr int kHistory = 5;          ///< nodes of the predictor (degree 4)
  int n_converged = 0;                        ///< how many of them are valid (0..kHistory)
  std::array<Eigen::VectorXd, kHistory> theta_hist;
  std::array<Vec6, kHistory> pose_hist{};
  std::array<Eigen::VectorXd, kHistory> task_hist;  ///< their task values (pose task coordinates)
};
}  // namespace pkm
