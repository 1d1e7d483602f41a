#pragma once
/// \file The allocation-free VSI of a closed pose of a generic machine, for maps and design
/// sweeps (src/mechanism/vsi.cpp). Same mathematics as stiffness_limbs() +
/// stiffness::evaluate(), with fixed-size workspaces.
#include "pkm/core/error.hpp"
#include "pkm/mechanism/model.hpp"
#include "pkm/mechanism/pose.hpp"

namespace pkm::mechanism {

/// The volumetric stiffness index kappa = 1 / (W^T C W) (seed 000, eq. 28; 1/(N*mm)) at the
/// configuration of `d`, which close_loops() has just solved, for the wrench W_o at the
/// reference point o (N, N*mm; moment about o, base axes). Call after close_loops(); returns
/// its status if that was not ok.
/// \return ok (kappa set); ill_conditioned (kappa set: the linear model's value, flagged) when
/// the eigenvalue span or the deformation under W_o is beyond the thresholds of
/// stiffness::conditioning_status() (machine size: machine_size(), chain.hpp); singular when a limb's wrench system loses rank against home, a
/// limb compliance or K is not positive definite (the test of stiffness/fixed.hpp), or a limb
/// cannot carry its wrenches. Does not allocate and does not throw on a bad pose.
PoseStatus vsi(const Machine& m, PoseData& d, const Vec6& W_o, double& kappa);

}  // namespace pkm::mechanism
