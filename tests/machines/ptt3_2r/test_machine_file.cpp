// 3PTT-2R machine files: the example equals the built-in machine; bad files name key and line.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <utility>
#include <vector>
#include <regex>
#include <unistd.h>

#include "pkm/core/error.hpp"
#include "pkm/io/machine_file.hpp"
#include "pkm/machines/ptt3_2r/file.hpp"
#include "pkm/core/units.hpp"
#include "pkm/io/machine_format1.hpp"

namespace pkm::io {
namespace {

namespace ptt = machines::ptt3_2r;
const std::string kExample = std::string(PKM_SOURCE_DIR) + "/machines/dedicated/3ptt-2r.yaml";

void expect_equal(const ptt::Model& a, const ptt::Model& b) {
  const double e = 1e-12;
  for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(a.screw_angle[i], b.screw_angle[i], e);
  EXPECT_NEAR(a.screw_radius, b.screw_radius, e);
  EXPECT_NEAR(a.saddle_offset, b.saddle_offset, e);
  EXPECT_NEAR(a.platform_radius, b.platform_radius, e);
  EXPECT_NEAR(a.link_length, b.link_length, e);
  EXPECT_NEAR(a.link_spacing, b.link_spacing, e);
  EXPECT_NEAR(a.link_radius, b.link_radius, e);
  EXPECT_NEAR(a.saddle_mass, b.saddle_mass, e);
  EXPECT_NEAR(a.link_mass, b.link_mass, e);
  EXPECT_NEAR(a.platform_mass, b.platform_mass, e);
  EXPECT_NEAR(a.h1_mass, b.h1_mass, e);
  EXPECT_NEAR(a.h2_mass, b.h2_mass, e);
  EXPECT_TRUE(a.h1_com.isApprox(b.h1_com, e));
  EXPECT_TRUE(a.h2_com.isApprox(b.h2_com, e));
  EXPECT_TRUE(a.h1_inertia.isApprox(b.h1_inertia, e));
  EXPECT_TRUE(a.h2_inertia.isApprox(b.h2_inertia, e));
  EXPECT_TRUE(a.d2.isApprox(b.d2, e));
  EXPECT_TRUE(a.d_tip.isApprox(b.d_tip, e));
  EXPECT_TRUE(a.gravity.isApprox(b.gravity, e));
  EXPECT_NEAR(a.screw_reflected_mass, b.screw_reflected_mass, e);
  EXPECT_NEAR(a.rotor_inertia_C, b.rotor_inertia_C, e);
  EXPECT_NEAR(a.rotor_inertia_A, b.rotor_inertia_A, e);
  EXPECT_NEAR(a.hooke_limit, b.hooke_limit, e);
  EXPECT_NEAR(a.workspace_radius, b.workspace_radius, e);
  EXPECT_NEAR(a.stroke_length, b.stroke_length, e);
  EXPECT_EQ(a.has_stroke, b.has_stroke);
}

std::string example_text() {
  std::ifstream f(kExample);
  return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

// Writes `text` to a temporary file and returns the loader's error message ("" if it loaded).
std::string load_error(const std::string& text) {
  static int counter = 0;
  const auto path = std::filesystem::temp_directory_path() / ("pkm_ptt_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + ".yaml");
  {
    std::ofstream f(path);
    f << text;
  }
  std::string msg;
  try {
    machines::ptt3_2r::load_file(path.string());
  } catch (const InvalidInput& e) {
    msg = e.what();
  }
  std::filesystem::remove(path);
  return msg;
}

TEST(Ptt3MachineFile, ExampleEqualsBuiltInDefaults) {
  expect_equal(machines::ptt3_2r::load_file(kExample), ptt::Model::defaults());
  EXPECT_EQ(machine_type(kExample), "3ptt-2r");
}

// The dedicated file, read by its loader, against the gallery's format-1 description of the
// same machine (machines/3ptt-2r.yaml, its parameter values as the generic loader evaluates
// them, file units): two files written separately, read by two loaders; among them Table 1 of
// seed 001 (screw radius 814, platform radius 312, link length 495 mm, stroke 850 mm).
TEST(Ptt3MachineFile, ExampleEqualsTheGalleryDescription) {
  const auto m = machines::ptt3_2r::load_file(kExample);
  const auto g = load_format1(std::string(PKM_SOURCE_DIR) + "/machines/3ptt-2r.yaml");
  std::map<std::string, double> p(g.parameters.begin(), g.parameters.end());
  const auto param = [&](const std::string& name) {
    EXPECT_TRUE(p.count(name)) << name;
    return p[name];
  };
  const double kg = units::kg, kg_m2 = units::kg_m2, deg = units::deg;
  const std::vector<std::pair<std::string, std::pair<double, double>>> same = {
      {"a1", {m.screw_angle[0], param("a1") * deg}},
      {"a2", {m.screw_angle[1], param("a2") * deg}},
      {"a3", {m.screw_angle[2], param("a3") * deg}},
      {"screw_radius", {m.screw_radius, param("screw_radius")}},
      {"saddle_offset", {m.saddle_offset, param("saddle_offset")}},
      {"platform_radius", {m.platform_radius, param("platform_radius")}},
      {"link_length", {m.link_length, param("link_length")}},
      {"link_spacing", {m.link_spacing, param("link_spacing")}},
      {"link_radius", {m.link_radius, param("link_radius")}},
      {"stroke", {m.stroke_length, param("stroke")}},
      {"saddle_mass", {m.saddle_mass, param("saddle_mass") * kg}},
      {"link_mass", {m.link_mass, param("link_mass") * kg}},
      {"platform_mass", {m.platform_mass, param("platform_mass") * kg}},
      {"h1_mass", {m.h1_mass, param("h1_mass") * kg}},
      {"h2_mass", {m.h2_mass, param("h2_mass") * kg}},
      {"h1_com_x", {m.h1_com.x(), param("h1_com_x")}},
      {"h1_com_z", {m.h1_com.z(), param("h1_com_z")}},
      {"h2_com_x", {m.h2_com.x(), param("h2_com_x")}},
      {"h2_com_z", {m.h2_com.z(), param("h2_com_z")}},
      {"h1_Ixx", {m.h1_inertia.x(), param("h1_Ixx") * kg_m2}},
      {"h1_Izz", {m.h1_inertia.z(), param("h1_Izz") * kg_m2}},
      {"h2_Iyy", {m.h2_inertia.y(), param("h2_Iyy") * kg_m2}},
      {"h2_Izz", {m.h2_inertia.z(), param("h2_Izz") * kg_m2}},
      {"d2_z", {m.d2.z(), param("d2_z")}},
      {"tip_z", {m.d_tip.z(), param("tip_z")}},
      {"screw_drive", {m.screw_reflected_mass, param("screw_drive") * kg}},
      {"rotor_C", {m.rotor_inertia_C, param("rotor_C") * kg_m2}},
      {"rotor_A", {m.rotor_inertia_A, param("rotor_A") * kg_m2}},
      {"g", {m.gravity.z(), -param("g") * units::m}},
  };
  // one unit conversion of a decimal value: a few ulps of the value
  for (const auto& [name, v] : same) EXPECT_NEAR(v.first, v.second, 4e-16 * std::abs(v.second)) << name;
  EXPECT_EQ(m.screw_radius, 814.0);  // Table 1 of seed 001, as printed
  EXPECT_EQ(m.platform_radius, 312.0);
  EXPECT_EQ(m.link_length, 495.0);
  EXPECT_EQ(m.stroke_length, 850.0);
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto pos = s.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  return s.replace(pos, from.size(), to);
}

// line number (1-based) of the first line containing `needle`
int line_of(const std::string& text, const std::string& needle) {
  int line = 1;
  const auto pos = text.find(needle);
  for (std::size_t i = 0; i < pos; ++i) line += text[i] == '\n';
  return line;
}

TEST(Ptt3MachineFile, BadFilesNameKeyAndLine) {
  const std::string ok = example_text();
  ASSERT_EQ(load_error(ok), "");
  {
    const std::string t = replace(ok, "  link_length: 495               # mm (Table 1)\n", "");
    const std::string e = load_error(t);
    EXPECT_NE(e.find("missing key 'geometry.link_length'"), std::string::npos) << e;
    EXPECT_TRUE(std::regex_search(e, std::regex(":[0-9]+:[0-9]+:"))) << e;
  }
  {
    const std::string t = replace(ok, "link_length: 495", "link_length: -495");
    const std::string e = load_error(t);
    EXPECT_NE(e.find("geometry.link_length"), std::string::npos) << e;
    EXPECT_NE(e.find(":" + std::to_string(line_of(t, "link_length")) + ":"), std::string::npos) << e;
  }
  {
    const std::string t = replace(ok, "saddle: 15 ", "saddle: 0 ");
    const std::string e = load_error(t);
    EXPECT_NE(e.find("masses.saddle"), std::string::npos) << e;
    EXPECT_NE(e.find(":" + std::to_string(line_of(t, "saddle: 0")) + ":"), std::string::npos) << e;
  }
  {
    const std::string t = replace(ok, "h2_mass: 10 ", "h2_mass: ten ");
    const std::string e = load_error(t);
    EXPECT_NE(e.find("head.h2_mass"), std::string::npos) << e;
    EXPECT_NE(e.find("must be a number"), std::string::npos) << e;
    EXPECT_NE(e.find(":" + std::to_string(line_of(t, "h2_mass: ten")) + ":"), std::string::npos) << e;
  }
  {
    const std::string t = replace(ok, "h1_inertia: [0.08, 0.08, 0.05]", "h1_inertia: [0.08, -0.08, 0.05]");
    EXPECT_NE(load_error(t).find("head.h1_inertia[1]"), std::string::npos);
  }
  {
    const std::string t = replace(ok, "link_radius: 15", "link_radus: 15");
    const std::string e = load_error(t);
    EXPECT_NE(e.find("unknown key 'geometry.link_radus'"), std::string::npos) << e;
  }
  {
    const std::string t = replace(ok, "\nmachine: 3ptt-2r", "\nmachine: 2upr-pru");
    EXPECT_NE(load_error(t).find("expected '3ptt-2r'"), std::string::npos);
  }
  {
    // optional keys: the drives section may go, a stroke may be given
    std::string t = ok.substr(0, ok.find("drives:"));
    t = replace(t, "  # stroke: [0, 850]", "  stroke: [0, 850]");
    EXPECT_EQ(load_error(t), "");
    EXPECT_NE(load_error(replace(t, "stroke: [0, 850]", "stroke: [850, 0]")).find("limits.stroke"), std::string::npos);
  }
  {
    // the paper's Table 1 read literally cannot be assembled: validate() says why
    const std::string t = replace(ok, "saddle_offset: 302", "saddle_offset: 0");
    EXPECT_NE(load_error(t).find("cannot be assembled"), std::string::npos);
  }
}

}  // namespace
}  // namespace pkm::io
