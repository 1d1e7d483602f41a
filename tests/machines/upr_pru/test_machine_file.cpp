#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "pkm/core/error.hpp"
#include "pkm/io/machine_file.hpp"
#include "pkm/machines/registry.hpp"
#include "pkm/machines/upr_pru/file.hpp"
#include "support/reference.hpp"

using namespace pkm;

namespace {
std::string write_tmp(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / ("pkm_test_" + name + ".yaml");
  std::ofstream(p) << text;
  return p.string();
}
std::string error_of(const std::string& path) {
  try {
    machines::upr_pru::load_file(path);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}
const char* good =
    "machine: 2upr-pru\n"
    "geometry: {l1: 135, l2: 400, l3: 172.5, l: 550}\n"
    "limbs:\n"
    "  upr: {d: 100, E: 210000, G: 80000}\n"
    "  pru: {d: 100, E: 210000, G: 80000}\n";
}  // namespace

// The shipped dedicated file, read by its loader, gives the seed paper's Table 1 as transcribed
// in tests/data/seed000_2upr_pru.json (independent of Model::table1(), which the registry and
// the loader's defaults share): the lengths and moduli exactly, the rods' area as printed
// (7853.98 mm^2, rounded to 6 digits: within 1e-6 relative of pi d^2 / 4).
TEST(MachineFileUprPru, ShippedFileGivesThePublishedTable1) {
  const std::string path = std::string(PKM_SOURCE_DIR) + "/machines/dedicated/2upr-pru.yaml";
  const auto m = machines::upr_pru::load_file(path);
  const auto t = test::load_reference("seed000_2upr_pru.json").at("table1_parameters");
  EXPECT_EQ(m.l1, t.at("l1").get<double>());
  EXPECT_EQ(m.l2, t.at("l2").get<double>());
  EXPECT_EQ(m.l3, t.at("l3").get<double>());
  EXPECT_EQ(m.l, t.at("l").get<double>());
  for (const auto* s : {&m.upr_section, &m.pru_section}) {
    EXPECT_EQ(s->d, t.at("d").get<double>());
    EXPECT_NEAR(s->A, t.at("A").get<double>(), 1e-6 * t.at("A").get<double>());
  }
  for (const auto* mat : {&m.upr_material, &m.pru_material}) {
    EXPECT_EQ(mat->E, t.at("E").get<double>());
    EXPECT_EQ(mat->G, t.at("G").get<double>());
  }
  EXPECT_EQ(io::machine_type(path), "2upr-pru");
}

// the built-in name and the dedicated file reach the map kernel through the one dispatch
TEST(MachineFileUprPru, ResolveGivesTheAccelerator) {
  EXPECT_TRUE(machines::resolve("2upr-pru").accelerator);
  EXPECT_TRUE(machines::resolve(std::string(PKM_SOURCE_DIR) + "/machines/dedicated/2upr-pru.yaml").accelerator);
}

TEST(MachineFileUprPru, EveryProblemNamedWithItsPlace) {
  std::string s = good;
  s.replace(s.find("l: 550"), 6, "l: -550");
  s.replace(s.find("E: 210000"), 9, "E: 0");
  const std::string e = error_of(write_tmp("neg", s));
  EXPECT_NE(e.find("geometry.l' must be positive"), std::string::npos) << e;
  EXPECT_NE(e.find("limbs.upr.E' must be positive"), std::string::npos) << e;
  EXPECT_NE(e.find(":2:"), std::string::npos) << e;  // line of the bad length
  EXPECT_NE(e.find("2 problems"), std::string::npos) << e;
}

TEST(MachineFileUprPru, MissingKeyTypoNotANumberMalformed) {
  std::string s = good;
  s.replace(s.find(", l: 550"), 8, "");
  EXPECT_NE(error_of(write_tmp("missing", s)).find("missing key 'geometry.l'"), std::string::npos);
  s = good;
  s.replace(s.find("l3:"), 3, "L3:");
  EXPECT_NE(error_of(write_tmp("typo", s)).find("unknown key 'geometry.L3'"), std::string::npos);
  s = good;
  s.replace(s.find("d: 100"), 6, "d: abc");
  EXPECT_NE(error_of(write_tmp("nan", s)).find("'limbs.upr.d' must be a number"), std::string::npos);
  s = good;
  s.replace(s.find("d: 100"), 6, "d: .nan");
  EXPECT_NE(error_of(write_tmp("nan2", s)).find("must be finite"), std::string::npos);
  EXPECT_NE(error_of(write_tmp("yaml", "machine: [2upr-pru\n")).find("not a valid YAML"), std::string::npos);
  EXPECT_NE(error_of("/nonexistent/x.yaml").find("does not exist"), std::string::npos);
  s = good;
  s.replace(s.find("2upr-pru"), 8, "3ptt-2r");
  EXPECT_NE(error_of(write_tmp("type", s)).find("expected '2upr-pru'"), std::string::npos);
  s = good;
  s.replace(s.find("G: 80000"), 8, "G: 50000");  // E/(2G) - 1 = 1.1 > 0.5
  EXPECT_NE(error_of(write_tmp("nu", s)).find("Poisson"), std::string::npos);
}
