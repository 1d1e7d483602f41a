#pragma once
/// \file Stiffness assembly (seed 000, eqs. 17-22) and the results at the platform origin o.
#include <algorithm>
#include <string>
#include <vector>

#include "pkm/core/error.hpp"

#include "pkm/stiffness/limb.hpp"

namespace pkm::stiffness {

/// K_O = sum_i J_wi K_i J_wi^T with K_i = C_i^-1 (eq. 21). About O: maps the platform's small
/// displacement at O, D_O = [d_O; theta] (mm, rad), to the wrench about O, W_O (N, N*mm).
Mat6 assemble_stiffness(const std::vector<Limb>& limbs);

/// How well posed a stiffness matrix is, at the reference point o, unit-consistently: K_o with
/// its rotation rows and columns scaled by the length Lk = sqrt(tr K_rr / tr K_tt) (so a
/// rotation theta counts as a displacement Lk theta).
struct Conditioning {
  double span = 1;           ///< largest / smallest eigenvalue of the scaled K_o (inf when not positive)
  Vec6 soft = Vec6::Zero();  ///< the soft direction: twist at o [d; theta] (mm, rad) of the smallest eigenvalue
  double length = 1;         ///< Lk, mm
};

/// The thresholds of the pose statuses (documented with the statuses):
///  - ill-conditioned: eigenvalue span of the scaled K_o beyond ill_conditioned_span (8 decades;
///    singular is 12 decades, singular_tolerance below), or a deformation under the given wrench
///    beyond the small-displacement range: a rotation over small_rotation (0.01 rad) or a
///    displacement of o over small_displacement (1 %) of the machine's size.
inline constexpr double ill_conditioned_span = 1e8;
inline constexpr double small_rotation = 0.01;      ///< rad
inline constexpr double small_displacement = 0.01;  ///< fraction of the machine's size

/// The conditioning of K_O (about O; symmetric, full) at o. Allocation-free.
Conditioning conditioning(const Mat6& K_O, const Vec3& o);

/// ok, or ill_conditioned when `span` or the deformation D_o (mm, rad) is beyond the thresholds
/// above; `size`: the machine's size (mm). Allocation-free.
PoseStatus conditioning_status(double span, const Vec6& D_o, double size);

/// Which criterion made a pose ill-conditioned, in words ("" when none).
std::string ill_conditioned_reason(const Conditioning& c, const Vec6& D_o, double size);

/// The soft direction in words: "mostly rotation about z at o", "mostly translation along
/// [0.71, 0.71, 0] at o", or a screw "translation along [...] with rotation about [...] at o".
std::string soft_direction_text(const Conditioning& c);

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
  Conditioning conditioning;  ///< of K at o
};

/// Solves the stiffness problem for wrench W_o applied at o. Throws PoseError (singular)
/// when K is not positive definite (a direction with no stiffness), its message naming the soft
/// direction (soft_direction_text()).
Result evaluate(const std::vector<Limb>& limbs, const Vec3& o, const Vec6& W_o);

/// Compliance about point P from the compliance about O: C_P = Y C_O Y^T, Y the twist
/// transport O -> P (so that W_P^T C_P W_P = W_O^T C_O W_O).
Mat6 compliance_at(const Mat6& C_O, const Vec3& P);

/// Relative tolerance of the positive-definiteness test: a Cholesky pivot of K below
/// singular_tolerance times the largest diagonal entry of its block (translations 0..2 in N/mm,
/// rotations 3..5 in N*mm/rad) marks the pose singular. Against the block's largest entry, not
/// the pivot's own: a direction whose whole row has collapsed (K_zz = 1e-22 N/mm beside 1e3)
/// is singular however well it factorises.
inline constexpr double singular_tolerance = 1e-12;

/// The test above for pivot i (0..5) of a Cholesky factor L of K (L(i, i)^2 = pivot).
template <class MatL, class MatK>
inline bool pivot_ok(const MatL& L, const MatK& K, int i) {
  const int b = i < 3 ? 0 : 3;
  const double scale = std::max(K(b, b), std::max(K(b + 1, b + 1), K(b + 2, b + 2)));
  return L(i, i) * L(i, i) > singular_tolerance * scale;
}

}  // namespace pkm::stiffness
