// machine_scene: the drawing data of a machine file. P joints as rails along their axes with the
// slider at the point they carry, base and platform in their own colours, up = -gravity, and
// labels apart in every gallery machine's layout.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>

#include "pkm/io/machine_format1.hpp"
#include "pkm/mechanism/chain.hpp"
#include "pkm/mechanism/closure.hpp"
#include "pkm/mechanism/pose.hpp"
#include "pkm/plot/machine_scene.hpp"

using pkm::Vec3;
using namespace pkm;
using namespace pkm::plot;

namespace {

mechanism::Machine gallery(const std::string& name) {
  return io::load_format1(std::string(PKM_SOURCE_DIR) + "/machines/" + name + ".yaml");
}

// Distance of p from the segment a-b, mm.
double off_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double t = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (a + t * d - p).norm();
}

const SceneMarker* marker(const Scene& s, const std::string& label) {
  for (const auto& m : s.markers)
    if (m.label == label) return &m;
  return nullptr;
}

const ScenePolyline* line(const Scene& s, const std::string& label) {
  for (const auto& l : s.lines)
    if (l.label == label) return &l;
  return nullptr;
}

constexpr double kEps = std::numeric_limits<double>::epsilon();

}  // namespace

/// The machine with every joint's `limits` removed (the rails then come from the ranges or
/// the machine's size).
mechanism::Machine without_limits(mechanism::Machine m) {
  for (auto& L : m.limbs)
    for (auto& J : L.joints) J.limits = {};
  return m;
}

// 3-PRS: each leg's P rail is along the guide's axis (0, 0, 1), passes through the R joint it
// carries, and covers the slider heights of the task ranges: at z = 700 and 880 mm (no tilt) and
// at the tilted corners the R joint lies on the rail. Round-off: a few eps times the machine's
// size (1000 mm) — the rail ends are the slider plus a multiple of the unit axis.
TEST(MachineScene, PrsRailsAlongTheAxisWithTheSliderAtTheR) {
  const auto m = without_limits(gallery("3-prs"));  // the file's limits would set the rails
  mechanism::PoseData d;
  mechanism::reset_to_home(m, d);
  const Scene s = machine_scene(m, d, "3-PRS");
  ASSERT_EQ(s.rails.size(), 3u);
  const double tol = 16 * kEps * 1000;
  for (int i = 0; i < 3; ++i) {
    const auto& r = s.rails[static_cast<std::size_t>(i)];
    const Vec3 along = r.to - r.from;
    EXPECT_GT(along.norm(), 100.0) << i;  // the slider moves over 100 mm in the ranges (190 measured)
    EXPECT_LT(along.normalized().cross(Vec3::UnitZ()).norm(), 4 * kEps) << i;
    const Vec3 R = mechanism::joint_frame(m, d, i, 1).point;
    EXPECT_LT((r.slider - R).norm(), tol) << i;
    EXPECT_LT(off_segment(r.slider, r.from, r.to), tol) << i;
    // the slider marker at the slider, labelled with the joint
    const auto* p = marker(s, fmt::format("P{} (act.)", i + 1));
    ASSERT_NE(p, nullptr) << i;
    EXPECT_EQ(p->symbol, "P");
    EXPECT_LT((p->point - R).norm(), tol) << i;
  }
  // the travel the ranges need: the R joints over z in [700, 880] and the tilted corners
  for (const std::vector<double>& task : {std::vector<double>{700, 0, 0}, std::vector<double>{880, 0, 0},
                                         std::vector<double>{880, 30 * M_PI / 180, 30 * M_PI / 180},
                                         std::vector<double>{700, -30 * M_PI / 180, 30 * M_PI / 180}}) {
    const auto e = mechanism::solve_pose(m, task);
    for (int i = 0; i < 3; ++i) {
      const auto& r = s.rails[static_cast<std::size_t>(i)];
      EXPECT_LT(off_segment(mechanism::joint_frame(m, e, i, 1).point, r.from, r.to), 1e-9 * 1000)
          << "leg " << i + 1 << " at z = " << task[0];
    }
  }
  const auto t = slide_travels(m);
  ASSERT_EQ(t.size(), 3u);
  for (const auto& x : t) EXPECT_EQ(x.source, "ranges");
}

