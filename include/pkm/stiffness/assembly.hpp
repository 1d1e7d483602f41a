#pragma once
/// \file Stiffness assembly (seed 000, eqs. 17-22) and the results at the platform origin o.
#include <vector>

#include "pkm/stiffness/limb.hpp"

namespace pkm::stiffness {

/// K_O = sum_i J_wi K_i J_wi^T with K_i = C_i^-1 (eq. 21). About O: maps the platform's small
/// displacement at O, D_O = [d_O; theta] (mm, rad), to the wrench about O, W_O (N, N*mm).
Mat6 assemble_stiffness(const std::vector<Limb>& limbs);

/// Everything one stiffness evaluation gives, expressed at the platform origin o (world
/// frame axes): W_o = [F; M_o] about o, D_o = [d_o; theta] displacement of o and rotation.
struct Result {
  Vec3 o = Vec3::Zero();   ///< the reference point o, mm
  Mat6 K_O;                ///< stiffness about the fixed origin O (N/mm, N, N*mm/rad)
  Mat6 K_o;                ///< stiffness at o
  Mat6 C_o;                ///< compliance at o: D_o = C_o W_o (mm/N, 1/N, rad/(N*mm))
  Vec6 W_o;                ///< applied wrench at o (N, N*mm)
  Vec6 D_o;                ///< deformation at o (mm, rad)  (eq. 20)
  std::vector<Eigen::VectorXd> limb_wrench_magnitudes;  ///< f_i = K_i J_wi^T K^-1 W (eq. 22)
  double vsi = 0;          ///< kappa = 1 / (W^T K^-1 W), 1/(N*mm)  (eq. 28)
  double work = 0;         ///< W^T D, N*mm
};

/// Solves the stiffness problem for wrench W_o applied at o. Throws PoseError (singular)
/// when K is not positive definite (a direction with no stiffness).
Result evaluate(const std::vector<Limb>& limbs, const Vec3& o, const Vec6& W_o);

/// Compliance about point P from the compliance about O: C_P = Y C_O Y^T, Y the twist
/// transport O -> P (so that W_P^T C_P W_P = W_O^T C_O W_O).
Mat6 compliance_at(const Mat6& C_O, const Vec3& P);

/// Relative tolerance of the positive-definiteness test: a Cholesky pivot below
/// singular_tolerance * its own diagonal entry marks the pose singular.
inline constexpr double singular_tolerance = 1e-12;

}  // namespace pkm::stiffness
