#include "pkm/workspace/vsi_map.hpp"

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
  sweep_rows<VsiRow>(
      map, [&](double b, VsiRow& row) { kernel.prepare_row(b, z, row); },
      [&](const VsiRow& row, double g, double& kappa) { return kernel.vsi(row, g, kappa); }, progress);
  return map;
}

}  // namespace pkm::workspace
