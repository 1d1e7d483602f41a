#include "pkm/plot/heatmap.hpp"

#include <plplot/plplot.h>

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <mutex>

#include "pkm/core/error.hpp"

namespace pkm::plot {

namespace {
std::mutex plplot_mutex;

// A viridis-like colour map for cmap1 (RGB control points).
void set_viridis() {
  const PLFLT pos[] = {0.0, 0.25, 0.5, 0.75, 1.0};
  const PLFLT r[] = {0.267, 0.229, 0.128, 0.369, 0.993};
  const PLFLT g[] = {0.005, 0.322, 0.567, 0.789, 0.906};
  const PLFLT b[] = {0.329, 0.546, 0.551, 0.383, 0.144};
  plscmap1l(1, 5, pos, r, g, b, nullptr);
  plscmap1n(256);
}

struct Stream {
  explicit Stream(const std::string& file, int w, int h) {
    const auto dot = file.rfind('.');
    const std::string ext = dot == std::string::npos ? "" : file.substr(dot + 1);
    const char* dev = ext == "png" ? "pngcairo" : ext == "svg" ? "svgcairo" : nullptr;
    if (!dev) throw InvalidInput(fmt::format("figure {}: use a .png or .svg file name", file));
    plsdev(dev);
    plsfnam(file.c_str());
    plspage(0, 0, w, h, 0, 0);
    plscolbg(255, 255, 255);
    plinit();
    plscol0(0, 255, 255, 255);  // background
    plscol0(1, 0, 0, 0);        // axes and text: black
    plscol0(2, 200, 200, 200);  // unreachable: light grey
    plscol0(3, 0, 0, 0);        // singular: black
    plscol0(4, 255, 255, 255);  // ill-conditioned: white hatching over the value
    plscol0(5, 230, 120, 40);   // joint limit: orange
    plcol0(1);
  }
  ~Stream() { plend(); }
};
}  // namespace

// long-function: one PLplot page: colour range, margins, each panel with its invalid cells, colour
// bar, all in the stream's state order.
void heatmaps(const std::string& file, const std::vector<HeatmapPanel>& panels, const HeatmapStyle& style) {
  require(!panels.empty(), "heatmaps: no panel");
  for (const auto& p : panels)
    require(p.x.size() >= 2 && p.y.size() >= 2 && p.value.size() == p.x.size() * p.y.size() &&
                p.status.size() == p.value.size(),
            "heatmaps: a panel needs at least 2 x 2 cells and one value and status per cell");
  // shared colour range over the valid cells
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  auto map = [&](double v) { return style.log_scale ? std::log10(v) : v; };
  for (const auto& p : panels)
    for (std::size_t k = 0; k < p.value.size(); ++k)
      if ((p.status[k] == 0 || p.status[k] == 3) && std::isfinite(p.value[k]) && (!style.log_scale || p.value[k] > 0)) {
        lo = std::min(lo, map(p.value[k]));
        hi = std::max(hi, map(p.value[k]));
      }
  if (!(lo <= hi)) lo = 0, hi = 1;  // nothing valid: empty colour range
  if (hi - lo < 1e-12) hi = lo + 1;

  const int n = static_cast<int>(panels.size());
  const int w = style.width_px > 0 ? style.width_px : 480 * n + 200;
  std::lock_guard<std::mutex> lock(plplot_mutex);
  Stream s(file, w, style.height_px);
  set_viridis();
  pladv(0);
  // PLplot's cairo text grows with the page width: wide figures of many panels scale it back
  const double text = std::min(1.0, 1640.0 / w);
  plschr(0, 0.9 * text);
  // margins in pixels, so one panel and many look alike
  const double left = 110.0 / w, right = 1.0 - 165.0 / w, gap = 70.0 / w;
  const double pw = (right - left - gap * (n - 1)) / n;
  for (int ip = 0; ip < n; ++ip) {
    const auto& p = panels[static_cast<std::size_t>(ip)];
    const std::size_t nx = p.x.size(), ny = p.y.size();
    const double dx = (p.x.back() - p.x.front()) / static_cast<double>(nx - 1);
    const double dy = (p.y.back() - p.y.front()) / static_cast<double>(ny - 1);
    const double x0 = p.x.front() - 0.5 * dx, x1 = p.x.back() + 0.5 * dx;
    const double y0 = p.y.front() - 0.5 * dy, y1 = p.y.back() + 0.5 * dy;
    const double vx = left + ip * (pw + gap);
    plvpor(vx, vx + pw, 0.22, 0.88);
    plwind(x0, x1, y0, y1);
    // image of the valid cells (invalid ones drawn at the bottom of the scale, then covered)
    std::vector<PLFLT> data(nx * ny);
    std::vector<const PLFLT*> rows(nx);
    for (std::size_t i = 0; i < nx; ++i) {
      for (std::size_t j = 0; j < ny; ++j) {
        const std::size_t k = i * ny + j;
        const bool ok = (p.status[k] == 0 || p.status[k] == 3) && std::isfinite(p.value[k]) &&
                        (!style.log_scale || p.value[k] > 0);
        data[k] = ok ? map(p.value[k]) : lo;
      }
      rows[i] = data.data() + i * ny;
    }
    plimagefr(rows.data(), static_cast<PLINT>(nx), static_cast<PLINT>(ny), x0, x1, y0, y1, lo, hi, lo, hi, nullptr,
              nullptr);
    // unreachable (grey) and singular (black) cells, as runs along y
    for (std::size_t i = 0; i < nx; ++i) {
      std::size_t j = 0;
      while (j < ny) {
        const std::uint8_t st = p.status[i * ny + j];
        std::size_t j1 = j;
        while (j1 < ny && p.status[i * ny + j1] == st) ++j1;
        if (st != 0) {
          const PLFLT xs[4] = {p.x[i] - 0.5 * dx, p.x[i] + 0.5 * dx, p.x[i] + 0.5 * dx, p.x[i] - 0.5 * dx};
          const PLFLT ys[4] = {p.y[j] - 0.5 * dy, p.y[j] - 0.5 * dy, p.y[j1 - 1] + 0.5 * dy, p.y[j1 - 1] + 0.5 * dy};
          if (st == 3) {  // ill-conditioned: the value stays visible under a hatching
            plcol0(4);
            plpsty(3);
            plfill(4, xs, ys);
            plpsty(0);
          } else {
            plcol0(st == 1 ? 2 : st == 4 ? 5 : 3);
            plfill(4, xs, ys);
          }
        }
        j = j1;
      }
    }
    plcol0(1);
    plbox("bcnst", 0, 0, "bcnstv", 0, 0);
    pllab(style.x_label.c_str(), ip == 0 ? style.y_label.c_str() : "", p.title.c_str());
  }
  // colour bar beside the last panel
  plvpor(right + 25.0 / w, right + 45.0 / w, 0.22, 0.88);
  plwind(0, 1, lo, hi);
  const int steps = 128;
  for (int k = 0; k < steps; ++k) {
    const double a = lo + (hi - lo) * k / steps, b = lo + (hi - lo) * (k + 1) / steps;
    const PLFLT xs[4] = {0, 1, 1, 0};
    const PLFLT ys[4] = {a, a, b, b};
    plcol1((k + 0.5) / steps);
    plfill(4, xs, ys);
  }
  plcol0(1);
  plbox("bc", 0, 0, "bcmstv", 0, 0);
  plmtex("r", 4.2, 0.5, 0.5, (style.log_scale ? "log#d10#u " + style.value_label : style.value_label).c_str());
  plvpor(0.0, 1.0, 0.0, 1.0);
  plwind(0, 1, 0, 1);
  // the key to the status colours: one line along the bottom, below the axis labels
  plschr(0, 0.7 * text);
  plptex(1.0 - 12.0 / w, 0.035, 1, 0, 1.0,
         "grey: unreachable    black: singular    orange: joint limit    hatched: ill-conditioned");
}

}  // namespace pkm::plot
