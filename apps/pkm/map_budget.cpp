#include "map_budget.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>

#include "pkm/core/error.hpp"
#include "pkm/mechanism/model.hpp"

namespace pkm::cli {

MapEstimate estimate_vsi_maps(const VsiMapRequest& req, double seconds_per_pose_limb) {
  MapEstimate e;
  e.outer = req.outer_values.size();
  e.inner = req.inner_values.size();
  e.poses_per_map = static_cast<double>(e.outer) * static_cast<double>(e.inner);
  e.maps = static_cast<double>(req.layer >= 0 ? std::max<std::size_t>(1, req.layer_values.size()) : 1);
  e.accelerated = req.machine != nullptr && req.machine->accelerator != nullptr;
  e.figures = req.figures;
  e.threads = std::max(1, omp_get_max_threads());
  const double total = e.poses_per_map * e.maps;
  e.bytes = e.poses_per_map * kMapBytesPerPose;
  if (req.figures) e.bytes += total * kFigureBytesPerPose + e.poses_per_map * kPlotBytesPerPose;
  // npy, HDF5 and a volume's single CSV hold the whole grid (and a volume's CSV text) at once
  e.whole_grid = req.formats.npy || req.formats.hdf5 || req.volume;
  e.volume_csv = req.volume && req.formats.csv;
  if (e.whole_grid) e.bytes += total * kWholeGridBytesPerPose;
  if (e.volume_csv) e.bytes += total * (kMapBytesPerPose - 12);
  double limbs = 1;
  if (req.machine) limbs = static_cast<double>(std::max<std::size_t>(1, req.machine->machine.limbs.size()));
  e.seconds_per_pose = e.accelerated ? kAcceleratedSecondsPerPose : limbs * seconds_per_pose_limb;
  e.seconds = total * e.seconds_per_pose / e.threads;
  return e;
}

namespace {
std::string human_bytes(double b) {
  if (b >= 1e12) return fmt::format("{:.3g} TB", b / 1e12);
  if (b >= 1e9) return fmt::format("{:.3g} GB", b / 1e9);
  if (b >= 1e6) return fmt::format("{:.3g} MB", b / 1e6);
  return fmt::format("{:.3g} kB", b / 1e3);
}
std::string human_seconds(double s) {
  if (s >= 86400) return fmt::format("{:.3g} days", s / 86400);
  if (s >= 3600) return fmt::format("{:.3g} h", s / 3600);
  if (s >= 60) return fmt::format("{:.3g} min", s / 60);
  return fmt::format("{:.3g} s", s);
}
}  // namespace

void check_map_budget(const MapEstimate& e, bool force, const char* what) {
  const std::string grid =
      e.maps == 1 ? fmt::format("a map of {} x {} poses", e.outer, e.inner)
                  : fmt::format("{:.0f} maps of {} x {} poses ({:.3g} poses)", e.maps, e.outer, e.inner, e.maps * e.poses_per_map);
  const std::string path = e.accelerated ? "dedicated kernel" : "generic path";
  if (e.bytes > kMaxBytes)
    throw InvalidInput(fmt::format(
        "{}: {} would need about {} of memory (limit {}; {:.0f} B per pose of a map for the values, statuses "
        "and CSV text{}); use a coarser grid or split the range into several runs",
        what, grid, human_bytes(e.bytes), human_bytes(kMaxBytes), kMapBytesPerPose,
        (e.figures ? fmt::format(", {:.0f} B more per pose for the figures", kFigureBytesPerPose + kPlotBytesPerPose)
                   : std::string()) +
            (e.whole_grid ? fmt::format(", {:.0f} B per pose of every map for the whole grid (npy, HDF5 or a volume)",
                                        kWholeGridBytesPerPose)
                          : std::string()) +
            (e.volume_csv ? fmt::format(", {:.0f} B per pose of every map for the volume's CSV text", kMapBytesPerPose - 12)
                          : std::string())));
  if (e.seconds > kMaxSeconds && !force)
    throw InvalidInput(fmt::format(
        "{}: {} would take about {} on {} core{} ({} at {:.3g} us per pose and core; limit {}); "
        "use a coarser grid, or --force to run it anyway",
        what, grid, human_seconds(e.seconds), e.threads, e.threads == 1 ? "" : "s", path,
        1e6 * e.seconds_per_pose, human_seconds(kMaxSeconds)));
}

}  // namespace pkm::cli
