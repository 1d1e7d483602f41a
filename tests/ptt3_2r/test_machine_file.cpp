// 3PTT-2R machine files: the example equals the built-in machine; bad files name key and line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <unistd.h>

#include "pkm/core/error.hpp"
#include "pkm/io/machine_file.hpp"
#include "pkm/machines/ptt3_2r/file.hpp"
#include "pkm/machines/registry.hpp"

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
