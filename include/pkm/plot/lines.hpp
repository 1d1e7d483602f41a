#pragma once
/// \file Line figures (curves against time, plan paths, 3-D paths) written as PNG through PLplot's
/// pngcairo driver. Plain arrays in, one file out; the caller names the file and supplies axis labels
/// with their units. PLplot itself stays private to src/plot/.
#include <filesystem>
#include <string>
#include <vector>

namespace pkm::plot {

/// One curve: x and y of equal length (>= 1), a legend label (empty: no legend entry).
struct Series {
  std::string label;
  std::vector<double> x, y;
};

/// One panel of an x-y line figure.
struct Panel {
  std::string title, x_label, y_label;  ///< labels include units, e.g. "t (s)"
  std::vector<Series> series;           ///< drawn in order with distinct colours
  bool equal_aspect = false;            ///< same scale on both axes (plan views)
};

/// Writes a PNG of `panels` stacked vertically (1 to 6 panels), width_px x height_px pixels
/// (height 0: 380 px per panel). Throws InvalidInput for empty or mismatched arrays, non-finite
/// values, or a file that cannot be written.
void line_figure(const std::filesystem::path& png, const std::vector<Panel>& panels, int width_px = 1000,
                 int height_px = 0);

/// A polyline in 3-D, drawn in grey (`highlight` false) or in the first series colour.
struct Polyline3 {
  std::vector<double> x, y, z;
  bool highlight = false;
};

/// A 3-D view: wireframe or path polylines inside a labelled box.
struct View3D {
  std::string title, x_label, y_label, z_label;  ///< labels include units
  std::vector<Polyline3> lines;
  double altitude_deg = 35, azimuth_deg = 30;  ///< viewing angles (PLplot plw3d)
};

/// Writes a PNG of a 3-D view. Same errors as line_figure.
void view3d_figure(const std::filesystem::path& png, const View3D& view, int width_px = 1000, int height_px = 800);

}  // namespace pkm::plot
