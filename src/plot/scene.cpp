#include "pkm/plot/scene.hpp"

#include <fmt/format.h>
#include <plplot/plstream.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <mutex>
#include <utility>

#include "pkm/core/error.hpp"
#include "stream.hpp"

namespace pkm::plot {

using Eigen::Vector2d;

namespace {

std::mutex scene_mutex;

// colour map 0: 0 white, 1..12 public (scene.hpp), then the frame axes, the grid and the fill
constexpr int kRed = 13, kGreen = 14, kBlue = 15, kGridGrey = 16, kFill = 17;
constexpr std::array<PLINT, 18> kR{255, 0, 31, 255, 44, 214, 148, 140, 227, 23, 170, 80, 200, 220, 0, 20, 225, 0};
constexpr std::array<PLINT, 18> kG{255, 0, 119, 127, 160, 39, 103, 86, 119, 190, 170, 80, 150, 20, 160, 60, 225, 0};
constexpr std::array<PLINT, 18> kB{255, 0, 180, 14, 44, 40, 189, 75, 194, 207, 170, 80, 0, 20, 0, 230, 225, 0};

// character scales (multiples of the page's default height)
constexpr double kTitleScale = 1.3, kNoteScale = 0.8, kViewTitleScale = 0.9, kTickScale = 0.8;
constexpr double kJointLabelScale = 0.6, kFrameLabelScale = 0.7, kIsoGlyphScale = 1.0, kOrthoGlyphScale = 0.9;
constexpr double kSliderGlyph = 1.7;  // the slider's open square, relative to the other glyphs
constexpr double kTextBoxHeight = 1.35;  // box height per character height (ascenders, descenders)
constexpr std::size_t kMaxNoteLines = 6;

struct Glyph {
  const char* symbol;
  const char* text;
  const char* name;
};
constexpr std::array<Glyph, 8> kGlyphs{{{"R", "\u25CF", "R revolute"},
                                        {"P", "\u25A1", "P prismatic (slider)"},
                                        {"U", "\u25C6", "U universal"},
                                        {"S", "\u25C9", "S spherical"},
                                        {"C", "\u25B2", "C cylindrical"},
                                        {"o", "\u25CB", "point"},
                                        {"tool", "\u2295", "tool centre"},
                                        {"", "*", "other"}}};

const Glyph& glyph(const std::string& symbol) {
  for (const auto& g : kGlyphs)
    if (symbol == g.symbol) return g;
  return kGlyphs.back();
}

double glyph_scale(const SceneMarker& m) { return m.symbol == "P" ? kSliderGlyph : 1.0; }

// PLplot reads '#' as an escape: double it in user text.
std::string esc(const std::string& s) {
  std::string out;
  for (char c : s) {
    out += c;
    if (c == '#') out += '#';
  }
  return out;
}

void check_point(const Vec3& p, const std::string& where) {
  if (!p.allFinite())
    throw InvalidInput(fmt::format("draw_scene: {} is not finite: ({}, {}, {}) mm", where, p.x(), p.y(), p.z()));
}

void check_colour(int c, const std::string& where) {
  if (c < 1 || c > kSceneColours)
    throw InvalidInput(fmt::format("draw_scene: {} has colour {}, expected 1..{}", where, c, kSceneColours));
}

void validate(const Scene& s, int w, int h) {
  if (w < 200 || w > 8000 || h < 200 || h > 8000)
    throw InvalidInput(fmt::format("draw_scene: figure size {} x {} px, expected 200..8000 each", w, h));
  if (!s.up.allFinite() || !(s.up.norm() > 1e-12))
    throw InvalidInput(fmt::format("draw_scene: the up direction ({}, {}, {}) is not a finite non-zero vector", s.up.x(),
                                   s.up.y(), s.up.z()));
  for (std::size_t i = 0; i < s.lines.size(); ++i) {
    const auto& l = s.lines[i];
    const std::string where = fmt::format("polyline {} '{}'", i, l.label);
    if (l.points.empty()) throw InvalidInput(fmt::format("draw_scene: {} has no point", where));
    for (std::size_t k = 0; k < l.points.size(); ++k) check_point(l.points[k], fmt::format("{} point {}", where, k));
    check_colour(l.colour, where);
    if (!(l.width > 0 && std::isfinite(l.width)))
      throw InvalidInput(fmt::format("draw_scene: {} has width {}, expected > 0", where, l.width));
  }
  for (std::size_t i = 0; i < s.rails.size(); ++i) {
    const auto& r = s.rails[i];
    const std::string where = fmt::format("rail {}", i);
    check_point(r.from, where + " start");
    check_point(r.to, where + " end");
    check_point(r.slider, where + " slider");
    check_colour(r.colour, where);
  }
  for (std::size_t i = 0; i < s.markers.size(); ++i) {
    const std::string where = fmt::format("marker {} '{}'", i, s.markers[i].label);
    check_point(s.markers[i].point, where);
    check_colour(s.markers[i].colour, where);
  }
  for (std::size_t i = 0; i < s.frames.size(); ++i) {
    const auto& f = s.frames[i];
    const std::string where = fmt::format("frame {} '{}'", i, f.label);
    check_point(f.origin, where + " origin");
    if (!f.axes.allFinite()) throw InvalidInput(fmt::format("draw_scene: {} axes are not finite", where));
    for (int k = 0; k < 3; ++k)
      if (!(f.axes.col(k).norm() > 1e-9))
        throw InvalidInput(fmt::format("draw_scene: {} axis {} has zero length", where, "xyz"[k]));
    if (!(f.length > 0 && std::isfinite(f.length)))
      throw InvalidInput(fmt::format("draw_scene: {} has arrow length {} mm, expected > 0", where, f.length));
  }
}

Vec3 tip(const SceneFrame& f, int k) { return f.origin + f.length * f.axes.col(k).normalized(); }

// The cubic box of the scene: centre and half side, mm.
struct Box {
  Vec3 c = Vec3::Zero();
  double h = 100;
};

Box bounds(const Scene& s) {
  Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
  auto add = [&](const Vec3& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  for (const auto& l : s.lines)
    for (const auto& p : l.points) add(p);
  for (const auto& r : s.rails) add(r.from), add(r.to), add(r.slider);
  for (const auto& m : s.markers) add(m.point);
  for (const auto& f : s.frames) {
    add(f.origin);
    for (int k = 0; k < 3; ++k) add(tip(f, k));
  }
  Box b;
  if (!(lo.x() <= hi.x())) return b;  // empty scene
  b.c = 0.5 * (lo + hi);
  const double half = 0.5 * (hi - lo).maxCoeff();
  // a single point: a box of 10 % of its distance from the origin, at least 50 mm
  b.h = half > 1e-9 ? 1.08 * half : std::max(50.0, 0.1 * b.c.norm());
  return b;
}

// A tick step of 1, 2 or 5 times a power of ten giving about three intervals over `span`.
double nice_step(double span) {
  const double raw = span / 3.0, p = std::pow(10.0, std::floor(std::log10(raw)));
  const double m = raw / p;
  return (m < 1.5 ? 1.0 : m < 3.5 ? 2.0 : m < 7.5 ? 5.0 : 10.0) * p;
}

// ---------------------------------------------------------------- layout

const char* axis_name(int k) { return k == 0 ? "x" : k == 1 ? "y" : "z"; }

// "+x", "-z", ... for a signed base axis; "(a, b, c)" otherwise
std::string signed_axis(const Vec3& v) {
  for (int k = 0; k < 3; ++k)
    if (std::abs(std::abs(v[k]) - 1.0) < 1e-12) return fmt::format("{}{}", v[k] > 0 ? "+" : "-", axis_name(k));
  return fmt::format("({:.2f}, {:.2f}, {:.2f})", v.x(), v.y(), v.z());
}

int axis_index(const Vec3& v) {
  int k = 0;
  v.cwiseAbs().maxCoeff(&k);
  return k;
}

// The signed base axis nearest to `up`.
Vec3 nearest_axis(const Vec3& up) {
  const int k = axis_index(up);
  Vec3 a = Vec3::Zero();
  a[k] = up[k] > 0 ? 1.0 : -1.0;
  return a;
}

// Words of `text` in lines no wider than `width` px at character height `ch`.
std::vector<std::string> wrap(const std::string& text, double width, double ch) {
  std::vector<std::string> lines;
  std::string line, word;
  auto flush_word = [&] {
    if (word.empty()) return;
    const std::string joined = line.empty() ? word : line + " " + word;
    if (!line.empty() && text_width_px(joined, ch) > width) {
      lines.push_back(line);
      line = word;
    } else {
      line = joined;
    }
    word.clear();
  };
  for (char c : text) {
    if (c == ' ')
      flush_word();
    else
      word += c;
  }
  flush_word();
  if (!line.empty()) lines.push_back(line);
  return lines;
}

// A caption centred at x = cx, top at y; shrunk to fit `width`.
SceneText caption(const std::string& text, double scale, double cx, double y, double width, double ch) {
  SceneText t;
  t.text = text;
  const double w = text_width_px(text, scale * ch);
  if (w > width) scale *= width / w;
  t.scale = scale;
  const double tw = text_width_px(text, scale * ch), th = kTextBoxHeight * scale * ch;
  t.box = {cx - 0.5 * tw, y, cx + 0.5 * tw, y + th};
  return t;
}

// Does the segment a-b cross the rectangle r? (Liang-Barsky clipping)
bool crosses(const Vector2d& a, const Vector2d& b, const SceneRect& r) {
  double t0 = 0, t1 = 1;
  const Vector2d d = b - a;
  const std::array<double, 4> p{-d.x(), d.x(), -d.y(), d.y()};
  const std::array<double, 4> q{a.x() - r.x0, r.x1 - a.x(), a.y() - r.y0, r.y1 - a.y()};
  for (std::size_t i = 0; i < 4; ++i) {
    if (std::abs(p[i]) < 1e-12) {
      if (q[i] < 0) return false;
    } else {
      const double t = q[i] / p[i];
      if (p[i] < 0)
        t0 = std::max(t0, t);
      else
        t1 = std::min(t1, t);
      if (t0 > t1) return false;
    }
  }
  return true;
}

struct LabelRequest {
  Vector2d anchor;
  std::string text;
  double scale;
  double clearance;  // px from the anchor to keep free (the glyph's half size)
  std::size_t names = 1;  // labels joined into this one
};

// The segments drawn in a view, page px (labels prefer places that cross few of them).
std::vector<std::pair<Vector2d, Vector2d>> view_segments(const Scene& s, const SceneView& v) {
  std::vector<std::pair<Vector2d, Vector2d>> out;
  for (const auto& l : s.lines)
    for (std::size_t k = 1; k < l.points.size(); ++k) out.push_back({v.to_page(l.points[k - 1]), v.to_page(l.points[k])});
  for (const auto& r : s.rails) out.push_back({v.to_page(r.from), v.to_page(r.to)});
  for (const auto& f : s.frames)
    for (int k = 0; k < 3; ++k) out.push_back({v.to_page(f.origin), v.to_page(tip(f, k))});
  return out;
}

void place_labels(SceneLayout& L, int view, std::vector<LabelRequest> req,
                  const std::vector<std::pair<Vector2d, Vector2d>>& segments) {
  const double ch = L.char_px;
  // labels at one place are joined
  std::vector<LabelRequest> merged;
  for (auto& r : req) {
    if (r.text.empty()) continue;
    auto near = std::find_if(merged.begin(), merged.end(), [&](const LabelRequest& m) {
      return (m.anchor - r.anchor).norm() < 0.5 * ch && std::abs(m.scale - r.scale) < 1e-9;
    });
    if (near == merged.end()) {
      merged.push_back(r);
    } else if ((", " + near->text + ", ").find(", " + r.text + ", ") == std::string::npos) {
      near->text += ", " + r.text;
      near->clearance = std::max(near->clearance, r.clearance);
      near->names += r.names;
    }
  }
  const SceneRect& vb = L.views[static_cast<std::size_t>(view)].box;
  const SceneRect inner{vb.x0 + 2, vb.y0 + 2, vb.x1 - 2, vb.y1 - 2};
  // candidate places at distance d from the anchor: right (centred, higher, lower), left
  // (likewise), above and below (five horizontal shifts each); fx, fy place the box's centre
  // relative to the anchor in units of (d + w/2, d + h/2) and of (w, h)
  struct Place {
    double sx, sy;  // side: -1, 0, 1 (which side of the anchor)
    double ox, oy;  // shift along the side, box sizes
  };
  constexpr std::array<Place, 18> places{{{1, 0, 0, 0},     {-1, 0, 0, 0},     {1, 0, 0, -0.6},  {1, 0, 0, 0.6},
                                          {-1, 0, 0, -0.6}, {-1, 0, 0, 0.6},   {0, -1, 0.5, 0},  {0, 1, 0.5, 0},
                                          {0, -1, 0, 0},    {0, 1, 0, 0},      {0, -1, -0.5, 0}, {0, 1, -0.5, 0},
                                          {0, -1, 0.25, 0}, {0, 1, 0.25, 0},   {0, -1, -0.25, 0}, {0, 1, -0.25, 0},
                                          {1, -1, 0, 0},    {-1, 1, 0, 0}}};
  constexpr int kRings = 14;
  for (const auto& r : merged) {
    double best = INFINITY;
    SceneRect best_box;
    int best_ring = 0;
    double scale = r.scale;
    // at the label's size, then smaller
    for (int attempt = 0; attempt < 2 && !std::isfinite(best); ++attempt, scale *= 0.8) {
      const double w = text_width_px(r.text, scale * ch), h = kTextBoxHeight * scale * ch;
      for (int ring = 0; ring < kRings; ++ring) {
        const double d = r.clearance + 0.2 * ch + ring * 0.9 * ch;
        if (ring * 0.8 > best) break;  // no farther place can score better
        for (std::size_t k = 0; k < places.size(); ++k) {
          const auto& pl = places[k];
          // centre: beyond d on the side(s) given, shifted along the side
          const double cx = r.anchor.x() + pl.sx * (d + 0.5 * w) + (pl.sx == 0 ? pl.ox * w : 0.0);
          const double cy = r.anchor.y() + pl.sy * (d + 0.5 * h) + (pl.sy == 0 ? pl.oy * h : 0.0);
          const SceneRect b{cx - 0.5 * w, cy - 0.5 * h, cx + 0.5 * w, cy + 0.5 * h};
          if (!inner.contains(b)) continue;
          bool free = !L.triads[static_cast<std::size_t>(view)].overlaps(b);
          for (std::size_t o = 0; free && o < L.labels.size(); ++o)
            if (L.labels[o].box.overlaps(b)) free = false;
          for (std::size_t g = 0; free && g < L.glyphs.size(); ++g)
            if (L.glyph_view[g] == view && L.glyphs[g].overlaps(b)) free = false;
          if (!free) continue;
          int n_cross = 0;
          for (const auto& [a, e] : segments) n_cross += crosses(a, e, b) ? 1 : 0;
          const double score = n_cross + 0.8 * ring + 0.01 * static_cast<double>(k) + 3.0 * attempt;
          if (score < best) best = score, best_box = b, best_ring = ring;
        }
      }
      if (std::isfinite(best)) break;
    }
    if (!std::isfinite(best)) {
      L.labels_left_out += r.names;
      continue;
    }
    SceneText t;
    t.text = r.text;
    t.box = best_box;
    t.scale = scale;
    t.view = view;
    t.anchor = r.anchor;
    t.leader = best_ring > 0;
    L.labels.push_back(std::move(t));
  }
}

}  // namespace

Vector2d SceneView::to_page(const Vec3& p) const {
  const Vec3 d = p - centre;
  return {0.5 * (box.x0 + box.x1) + px_per_mm * right.dot(d), 0.5 * (box.y0 + box.y1) - px_per_mm * up.dot(d)};
}

double text_width_px(const std::string& text, double char_px) {
  // advance widths of DejaVu Sans (pngcairo's sans), units of 1/2048 em, ASCII 32..126
  static constexpr std::array<int, 95> kAdvance{
      651,  821,  942,  1716, 1303, 1946, 1597, 563,  799,  799,  1024, 1716, 651,  739,  651,  690,  1303, 1303, 1303,
      1303, 1303, 1303, 1303, 1303, 1303, 1303, 690,  690,  1716, 1716, 1716, 1087, 2048, 1401, 1405, 1430, 1577, 1294,
      1178, 1587, 1540, 604,  604,  1343, 1141, 1767, 1532, 1612, 1235, 1612, 1423, 1300, 1251, 1499, 1401, 2025, 1403,
      1251, 1403, 799,  690,  799,  1716, 1024, 1024, 1255, 1300, 1126, 1300, 1260, 721,  1300, 1298, 569,  569,  1186,
      569,  1995, 1298, 1253, 1300, 1300, 842,  1067, 803,  1298, 1212, 1675, 1212, 1212, 1075, 1303, 690,  1303, 1716};
  // one em is 1.355 character heights (measured: 20 digits and a space, 265 px at 15 px); 2 % margin
  constexpr double kEmPerUnit = 1.02 * 1.355 / 2048.0;
  double units = 0;
  for (char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c >= 32 && c < 127)
      units += kAdvance[c - 32];
    else if (c >= 0xC0 || c < 0x80)  // the lead byte of a multi-byte UTF-8 character (or a control)
      units += 2048;
  }
  return units * kEmPerUnit * char_px;
}

// long-function: the page layout in the order its decisions depend on each other (captions, view
// directions, panel boxes, obstacles, label placement); left whole in issue 15.
SceneLayout layout_scene(const Scene& s, int width_px, int height_px) {
  validate(s, width_px, height_px);
  SceneLayout L;
  L.width_px = width_px;
  L.height_px = height_px;
  const double W = width_px, H = height_px, ch = (W + H) / 100.0;
  L.char_px = ch;

  // captions: the title, then the notes wrapped to the page width
  const double text_w = 0.96 * W;
  double y = 0.3 * ch;
  if (!s.title.empty()) {
    L.captions.push_back(caption(s.title, kTitleScale, 0.5 * W, y, text_w, ch));
    y = L.captions.back().box.y1;
  }
  std::size_t n_lines = 0;
  for (const auto& note : s.notes)
    for (const auto& line : wrap(note, text_w, kNoteScale * ch)) {
      if (n_lines++ >= kMaxNoteLines) break;
      L.captions.push_back(caption(line, kNoteScale, 0.5 * W, y, text_w, ch));
      y = L.captions.back().box.y1;
    }
  const double top = y + 0.4 * ch, mid = top + 0.5 * (H - top);

  // the views' directions from the machine's up
  const Vec3 a = nearest_axis(s.up);
  L.up_axis = a;
  const Vec3 h = axis_index(a) == 0 ? Vec3::UnitY() : Vec3::UnitX();
  const Vec3 v_top = a.cross(h);
  const Box box = bounds(s);
  auto axes_text = [](const Vec3& r, const Vec3& u) {
    return fmt::format("{}-{}", axis_name(axis_index(r)), axis_name(axis_index(u)));
  };
  // the three orthographic panels; one box side for all three (equal scales)
  const double c1 = 0.37 * W, c2 = 0.72 * W;
  const std::array<SceneRect, 3> panels{SceneRect{0, top, c1, mid}, SceneRect{0, mid, c1, H}, SceneRect{c1, mid, c2, H}};
  const double t = kTickScale * ch;
  const double left = 6.6 * t, right_m = 1.6 * t, top_m = 2.0 * kViewTitleScale * ch, bottom = 4.0 * t;
  double side = INFINITY;
  for (const auto& p : panels) side = std::min({side, p.width() - left - right_m, p.height() - top_m - bottom});
  side = std::max(side, 10.0);
  auto ortho = [&](SceneView& v, const char* name, const Vec3& right, const Vec3& up, const SceneRect& panel) {
    v.name = name;
    v.right = right;
    v.up = up;
    v.toward_viewer = right.cross(up);
    v.title = fmt::format("{} ({}), seen from {}", name, axes_text(right, up), signed_axis(v.toward_viewer));
    const double aw = panel.width() - left - right_m, ah = panel.height() - top_m - bottom;
    const double x0 = panel.x0 + left + 0.5 * (aw - side), y0 = panel.y0 + top_m + 0.5 * (ah - side);
    v.box = {x0, y0, x0 + side, y0 + side};
    v.centre = box.c;
    v.px_per_mm = side / (2 * box.h);
  };
  ortho(L.views[0], "top", h, v_top, panels[0]);
  ortho(L.views[2], "front", h, a, panels[1]);
  ortho(L.views[3], "side", v_top, a, panels[2]);
  {
    SceneView& v = L.views[1];
    v.name = "isometric";
    const Vec3 d = (h.cross(a) + h + a).normalized();
    v.toward_viewer = d;
    v.right = a.cross(d).normalized();
    v.up = d.cross(v.right);
    v.title = fmt::format("isometric, seen from {}{} {}{} {}{}", d.x() > 0 ? "+" : "-", "x", d.y() > 0 ? "+" : "-", "y",
                          d.z() > 0 ? "+" : "-", "z");
    v.box = {c1 + 0.5 * ch, top + 2.0 * kViewTitleScale * ch, W - 0.5 * ch, mid - 0.5 * ch};
    v.centre = box.c;
    double umax = 0, vmax = 0;
    for (int k = 0; k < 8; ++k) {
      const Vec3 corner(k & 1 ? box.h : -box.h, k & 2 ? box.h : -box.h, k & 4 ? box.h : -box.h);
      umax = std::max(umax, std::abs(v.right.dot(corner)));
      vmax = std::max(vmax, std::abs(v.up.dot(corner)));
    }
    v.px_per_mm = 0.97 * std::min(v.box.width() / (2 * umax), v.box.height() / (2 * vmax));
  }
  L.legend = {c2 + 0.01 * W, mid + 0.5 * ch, W - 0.01 * W, H - 0.5 * ch};

  // obstacles: the glyphs, and the axis triads in the corners
  for (int vi = 0; vi < 4; ++vi) {
    const SceneView& v = L.views[static_cast<std::size_t>(vi)];
    const double gs = (vi == 1 ? kIsoGlyphScale : kOrthoGlyphScale) * ch;
    for (const auto& m : s.markers) {
      const Vector2d p = v.to_page(m.point);
      const double half = 0.5 * gs * glyph_scale(m);
      L.glyphs.push_back({p.x() - half, p.y() - half, p.x() + half, p.y() + half});
      L.glyph_view.push_back(vi);
    }
    // the axis triad: 3.2 characters square in the corner of the box with the fewest glyphs and
    // lines in it (ties: the corner its arrows point away from, then the others)
    const double tri = 3.2 * ch;
    const bool at_left = vi == 1 || v.right.dot(Vec3::Ones()) > 0;  // iso: bottom left
    const bool at_bottom = vi == 1 || v.up.dot(Vec3::Ones()) > 0;
    const auto segments = view_segments(s, v);
    double best = INFINITY;
    for (int c = 0; c < 4; ++c) {
      const bool to_left = (c & 1) ? !at_left : at_left, to_bottom = (c & 2) ? !at_bottom : at_bottom;
      const double x0 = to_left ? v.box.x0 : v.box.x1 - tri, y0 = to_bottom ? v.box.y1 - tri : v.box.y0;
      const SceneRect r{x0, y0, x0 + tri, y0 + tri};
      double score = 0.01 * c;
      for (std::size_t g = 0; g < L.glyphs.size(); ++g)
        if (L.glyph_view[g] == vi && L.glyphs[g].overlaps(r)) score += 3;
      for (const auto& [p0, p1] : segments) score += crosses(p0, p1, r) ? 1 : 0;
      if (score < best) best = score, L.triads[static_cast<std::size_t>(vi)] = r;
    }
  }

  // labels: frames in every view, joints in the isometric view
  for (int vi = 0; vi < 4; ++vi) {
    const SceneView& v = L.views[static_cast<std::size_t>(vi)];
    std::vector<LabelRequest> req;
    for (const auto& f : s.frames) req.push_back({v.to_page(f.origin), f.label, kFrameLabelScale, 0.3 * ch});
    if (vi == 1 && s.markers.size() <= kSceneMaxLabelledMarkers)
      for (const auto& m : s.markers)
        req.push_back({v.to_page(m.point), m.label, kJointLabelScale, 0.5 * kIsoGlyphScale * ch * glyph_scale(m)});
    place_labels(L, vi, std::move(req), view_segments(s, v));
  }
  return L;
}

namespace {

// One stream, device by extension, pkm's colour map 0 plus the frame colours.
std::unique_ptr<plstream> open(const std::string& file, int w, int h) {
  const auto dot = file.rfind('.');
  const std::string ext = dot == std::string::npos ? "" : file.substr(dot + 1);
  const char* dev = ext == "png" ? "pngcairo" : ext == "svg" ? "svg" : nullptr;
  if (!dev) throw InvalidInput(fmt::format("draw_scene: {}: use a .png or .svg file name", file));
  detail::check_writable(file);
  auto pls = std::make_unique<plstream>();
  pls->sdev(dev);
  pls->sfnam(file.c_str());
  pls->spage(0, 0, w, h, 0, 0);
  pls->scmap0(kR.data(), kG.data(), kB.data(), static_cast<PLINT>(kR.size()));
  pls->setopt("verbose", "0");
  pls->init();
  return pls;
}

// Drawing in page pixels (y down) over the whole page.
void page_window(plstream& pls, const SceneLayout& L) {
  pls.vpor(0, 1, 0, 1);
  pls.wind(0, L.width_px, L.height_px, 0);
}

void seg(plstream& pls, const Vector2d& a, const Vector2d& b) {
  std::array<PLFLT, 2> x{a.x(), b.x()}, y{a.y(), b.y()};
  pls.line(2, x.data(), y.data());
}

void text_at(plstream& pls, const SceneText& t, double ch) {
  pls.schr(0, t.scale);
  // left-justified at the box's left edge, vertically centred (PLplot's reference point)
  pls.ptex(t.box.x0 + 0.05 * ch * t.scale, 0.5 * (t.box.y0 + t.box.y1), 1, 0, 0.0, esc(t.text).c_str());
}

void arrow(plstream& pls, const Vector2d& from, const Vector2d& to, double head_len, double head_w) {
  seg(pls, from, to);
  const Vector2d d = to - from;
  const double len = d.norm();
  if (len < 1e-9) return;
  const Vector2d u = d / len, n(-u.y(), u.x());
  seg(pls, to, to - head_len * u + head_w * n);
  seg(pls, to, to - head_len * u - head_w * n);
}

// long-function: draws one view in PLplot's state order (window, fills, rails, lines, arrows,
// glyphs, labels, triad); the stream's state runs through every step.
void draw_view(plstream& pls, const Scene& s, const SceneLayout& L, int vi) {
  const SceneView& v = L.views[static_cast<std::size_t>(vi)];
  const double ch = L.char_px, W = L.width_px, H = L.height_px;
  const Box box = bounds(s);
  if (vi != 1) {
    // the axes box in world coordinates: a reversed window for an axis drawn negative
    pls.vpor(v.box.x0 / W, v.box.x1 / W, 1 - v.box.y1 / H, 1 - v.box.y0 / H);
    const int a = axis_index(v.right), b = axis_index(v.up);
    const double sa = v.right[a], sb = v.up[b];
    pls.wind(box.c[a] - sa * box.h, box.c[a] + sa * box.h, box.c[b] - sb * box.h, box.c[b] + sb * box.h);
    pls.schr(0, kTickScale);
    pls.col0(kGridGrey);
    pls.width(1);
    pls.box("g", 0, 0, "g", 0, 0);
    pls.col0(1);
    const double step = nice_step(2 * box.h);
    pls.box("bcnst", step, 0, "bcnstv", step, 0);
    pls.lab(fmt::format("{} (mm)", axis_name(a)).c_str(), fmt::format("{} (mm)", axis_name(b)).c_str(), "");
  }
  page_window(pls, L);
  pls.col0(1);
  pls.schr(0, kViewTitleScale);
  pls.ptex(0.5 * (v.box.x0 + v.box.x1), v.box.y0 - 0.9 * kViewTitleScale * ch, 1, 0, 0.5, v.title.c_str());
  if (vi == 1) {  // the isometric view's cube, thin grey
    pls.col0(10);
    pls.width(1);
    for (int k = 0; k < 8; ++k)
      for (int bit : {1, 2, 4}) {
        if (k & bit) continue;
        auto corner = [&](int c) {
          return Vec3(box.c.x() + (c & 1 ? box.h : -box.h), box.c.y() + (c & 2 ? box.h : -box.h),
                      box.c.z() + (c & 4 ? box.h : -box.h));
        };
        seg(pls, v.to_page(corner(k)), v.to_page(corner(k | bit)));
      }
  }
  // translucent fills first, then rails, lines, arrows and glyphs
  for (const auto& l : s.lines) {
    if (!l.fill || l.points.size() < 3) continue;
    std::vector<PLFLT> x, y;
    for (const auto& p : l.points) {
      const Vector2d q = v.to_page(p);
      x.push_back(q.x()), y.push_back(q.y());
    }
    const auto c = static_cast<std::size_t>(l.colour);
    pls.scol0a(kFill, kR[c], kG[c], kB[c], 0.18);
    pls.col0(kFill);
    pls.fill(static_cast<PLINT>(x.size()), x.data(), y.data());
  }
  for (const auto& r : s.rails) {
    const Vector2d a = v.to_page(r.from), b = v.to_page(r.to);
    pls.col0(10);
    pls.width(9);
    seg(pls, a, b);
    pls.col0(r.colour);
    pls.width(1.5);
    seg(pls, a, b);
    // end stops across the rail
    const Vector2d d = b - a;
    if (d.norm() > 1e-6) {
      const Vector2d n = Vector2d(-d.y(), d.x()).normalized() * 0.35 * ch;
      seg(pls, a - n, a + n);
      seg(pls, b - n, b + n);
    }
  }
  for (const auto& l : s.lines) {
    if (l.points.size() < 2) continue;
    std::vector<PLFLT> x, y;
    for (const auto& p : l.points) {
      const Vector2d q = v.to_page(p);
      x.push_back(q.x()), y.push_back(q.y());
    }
    pls.col0(l.colour);
    pls.width(l.width);
    pls.line(static_cast<PLINT>(x.size()), x.data(), y.data());
  }
  const std::array<int, 3> col{kRed, kGreen, kBlue};
  pls.width(2.5);
  for (const auto& f : s.frames)
    for (int k = 0; k < 3; ++k) {
      const Vector2d o = v.to_page(f.origin), t = v.to_page(tip(f, k));
      if ((t - o).norm() < 1e-3 * f.length * v.px_per_mm) continue;  // along the view direction
      pls.col0(col[static_cast<std::size_t>(k)]);
      arrow(pls, o, t, 0.2 * f.length * v.px_per_mm, 0.07 * f.length * v.px_per_mm);
    }
  pls.width(1);
  const double gs = vi == 1 ? kIsoGlyphScale : kOrthoGlyphScale;
  for (const auto& m : s.markers) {
    pls.col0(m.colour);
    pls.schr(0, gs * glyph_scale(m));
    const Vector2d p = v.to_page(m.point);
    PLFLT x = p.x(), y = p.y();
    pls.string(1, &x, &y, glyph(m.symbol).text);
  }
  // the axis triad in its corner (the obstacle layout_scene reserved), centred in it
  {
    const SceneRect& tri = L.triads[static_cast<std::size_t>(vi)];
    const double len = 1.7 * ch;
    std::array<Vector2d, 3> d;
    Vector2d lo(0, 0), hi(0, 0);
    for (int k = 0; k < 3; ++k) {
      Vec3 e = Vec3::Zero();
      e[k] = 1;
      d[static_cast<std::size_t>(k)] = Vector2d(v.right.dot(e), -v.up.dot(e));
      const Vector2d t = (len + 0.45 * ch) * d[static_cast<std::size_t>(k)];
      lo = lo.cwiseMin(t), hi = hi.cwiseMax(t);
    }
    const Vector2d o = Vector2d(0.5 * (tri.x0 + tri.x1), 0.5 * (tri.y0 + tri.y1)) - 0.5 * (lo + hi);
    pls.width(1.5);
    pls.schr(0, 0.6);
    for (std::size_t k = 0; k < 3; ++k) {
      if (d[k].norm() < 1e-6) continue;  // along the view direction
      pls.col0(col[k]);
      const Vector2d t = o + len * d[k];
      arrow(pls, o, t, 0.35 * ch, 0.15 * ch);
      pls.col0(1);
      const Vector2d at = t + 0.45 * ch * d[k].normalized();
      pls.ptex(at.x(), at.y(), 1, 0, 0.5, axis_name(static_cast<int>(k)));
    }
  }
}

void draw_legend(plstream& pls, const Scene& s, const SceneLayout& L) {
  std::vector<std::string> text;
  std::vector<PLINT> opt, colours, styles;
  std::vector<PLFLT> widths;
  std::vector<const char*> symbols;
  auto line_entry = [&](const std::string& t, int colour, double width) {
    text.push_back(t);
    opt.push_back(PL_LEGEND_LINE);
    colours.push_back(colour);
    styles.push_back(1);
    widths.push_back(width);
    symbols.push_back("");
  };
  for (const auto& l : s.lines) {
    if (l.label.empty() || std::find(text.begin(), text.end(), esc(l.label)) != text.end()) continue;
    line_entry(esc(l.label), l.colour, std::max(2.0, l.width));
  }
  if (!s.rails.empty()) line_entry("rail: slider travel", 10, 9);
  for (const auto& g : kGlyphs) {
    const bool used = std::any_of(s.markers.begin(), s.markers.end(),
                                  [&](const SceneMarker& m) { return &glyph(m.symbol) == &g; });
    if (!used) continue;
    text.emplace_back(g.name);
    opt.push_back(PL_LEGEND_SYMBOL);
    colours.push_back(1);
    styles.push_back(1);
    widths.push_back(1);
    symbols.push_back(g.text);
  }
  if (!s.frames.empty())
    for (const char* axis : {"frame x", "frame y", "frame z"})
      line_entry(axis, axis[6] == 'x' ? kRed : axis[6] == 'y' ? kGreen : kBlue, 2.5);
  for (const auto& t : s.legend_notes) {
    text.push_back(esc(t));
    opt.push_back(PL_LEGEND_NONE);
    colours.push_back(1);
    styles.push_back(1);
    widths.push_back(1);
    symbols.push_back("");
  }
  if (text.empty()) return;
  const auto n = static_cast<PLINT>(text.size());
  // the text scale so that the legend fits its region: rows of 1.5 character heights (measured),
  // text of 0.8 (text_scale below), one row of margins
  double widest = 0;
  for (const auto& t : text) widest = std::max(widest, text_width_px(t, 0.8 * L.char_px));
  const double rows_h = 1.5 * (static_cast<double>(n) + 1.0) * L.char_px;
  double scale = std::min({0.75, 0.92 * L.legend.height() / rows_h, 0.88 * L.legend.width() / (widest + 4 * L.char_px)});
  scale = std::max(scale, 0.3);
  std::vector<const char*> ctext;
  for (const auto& t : text) ctext.push_back(t.c_str());
  std::vector<PLINT> sym_colours(text.size(), 1), sym_numbers(text.size(), 1), text_colours(text.size(), 1);
  std::vector<PLFLT> sym_scales(text.size(), 1.6 * scale);
  const double W = L.width_px, H = L.height_px;
  pls.vpor(L.legend.x0 / W, L.legend.x1 / W, 1 - L.legend.y1 / H, 1 - L.legend.y0 / H);
  pls.wind(0, 1, 0, 1);
  PLFLT w = 0, h = 0;
  // pllegend scales its text by text_scale from the default height, its rows from the current one
  pls.schr(0, scale);
  pls.legend(&w, &h, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX, PL_POSITION_TOP | PL_POSITION_LEFT | PL_POSITION_INSIDE,
             0.0, 0.0, 0.08, 0, 1, 1, 0, 0, n, opt.data(), 0.8, 0.8 * scale, 1.5, 0.0, text_colours.data(), ctext.data(),
             nullptr, nullptr, nullptr, nullptr, colours.data(), styles.data(), widths.data(), sym_colours.data(),
             sym_scales.data(), sym_numbers.data(), symbols.data());
}

}  // namespace

void draw_scene(const std::string& png_path, const Scene& scene, int width_px, int height_px) {
  const SceneLayout L = layout_scene(scene, width_px, height_px);
  std::lock_guard<std::mutex> lock(scene_mutex);
  auto pls = open(png_path, width_px, height_px);
  pls->adv(0);
  page_window(*pls, L);
  pls->col0(1);
  for (const auto& c : L.captions) {
    pls->schr(0, c.scale);
    pls->ptex(0.5 * (c.box.x0 + c.box.x1), 0.5 * (c.box.y0 + c.box.y1), 1, 0, 0.5, esc(c.text).c_str());
  }
  for (int vi = 0; vi < 4; ++vi) draw_view(*pls, scene, L, vi);
  page_window(*pls, L);
  for (const auto& t : L.labels) {
    if (t.leader) {
      // from the anchor to the nearest point of the box
      const Vector2d p(std::clamp(t.anchor.x(), t.box.x0, t.box.x1), std::clamp(t.anchor.y(), t.box.y0, t.box.y1));
      pls->col0(kBaseColour);
      pls->width(0.8);
      seg(*pls, t.anchor, p);
    }
    pls->col0(1);
    text_at(*pls, t, L.char_px);
  }
  draw_legend(*pls, scene, L);
}

}  // namespace pkm::plot