// A UPS leg (Stewart): the slider is the S joint the P carries; the rail lies along the leg.
// The Tricept's passive central P (U-P, a segment to a platform point): the slider is that
// platform point.
TEST(MachineScene, SliderIsThePointTheJointCarries) {
  {
    const auto m = gallery("stewart");
    mechanism::PoseData d;
    mechanism::reset_to_home(m, d);
    const Scene s = machine_scene(m, d, "stewart");
    ASSERT_EQ(s.rails.size(), 6u);
    for (int i = 0; i < 6; ++i) {
      const Vec3 U = mechanism::joint_frame(m, d, i, 0).point, S = mechanism::joint_frame(m, d, i, 2).point;
      const auto& r = s.rails[static_cast<std::size_t>(i)];
      EXPECT_LT((r.slider - S).norm(), 16 * kEps * 1000) << i;
      EXPECT_LT((r.to - r.from).normalized().cross((S - U).normalized()).norm(), 1e-12) << i;
    }
  }
  {
    const auto m = gallery("tricept");
    mechanism::PoseData d;
    mechanism::reset_to_home(m, d);
    const Scene s = machine_scene(m, d, "tricept");
    ASSERT_EQ(s.rails.size(), 4u);
    const auto& central = s.rails.back();
    EXPECT_LT((central.slider - d.p).norm(), 16 * kEps * 1000);
    EXPECT_LT((central.to - central.from).normalized().cross(Vec3::UnitZ()).norm(), 4 * kEps);
    const auto* p0 = marker(s, "P0");
    ASSERT_NE(p0, nullptr);
    EXPECT_LT((p0->point - d.p).norm(), 16 * kEps * 1000);
  }
}

// Without ranges the rails take +-25 % of the machine's size about home.
TEST(MachineScene, RailsWithoutRangesTakeAFractionOfTheSize) {
  auto m = without_limits(gallery("3-prs"));
  for (auto& c : m.task) c.has_range = false;
  const auto t = slide_travels(m);
  ASSERT_EQ(t.size(), 3u);
  for (const auto& x : t) {
    EXPECT_EQ(x.source, "size");
    EXPECT_DOUBLE_EQ(x.min, -x.max);
    EXPECT_GT(x.max, 100.0);  // a quarter of the 3-PRS's size (from o to the R joints: 547 mm)
  }
}

// Base and platform: their own colours, apart from each other and from every limb.
TEST(MachineScene, BaseAndPlatformHaveTheirOwnColours) {
  for (const char* name : {"3-prs", "stewart", "tricept", "2upr-pru", "exechon", "3ptt-2r"}) {
    const auto m = gallery(name);
    mechanism::PoseData d;
    mechanism::reset_to_home(m, d);
    const Scene s = machine_scene(m, d, name);
    const auto* base = line(s, "base (fixed)");
    const auto* platform = line(s, "platform (moving)");
    ASSERT_NE(base, nullptr) << name;
    ASSERT_NE(platform, nullptr) << name;
    EXPECT_EQ(base->colour, kBaseColour);
    EXPECT_EQ(platform->colour, kPlatformColour);
    EXPECT_NE(base->colour, platform->colour);
    for (const auto& L : m.limbs) {
      const auto* l = line(s, L.name);
      ASSERT_NE(l, nullptr) << name << " " << L.name;
      EXPECT_NE(l->colour, base->colour) << name << " " << L.name;
      EXPECT_NE(l->colour, platform->colour) << name << " " << L.name;
    }
  }
}

// Up is minus gravity: the 3-PRS head (gravity +z) is drawn hanging, its platform (z = 790 mm)
// below its guides' tops (z = 0) in the front and side views; the Stewart platform (gravity -z)
// above its base.
TEST(MachineScene, UpFollowsGravity) {
  struct Case {
    const char* name;
    Vec3 up;
  };
  for (const auto& c : {Case{"3-prs", -Vec3::UnitZ()}, Case{"stewart", Vec3::UnitZ()}}) {
    const auto m = gallery(c.name);
    mechanism::PoseData d;
    mechanism::reset_to_home(m, d);
    const Scene s = machine_scene(m, d, c.name);
    EXPECT_LT((s.up - c.up).norm(), kEps) << c.name;
    const auto L = layout_scene(s);
    EXPECT_EQ(L.up_axis, c.up) << c.name;
    for (int v : {2, 3}) {  // front, side
      const auto& view = L.views[static_cast<std::size_t>(v)];
      const double y_platform = view.to_page(d.p).y(), y_base = view.to_page(Vec3::Zero()).y();
      if (c.up.z() < 0)
        EXPECT_GT(y_platform, y_base) << c.name << " " << view.name;  // hanging: lower on the page
      else
        EXPECT_LT(y_platform, y_base) << c.name << " " << view.name;
    }
  }
}

