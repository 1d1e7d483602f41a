#pragma once
/// \file Fixed-size linear-algebra types used throughout pkm.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace pkm {

using Vec3 = Eigen::Vector3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat3 = Eigen::Matrix3d;
using Mat6 = Eigen::Matrix<double, 6, 6>;
template <int K>
using Mat6K = Eigen::Matrix<double, 6, K>;
template <int K>
using MatK = Eigen::Matrix<double, K, K>;

/// Skew-symmetric matrix [v]x with [v]x * u = v x u.
inline Mat3 skew(const Vec3& v) {
  Mat3 S;
  S << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return S;
}

}  // namespace pkm
