#pragma once
/// \file Screw algebra: wrenches, twists, transport between reference points, reciprocity.
///
/// Conventions (used everywhere in pkm):
///  - a wrench about point P is W_P = [f; m_P]: force (N), then moment about P (N*mm);
///  - a twist (or small displacement) at point P is T_P = [v_P; w]: linear velocity of the body
///    point at P (mm/s, or displacement mm), then angular velocity (rad/s, or rotation rad);
///  - all vectors are in the fixed (world) frame unless a name says otherwise.
/// With this ordering the reciprocal product (power, or virtual work) is the plain dot product
/// W_P . T_P = f.v_P + m_P.w, and it does not depend on P.
#include <Eigen/Core>

#include "pkm/spatial/types.hpp"

namespace pkm::spatial {

/// Dynamic set of at most six screws, one per column; never allocates.
using ScrewSet = Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::ColMajor, 6, 6>;

/// Unit force along `dir` whose line passes through `point`, as a wrench about the origin O.
/// \param dir unit direction (normalised here), \param point any point of the line (mm).
inline Vec6 line_force(const Vec3& dir, const Vec3& point) {
  const Vec3 d = dir.normalized();
  Vec6 w;
  w << d, point.cross(d);
  return w;
}

/// Unit couple (pure moment) about `dir`; the same about every point.
inline Vec6 couple(const Vec3& dir) {
  Vec6 w;
  w << Vec3::Zero(), dir.normalized();
  return w;
}

/// Unit twist of a revolute joint with axis `dir` through `point`, at the origin O:
/// [v_O; w] = [point x dir; dir].
inline Vec6 revolute_twist(const Vec3& dir, const Vec3& point) {
  const Vec3 d = dir.normalized();
  Vec6 t;
  t << point.cross(d), d;
  return t;
}

/// Unit twist of a prismatic joint along `dir`: [dir; 0].
inline Vec6 prismatic_twist(const Vec3& dir) {
  Vec6 t;
  t << dir.normalized(), Vec3::Zero();
  return t;
}

/// 6x6 matrix X with W_B = X * W_A for a wrench moved from point A to point B
/// (m_B = m_A + (A - B) x f). Points in mm.
inline Mat6 wrench_transport(const Vec3& from_A, const Vec3& to_B) {
  Mat6 X = Mat6::Identity();
  X.block<3, 3>(3, 0) = skew(from_A - to_B);
  return X;
}

/// 6x6 matrix Y with T_B = Y * T_A for a twist moved from point A to point B
/// (v_B = v_A + w x (B - A)). Y = X^-T for the wrench transport X of the same move, so the
/// reciprocal product is unchanged.
inline Mat6 twist_transport(const Vec3& from_A, const Vec3& to_B) {
  Mat6 Y = Mat6::Identity();
  Y.block<3, 3>(0, 3) = skew(from_A - to_B);
  return Y;
}

/// Moves a wrench from A to B.
inline Vec6 transport_wrench(const Vec6& W_A, const Vec3& A, const Vec3& B) {
  Vec6 W_B = W_A;
  W_B.tail<3>() += (A - B).cross(W_A.head<3>());
  return W_B;
}

/// Moves a twist (or small displacement) from A to B.
inline Vec6 transport_twist(const Vec6& T_A, const Vec3& A, const Vec3& B) {
  Vec6 T_B = T_A;
  T_B.head<3>() += T_A.tail<3>().cross(B - A);
  return T_B;
}

/// Reciprocal product W . T = f.v + m.w (power, N*mm/s, or work, N*mm). Both about one point.
inline double reciprocal_product(const Vec6& W, const Vec6& T) { return W.dot(T); }

/// The wrench system reciprocal to the given twists (columns, about O): an orthonormal
/// (Euclidean) basis of the null space of T^T, of dimension 6 - rank(T).
/// \param twists 6 x n twists about O. \param rel_tol singular values below rel_tol * the
/// largest count as zero. Allocates; not for hot loops.
ScrewSet reciprocal_wrenches(const Eigen::Matrix<double, 6, Eigen::Dynamic>& twists,
                             double rel_tol = 1e-10);

/// The actuation wrench of a limb: reciprocal to every passive joint twist but not to the
/// actuated one, scaled so that its reciprocal product with the actuated twist is 1 (so its
/// magnitude is the actuator force or torque). Throws PoseError (singular) when no such wrench
/// exists.
Vec6 actuation_wrench(const Eigen::Matrix<double, 6, Eigen::Dynamic>& passive_twists,
                      const Vec6& actuated_twist, double rel_tol = 1e-10);

}  // namespace pkm::spatial