// Every gallery machine and test file: its labels inside their views and apart, none left out,
// and the captions inside the page.
TEST(MachineScene, GalleryLayoutsAreTidy) {
  namespace fs = std::filesystem;
  std::vector<fs::path> files;
  for (const auto& dir : {fs::path(PKM_SOURCE_DIR) / "machines", fs::path(PKM_TEST_DATA_DIR)})
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().extension() == ".yaml" && io::machine_file_kind(e.path().string()) == "pkm-machine/1")
        files.push_back(e.path());
  ASSERT_GE(files.size(), 6u);
  for (const auto& f : files) {
    const auto m = io::load_format1(f.string());
    mechanism::PoseData d;
    mechanism::reset_to_home(m, d);
    const auto L = layout_scene(machine_scene(m, d, m.name + " at home"));
    EXPECT_EQ(L.labels_left_out, 0u) << f;
    const SceneRect page{0, 0, static_cast<double>(L.width_px), static_cast<double>(L.height_px)};
    for (const auto& c : L.captions) EXPECT_TRUE(page.contains(c.box)) << f << ": " << c.text;
    for (std::size_t i = 0; i < L.labels.size(); ++i) {
      const auto& a = L.labels[i];
      EXPECT_TRUE(L.views[static_cast<std::size_t>(a.view)].box.contains(a.box)) << f << ": " << a.text;
      for (std::size_t k = 0; k < i; ++k)
        EXPECT_FALSE(a.box.overlaps(L.labels[k].box)) << f << ": '" << a.text << "' and '" << L.labels[k].text << "'";
    }
  }
}

// A C joint's slide: a rail through the joint's point along its axis, the slider at the point
// moved by the current slide. The 3-PRS with its first leg's R turned into a C (same point and
// axis), and that slide set to 25 mm by hand.
TEST(MachineScene, CylindricalSlideIsARail) {
  auto m = gallery("3-prs");
  m.limbs[0].joints[1].type = mechanism::JointType::C;
  mechanism::PoseData d;
  mechanism::reset_to_home(m, d);
  ASSERT_EQ(d.q[0].size(), 6u);  // P, C (angle, slide), S
  d.q[0][2] = 25.0;               // the C's slide, mm
  const Scene s = machine_scene(m, d, "3-PCS");
  ASSERT_EQ(s.rails.size(), 4u);  // leg 1: P and C; legs 2, 3: P
  const auto f = mechanism::joint_frame(m, d, 0, 1);
  const auto& c = s.rails[1];
  const Vec3 axis = f.axis.normalized();
  EXPECT_LT((c.slider - (f.point + 25.0 * axis)).norm(), 16 * kEps * 1000);
  EXPECT_LT((c.to - c.from).normalized().cross(axis).norm(), 4 * kEps);
  EXPECT_LT(off_segment(c.slider, c.from, c.to), 16 * kEps * 1000);
  EXPECT_LT(off_segment(f.point, c.from, c.to), 16 * kEps * 1000);  // home (slide 0) on the rail too
  // the P rail of that leg still carries the C's point
  EXPECT_LT((s.rails[0].slider - f.point).norm(), 16 * kEps * 1000);
}

// The hook for joint limits: a joint type with `limits` gives its travel as joint values (P:
// the stroke minus the actuator offset; C: the slide entry); one without gives nothing.
TEST(MachineScene, SlideLimitsHook) {
  struct Limits {
    bool present = true;
    std::array<double, 2> min{0, 0}, max{0, 0};
  };
  struct WithLimits {
    mechanism::JointType type = mechanism::JointType::P;
    bool actuated = true;
    double offset = 300;
    Limits limits;
  };
  WithLimits p;
  p.limits.min = {200, 0};
  p.limits.max = {450, 0};
  const auto lp = detail::slide_limits(p);
  ASSERT_TRUE(lp.has_value());
  EXPECT_EQ((*lp)[0], -100.0);
  EXPECT_EQ((*lp)[1], 150.0);
  WithLimits c = p;
  c.type = mechanism::JointType::C;
  c.actuated = false;
  c.limits.min = {-1, -20};
  c.limits.max = {1, 35};
  const auto lc = detail::slide_limits(c);
  ASSERT_TRUE(lc.has_value());
  EXPECT_EQ((*lc)[0], -20.0);
  EXPECT_EQ((*lc)[1], 35.0);
  c.limits.present = false;
  EXPECT_FALSE(detail::slide_limits(c).has_value());
  struct WithoutLimits {
    mechanism::JointType type = mechanism::JointType::P;
  };
  EXPECT_FALSE(detail::slide_limits(WithoutLimits{}).has_value());
}
