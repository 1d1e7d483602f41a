#include "pkm/stiffness/indices.hpp"

#include <Eigen/Eigenvalues>

#include "pkm/core/error.hpp"

namespace pkm::stiffness {

double vsi(const Mat6& C, const Vec6& W) {
  require(W.squaredNorm() > 0, "VSI: the wrench is zero");
  return 1.0 / W.dot(C * W);
}

ClassicIndices classic_indices(const Mat6& K_o) {
  ClassicIndices r;
  Eigen::SelfAdjointEigenSolver<Mat3> st(K_o.topLeftCorner<3, 3>(), Eigen::EigenvaluesOnly);
  Eigen::SelfAdjointEigenSolver<Mat3> sr(K_o.bottomRightCorner<3, 3>(), Eigen::EigenvaluesOnly);
  r.translational_eigenvalues = st.eigenvalues();
  r.rotational_eigenvalues = sr.eigenvalues();
  return r;
}

double directional_stiffness(const Mat6& C_o, const Vec3& u) {
  require(u.squaredNorm() > 0, "directional stiffness: zero direction");
  const Vec3 n = u.normalized();
  return 1.0 / n.dot(C_o.topLeftCorner<3, 3>() * n);
}

double directional_rotational_stiffness(const Mat6& C_o, const Vec3& a) {
  require(a.squaredNorm() > 0, "directional stiffness: zero axis");
  const Vec3 n = a.normalized();
  return 1.0 / n.dot(C_o.bottomRightCorner<3, 3>() * n);
}

}  // namespace pkm::stiffness
