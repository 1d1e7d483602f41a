#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>

#include "pkm/core/error.hpp"
#include "pkm/io/machine_format1.hpp"

using namespace pkm;
using mechanism::JointType;

namespace {
constexpr double pi = std::numbers::pi;
const std::string kDemo = std::string(PKM_TEST_DATA_DIR) + "/3rps-demo.yaml";

/// The message of the InvalidInput that parsing `text` throws, or "" if it loads.
std::string error_of(const std::string& text, const io::Parameters& overrides = {}) {
  try {
    io::parse_format1(text, "t.yaml", overrides);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}

/// "t.yaml:line:column" of the first occurrence of `anchor` in `text` (1-based).
std::string place_of(const std::string& text, const std::string& anchor) {
  const std::size_t at = text.find(anchor);
  EXPECT_NE(at, std::string::npos) << "anchor '" << anchor << "' not in the file";
  int line = 1;
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < at; ++i)
    if (text[i] == '\n') ++line, line_start = i + 1;
  return "t.yaml:" + std::to_string(line) + ":" + std::to_string(at - line_start + 1) + ": ";
}

/// True when one line of `msg` holds both `place` and `phrase`.
bool line_with(const std::string& msg, const std::string& place, const std::string& phrase) {
  std::istringstream s(msg);
  for (std::string l; std::getline(s, l);)
    if (l.find(place) != std::string::npos && l.find(phrase) != std::string::npos) return true;
  return false;
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const std::size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' not in the file";
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

// A small valid file; the bad files below are one or two edits of it.
const std::string kGood =
    "format: pkm-machine/1\n"
    "name: t\n"
    "parameters: {l: 100, d: 20}\n"
    "pose:\n"
    "  rotation: [[a, x], [b, y], [c, z]]\n"
    "  task: [z, a, b]\n"
    "home: {x: 0, y: 0, z: l, a: 0, b: 0, c: 0}\n"
    "limbs:\n"
    "  - name: L1\n"
    "    joints:\n"
    "      - {name: R1, type: R, at: [l, 0, 0], axis: [0, 1, 0]}\n"
    "      - {name: P1, type: P, axis: [-1, 0, 1], actuated: true, offset: 10}\n"
    "      - {name: S1, type: S, at: [0, 0, l]}\n"
    "    segments:\n"
    "      - {from: R1, to: S1, section: {d: d}, material: {E: 210000, G: 80000}}\n";

const std::string kHead =
    "head:\n"
    "  joints:\n"
    "    - {name: C1, type: R, at: [0, 0, 0], axis: [0, 0, 1]}\n"
    "  tool: [0, 0, -50]\n";
}  // namespace

TEST(MachineFormat1, SpecExampleValues) {
  const auto m = io::load_format1(kDemo);
  EXPECT_EQ(m.name, "3-RPS demo");
  EXPECT_EQ(m.file, kDemo);
  ASSERT_EQ(m.parameters.size(), 6u);
  EXPECT_EQ(m.parameters[4].first, "c2");
  EXPECT_NEAR(m.parameters[4].second, -0.5, 1e-15);
  EXPECT_EQ(m.coordinate_names[3], "a");
  EXPECT_EQ(m.coordinate_names[5], "c");
  EXPECT_EQ(m.rotation_axes, (std::array<int, 3>{0, 1, 2}));
  ASSERT_EQ(m.task.size(), 3u);
  EXPECT_EQ(m.task[0].pose_index, 2);
  EXPECT_FALSE(m.task[0].angular);
  EXPECT_EQ(m.task[1].pose_index, 3);
  EXPECT_TRUE(m.task[1].angular);
  EXPECT_EQ(m.task[2].pose_index, 4);
  EXPECT_TRUE(m.task[0].has_range);
  EXPECT_EQ(m.task[0].min, 250.0);
  EXPECT_EQ(m.task[0].max, 400.0);
  EXPECT_NEAR(m.task[1].min, -20 * pi / 180, 1e-15);
  EXPECT_NEAR(m.task[2].max, 20 * pi / 180, 1e-15);
  EXPECT_EQ(m.home(2), 300.0);
  EXPECT_EQ(m.point, Vec3::Zero());
  EXPECT_EQ(m.gravity, Vec3(0, 0, -9810.0));
  ASSERT_EQ(m.limbs.size(), 3u);
  EXPECT_EQ(m.actuator_count(), 3);
  EXPECT_EQ(m.parallel_task_count(), 3);

  const auto& l1 = m.limbs[0];
  ASSERT_EQ(l1.joints.size(), 3u);
  EXPECT_EQ(l1.actuated, 1);
  EXPECT_EQ(l1.joints[1].type, JointType::P);
  // P1 axis [rp - rb, 0, h] = [-100, 0, 300], normalised: [-1, 0, 3] / sqrt(10)
  EXPECT_NEAR((l1.joints[1].axis - Vec3(-1, 0, 3) / std::sqrt(10.0)).norm(), 0, 1e-15);
  EXPECT_NEAR(l1.joints[1].offset, std::hypot(100.0, 300.0), 1e-12);  // 316.2278 mm
  EXPECT_EQ(l1.joints[2].at, Vec3(100, 0, 300));

  const auto& l2 = m.limbs[1];
  const double c = -0.5, s = std::sqrt(3.0) / 2;  // cos, sin 120 deg
  EXPECT_NEAR((l2.joints[0].at - Vec3(200 * c, 200 * s, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((l2.joints[0].axis - Vec3(-s, c, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((m.limbs[2].joints[2].at - Vec3(100 * c, -100 * s, 300)).norm(), 0, 1e-12);

  ASSERT_EQ(l2.segments.size(), 1u);
  const auto& seg = l2.segments[0];
  EXPECT_EQ(seg.from.joint, 0);
  EXPECT_EQ(seg.to.joint, 2);
  EXPECT_EQ(seg.section.d, 30.0);
  EXPECT_NEAR(seg.section.A, pi * 225, 1e-9);             // pi d^2 / 4 = 706.86 mm^2
  EXPECT_NEAR(seg.section.Ix, pi * 810000 / 64, 1e-7);    // pi d^4 / 64 = 39760.8 mm^4
  EXPECT_NEAR(seg.section.J, pi * 810000 / 32, 1e-7);
  EXPECT_EQ(seg.section.Asx, seg.section.A);
  EXPECT_EQ(seg.material.E, 210000.0);
  EXPECT_EQ(seg.material.G, 80000.0);
  EXPECT_EQ(l2.joints[1].place.line, 20);  // "- {name: P2, ..." in the file
  EXPECT_EQ(l2.joints[1].place.column, 9);
}

TEST(MachineFormat1, SetOverridesFlowIntoEveryExpression) {
  const auto m = io::load_format1(kDemo, {{"rb", 250}, {"h", 400}});
  EXPECT_EQ(m.parameters[0], (std::pair<std::string, double>{"rb", 250}));
  EXPECT_EQ(m.home(2), 400.0);
  const double c = -0.5, s = std::sqrt(3.0) / 2;
  EXPECT_NEAR((m.limbs[1].joints[0].at - Vec3(250 * c, 250 * s, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR(m.limbs[0].joints[1].offset, std::hypot(150.0, 400.0), 1e-12);
  // A derived parameter follows its base.
  const std::string t = replaced(kGood, "{l: 100, d: 20}", "{l: 100, d: \"l/5\"}");
  const auto a = io::parse_format1(t, "t.yaml");
  EXPECT_EQ(a.limbs[0].segments[0].section.d, 20.0);
  const auto b = io::parse_format1(t, "t.yaml", {{"l", 150}});
  EXPECT_EQ(b.limbs[0].segments[0].section.d, 30.0);
  EXPECT_EQ(b.limbs[0].joints[2].at, Vec3(0, 0, 150));
  // An overridden parameter's own expression is not evaluated.
  EXPECT_EQ(error_of(replaced(t, "\"l/5\"", "\"l/0\""), {{"d", 7}}), "");
}

TEST(MachineFormat1, YamlNumberSpellingsOutsideTheGrammar) {
  // "+300" is no expression (no unary plus) but a YAML number: taken as YAML reads it.
  EXPECT_EQ(io::parse_format1(replaced(kGood, "z: l,", "z: +300,"), "t.yaml").home(2), 300.0);
  const std::string t = replaced(kGood, "z: l,", "z: .inf,");
  EXPECT_TRUE(line_with(error_of(t), place_of(t, ".inf"), "must be a finite number")) << error_of(t);
}

TEST(MachineFormat1, SetOfAnUnknownParameterNamesItAndListsTheFile) {
  const std::string e = error_of(kGood, {{"q", 1}});
  EXPECT_NE(e.find("'q' is not a parameter of this file (its parameters: l, d)"), std::string::npos) << e;
}

TEST(MachineFormat1, EveryOtherFeature) {
  std::string t = kGood;
  t = replaced(t, "name: t\n", "name: t\ndescription: a test\nsource: hand\npoint: [1, 2, 3]\ngravity: [0, -9.81, 0]\n"
                               "platform: {body: {mass: 5, com: [0, 0, l], inertia: [0.1, 0.2, 0.25, 0.01, 0.02, 0.03]}}\n");
  t = replaced(t, "{name: R1, type: R, at: [l, 0, 0], axis: [0, 1, 0]}",
               "{name: R1, type: R, at: [l, 0, 0], axis: [0, 2, 0], actuated: true, offset: 30, stiffness: 1e6, "
               "drive: {inertia: 0.5}}");
  t = replaced(t, "axis: [-1, 0, 1], actuated: true, offset: 10}", "axis: [-1, 0, 1], body: {mass: 2, com: [1, 0, 0]}}");
  t = replaced(t, "{name: S1, type: S", "{name: S1, type: U, axes: [[1, 0, 0], [0, 0, 3]]");
  t = replaced(t, "section: {d: d}", "section: {d: d, t: 2, shear_area: 50}");
  t += "      - {from: R1, to: {platform: [0, 0, 10]}, section: {A: 10, I: 20, J: 30}, material: {E: 1, G: 0.4}}\n";
  t += "  - name: L2\n    joints:\n      - {name: C2, type: C, at: [0, 1, 0], axis: [0, 0, -2]}\n";
  t += "      - {name: P2, type: P, axis: [1, 0, 0], actuated: true, drive: {inertia: 3}}\n";
  t += replaced(kHead, "  tool:", "    - {name: W1, type: P, axis: [0, 1, 0], actuated: true}\n  tool:");
  t = replaced(t, "task: [z, a, b]", "task: [z, a, C1, W1]\n  ranges: {C1: [-90, 90], W1: [0, 10]}");
  const auto m = io::parse_format1(t, "t.yaml");
  EXPECT_EQ(m.description, "a test");
  EXPECT_EQ(m.source, "hand");
  EXPECT_EQ(m.point, Vec3(1, 2, 3));
  EXPECT_NEAR((m.gravity - Vec3(0, -9810, 0)).norm(), 0, 1e-9);
  ASSERT_TRUE(m.platform_body.has_value());
  EXPECT_EQ(m.platform_body->mass, 5e-3);  // kg -> t
  EXPECT_EQ(m.platform_body->com, Vec3(0, 0, 100));
  Mat3 I;  // kg m^2 -> t mm^2 is x 1e3; off-diagonals are -Ixy, -Ixz, -Iyz
  I << 100, -10, -20, -10, 200, -30, -20, -30, 250;
  EXPECT_NEAR((m.platform_body->inertia - I).norm(), 0, 1e-12);

  const auto& l1 = m.limbs[0];
  EXPECT_EQ(l1.actuated, 0);
  EXPECT_EQ(l1.joints[0].axis, Vec3(0, 1, 0));
  EXPECT_NEAR(l1.joints[0].offset, 30 * pi / 180, 1e-15);  // deg -> rad on an R joint
  EXPECT_EQ(l1.joints[0].stiffness, 1e6);
  EXPECT_EQ(l1.joints[0].drive_inertia, 500.0);             // 0.5 kg m^2 -> 500 t mm^2
  EXPECT_FALSE(l1.joints[1].actuated);
  ASSERT_TRUE(l1.joints[1].body.has_value());
  EXPECT_EQ(l1.joints[1].body->mass, 2e-3);
  EXPECT_EQ(l1.joints[1].body->inertia, Mat3::Zero());      // a point mass when inertia is left out
  EXPECT_EQ(l1.joints[2].type, JointType::U);
  EXPECT_EQ(l1.joints[2].axis, Vec3(1, 0, 0));
  EXPECT_EQ(l1.joints[2].axis2, Vec3(0, 0, 1));
  ASSERT_EQ(l1.segments.size(), 2u);
  const auto& tube = l1.segments[0].section;  // D 20, T 2: Di 16
  EXPECT_NEAR(tube.A, pi / 4 * (400 - 256), 1e-9);           // 113.10 mm^2
  EXPECT_NEAR(tube.Ix, pi / 64 * (160000 - 65536), 1e-7);    // 4636.99 mm^4
  EXPECT_EQ(tube.Iy, tube.Ix);
  EXPECT_EQ(tube.J, 2 * tube.Ix);
  EXPECT_EQ(tube.Asx, 50.0);
  EXPECT_EQ(tube.Asy, 50.0);
  EXPECT_EQ(tube.d, 0.0);
  const auto& gen = l1.segments[1];
  EXPECT_EQ(gen.to.joint, -1);
  EXPECT_EQ(gen.to.platform_point, Vec3(0, 0, 10));
  EXPECT_EQ(gen.section.A, 10.0);
  EXPECT_EQ(gen.section.Ix, 20.0);
  EXPECT_EQ(gen.section.Iy, 20.0);
  EXPECT_EQ(gen.section.J, 30.0);
  EXPECT_EQ(gen.section.Asy, 10.0);
  EXPECT_EQ(gen.section.d, 0.0);

  const auto& l2 = m.limbs[1];
  EXPECT_EQ(l2.joints[0].type, JointType::C);
  EXPECT_EQ(l2.joints[0].axis, Vec3(0, 0, -1));
  EXPECT_TRUE(l2.segments.empty());
  EXPECT_EQ(l2.joints[1].drive_inertia, 3e-3);  // 3 kg -> t on a P joint

  ASSERT_EQ(m.head.joints.size(), 2u);
  EXPECT_TRUE(m.head.joints[0].actuated);
  EXPECT_EQ(m.head.tool, Vec3(0, 0, -50));
  ASSERT_EQ(m.task.size(), 4u);
  EXPECT_EQ(m.parallel_task_count(), 2);
  EXPECT_EQ(m.task[2].head_joint, 0);
  EXPECT_EQ(m.task[2].pose_index, -1);
  EXPECT_TRUE(m.task[2].angular);
  EXPECT_NEAR(m.task[2].max, pi / 2, 1e-15);
  EXPECT_EQ(m.task[3].head_joint, 1);
  EXPECT_FALSE(m.task[3].angular);
  EXPECT_EQ(m.task[3].max, 10.0);
}

TEST(MachineFormat1, PlatformPointsAreCarriedByTheHomePose) {
  // A segment from a joint to a platform point that, at home, coincides with it has zero length.
  std::string t = replaced(kGood, "home: {x: 0, y: 0, z: l, a: 0, b: 0, c: 0}", "home: {x: 0, y: 0, z: l, a: 90, b: 0, c: 0}");
  t += "      - {from: S1, to: {platform: [0, 0, 0]}, section: {d: d}, material: {E: 210000, G: 80000}}\n";
  EXPECT_TRUE(line_with(error_of(t), place_of(t, "{from: S1"), "zero length at home")) << error_of(t);
  // Platform [0, 10, 0] rotated 90 deg about x is [0, 0, 10] in B: 10 mm from S1 at [0, 0, 100].
  EXPECT_EQ(error_of(replaced(t, "{platform: [0, 0, 0]}", "{platform: [0, 10, 0]}")), "");
}

struct BadCase {
  const char* what;
  const char* from;    // edit of kGood (with kHead appended when `head`)
  const char* to;
  const char* anchor;  // the text the error must point at (its first occurrence)
  const char* phrase;  // part of the message
  bool head = false;
};

TEST(MachineFormat1, BadFilesNamePlaceAndProblem) {
  const BadCase cases[] = {
      {"format", "pkm-machine/1", "pkm-machine/2", "pkm-machine/2", "this loader reads 'pkm-machine/1'"},
      {"top-level typo", "name: t\n", "name: t\ngravty: [0, 0, -9.81]\n", "gravty", "unknown key 'gravty'"},
      {"joint key typo", "axis: [0, 1, 0]", "axsi: [0, 1, 0]", "axsi", "unknown key 'axsi'"},
      {"joint key missing", "axis: [0, 1, 0]", "axsi: [0, 1, 0]", "{name: R1", "missing the key 'axis'"},
      {"zero axis", "axis: [-1, 0, 1]", "axis: [0, 0, 0]", "[0, 0, 0]", "must not be the zero vector"},
      {"wrong joint type", "type: S", "type: Q", "Q", "must be one of R, P, U, S, C"},
      {"actuated S", "at: [0, 0, l]}", "at: [0, 0, l], actuated: true}", "true}", "only R or P joints can be actuated"},
      {"two actuated", "axis: [0, 1, 0]}", "axis: [0, 1, 0], actuated: true}", "{name: P1", "two actuated joints, 'R1' and 'P1'"},
      {"offset on passive", "axis: [0, 1, 0]}", "axis: [0, 1, 0], offset: 5}", "5}", "only for actuated joints"},
      {"drive on passive", "axis: [0, 1, 0]}", "axis: [0, 1, 0], drive: {inertia: 1}}", "{inertia", "only for actuated joints"},
      {"negative stiffness", "offset: 10}", "offset: 10, stiffness: -3}", "-3", "stiffness' must be positive"},
      {"not actuated bool", "actuated: true", "actuated: maybe", "maybe", "must be true or false"},
      {"U axes parallel", "{name: S1, type: S, at: [0, 0, l]}", "{name: S1, type: U, at: [0, 0, l], axes: [[0, 1, 0], [0, -2, 0]]}",
       "[[0, 1, 0]", "must not be parallel"},
      {"negative diameter", "{d: d}", "{d: -20}", "-20", "section.d' must be positive"},
      {"tube too thick", "{d: d}", "{d: d, t: 12}", "12}", "must be less than d/2 = 10 mm"},
      {"section d and A", "{d: d}", "{d: d, A: 5}", "{d: d, A", "not both"},
      {"section A without J", "{d: d}", "{A: 5, I: 3}", "{A: 5", "missing the key 'J'"},
      {"negative shear area", "{d: d}", "{d: d, shear_area: -1}", "-1}", "shear_area' must be positive"},
      {"zero modulus", "E: 210000", "E: 0", "0, G", "E' must be positive"},
      {"poisson", "G: 80000", "G: 10000", "{E: 210000", "Poisson"},
      {"unknown name", "at: [0, 0, l]", "at: [0, 0, l4]", "l4", "unknown name 'l4'"},
      {"later parameter", "{l: 100, d: 20}", "{l: \"d*5\", d: 20}", "\"d*5\"", "'d' is defined later"},
      {"parameter named sin", "{l: 100, d: 20}", "{l: 100, d: 20, sin: 1}", "sin", "cannot name a parameter"},
      {"NaN parameter", "d: 20}", "d: .nan}", ".nan", "must be a finite number"},
      {"division by zero", "{d: d}", "{d: \"d/0\"}", "\"d/0\"", "division by zero"},
      {"segment to unknown joint", "to: S1", "to: S9", "S9", "no joint named 'S9'"},
      {"segment to P", "to: S1", "to: P1", "P1, section", "has no point"},
      {"zero-length segment", "to: S1", "to: R1", "{from: R1, to: R1", "zero length at home"},
      {"duplicate joint name", "{name: S1, type: S", "{name: R1, type: S", "R1, type: S", "'R1' is already used in limbs[L1]"},
      {"same consecutive axes", "[b, y]", "[b, x]", "x], [c", "two consecutive rotations about the same axis"},
      {"bad axis letter", "[c, z]", "[c, w]", "w]", "must be x, y or z"},
      {"angle named z", "[c, z]", "[z, x]", "z, x]", "other than x, y, z"},
      {"task unknown", "task: [z, a, b]", "task: [z, a, q]", "q]", "neither a pose coordinate"},
      {"task duplicate", "task: [z, a, b]", "task: [z, a, a]", "a]\n", "listed twice"},
      {"home missing angle", ", c: 0}", "}", "{x: 0", "missing the key 'c'"},
      {"home typo", "c: 0}", "cc: 0}", "cc", "unknown key 'cc'"},
      {"range reversed", "task: [z, a, b]\n", "task: [z, a, b]\n  ranges: {z: [400, 300]}\n", "[400, 300]", "min < max"},
      {"range of non-task", "task: [z, a, b]\n", "task: [z, a, b]\n  ranges: {x: [0, 1]}\n", "x: [0, 1]", "not a task coordinate"},
      {"negative mass", "at: [0, 0, l]}", "at: [0, 0, l], body: {mass: -2, com: [0, 0, 0]}}", "-2", "mass' must not be negative"},
      {"impossible inertia", "at: [0, 0, l]}", "at: [0, 0, l], body: {mass: 1, com: [0, 0, 0], inertia: [1, 1, 5, 0, 0, 0]}}",
       "[1, 1, 5", "triangle inequality"},
      {"body without com", "at: [0, 0, l]}", "at: [0, 0, l], body: {mass: 1}}", "{mass: 1}", "missing the key 'com'"},
      {"gravity of 2", "name: t\n", "name: t\ngravity: [0, -9.81]\n", "[0, -9.81]", "list of 3 numbers"},
      {"no limbs", "limbs:\n", "limbs: []\nx_limbs:\n", "[]", "non-empty list of limbs"},
      {"head actuated false", "axis: [0, 0, 1]}", "axis: [0, 0, 1], actuated: false}", "false", "'actuated: false' is not allowed", true},
      {"head U joint", "{name: C1, type: R, at: [0, 0, 0], axis: [0, 0, 1]}", "{name: C1, type: U, at: [0, 0, 0], axes: [[1, 0, 0], [0, 1, 0]]}",
       "U, at", "head joints must be R or P", true},
      {"head joint not in task", "task: [z, a, b, C1]", "task: [z, a, b]", "[z, a, b]", "does not list the head joint 'C1'", true},
      {"head joint before pose", "task: [z, a, b, C1]", "task: [z, C1, a, b]", "a, b]", "comes after a head joint", true},
      {"head joint named like a limb joint", "{name: C1,", "{name: S1,", "S1, type: R", "'S1' is already used in limbs[L1]", true},
      {"head without tool", "  tool: [0, 0, -50]\n", "", "joints:\n    -", "missing the key 'tool'", true},  // at the head map
  };
  for (const auto& c : cases) {
    std::string good = kGood;
    if (c.head) good = replaced(good + kHead, "task: [z, a, b]", "task: [z, a, b, C1]");
    ASSERT_EQ(error_of(good), "") << c.what;
    const std::string bad = replaced(good, c.from, c.to);
    const std::string e = error_of(bad);
    const std::string anchor_place = place_of(bad, c.anchor);
    EXPECT_TRUE(line_with(e, anchor_place, c.phrase))
        << c.what << ": expected a line with '" << anchor_place << "' and '" << c.phrase << "', got:\n" << e;
  }
}

TEST(MachineFormat1, ThreeProblemsAreAllReported) {
  std::string t = replaced(kGood, "axis: [-1, 0, 1]", "axis: [0, 0, 0]");
  t = replaced(t, "E: 210000", "E: -5");
  t = replaced(t, "name: t\n", "name: t\ncolour: red\n");
  const std::string e = error_of(t);
  EXPECT_NE(e.find("(3 problems)"), std::string::npos) << e;
  EXPECT_TRUE(line_with(e, place_of(t, "colour"), "unknown key 'colour'")) << e;
  EXPECT_TRUE(line_with(e, place_of(t, "[0, 0, 0]"), "zero vector")) << e;
  EXPECT_TRUE(line_with(e, place_of(t, "-5"), "E' must be positive")) << e;
}

TEST(MachineFormat1, AFailedParameterIsReportedOnceNotAtEveryUse) {
  const std::string t = replaced(kGood, "{l: 100, d: 20}", "{l: \"sqrt(-1)\", d: 20}");
  const std::string e = error_of(t);
  EXPECT_NE(e.find("(1 problem)"), std::string::npos) << e;  // not again at home.z, R1.at, S1.at
}

TEST(MachineFormat1, AnImpossibleValueNamesTheExpressionItCameFrom) {
  // a parameter that is a valid number but no valid diameter is reported where it is used, with
  // the expression, so that the parameter is found; a literal value is quoted as before
  std::string e = error_of(replaced(kGood, "{l: 100, d: 20}", "{l: 100, d: -12}"));
  EXPECT_NE(e.find("section.d' must be positive, got -12 mm (the value of 'd')"), std::string::npos) << e;
  e = error_of(replaced(kGood, "section: {d: d}", "section: {d: -12}"));
  EXPECT_NE(e.find("section.d' must be positive, got -12 mm"), std::string::npos) << e;
  EXPECT_EQ(e.find("the value of"), std::string::npos) << e;
  e = error_of(replaced(kGood, "section: {d: d}", "section: {d: \"d - 2*l\"}"));
  EXPECT_NE(e.find("got -180 mm (the value of 'd - 2*l')"), std::string::npos) << e;
}

TEST(MachineFormat1, NotYamlOrNotAMap) {
  EXPECT_NE(error_of("format: [unclosed\n").find("not a valid YAML file"), std::string::npos);
  EXPECT_NE(error_of("- just\n- a list\n").find("must be a YAML map"), std::string::npos);
  EXPECT_THROW(io::load_format1("/nonexistent/machine.yaml"), InvalidInput);
}

TEST(MachineFormat1, FileKind) {
  const auto dir = std::filesystem::temp_directory_path();
  const auto write = [&](const char* name, const char* text) {
    const auto p = (dir / name).string();
    std::ofstream(p) << text;
    return p;
  };
  EXPECT_EQ(io::machine_file_kind(kDemo), "pkm-machine/1");
  EXPECT_EQ(io::machine_file_kind(write("pkm_kind_other.yaml", "format: pkm-machine/7\n")), "pkm-machine/7");
  EXPECT_EQ(io::machine_file_kind(std::string(PKM_SOURCE_DIR) + "/machines/dedicated/2upr-pru.yaml"), "2upr-pru");
  EXPECT_EQ(io::machine_file_kind(write("pkm_kind_none.yaml", "name: x\n")), "");
  EXPECT_THROW(io::machine_file_kind(write("pkm_kind_bad.yaml", "a: [b\n")), InvalidInput);
  EXPECT_THROW(io::machine_file_kind("/nonexistent/machine.yaml"), InvalidInput);
}

TEST(MachineFormat1, RandomEditsLoadOrThrowInvalidInput) {
  // Deterministic mini-fuzz of the spec example: delete, duplicate or replace characters with
  // YAML-significant ones. Every result must load or throw InvalidInput (never crash or throw
  // something else).
  std::ifstream in(kDemo);
  const std::string demo((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string alphabet = "{}[]:,-\"' \n#&*!|>0123456789.eE+-/^()abcxyzRPUSC";
  std::mt19937 rng(12345);
  int loaded = 0, rejected = 0;
  for (int i = 0; i < 1500; ++i) {
    std::string t = demo;
    const int edits = 1 + static_cast<int>(rng() % 3);
    for (int e = 0; e < edits && !t.empty(); ++e) {
      const std::size_t at = rng() % t.size();
      const char c = alphabet[rng() % alphabet.size()];
      switch (rng() % 3) {
        case 0: t.erase(at, 1); break;
        case 1: t.insert(at, 1, c); break;
        default: t[at] = c; break;
      }
    }
    try {
      io::parse_format1(t, "fuzz.yaml");
      ++loaded;
    } catch (const InvalidInput&) {
      ++rejected;
    }
  }
  // Measured with this seed: 1447 rejected, 53 loaded. The counts only show that the edits
  // reach both outcomes; the test's point is that nothing else happens.
  EXPECT_GT(rejected, 1000);
  EXPECT_GT(loaded, 20);
}

// Joint limits (`limits`): shapes per joint type, values in internal units, errors at the place.
TEST(MachineFormat1, JointLimitsAreReadPerType) {
  std::string t = replaced(kGood, "axis: [0, 1, 0]}", "axis: [0, 1, 0], limits: [-30, 45]}");
  t = replaced(t, "offset: 10}", "offset: 10, limits: [5, 120]}");
  t = replaced(t, "at: [0, 0, l]}", "at: [0, 0, l], limits: {axis: [0, 0, 2], cone: 35}}");
  const auto m = io::parse_format1(t, "t.yaml");
  const auto& R = m.limbs[0].joints[0].limits;
  ASSERT_TRUE(R.present);
  EXPECT_NEAR(R.min[0], -30 * pi / 180, 1e-15);
  EXPECT_NEAR(R.max[0], 45 * pi / 180, 1e-15);
  const auto& P = m.limbs[0].joints[1].limits;
  ASSERT_TRUE(P.present);
  EXPECT_EQ(P.min[0], 5.0);
  EXPECT_EQ(P.max[0], 120.0);
  const auto& S = m.limbs[0].joints[2].limits;
  ASSERT_TRUE(S.present);
  EXPECT_NEAR((S.axis - Vec3::UnitZ()).norm(), 0, 1e-15);
  EXPECT_NEAR(S.cone, 35 * pi / 180, 1e-15);
  EXPECT_TRUE(m.has_limits());
  EXPECT_FALSE(io::parse_format1(kGood, "t.yaml").has_limits());
  // U: two angles (deg); C: angle (deg) and slide (mm)
  const std::string u = replaced(kGood, "{name: S1, type: S, at: [0, 0, l]}",
                                 "{name: S1, type: U, at: [0, 0, l], axes: [[0, 1, 0], [1, 0, 0]], "
                                 "limits: [[-10, 20], [-30, 40]]}");
  const auto mu = io::parse_format1(u, "t.yaml");
  const auto& U = mu.limbs[0].joints[2].limits;
  ASSERT_TRUE(U.present);
  EXPECT_NEAR(U.min[0], -10 * pi / 180, 1e-15);
  EXPECT_NEAR(U.max[0], 20 * pi / 180, 1e-15);
  EXPECT_NEAR(U.min[1], -30 * pi / 180, 1e-15);
  EXPECT_NEAR(U.max[1], 40 * pi / 180, 1e-15);
  const std::string c = replaced(kGood, "{name: R1, type: R, at: [l, 0, 0], axis: [0, 1, 0]}",
                                 "{name: R1, type: C, at: [l, 0, 0], axis: [0, 1, 0], limits: [[-10, 20], [-5, 15]]}");
  const auto mc = io::parse_format1(c, "t.yaml");
  const auto& C = mc.limbs[0].joints[0].limits;
  ASSERT_TRUE(C.present);
  EXPECT_NEAR(C.min[0], -10 * pi / 180, 1e-15);
  EXPECT_NEAR(C.max[0], 20 * pi / 180, 1e-15);
  EXPECT_EQ(C.min[1], -5.0);
  EXPECT_EQ(C.max[1], 15.0);
}

TEST(MachineFormat1, BadJointLimitsNamePlaceAndProblem) {
  const BadCase cases[] = {
      {"R min > max", "axis: [0, 1, 0]}", "axis: [0, 1, 0], limits: [30, -30]}", "[30, -30]",
       "min 30 is greater than max -30 deg"},
      {"R three numbers", "axis: [0, 1, 0]}", "axis: [0, 1, 0], limits: [1, 2, 3]}", "[1, 2, 3]", "must be a list [min, max]"},
      {"R not a list", "axis: [0, 1, 0]}", "axis: [0, 1, 0], limits: 30}", "30}", "must be a list [min, max]"},
      {"P min > max", "offset: 10}", "offset: 10, limits: [20, 10]}", "[20, 10]", "min 20 is greater than max 10 mm"},
      {"P not a number", "offset: 10}", "offset: 10, limits: [0, x9]}", "x9", "unknown name 'x9'"},
      {"S cone too wide", "at: [0, 0, l]}", "at: [0, 0, l], limits: {axis: [0, 0, 1], cone: 200}}", "200",
       "cone' must be in (0, 180] deg"},
      {"S cone zero", "at: [0, 0, l]}", "at: [0, 0, l], limits: {axis: [0, 0, 1], cone: 0}}", "0}}",
       "cone' must be in (0, 180] deg"},
      {"S zero axis", "at: [0, 0, l]}", "at: [0, 0, l], limits: {axis: [0, 0, 0], cone: 30}}", "[0, 0, 0]",
       "must not be the zero vector"},
      {"S list", "at: [0, 0, l]}", "at: [0, 0, l], limits: [0, 30]}", "[0, 30]", "of an S joint must be {axis"},
      {"S no cone", "at: [0, 0, l]}", "at: [0, 0, l], limits: {axis: [0, 0, 1]}}", "{axis: [0, 0, 1]}",
       "missing the key 'cone'"},
      {"U flat list", "{name: S1, type: S, at: [0, 0, l]}",
       "{name: S1, type: U, at: [0, 0, l], axes: [[0, 1, 0], [1, 0, 0]], limits: [10, 20]}", "[10, 20]",
       "of a U joint must be [[min1, max1], [min2, max2]]"},
      {"U second reversed", "{name: S1, type: S, at: [0, 0, l]}",
       "{name: S1, type: U, at: [0, 0, l], axes: [[0, 1, 0], [1, 0, 0]], limits: [[-10, 20], [40, -30]]}", "[40, -30]",
       "min 40 is greater than max -30 deg"},
      {"C flat list", "{name: R1, type: R, at: [l, 0, 0], axis: [0, 1, 0]}",
       "{name: R1, type: C, at: [l, 0, 0], axis: [0, 1, 0], limits: [1, 2]}", "[1, 2]",
       "of a C joint must be [[amin, amax], [smin, smax]]"},
      {"C slide reversed", "{name: R1, type: R, at: [l, 0, 0], axis: [0, 1, 0]}",
       "{name: R1, type: C, at: [l, 0, 0], axis: [0, 1, 0], limits: [[-5, 5], [9, 3]]}", "[9, 3]",
       "min 9 is greater than max 3 mm"},
  };
  for (const auto& c : cases) {
    ASSERT_EQ(error_of(kGood), "") << c.what;
    const std::string bad = replaced(kGood, c.from, c.to);
    const std::string e = error_of(bad);
    const std::string anchor_place = place_of(bad, c.anchor);
    EXPECT_TRUE(line_with(e, anchor_place, c.phrase))
        << c.what << ": expected a line with '" << anchor_place << "' and '" << c.phrase << "', got:\n" << e;
  }
}

// Sections with two bending axes: the derived values in the beam's frame (beam x = the
// section's y: Ix = the file's Iy, Iy = its Iz, Asx = shear_area_y, Asy = shear_area_z), the
// home y (its component along the segment removed), and y on axisymmetric sections.
TEST(MachineFormat1, OrientedSectionsDerivedValuesAndY) {
  const auto section_of = [](const std::string& sec) {
    const std::string t = replaced(kGood, "section: {d: d}", "section: " + sec);
    return io::parse_format1(t, "t.yaml", {}).limbs.at(0).segments.at(0);
  };
  const Vec3 x = Vec3(-1, 0, 1).normalized();  // R1 -> S1 at home
  {
    const auto s = section_of("{b: 30, h: 20, y: [0, 2, 0]}");
    EXPECT_EQ(s.section.shape, beam::Section::Shape::rectangle);
    EXPECT_EQ(s.section.A, 600.0);
    EXPECT_EQ(s.section.Ix, 20000.0);  // the file's Iy = b h^3/12
    EXPECT_EQ(s.section.Iy, 45000.0);  // its Iz = h b^3/12
    EXPECT_NEAR(s.section.J, 46953.08641975308, 1e-9);  // l s^3 (1/3 - 0.21 (s/l)(1 - (s/l)^4/12))
    EXPECT_EQ(s.section.Asx, 600.0);
    EXPECT_EQ(s.section.Asy, 600.0);
    EXPECT_EQ(s.y, Vec3(0, 1, 0));
    EXPECT_TRUE(s.oriented());
  }
  {
    // y = [1, 1, 0]: minus its part along x, (y.x) x = [0.5, 0, -0.5], leaves [0.5, 1, 0.5]
    const auto s = section_of("{b: 40, h: 30, t: 3, y: [1, 1, 0], shear_area_y: 200, shear_area_z: 150}");
    EXPECT_EQ(s.section.shape, beam::Section::Shape::box);
    EXPECT_EQ(s.section.A, 384.0);
    EXPECT_EQ(s.section.Ix, 50832.0);
    EXPECT_EQ(s.section.Iy, 81392.0);
    EXPECT_NEAR(s.section.J, 93562.59375, 1e-9);  // Bredt: 2 t (b - t)^2 (h - t)^2 / (b + h - 2 t)
    EXPECT_EQ(s.section.Asx, 200.0);
    EXPECT_EQ(s.section.Asy, 150.0);
    EXPECT_NEAR((s.y - Vec3(0.5, 1, 0.5) / std::sqrt(1.5)).norm(), 0, 4e-16);
    EXPECT_NEAR(s.y.dot(x), 0, 4e-16);
  }
  {
    const auto s = section_of("{A: 500, Iy: 3000, Iz: 7000, J: 2000, y: [0, 0, 1], shear_area: 450}");
    EXPECT_EQ(s.section.shape, beam::Section::Shape::general);
    EXPECT_EQ(s.section.A, 500.0);
    EXPECT_EQ(s.section.Ix, 3000.0);
    EXPECT_EQ(s.section.Iy, 7000.0);
    EXPECT_EQ(s.section.J, 2000.0);
    EXPECT_EQ(s.section.Asx, 450.0);
    EXPECT_EQ(s.section.Asy, 450.0);
    EXPECT_NEAR((s.y - Vec3(1, 0, 1).normalized()).norm(), 0, 4e-16);
  }
  {
    const auto s = section_of("{A: 500, Iy: 3000, Iz: 7000, J: 2000, y: [0, 1, 0], shear_area_z: 300}");
    EXPECT_EQ(s.section.Asx, 500.0);  // shear_area_y defaults to A
    EXPECT_EQ(s.section.Asy, 300.0);
  }
  // y on a circle, tube or {A, I, J} changes nothing, even along the segment
  for (const auto& [plain, with_y] : std::vector<std::pair<std::string, std::string>>{
           {"{d: d}", "{d: d, y: [-1, 0, 1]}"},
           {"{d: d, t: 2}", "{d: d, t: 2, y: [0, 1, 0]}"},
           {"{A: 10, I: 20, J: 30}", "{A: 10, I: 20, J: 30, y: [1, 0, 0]}"}}) {
    const auto a = section_of(plain), b = section_of(with_y);
    EXPECT_FALSE(b.oriented()) << with_y;
    EXPECT_EQ(b.y, Vec3::Zero());
    EXPECT_EQ(a.section.A, b.section.A);
    EXPECT_EQ(a.section.Ix, b.section.Ix);
    EXPECT_EQ(a.section.Iy, b.section.Iy);
    EXPECT_EQ(a.section.J, b.section.J);
    EXPECT_EQ(a.section.Asx, b.section.Asx);
    EXPECT_EQ(a.section.shape, b.section.shape);
  }
  EXPECT_EQ(section_of("{d: d}").section.shape, beam::Section::Shape::circle);
  EXPECT_EQ(section_of("{d: d, t: 2}").section.shape, beam::Section::Shape::tube);
  EXPECT_EQ(section_of("{d: d, t: 2}").section.D, 20.0);
  EXPECT_EQ(section_of("{A: 10, I: 20, J: 30}").section.shape, beam::Section::Shape::general);
}

TEST(MachineFormat1, BadOrientedSectionsNamePlaceAndProblem) {
  const BadCase cases[] = {
      {"y along the segment", "{d: d}", "{b: 30, h: 20, y: [-2, 0, 2]}", "[-2, 0, 2]", "is along the segment"},
      {"y zero", "{d: d}", "{b: 30, h: 20, y: [0, 0, 0]}", "[0, 0, 0]", "must not be the zero vector"},
      {"general y along", "{d: d}", "{A: 5, Iy: 3, Iz: 4, J: 1, y: [1, 0, -1]}", "[1, 0, -1]", "is along the segment"},
      {"rectangle without y", "{d: d}", "{b: 30, h: 20}", "{b: 30", "needs y: [x, y, z]"},
      {"box without y", "{d: d}", "{b: 30, h: 20, t: 2}", "{b: 30", "a box section has two bending axes"},
      {"general without y", "{d: d}", "{A: 5, Iy: 3, Iz: 4, J: 1}", "{A: 5", "needs y"},
      {"negative b", "{d: d}", "{b: -30, h: 20, y: [0, 1, 0]}", "-30", "section.b' must be positive"},
      {"zero h", "{d: d}", "{b: 30, h: 0, y: [0, 1, 0]}", "0, y: [0, 1, 0]}", "section.h' must be positive"},
      {"h missing", "{d: d}", "{b: 30, y: [0, 1, 0]}", "{b: 30", "missing the key 'h'"},
      {"box wall too thick", "{d: d}", "{b: 30, h: 20, t: 10, y: [0, 1, 0]}", "10, y: [", "less than min(b, h)/2 = 10 mm"},
      {"box wall negative", "{d: d}", "{b: 30, h: 20, t: -1, y: [0, 1, 0]}", "-1, y", "section.t' must be positive"},
      {"I with Iy", "{d: d}", "{A: 5, I: 3, Iy: 3, J: 1, y: [0, 1, 0]}", "{A: 5", "either I (both bending axes) or Iy and Iz"},
      {"Iz missing", "{d: d}", "{A: 5, Iy: 3, J: 1, y: [0, 1, 0]}", "{A: 5", "missing the key 'Iz'"},
      {"b with d", "{d: d}", "{d: d, b: 3, h: 2, y: [0, 1, 0]}", "{d: d, b", "either d (and t) or b and h (and t), not both"},
      {"b with A", "{d: d}", "{A: 5, b: 3, h: 2, y: [0, 1, 0]}", "{A: 5, b", "either b and h (and t) or A, I (or Iy and Iz) and J, not both"},
      {"both shear forms", "{d: d}", "{b: 30, h: 20, y: [0, 1, 0], shear_area: 5, shear_area_y: 4}", "{b: 30",
       "either shear_area (both directions) or shear_area_y"},
      {"shear_area_y on a circle", "{d: d}", "{d: d, shear_area_y: 4}", "shear_area_y", "unknown key 'shear_area_y'"},
      {"y of 2", "{d: d}", "{b: 30, h: 20, y: [0, 1]}", "[0, 1]", "list of 3 numbers"},
      {"y on a circle not numbers", "{d: d}", "{d: d, y: [0, q, 1]}", "q, 1", "unknown name 'q'"},
  };
  for (const auto& c : cases) {
    const std::string bad = replaced(kGood, c.from, c.to);
    const std::string e = error_of(bad);
    const std::string anchor_place = place_of(bad, c.anchor);
    EXPECT_TRUE(line_with(e, anchor_place, c.phrase))
        << c.what << ": expected a line with '" << anchor_place << "' and '" << c.phrase << "', got:\n" << e;
  }
}
