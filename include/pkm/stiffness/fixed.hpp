#pragma once
/// \file Allocation-free, fixed-size stiffness kernels for sweeps (maps, design studies).
/// The same mathematics as assembly.hpp, for limbs with a 6 x K basis and one segment.
#include <Eigen/Cholesky>

#include "pkm/beam/segment.hpp"
#include "pkm/core/error.hpp"
#include "pkm/stiffness/assembly.hpp"

namespace pkm::stiffness {

/// Adds one limb's K_O contribution J_w C^-1 J_w^T (eq. 21) to the LOWER triangle of K_O.
/// \param seg the limb's straight segment, \param frame seg.local_frame(), \param H the
/// segment's section compliance (beam::section_compliance), \param W_O 6 x K basis about O.
/// \return false if the limb compliance is not positive definite.
template <int K>
inline bool add_limb_stiffness_lower(const beam::Segment& seg, const Mat3& frame, const Vec6& H, const Mat6K<K>& W_O,
                                     Mat6& K_O) {
  const MatK<K> C = beam::segment_compliance(seg, frame, H, W_O);
  const Eigen::LLT<MatK<K>> llt(C);
  if (llt.info() != Eigen::Success) return false;
  // C = L L^T  =>  J C^-1 J^T = B B^T with B = J L^-T
  Eigen::Matrix<double, K, 6> Bt = W_O.transpose();
  llt.matrixL().solveInPlace(Bt);
  K_O.template selfadjointView<Eigen::Lower>().rankUpdate(Bt.transpose());
  return true;
}

/// kappa = 1 / (W_O^T K_O^-1 W_O) (eq. 28) from the LOWER triangle of K_O by Cholesky, with the
/// singularity test of evaluate(): a pivot below singular_tolerance times its diagonal.
inline PoseStatus vsi_from_lower(const Mat6& K_O, const Vec6& W_O, double& kappa) {
  const Eigen::LLT<Mat6, Eigen::Lower> llt(K_O);
  if (llt.info() != Eigen::Success) return PoseStatus::singular;
  const auto& L = llt.matrixLLT();
  for (int i = 0; i < 6; ++i)
    if (!(L(i, i) * L(i, i) > singular_tolerance * K_O(i, i))) return PoseStatus::singular;
  // W^T K^-1 W = |L^-1 W|^2
  Vec6 y = W_O;
  llt.matrixL().solveInPlace(y);
  kappa = 1.0 / y.squaredNorm();
  return PoseStatus::ok;
}

}  // namespace pkm::stiffness
