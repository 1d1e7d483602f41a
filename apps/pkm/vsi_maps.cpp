#include "vsi_maps.hpp"

#include <chrono>
#include <cmath>
#include <fmt/format.h>

#include "common.hpp"
#include "pkm/core/units.hpp"
#include "pkm/io/csv.hpp"
#include "pkm/plot/heatmap.hpp"
#include "pkm/workspace/vsi_map.hpp"

namespace pkm::cli {

std::string z_label(double z) { return fmt::format("{:g}", z); }

namespace {
plot::HeatmapPanel panel(const workspace::Map2D& m, const std::string& title) {
  plot::HeatmapPanel p;
  p.title = title;
  for (double b : m.outer) p.x.push_back(b / units::deg);
  for (double g : m.inner) p.y.push_back(g / units::deg);
  p.value = m.value;
  p.status.reserve(m.status.size());
  for (auto s : m.status) p.status.push_back(static_cast<std::uint8_t>(s));
  return p;
}
}  // namespace

std::vector<VsiMapSummary> write_vsi_maps(io::StagedDir& out, const VsiMapRequest& req,
                                          std::vector<workspace::Map2D>* maps_out) {
  std::vector<VsiMapSummary> summaries;
  std::vector<plot::HeatmapPanel> panels;
  const bool tty = stderr_is_tty();
  const std::size_t nz = req.z_mm.size();
  for (std::size_t iz = 0; iz < nz; ++iz) {
    const double z = req.z_mm[iz];
    const auto t0 = std::chrono::steady_clock::now();
    workspace::Progress progress;
    if (tty)
      progress = [&](std::size_t done, std::size_t total) {
        const int width = 40;
        const int fill = static_cast<int>(width * done / total);
        fmt::print(stderr, "\rvsi-map z = {} mm ({}/{}) [{}{}] {:3d}%", z_label(z), iz + 1, nz, std::string(fill, '#'),
                   std::string(width - fill, ' '), static_cast<int>(100 * done / total));
      };
    auto map = workspace::vsi_map(req.model, req.wrench, z, req.beta, req.gamma, progress);
    if (tty) fmt::print(stderr, "\n");
    VsiMapSummary s;
    s.z = z;
    s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    s.ok = map.count(PoseStatus::ok);
    s.unreachable = map.count(PoseStatus::unreachable);
    s.singular = map.count(PoseStatus::singular);
    s.vsi_min = INFINITY;
    s.vsi_max = -INFINITY;
    for (std::size_t k = 0; k < map.size(); ++k)
      if (map.status[k] == PoseStatus::ok) {
        s.vsi_min = std::min(s.vsi_min, map.value[k]);
        if (map.value[k] > s.vsi_max) {
          s.vsi_max = map.value[k];
          s.beta_at_max = map.outer[k / map.inner.size()] / units::deg;
          s.gamma_at_max = map.inner[k % map.inner.size()] / units::deg;
        }
      }
    if (s.ok == 0) s.vsi_min = s.vsi_max = std::nan("");
    const std::string base = fmt::format("{}_z{}", req.prefix, z_label(z));
    out.write(base + ".csv", io::map_csv(map, "beta_deg", "gamma_deg", "vsi", 1.0 / units::deg));
    if (req.figures) {
      plot::HeatmapStyle st;
      st.x_label = "#gb (deg)";
      st.y_label = "#gg (deg)";
      st.value_label = "VSI (1/(N mm))";
      auto p = panel(map, fmt::format("z#do#u = {} mm{}", z_label(z), req.title));
      plot::heatmaps(out.path(base + ".png").string(), std::vector<plot::HeatmapPanel>{p}, st);
      panels.push_back(std::move(p));
    }
    summaries.push_back(s);
    if (maps_out) maps_out->push_back(std::move(map));
  }
  if (req.figures && nz > 1) {
    plot::HeatmapStyle st;
    st.x_label = "#gb (deg)";
    st.y_label = "#gg (deg)";
    st.value_label = "VSI (1/(N mm))";
    plot::heatmaps(out.path(req.prefix + "_all.png").string(), panels, st);
  }
  return summaries;
}

}  // namespace pkm::cli
