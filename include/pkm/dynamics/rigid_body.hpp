#pragma once
/// \file Rigid bodies and their motion described by partial velocities (Kane's method).
///
/// Knows no machine. For n generalized speeds u (any units), a body's COM velocity is
/// v = Jv u and its angular velocity w = Jw u; its accelerations are a = Jv u_dot + a_bias and
/// alpha = Jw u_dot + alpha_bias (the bias terms are Jv_dot u and Jw_dot u). pkm units: mm,
/// t, t*mm^2, s, so forces come out in N and moments in N*mm per unit of u.
#include <Eigen/Core>

#include "pkm/spatial/types.hpp"

namespace pkm::dynamics {

/// Constant inertial description of one body.
struct RigidBody {
  double mass = 0;               ///< t
  Mat3 inertia = Mat3::Zero();   ///< about the COM, in the body frame, t*mm^2
};

/// Motion of one body at one instant, for N generalized speeds.
template <int N>
struct BodyMotion {
  Vec3 com = Vec3::Zero();                               ///< COM position, world, mm
  Mat3 R = Mat3::Identity();                             ///< body frame -> world
  Eigen::Matrix<double, 3, N> Jv = Eigen::Matrix<double, 3, N>::Zero();  ///< partial velocities of the COM (3 x N)
  Eigen::Matrix<double, 3, N> Jw = Eigen::Matrix<double, 3, N>::Zero();  ///< partial angular velocities (3 x N)
  Vec3 a_bias = Vec3::Zero();      ///< Jv_dot u: COM acceleration at u_dot = 0, mm/s^2
  Vec3 alpha_bias = Vec3::Zero();  ///< Jw_dot u: angular acceleration at u_dot = 0, rad/s^2
};

}  // namespace pkm::dynamics
