// draw_scene: a tripod (three limbs from base points to a triangular platform) as PNG and SVG;
// layout_scene: the views follow the scene's up, labels and captions stay inside and apart.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>

#include "pkm/core/error.hpp"
#include "pkm/plot/scene.hpp"

namespace fs = std::filesystem;
using pkm::Mat3;
using pkm::Vec3;
using namespace pkm::plot;

namespace {

fs::path temp_dir() {
  const auto d = fs::temp_directory_path() / "pkm_test_scene";
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

// PLplot's svg driver writes each character as "&#xHH;": turn those back into ASCII.
std::string svg_text(const std::string& svg) {
  std::string out;
  for (std::size_t i = 0; i < svg.size(); ++i) {
    if (svg.compare(i, 3, "&#x") == 0) {
      const auto end = svg.find(';', i);
      const unsigned long code = std::stoul(svg.substr(i + 3, end - i - 3), nullptr, 16);
      out += code < 128 ? static_cast<char>(code) : '?';
      i = end;
    } else {
      out += svg[i];
    }
  }
  return out;
}

std::uint32_t be32(const std::string& s, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(s[at + i]);
  return v;
}

// A 3-RPS-like tripod: base radius 200 mm, platform radius 80 mm at z = 400 mm.
Scene tripod() {
  Scene s;
  s.title = "tripod test scene";
  s.notes = {"pose: z = 400 mm, no tilt", "limb colours 2, 3, 4"};
  ScenePolyline platform{{}, 1, 2.5, "platform"};
  for (int i = 0; i < 3; ++i) {
    const double a = 2.0 * M_PI * i / 3.0;
    const Vec3 base(200 * std::cos(a), 200 * std::sin(a), 0), top(80 * std::cos(a), 80 * std::sin(a), 400);
    s.lines.push_back({{base, 0.5 * (base + top), top}, 2 + i, 3, "limb " + std::to_string(i + 1)});
    s.markers.push_back({base, "R", 2 + i, "A" + std::to_string(i + 1)});
    s.markers.push_back({0.5 * (base + top), "P", 2 + i, "P" + std::to_string(i + 1)});
    s.markers.push_back({top, "S", 2 + i, "B" + std::to_string(i + 1)});
    platform.points.push_back(top);
  }
  platform.points.push_back(platform.points.front());
  s.lines.push_back(platform);
  s.markers.push_back({Vec3(0, 0, 450), "tool", 1, "TCP"});
  s.frames.push_back({Vec3::Zero(), Mat3::Identity(), 100, "base"});
  s.frames.push_back({Vec3(0, 0, 400), Eigen::AngleAxisd(0.3, Vec3::UnitX()).toRotationMatrix(), 60, "platform"});
  return s;
}

}  // namespace

TEST(Scene, WritesPngOfRequestedSize) {
  const auto png = temp_dir() / "tripod.png";
  fs::remove(png);
  draw_scene(png.string(), tripod(), 1200, 900);
  const std::string bytes = slurp(png);
  ASSERT_GT(bytes.size(), 24u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(bytes.substr(12, 4), "IHDR");
  EXPECT_EQ(be32(bytes, 16), 1200u);
  EXPECT_EQ(be32(bytes, 20), 900u);
}

// Not blank: the limbs, glyphs and arrows add pixels on top of the boxes and the title. The
// measured sizes were 202219 vs 96448 bytes (ratio 2.1, default 1600 x 1200); the bound asks
// for 1.5 times the bytes of the empty drawing.
TEST(Scene, ContentMakesThePngLarger) {
  const auto dir = temp_dir();
  Scene empty;
  empty.title = tripod().title;
  draw_scene((dir / "empty.png").string(), empty);
  draw_scene((dir / "full.png").string(), tripod());
  const auto n_empty = fs::file_size(dir / "empty.png"), n_full = fs::file_size(dir / "full.png");
  EXPECT_GT(static_cast<double>(n_full), 1.5 * static_cast<double>(n_empty)) << n_full << " vs " << n_empty;
}

// The SVG keeps text as text: the joint, frame and legend labels must be there, and the joint
// labels must vanish above kSceneMaxLabelledMarkers markers.
TEST(Scene, SvgHoldsTheLabels) {
  const auto svg = temp_dir() / "tripod.svg";
  Scene s = tripod();
  draw_scene(svg.string(), s);
  std::string text = svg_text(slurp(svg));
  for (const char* label : {"A1", "B3", "P2", "TCP", "platform", "limb 2", "base", "front (x-z), seen from -y"})
    EXPECT_NE(text.find(label), std::string::npos) << label;
  for (std::size_t i = 0; i < kSceneMaxLabelledMarkers; ++i) s.markers.push_back({Vec3(0, 0, 10.0 * static_cast<double>(i)), "o", 10, "Q"});
  draw_scene(svg.string(), s);
  text = svg_text(slurp(svg));
  EXPECT_EQ(text.find("A1"), std::string::npos);
  EXPECT_NE(text.find("limb 2"), std::string::npos);
}

TEST(Scene, FlatSceneStillDraws) {
  Scene s;
  s.lines.push_back({{Vec3(0, 0, 0), Vec3(100, 0, 0), Vec3(100, 50, 0)}, 2, 2, "flat"});
  const auto png = temp_dir() / "flat.png";
  draw_scene(png.string(), s, 400, 300);
  EXPECT_EQ(be32(slurp(png), 16), 400u);
}

TEST(Scene, NonFinitePointThrowsAndWritesNothing) {
  const auto png = temp_dir() / "nan.png";
  fs::remove(png);
  Scene s = tripod();
  s.markers[4].point.y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(draw_scene(png.string(), s), pkm::InvalidInput);
  EXPECT_FALSE(fs::exists(png));
  s = tripod();
  s.frames[1].axes(2, 2) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(draw_scene(png.string(), s), pkm::InvalidInput);
  EXPECT_FALSE(fs::exists(png));
}

TEST(Scene, UnwritableFileThrows) {
  const auto png = temp_dir() / "no_such_folder" / "x.png";
  EXPECT_THROW(draw_scene(png.string(), tripod()), std::runtime_error);
  EXPECT_THROW(draw_scene((temp_dir() / "x.pdf").string(), tripod()), pkm::InvalidInput);
}

namespace {

// Every placed label inside its view's box, clear of every other label and of the glyphs and
// the axis triad of its view; every caption inside the page, above the views, apart.
void expect_tidy(const SceneLayout& L, const std::string& what) {
  const SceneRect page{0, 0, static_cast<double>(L.width_px), static_cast<double>(L.height_px)};
  double views_top = INFINITY;
  for (const auto& v : L.views) views_top = std::min(views_top, v.box.y0);
  for (std::size_t i = 0; i < L.captions.size(); ++i) {
    const auto& c = L.captions[i];
    EXPECT_TRUE(page.contains(c.box)) << what << ": caption '" << c.text << "' leaves the page";
    EXPECT_LE(c.box.y1, views_top) << what << ": caption '" << c.text << "' reaches into the views";
    for (std::size_t k = 0; k < i; ++k)
      EXPECT_FALSE(c.box.overlaps(L.captions[k].box)) << what << ": captions '" << c.text << "' and '" << L.captions[k].text << "'";
  }
  for (std::size_t i = 0; i < L.labels.size(); ++i) {
    const auto& a = L.labels[i];
    ASSERT_GE(a.view, 0);
    const auto& v = L.views[static_cast<std::size_t>(a.view)];
    EXPECT_TRUE(v.box.contains(a.box)) << what << ": label '" << a.text << "' leaves the " << v.name << " view";
    EXPECT_FALSE(L.triads[static_cast<std::size_t>(a.view)].overlaps(a.box)) << what << ": label '" << a.text << "' on the axis arrows";
    for (std::size_t k = 0; k < i; ++k)
      EXPECT_FALSE(a.box.overlaps(L.labels[k].box)) << what << ": labels '" << a.text << "' and '" << L.labels[k].text << "' overlap";
    for (std::size_t g = 0; g < L.glyphs.size(); ++g)
      if (L.glyph_view[g] == a.view) {
        EXPECT_FALSE(a.box.overlaps(L.glyphs[g])) << what << ": label '" << a.text << "' on a glyph";
      }
  }
  for (std::size_t i = 0; i < L.views.size(); ++i)
    for (std::size_t k = 0; k < i; ++k)
      EXPECT_FALSE(L.views[i].box.overlaps(L.views[k].box)) << what << ": views " << L.views[i].name << ", " << L.views[k].name;
}

std::size_t count_text(const SceneLayout& L, const std::string& piece) {
  std::size_t n = 0;
  for (const auto& t : L.labels) n += t.text.find(piece) != std::string::npos ? 1 : 0;
  return n;
}

}  // namespace

// The width estimate against pngcairo's text as measured: 20 digits and a space took 265 px at
// a 15 px character height, the lower-case alphabet 295 px, "home: x = 0 mm, y = 0 mm, z =
// 789.898 mm" 456 px. The estimate must not be short (labels would overlap) nor much long
// (2 % margin, plus the table's own rounding: measured within +3 %).
TEST(SceneLayout, TextWidthEstimateMatchesTheFont) {
  const std::pair<const char*, double> measured[] = {{"0123456789 0123456789", 265},
                                                     {"abcdefghijklmnopqrstuvwxyz", 295},
                                                     {"home: x = 0 mm, y = 0 mm, z = 789.898 mm", 456}};
  for (const auto& [text, px] : measured) {
    const double w = text_width_px(text, 15.0);
    EXPECT_GE(w, px) << text;
    EXPECT_LE(w, 1.06 * px) << text;
  }
  EXPECT_NEAR(text_width_px("R1", 30.0), 2 * text_width_px("R1", 15.0), 1e-12);
}

TEST(SceneLayout, TripodLabelsApartAndInside) {
  const auto L = layout_scene(tripod());
  expect_tidy(L, "tripod");
  EXPECT_EQ(L.labels_left_out, 0u);
  // every joint label in the isometric view, the frame labels in every view
  for (const char* label : {"A1", "A2", "A3", "P1", "P2", "P3", "B1", "B2", "B3", "TCP"}) EXPECT_EQ(count_text(L, label), 1u) << label;
  EXPECT_EQ(count_text(L, "platform"), 4u);
}

// 30 labelled markers packed in a 80 mm cube (about 16 px apart in the isometric view): no two
// labels overlap; each is placed (most with a leader line) or counted as left out.
TEST(SceneLayout, CrowdedLabelsArePushedApart) {
  Scene s = tripod();
  const std::size_t n = kSceneMaxLabelledMarkers - s.markers.size();
  for (std::size_t i = 0; i < n; ++i) {
    const double x = 40.0 * static_cast<double>(i % 3), y = 40.0 * static_cast<double>((i / 3) % 3);
    s.markers.push_back({Vec3(x, y, 200 + 40.0 * static_cast<double>(i / 9)), "U", 6, "J" + std::to_string(i)});
  }
  const auto L = layout_scene(s);
  expect_tidy(L, "crowded");
  // labels at one place are joined ("J3, J17"): count the names
  std::size_t placed = 0;
  for (const auto& t : L.labels)
    for (std::size_t at = t.text.find('J'); at != std::string::npos; at = t.text.find('J', at + 1)) ++placed;
  EXPECT_EQ(placed + L.labels_left_out, n);
  EXPECT_GE(placed, n / 2) << L.labels_left_out << " left out";
}

// Captions longer than the page: the title shrinks, the notes wrap; all inside the page.
TEST(SceneLayout, LongCaptionsStayInsideThePage) {
  Scene s = tripod();
  s.title = std::string(150, 'W');
  s.notes = {"a very long note " + std::string(20, 'x') + " that goes on and on with many words, more words and more words, "
             "enough words to need two lines or more at this size of the figure",
             "short"};
  const auto L = layout_scene(s, 800, 600);
  expect_tidy(L, "long captions");
  ASSERT_GE(L.captions.size(), 4u);  // title, the long note in >= 2 lines, "short"
  EXPECT_LT(L.captions[0].scale, 1.3);
}

// Up follows the scene: +z up draws larger z higher on the page (smaller y); -z up (a head
// hanging, gravity +z) draws it lower; the views are named by their axes and seen-from sides.
TEST(SceneLayout, UpFollowsTheScene) {
  Scene s = tripod();
  const Vec3 low(0, 0, 0), high(0, 0, 400);
  auto L = layout_scene(s);
  EXPECT_EQ(L.up_axis, Vec3::UnitZ());
  EXPECT_EQ(L.views[2].title, "front (x-z), seen from -y");
  EXPECT_EQ(L.views[0].title, "top (x-y), seen from +z");
  EXPECT_EQ(L.views[3].title, "side (y-z), seen from +x");
  for (int v : {1, 2, 3}) EXPECT_LT(L.views[static_cast<std::size_t>(v)].to_page(high).y(), L.views[static_cast<std::size_t>(v)].to_page(low).y());
  s.up = Vec3(0.1, 0, -9.81);  // minus a gravity of +z, slightly off the axis
  L = layout_scene(s);
  EXPECT_EQ(L.up_axis, -Vec3::UnitZ());
  EXPECT_EQ(L.views[2].title, "front (x-z), seen from +y");
  EXPECT_EQ(L.views[0].title, "top (x-y), seen from -z");
  for (int v : {1, 2, 3}) EXPECT_GT(L.views[static_cast<std::size_t>(v)].to_page(high).y(), L.views[static_cast<std::size_t>(v)].to_page(low).y());
  // the views stay right-handed: right x up = toward the viewer, in every view
  for (const auto& v : L.views) EXPECT_LT((v.right.cross(v.up) - v.toward_viewer).norm(), 1e-15) << v.name;
  s.up = Vec3(0, 2, 0.5);
  L = layout_scene(s);
  EXPECT_EQ(L.up_axis, Vec3::UnitY());
  EXPECT_EQ(L.views[2].title, "front (x-y), seen from +z");
  s.up = Vec3::Zero();
  EXPECT_THROW(layout_scene(s), pkm::InvalidInput);
}

// The orthographic views share one scale and show the scene's cube with its margin.
TEST(SceneLayout, OrthographicViewsShareOneScale) {
  const auto L = layout_scene(tripod());
  EXPECT_DOUBLE_EQ(L.views[0].px_per_mm, L.views[2].px_per_mm);
  EXPECT_DOUBLE_EQ(L.views[2].px_per_mm, L.views[3].px_per_mm);
  const auto& front = L.views[2];
  for (const auto& p : {Vec3(200, 0, 0), Vec3(0, 0, 450), Vec3(-100, 173.2, 0)}) {
    const auto q = front.to_page(p);
    EXPECT_GT(q.x(), front.box.x0);
    EXPECT_LT(q.x(), front.box.x1);
    EXPECT_GT(q.y(), front.box.y0);
    EXPECT_LT(q.y(), front.box.y1);
  }
}

TEST(Scene, RailsDrawAndValidate) {
  Scene s = tripod();
  s.rails.push_back({Vec3(200, 0, -50), Vec3(200, 0, 300), Vec3(200, 0, 0), 2});
  const auto png = temp_dir() / "rails.png";
  draw_scene(png.string(), s, 800, 600);
  EXPECT_EQ(be32(slurp(png), 16), 800u);
  s.rails.back().slider.x() = std::numeric_limits<double>::quiet_NaN();
  fs::remove(png);
  EXPECT_THROW(draw_scene(png.string(), s), pkm::InvalidInput);
  EXPECT_FALSE(fs::exists(png));
  s.rails.back().slider.x() = 0;
  s.rails.back().colour = 13;
  EXPECT_THROW(draw_scene(png.string(), s), pkm::InvalidInput);
}
