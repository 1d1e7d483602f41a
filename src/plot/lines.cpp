#include "pkm/plot/lines.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "pkm/core/error.hpp"
#include "stream.hpp"

namespace pkm::plot {

namespace {

struct Range {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  void add(const std::vector<double>& v) {
    for (double a : v) {
      lo = std::min(lo, a);
      hi = std::max(hi, a);
    }
  }
  // Padded range, never empty.
  void pad(double frac) {
    double span = hi - lo;
    if (!(span > 0)) span = std::max(std::abs(hi), 1.0) * 0.1;
    const double mid = 0.5 * (hi + lo);
    if (hi - lo <= 0) {
      lo = mid - span;
      hi = mid + span;
    } else {
      lo -= frac * span;
      hi += frac * span;
    }
  }
};

void check_array(const std::string& what, const std::vector<double>& v, std::size_t n) {
  if (v.size() != n) throw InvalidInput(fmt::format("plot: {} has {} values, expected {}", what, v.size(), n));
  for (double a : v)
    if (!std::isfinite(a)) throw InvalidInput(fmt::format("plot: {} holds a non-finite value", what));
}

void legend(plstream& pls, const std::vector<Series>& series) {
  std::vector<const char*> text;
  std::vector<PLINT> opt, colours, styles;
  std::vector<PLFLT> widths;
  for (std::size_t i = 0; i < series.size(); ++i) {
    if (series[i].label.empty()) continue;
    text.push_back(series[i].label.c_str());
    opt.push_back(PL_LEGEND_LINE);
    colours.push_back(detail::PngStream::curve_colour(i));
    styles.push_back(1);
    widths.push_back(2.0);
  }
  if (text.empty()) return;
  std::vector<PLINT> text_colours(text.size(), detail::PngStream::kBlack);
  PLFLT w = 0, h = 0;
  pls.legend(&w, &h, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX,
             PL_POSITION_TOP | PL_POSITION_RIGHT | PL_POSITION_INSIDE, 0.01, 0.01, 0.06, 0, detail::PngStream::kBlack,
             1, 0, 0, static_cast<PLINT>(text.size()), opt.data(), 0.8, 0.7, 1.6, 0.0, text_colours.data(), text.data(),
             nullptr, nullptr, nullptr, nullptr, colours.data(), styles.data(), widths.data(), nullptr, nullptr,
             nullptr, nullptr);
}

}  // namespace

void line_figure(const std::filesystem::path& png, const std::vector<Panel>& panels, int width_px, int height_px) {
  if (panels.empty() || panels.size() > 6)
    throw InvalidInput(fmt::format("plot: a line figure needs 1 to 6 panels, got {}", panels.size()));
  for (const auto& p : panels) {
    if (p.series.empty()) throw InvalidInput(fmt::format("plot: panel '{}' has no curve", p.title));
    for (const auto& s : p.series) {
      if (s.x.empty()) throw InvalidInput(fmt::format("plot: curve '{}' in '{}' is empty", s.label, p.title));
      check_array("x of '" + s.label + "'", s.x, s.x.size());
      check_array("y of '" + s.label + "'", s.y, s.x.size());
    }
  }
  const int rows = static_cast<int>(panels.size());
  if (height_px <= 0) height_px = 380 * rows;
  detail::PngStream pls(png, width_px, height_px, rows);
  for (const auto& p : panels) {
    Range rx, ry;
    for (const auto& s : p.series) {
      rx.add(s.x);
      ry.add(s.y);
    }
    rx.pad(0.0);
    ry.pad(0.05);
    if (p.equal_aspect) {
      rx.pad(0.05);
    }
    pls->col0(detail::PngStream::kBlack);
    pls->env(rx.lo, rx.hi, ry.lo, ry.hi, p.equal_aspect ? 1 : 0, 0);
    pls->col0(detail::PngStream::kGrey);
    pls->box("g", 0, 0, "g", 0, 0);
    pls->col0(detail::PngStream::kBlack);
    pls->box("bcnst", 0, 0, "bcnstv", 0, 0);
    pls->lab(p.x_label.c_str(), p.y_label.c_str(), p.title.c_str());
    pls->width(2.0);
    for (std::size_t i = 0; i < p.series.size(); ++i) {
      const auto& s = p.series[i];
      pls->col0(detail::PngStream::curve_colour(i));
      pls->line(static_cast<PLINT>(s.x.size()), s.x.data(), s.y.data());
    }
    pls->width(1.0);
    legend(*pls, p.series);
  }
}

void view3d_figure(const std::filesystem::path& png, const View3D& view, int width_px, int height_px) {
  if (view.lines.empty()) throw InvalidInput("plot: a 3-D view needs at least one polyline");
  Range rx, ry, rz;
  for (const auto& l : view.lines) {
    if (l.x.empty()) throw InvalidInput("plot: empty 3-D polyline");
    check_array("3-D x", l.x, l.x.size());
    check_array("3-D y", l.y, l.x.size());
    check_array("3-D z", l.z, l.x.size());
    rx.add(l.x);
    ry.add(l.y);
    rz.add(l.z);
  }
  rx.pad(0.02);
  ry.pad(0.02);
  rz.pad(0.02);
  detail::PngStream pls(png, width_px, height_px);
  pls->adv(0);
  pls->vpor(0.0, 1.0, 0.0, 0.92);
  pls->wind(-1.0, 1.0, -0.9, 1.1);
  pls->col0(detail::PngStream::kBlack);
  pls->w3d(1.0, 1.0, 0.8, rx.lo, rx.hi, ry.lo, ry.hi, rz.lo, rz.hi, view.altitude_deg, view.azimuth_deg);
  pls->box3("bnstu", view.x_label.c_str(), 0, 0, "bnstu", view.y_label.c_str(), 0, 0, "bcdmnstuv", view.z_label.c_str(),
            0, 0);
  for (const auto& l : view.lines) {
    pls->col0(l.highlight ? detail::PngStream::curve_colour(0) : detail::PngStream::kGrey);
    pls->width(l.highlight ? 1.5 : 1.0);
    pls->line3(static_cast<PLINT>(l.x.size()), l.x.data(), l.y.data(), l.z.data());
  }
  pls->col0(detail::PngStream::kBlack);
  pls->mtex("t", 1.0, 0.5, 0.5, view.title.c_str());
}

}  // namespace pkm::plot
