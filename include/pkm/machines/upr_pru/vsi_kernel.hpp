#pragma once
/// \file Per-pose VSI of the 2-UPR-PRU for maps: allocation-free, with the constants of a
/// (beta, z) row computed once. The PRU limb depends only on beta and z (its joints lie in the
/// plane y = 0 and eq. 3 gives q3(beta, z)), so its stiffness is a row constant; the two UPR
/// limbs are evaluated per gamma. Same model and results as limbs() + stiffness::evaluate().
#include "pkm/machines/upr_pru/limbs.hpp"
#include <cmath>

#include "pkm/stiffness/fixed.hpp"

namespace pkm::machines::upr_pru {

/// Constants of one (beta, z) row.
struct VsiRow {
  PoseStatus status = PoseStatus::ok;
  double beta = 0, z = 0, cb = 1, sb = 0;
  Vec3 o;          ///< platform origin (mm)
  Vec3 u, n;       ///< platform u axis, constraint-couple axis
  Vec6 W_O;        ///< the map's wrench moved from o to O
  Mat6 K_pru;      ///< lower triangle of the PRU limb's K_O contribution
};

class VsiKernel {
 public:
  /// \param W_o the wrench at o (N, N*mm) for which the index is computed.
  VsiKernel(const Model& m, const Vec6& W_o);

  /// Fills the row constants for (beta rad, z mm).
  void prepare_row(double beta, double z, VsiRow& row) const;

  /// VSI (1/(N*mm)) at (row.beta, gamma rad, row.z); returns the pose status (kappa untouched
  /// unless ok).
  PoseStatus vsi(const VsiRow& row, double gamma, double& kappa) const {
    return vsi(row, gamma, std::cos(gamma), std::sin(gamma), kappa);
  }
  /// Same with cos(gamma), sin(gamma) given (maps precompute them per column).
  PoseStatus vsi(const VsiRow& row, double gamma, double cg, double sg, double& kappa) const;

  /// Lower triangle of K_O (about O) at (row.beta, gamma, row.z).
  PoseStatus stiffness_lower(const VsiRow& row, double gamma, double cg, double sg, Mat6& K_O) const;

  /// Adds the K_O contribution (lower triangle) of UPR limb `limb` (0 or 1) at gamma given by
  /// cos, sin. Returns false if its compliance is not positive definite.
  bool add_upr_limb_lower(const VsiRow& row, double cg, double sg, int limb, Mat6& K_O) const;

  /// Compliance at o (mm/N, 1/N, rad/(N*mm)), as stiffness::evaluate() gives it.
  PoseStatus compliance_at_o(const VsiRow& row, double gamma, Mat6& C_o) const;

 private:
  Model m_;
  Vec6 W_o_;
  Vec6 H_upr_;
  beam::Cantilever G_pru_;
};

/// Reflection of a stiffness about O through the plane y = 0 (lower triangle): UPR limb 2 at
/// gamma is the mirror image of UPR limb 1 at -gamma (A_2(gamma) = mirror of A_1(-gamma),
/// B_2 = mirror of B_1, the u and n axes lie in y = 0), so maps over a gamma grid symmetric
/// about 0 evaluate one UPR limb per pose. The mirrored stiffness is K.cwiseProduct(signs).
const Mat6& mirror_y_signs();

}  // namespace pkm::machines::upr_pru
