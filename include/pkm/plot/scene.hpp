#pragma once
/// \file A machine drawing from plain arrays: polylines (limbs, links, base and platform
/// outlines), rails of sliding joints, joint markers and coordinate frames in one figure of four
/// panels (the top, front and side orthographic views and an isometric view). Knows nothing of
/// machines: the caller turns a model and a pose into these arrays (plot/machine_scene.hpp does
/// it for a mechanism::Machine). PLplot stays private to src/plot/.
///
/// The figure is laid out first (layout_scene(): views, captions and label boxes in pixels), then
/// drawn from that layout (draw_scene()), so that what a test checks of the layout is what is
/// drawn.
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "pkm/spatial/types.hpp"

namespace pkm::plot {

/// Colour indices shared by lines and markers (pkm's colour map 0): 1 black, 2 blue, 3 orange,
/// 4 green, 5 red, 6 purple, 7 brown, 8 pink, 9 cyan, 10 light grey, 11 dark grey (the base),
/// 12 gold (the platform). Range 1..12.
inline constexpr int kSceneColours = 12;
inline constexpr int kBaseColour = 11;      ///< the fixed base: dark grey
inline constexpr int kPlatformColour = 12;  ///< the moving platform: gold

/// A polyline (a limb, a link, a platform outline), points in mm in the base frame.
struct ScenePolyline {
  std::vector<Vec3> points;  ///< mm, base frame; >= 1 point
  int colour = 1;            ///< colour index 1..12 (see kSceneColours)
  double width = 2;          ///< line width (PLplot width units, ~px at 1600 x 1200), > 0
  std::string label;         ///< legend entry (empty: none); one entry per distinct label
  bool fill = false;         ///< a closed outline: also filled, translucent, in its colour
};

/// The guide of a sliding joint (a P joint, or the slide of a C joint): the segment `from` ->
/// `to` is the locus of the slider over the joint's travel (everything else fixed), `slider` the
/// slider's place now (on the segment). Drawn as a wide pale band with a thin centre line in
/// `colour`, the slider as an open square around `slider`.
struct SceneRail {
  Vec3 from = Vec3::Zero(), to = Vec3::Zero();  ///< mm, base frame; the travel's two ends
  Vec3 slider = Vec3::Zero();                   ///< mm, base frame
  int colour = 1;                               ///< 1..12
};

/// A joint or point of interest. `symbol` picks the glyph: "R" revolute (filled circle),
/// "P" prismatic slider (open square, drawn around the point it carries), "U" universal (filled
/// diamond), "S" spherical (circled dot), "C" cylindrical (filled triangle), "o" plain point
/// (open circle), "tool" tool centre point (circled plus); any other text: an asterisk. The
/// legend lists the types present.
struct SceneMarker {
  Vec3 point;          ///< mm, base frame
  std::string symbol;  ///< joint type, see above
  int colour = 1;      ///< colour index 1..12
  std::string label;   ///< small text next to the glyph (isometric view only, see draw_scene)
};

/// A coordinate frame drawn as three arrows: the columns x, y, z of `axes` (normalised) in
/// red, green, blue, each `length` mm long.
struct SceneFrame {
  Vec3 origin;          ///< mm, base frame
  Mat3 axes;            ///< columns: the frame's unit axes expressed in the base frame
  double length = 50;   ///< arrow length, mm, > 0
  std::string label;    ///< printed at the origin in every view
};

struct Scene {
  std::string title;
  std::vector<ScenePolyline> lines;
  std::vector<SceneRail> rails;
  std::vector<SceneMarker> markers;
  std::vector<SceneFrame> frames;
  std::vector<std::string> notes;  ///< text lines printed under the title (wrapped; at most 6 lines shown)
  std::vector<std::string> legend_notes;  ///< text-only legend entries, after the others
  /// The machine's up, base frame (for a machine: minus its gravity). The views are drawn with
  /// the base axis nearest to it pointing up the page (see layout_scene); finite, non-zero.
  Vec3 up = Vec3::UnitZ();
};

/// Most markers whose labels are printed; above this the labels are left out (glyphs and the
/// legend stay) so that a many-joint machine does not drown in text.
inline constexpr std::size_t kSceneMaxLabelledMarkers = 40;

/// A rectangle on the page, pixels, x to the right and y down from the page's top-left corner.
struct SceneRect {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;  ///< x0 <= x1, y0 <= y1
  double width() const { return x1 - x0; }
  double height() const { return y1 - y0; }
  /// True when the interiors intersect (touching edges do not count).
  bool overlaps(const SceneRect& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
  bool contains(const SceneRect& o) const { return o.x0 >= x0 && o.x1 <= x1 && o.y0 >= y0 && o.y1 <= y1; }
};

/// One of the four views: a parallel projection of the base frame onto the page.
struct SceneView {
  std::string name;   ///< "top", "isometric", "front", "side"
  std::string title;  ///< e.g. "front (x-z), seen from -y"
  Vec3 right = Vec3::UnitX(), up = Vec3::UnitZ();  ///< unit base-frame directions drawn rightward and upward
  Vec3 toward_viewer = -Vec3::UnitY();             ///< right x up
  SceneRect box;      ///< the drawing box, px (the axes' box of an orthographic view)
  Vec3 centre = Vec3::Zero();  ///< base-frame point drawn at the centre of `box`, mm
  double px_per_mm = 1;
  /// Where the base-frame point p lands on the page, px.
  Eigen::Vector2d to_page(const Vec3& p) const;
};

/// A piece of text on the page and the box it takes.
struct SceneText {
  std::string text;
  SceneRect box;       ///< px
  double scale = 1;    ///< character height as a multiple of the page's default
  int view = -1;       ///< index into SceneLayout::views, -1 for page captions
  Eigen::Vector2d anchor = Eigen::Vector2d::Zero();  ///< the point labelled, px (labels)
  bool leader = false;  ///< drawn with a thin line from the anchor (placed away from it)
};

/// Where everything of a figure goes.
struct SceneLayout {
  int width_px = 0, height_px = 0;
  double char_px = 0;                  ///< default character height, px (PLplot: (w + h) / 100)
  std::vector<SceneText> captions;     ///< the title, then the note lines (wrapped)
  std::array<SceneView, 4> views;      ///< top, isometric, front, side
  SceneRect legend;                    ///< the legend's region, px
  std::vector<SceneText> labels;       ///< joint and frame labels placed in the views
  std::size_t labels_left_out = 0;     ///< labels that found no free place (not drawn), counted before joining
  Vec3 up_axis = Vec3::UnitZ();        ///< the signed base axis drawn up (nearest to Scene::up)
  /// Boxes the glyphs of the markers take in each view, px (the labels keep clear of them).
  std::vector<SceneRect> glyphs;
  std::vector<int> glyph_view;         ///< the view of each glyph box
  std::array<SceneRect, 4> triads;     ///< the axis arrows in a corner of each view, px
};

/// Estimated width, px, of `text` at character height `char_px` in the figure's sans-serif font
/// (pngcairo's DejaVu Sans: its advance widths, one em = 1.355 character heights as measured,
/// plus 2 %; a character outside ASCII counts one em).
double text_width_px(const std::string& text, double char_px);

/// The layout of `scene` on a width_px x height_px page:
///  - the title (shrunk to fit the width) and the notes (wrapped at spaces to the width) at the
///    top, inside the page, one under the other;
///  - four views in a third-angle layout: top view over the front view, the side view right of
///    the front view, the isometric view top right, the legend bottom right. "Up" is the base
///    axis nearest to Scene::up (a = that axis with its sign): the front view draws h (x, or y
///    when a is along x) to the right and a up, seen from h x a; the top view h to the right and
///    a x h up, seen from a; the side view a x h to the right and a up, seen from h; the
///    isometric view is seen from (h x a) + h + a with a up the page. A machine whose gravity
///    is +z is thus drawn hanging: z grows down the page.
///  - all orthographic views use one cubic box (equal scales on every axis), holding all points,
///    rail ends and frame arrow tips with a 8 % margin (a single-point scene gets a box of 10 % of
///    its distance from the origin, at least 50 mm; an empty one a 200 mm box at the origin);
///  - labels: joint labels in the isometric view (only up to kSceneMaxLabelledMarkers markers)
///    and frame labels in every view; labels whose points coincide in a view are joined ("B, P");
///    each is put at the first free place of rings of candidate places around its point (free:
///    inside its view's box, clear of every other label and of every glyph), preferring places
///    that cross fewer lines; one put away from its point gets a leader line. A label with no free
///    place is left out (counted in labels_left_out). So no two labels overlap and every label is
///    inside its view.
/// Throws InvalidInput as draw_scene does.
SceneLayout layout_scene(const Scene& scene, int width_px = 1600, int height_px = 1200);

/// Writes a figure of `scene`, width_px x height_px pixels, as layout_scene() lays it out. The
/// format follows the extension: ".png" (pngcairo) or ".svg" (PLplot's svg driver, text kept as
/// text). Throws InvalidInput on a non-finite point, axis or up, a zero up, a colour out of
/// 1..12, a width or length <= 0, an empty polyline, a size outside 200..8000 px, or another
/// extension — all before any file is touched — and InvalidInput (a std::runtime_error) if the
/// file cannot be created. Serialised by a mutex (PLplot is not thread-safe).
void draw_scene(const std::string& png_path, const Scene& scene, int width_px = 1600, int height_px = 1200);

}  // namespace pkm::plot
