#pragma once
/// \file Colour maps of a scalar over a 2-D grid (performance maps), drawn with PLplot.
#include <cstdint>
#include <string>
#include <vector>

namespace pkm::plot {

/// One panel: values on a grid x (columns of the figure) by y, with a status per cell
/// (0 ok, 1 unreachable, 2 singular, 3 ill-conditioned, 4 limit: pkm::PoseStatus). value[i * y.size() + j] belongs to (x[i], y[j]).
struct HeatmapPanel {
  std::string title;
  std::vector<double> x, y;
  std::vector<double> value;
  std::vector<std::uint8_t> status;
};

struct HeatmapStyle {
  std::string x_label = "x";
  std::string y_label = "y";
  std::string value_label = "value";  ///< colour-bar label (units included)
  bool log_scale = true;              ///< colour by log10(value)
  int width_px = 0;                   ///< 0: 520 per panel + colour bar
  int height_px = 520;
};

/// Draws the panels side by side on one shared colour scale with one colour bar, and marks
/// unreachable cells light grey, singular cells black, joint-limit cells orange and hatches the
/// ill-conditioned ones over their value (with legend lines). The format
/// follows the file extension: .png (pngcairo) or .svg (svgcairo). Throws InvalidInput on a
/// bad extension or inconsistent sizes. Not thread-safe across calls (PLplot is global); the
/// function serialises itself.
void heatmaps(const std::string& file, const std::vector<HeatmapPanel>& panels, const HeatmapStyle& style);

}  // namespace pkm::plot
