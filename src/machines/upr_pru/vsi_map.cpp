#include "pkm/machines/upr_pru/vsi_map.hpp"

#include <algorithm>
#include <cmath>

#include "pkm/machines/upr_pru/vsi_kernel.hpp"

namespace pkm::machines::upr_pru {

namespace {
// Row data of the symmetric-grid path: the row constants and UPR limb 1 at every column.
struct MirroredRow {
  machines::upr_pru::VsiRow row;
  std::vector<Mat6> K1;
  std::vector<char> ok1;
};

bool symmetric_about_zero(const std::vector<double>& g) {
  // g_j = -g_{n-1-j} for every j, to rounding
  return std::equal(g.begin(), g.end(), g.rbegin(),
                    [](double a, double b) { return std::abs(a + b) <= 1e-12 * (1.0 + std::abs(a)); });
}
}  // namespace

workspace::Map2D vsi_map(const Model& m, const Vec6& W_o, double z, const std::vector<double>& beta,
              const std::vector<double>& gamma, const workspace::Progress& progress) {
  using machines::upr_pru::VsiKernel;
  using machines::upr_pru::VsiRow;
  workspace::Map2D map;
  map.outer = beta;
  map.inner = gamma;
  const VsiKernel kernel(m, W_o);
  const std::size_t nc = gamma.size();
  std::vector<double> cg(nc), sg(nc);  // per-column constants
  for (std::size_t j = 0; j < nc; ++j) {
    cg[j] = std::cos(gamma[j]);
    sg[j] = std::sin(gamma[j]);
  }
  const bool reachable_gamma = std::all_of(gamma.begin(), gamma.end(), [](double g) { return std::abs(g) < M_PI_2; });
  if (symmetric_about_zero(gamma) && reachable_gamma) {
    const Mat6& signs = machines::upr_pru::mirror_y_signs();
    // limb 2 at gamma_j is limb 1 at gamma_{n-1-j} mirrored: one UPR limb per pose
    workspace::sweep_rows<MirroredRow>(
        map,
        [&](double b, MirroredRow& r) {
          kernel.prepare_row(b, z, r.row);
          r.K1.resize(nc);
          r.ok1.resize(nc);
          if (r.row.status != PoseStatus::ok) return;
          for (std::size_t j = 0; j < nc; ++j) {
            r.K1[j].setZero();
            r.ok1[j] = kernel.add_upr_limb_lower(r.row, cg[j], sg[j], 0, r.K1[j]);
          }
        },
        [&](const MirroredRow& r, std::size_t j, double& kappa) {
          if (r.row.status != PoseStatus::ok) return r.row.status;
          if (!r.ok1[j] || !r.ok1[nc - 1 - j]) return PoseStatus::singular;
          const Mat6 K = r.row.K_pru + r.K1[j] + r.K1[nc - 1 - j].cwiseProduct(signs);
          return stiffness::vsi_from_lower(K, r.row.W_O, kappa);
        },
        progress);
    return map;
  }
  workspace::sweep_rows<VsiRow>(
      map, [&](double b, VsiRow& row) { kernel.prepare_row(b, z, row); },
      [&](const VsiRow& row, std::size_t j, double& kappa) { return kernel.vsi(row, gamma[j], cg[j], sg[j], kappa); },
      progress);
  return map;
}

}  // namespace pkm::machines::upr_pru
