#pragma once
/// \file Private interface of the 4-lane (AVX2 + FMA) map kernel of the 2-UPR-PRU
/// (vsi_lanes_avx2.cpp): plain doubles only. That translation unit is compiled with -mavx2
/// -mfma while the rest of the library is not necessarily, so it must not instantiate any inline
/// function or template shared with other translation units (Eigen, the standard library): the
/// linker could keep its AVX2 copy for everyone. Hence no Eigen types cross this interface.
#include <cstddef>

#include "pkm/core/error.hpp"

namespace pkm::machines::upr_pru::lanes {

/// Constants of the machine and of the map's wrench (VsiKernel's, as plain doubles).
struct Params {
  double l1 = 0, l2 = 0;  ///< platform half-width and base half-width of the UPR limbs (mm)
  double H[6] = {};       ///< section compliance of the UPR rods (beam::section_compliance)
};

/// Constants of one (beta, z) row (VsiRow's, as plain doubles). Every vector named here has
/// y = 0 exactly (o, u, the couple axis): the kernel relies on it.
struct Row {
  double cb = 1, sb = 0;   ///< cos, sin(beta)
  double ox = 0, oz = 0;   ///< platform origin (ox, 0, oz)
  double ux = 1, uz = 0;   ///< platform u axis (frame y axis of the UPR rods)
  double unx = 1, unz = 0; ///< u normalised (the constraint force direction)
  double nnx = 0, nnz = 1; ///< couple axis normalised
  double W_O[6] = {};      ///< the map's wrench about O
  double K_pru[21] = {};   ///< PRU limb's K_O, lower triangle column by column
};

/// Doubles of scratch vsi_row_avx2() needs for a row of nc columns.
inline std::size_t scratch_size(std::size_t nc) { return 16 * ((nc + 3) & ~std::size_t(3)); }

/// True if this build holds the AVX2 kernel (x86-64 with a compiler taking -mavx2 -mfma); the
/// CPU must also have AVX2 and FMA before vsi_row_avx2() may be called.
bool avx2_compiled();

/// One map row, 4 gamma columns at a time: value[j] (NaN unless ok) and status[j] for j < nc,
/// as VsiKernel gives them (row status ok). mirrored: the gamma grid is symmetric about 0 and
/// |gamma| < 90 deg everywhere (one UPR limb per pose, the other its mirror image), else both
/// limbs per pose. cg, sg: cos, sin of gamma. scratch: scratch_size(nc) doubles.
void vsi_row_avx2(const Params& p, const Row& r, const double* gamma, const double* cg, const double* sg,
                  std::size_t nc, bool mirrored, double* scratch, double* value, PoseStatus* status);

}  // namespace pkm::machines::upr_pru::lanes
