#pragma once
/// \file Stiffness indices at one pose.
#include "pkm/spatial/types.hpp"

namespace pkm::stiffness {

/// Virtual-work stiffness index kappa = 1 / (W^T C W) (seed 000, eq. 28), 1/(N*mm).
/// C and W about the same point (the value does not depend on which).
double vsi(const Mat6& C, const Vec6& W);

/// Classic indices of a stiffness at o (Carbone & Ceccarelli): eigenvalues of the
/// translational block K_tt (N/mm) and of the rotational block K_rr (N*mm/rad), ascending,
/// and the stiffness felt along a unit direction.
struct ClassicIndices {
  Vec3 translational_eigenvalues;  ///< eig(K_tt), N/mm
  Vec3 rotational_eigenvalues;     ///< eig(K_rr), N*mm/rad
};
ClassicIndices classic_indices(const Mat6& K_o);

/// Stiffness along unit direction u for a pure force along u (rotations free):
/// 1 / (u^T C_tt u), N/mm.
double directional_stiffness(const Mat6& C_o, const Vec3& u);

/// Torsional stiffness about unit axis a for a pure couple about a: 1 / (a^T C_rr a), N*mm/rad.
double directional_rotational_stiffness(const Mat6& C_o, const Vec3& a);

}  // namespace pkm::stiffness
