#pragma once
// VSI maps of the 2-UPR-PRU written as CSV + figures: shared by `pkm vsi-map` and the seed-000
// study.
#include <string>
#include <vector>

#include "pkm/io/output.hpp"
#include "pkm/machines/upr_pru/model.hpp"
#include "pkm/spatial/types.hpp"
#include "pkm/workspace/map.hpp"

namespace pkm::cli {

struct VsiMapRequest {
  machines::upr_pru::Model model;
  Vec6 wrench;                 // at o, N and N*mm
  std::vector<double> z_mm;    // heights
  std::vector<double> beta;    // rad
  std::vector<double> gamma;   // rad
  bool figures = true;
  std::string prefix = "vsi";  // file names: <prefix>_z<Z>.csv / .png, <prefix>_all.png
  std::string title;           // figure title suffix (e.g. the wrench)
};

struct VsiMapSummary {
  double z = 0, vsi_min = 0, vsi_max = 0, beta_at_max = 0, gamma_at_max = 0;
  std::size_t ok = 0, unreachable = 0, singular = 0;
  double seconds = 0;
};

/// Computes every height (progress bar on stderr when it is a terminal), stages
/// <prefix>_z<Z>.csv (header beta_deg,gamma_deg,vsi,status) and, if asked, <prefix>_z<Z>.png
/// and <prefix>_all.png into `out`. Returns one summary per height and the maps.
std::vector<VsiMapSummary> write_vsi_maps(io::StagedDir& out, const VsiMapRequest& req,
                                          std::vector<workspace::Map2D>* maps = nullptr);

/// "300" for 300.0, "312.5" otherwise.
std::string z_label(double z);

}  // namespace pkm::cli
