#include "pkm/workspace/vsi_map.hpp"

#include <cmath>

#include "pkm/machines/upr_pru/vsi_kernel.hpp"

namespace pkm::workspace {

Map2D vsi_map(const machines::upr_pru::Model& m, const Vec6& W_o, double z, const std::vector<double>& beta,
              const std::vector<double>& gamma, const Progress& progress) {
  using machines::upr_pru::VsiKernel;
  using machines::upr_pru::VsiRow;
  Map2D map;
  map.outer = beta;
  map.inner = gamma;
  const VsiKernel kernel(m, W_o);
  std::vector<double> cg(gamma.size()), sg(gamma.size());  // per-column constants
  for (std::size_t j = 0; j < gamma.size(); ++j) {
    cg[j] = std::cos(gamma[j]);
    sg[j] = std::sin(gamma[j]);
  }
  sweep_rows<VsiRow>(
      map, [&](double b, VsiRow& row) { kernel.prepare_row(b, z, row); },
      [&](const VsiRow& row, std::size_t j, double& kappa) { return kernel.vsi(row, gamma[j], cg[j], sg[j], kappa); },
      progress);
  return map;
}

}  // namespace pkm::workspace
