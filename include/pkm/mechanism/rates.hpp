#pragma once
/// \file Velocities and accelerations of a closed configuration of any machine: every joint
/// freedom's rate and every link's twist as a linear map of the task rates (from the loop-closure
/// velocity equations), and the acceleration terms that do not depend on the task accelerations,
/// exact: a joint screw fixed in a moving link changes at the Lie bracket of that link's twist
/// with it, so no finite differences are taken.
///
/// Twists are spatial, about O of B: [v; w], v the velocity of the body point at O (mm/s), w the
/// angular velocity (rad/s); accelerations are their time derivatives [v_dot; w_dot]. Task rates
/// are in internal units per second (mm/s, rad/s), in Machine::task order.
///
/// A limb with an idle freedom (an S-S link's spin about its axis) has a rate the loops do not
/// fix: it is taken at the smallest norm of the limb's freedom rates (rotations in rad/s,
/// translations in machine lengths per second).
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "pkm/mechanism/model.hpp"
#include "pkm/mechanism/pose.hpp"

namespace pkm::mechanism {

/// Where a joint's link is after the motion from home: x -> R x + t (mm, B).
struct Placement {
  Mat3 R = Mat3::Identity();
  Vec3 t = Vec3::Zero();
  Vec3 operator()(const Vec3& x) const { return R * x + t; }
};

/// Per-pose rates workspace of one machine, sized by reset_rates(); one per thread. Nothing in
/// velocity_map() or acceleration_bias() allocates once it is sized.
struct Rates {
  int k = 0;        ///< task coordinates
  int n_theta = 0;  ///< joint freedoms of all limbs (PoseData::q flattened, limb-major)

  // ---- filled by velocity_map() ----
  /// Current unit twists of every limb freedom (6 x n_theta), about O, in the PoseData::q layout:
  /// R, P, C and U as their axes; an S joint's three rotations about its point along the axes of
  /// B carried by the link before it.
  Eigen::Matrix<double, 6, Eigen::Dynamic> xi;
  /// Freedom rates per unit task rate (n_theta x k): u = U x_dot (rad/s or mm/s).
  Eigen::MatrixXd U;
  /// Rates of the six pose coordinates per unit task rate (6 x k; task columns are unit vectors).
  Eigen::Matrix<double, 6, Eigen::Dynamic> pose_rate;
  /// Platform twist per unit task rate (6 x k).
  Eigen::Matrix<double, 6, Eigen::Dynamic> platform;
  /// Current unit twists of the head joints (6 x head joints), and their task columns.
  Eigen::Matrix<double, 6, Eigen::Dynamic> head_xi;
  std::vector<int> head_task;
  /// Placement after each limb joint (limb-major, joint by joint: joint_start[i] + j), after each
  /// head joint, and of the platform.
  std::vector<Placement> after_joint, after_head;
  std::vector<int> joint_start;  ///< first entry of limb i in after_joint
  std::vector<int> freedom_start;  ///< first freedom of limb joint (joint_start[i] + j) in the flat layout
  Placement platform_placement;

  // ---- filled by acceleration_bias() for one x_dot ----
  Eigen::VectorXd x_dot;      ///< the task rates used (k)
  Eigen::VectorXd u;          ///< freedom rates U x_dot (n_theta)
  /// Rate of each freedom's unit twist, [V_link, xi] for the link that carries it (6 x n_theta).
  Eigen::Matrix<double, 6, Eigen::Dynamic> xi_dot;
  Eigen::Matrix<double, 6, Eigen::Dynamic> head_xi_dot;  ///< the same for the head joints
  /// Freedom accelerations at zero task accelerations (n_theta): u_dot = U x_ddot + u_dot_bias.
  Eigen::VectorXd u_dot_bias;
  Vec6 pose_acc_bias = Vec6::Zero();       ///< pose-coordinate accelerations at x_ddot = 0
  Vec6 platform_acc_bias = Vec6::Zero();   ///< platform acceleration at x_ddot = 0

  struct Work;
  std::shared_ptr<Work> work;
};

/// Sizes `r` for machine `m` (after reset_to_home() of a PoseData of the same machine).
void reset_rates(const Machine& m, const PoseData& d, Rates& r);

/// The velocity maps at the closed configuration `d` (status ok): xi, U, pose_rate, platform,
/// head_xi and the placements. Throws InvalidInput when `d` is not an ok pose of `m` or `r` is
/// not sized for it.
void velocity_map(const Machine& m, const PoseData& d, Rates& r);

/// The velocity-product accelerations for task rates `x_dot` (k, internal units per second),
/// after velocity_map() at the same configuration: u, xi_dot, head_xi_dot, u_dot_bias,
/// pose_acc_bias, platform_acc_bias.
void acceleration_bias(const Machine& m, const PoseData& d, const double* x_dot, Rates& r);

/// The Lie bracket [a, b] of two twists about O: [w_a x v_b + v_a x w_b; w_a x w_b].
inline Vec6 bracket(const Vec6& a, const Vec6& b) {
  Vec6 out;
  out.head<3>() = a.tail<3>().cross(b.head<3>()) + a.head<3>().cross(b.tail<3>());
  out.tail<3>() = a.tail<3>().cross(b.tail<3>());
  return out;
}

}  // namespace pkm::mechanism
