#pragma once
/// \file VSI maps of the 2-UPR-PRU over (beta, gamma) at a fixed height (seed 000, Figs. 6-7):
/// the dedicated accelerator behind the generic map (used for the built-in name and dedicated
/// files only; a test holds it equal to the generic path).
#include "pkm/machines/upr_pru/model.hpp"
#include "pkm/spatial/types.hpp"
#include "pkm/workspace/map.hpp"

namespace pkm::machines::upr_pru {

/// Which per-pose kernel a map runs: `automatic` takes the 4-lane AVX2 + FMA kernel when the
/// build has it and the CPU supports it, unless the environment variable PKM_VSI_KERNEL is
/// "scalar"; `scalar` forces the scalar VsiKernel; `avx2` asks for the vector kernel (throws
/// InvalidInput when it is not available). Both give the same map to rounding
/// (tests/machines/upr_pru/test_vsi_lanes.cpp).
enum class MapKernel { automatic, scalar, avx2 };

/// True if the 4-lane AVX2 + FMA map kernel is compiled in and this CPU can run it.
bool avx2_kernel_available();

/// kappa(beta, gamma) = 1 / (W^T K^-1 W) at height z (mm) for the wrench W_o at o (N, N*mm);
/// beta (outer) and gamma (inner) in rad. Uses all cores; status per pose.
workspace::Map2D vsi_map(const Model& m, const Vec6& W_o, double z, const std::vector<double>& beta,
              const std::vector<double>& gamma, const workspace::Progress& progress = {},
              MapKernel kernel = MapKernel::automatic);

}  // namespace pkm::machines::upr_pru
