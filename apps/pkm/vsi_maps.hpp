#pragma once
// VSI maps of any machine over two task coordinates written as CSV + figures: shared by
// `pkm vsi-map` and the seed-000 study. Optionally one map per value of a third task
// coordinate (the 2-UPR-PRU's heights z), drawn side by side on one colour scale.
#include <string>
#include <vector>

#include "pkm/io/grid.hpp"
#include "pkm/io/output.hpp"
#include "pkm/machines/registry.hpp"
#include "pkm/spatial/types.hpp"
#include "pkm/workspace/map.hpp"

namespace pkm::cli {

struct VsiMapRequest {
  const machines::Resolved* machine = nullptr;
  Vec6 wrench = Vec6::Zero();           // at o, N and N*mm
  int outer = -1, inner = -1;           // task coordinate indices of the grid
  std::vector<double> outer_values, inner_values;  // internal units (mm, rad)
  std::vector<double> task;             // every task value, internal units (grid entries ignored)
  int layer = -1;                       // optional third task coordinate: one map per value
  std::vector<double> layer_values;     // internal units
  bool figures = true;
  io::Formats formats;                  // csv (default), npy, hdf5
  bool volume = false;                  // the layer is a third --grid: one CSV of rows, slice figures
  std::vector<std::pair<std::string, std::string>> attributes;  // HDF5 root attributes (machine, pose, ...)
  std::string prefix = "vsi";  // files: <prefix>.csv/.png, or <prefix>_<layer><v>.csv/.png and <prefix>_all.png
  std::string title;           // figure title suffix (e.g. the wrench)
};

struct VsiMapSummary {
  double layer = 0;  // layer value in file units (mm or deg), when there is a layer
  // over the ok poses only (NaN when there is none: ok == 0); 1/(N*mm); file units
  double vsi_min = 0, vsi_max = 0, outer_at_max = 0, inner_at_max = 0;
  std::size_t ok = 0, unreachable = 0, singular = 0, ill_conditioned = 0, limit = 0;
  std::size_t total() const { return ok + unreachable + singular + ill_conditioned + limit; }
  double seconds = 0;
  std::string csv;  // file name (empty when no CSV is written or the map is a layer of a volume)
};

/// Computes every map (progress bar on stderr when it is a terminal) and stages into `out`, in
/// the requested formats: CSV (header <outer>_<unit>,<inner>_<unit>,vsi,status; one file per
/// layer of the 2-UPR-PRU form, one file with three coordinate columns for a volume), npy
/// (<prefix>.npy over the grid, layers first; status.npy, uint8 PoseStatus codes; one 1-D
/// <axis>.npy per coordinate, file units), HDF5 (<prefix>.h5) and, if asked, the PNGs.
std::vector<VsiMapSummary> write_vsi_maps(io::StagedDir& out, const VsiMapRequest& req,
                                          std::vector<workspace::Map2D>* maps = nullptr);

/// "300" for 300.0, "312.5" otherwise.
std::string z_label(double z);

}  // namespace pkm::cli
