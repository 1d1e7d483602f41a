// The tables that translate the dedicated files into format 1 (machines/dedicated.hpp): every
// row names a parameter of the built-in description, and the dedicated files of the repository
// (machines/dedicated/*.yaml) translate into the built-in's own values, so a wrong unit or a
// swapped row shows.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "pkm/machines/dedicated.hpp"
#include "pkm/machines/ptt3_2r/file.hpp"
#include "pkm/machines/registry.hpp"
#include "pkm/machines/upr_pru/file.hpp"

using namespace pkm;

namespace {

/// Each row of `table` against the built-in `name`: a parameter of it, and (where the dedicated
/// file gives it) of the same value. Returns how many rows were compared.
template <class Model>
int expect_same_values(const std::string& name, const Model& dedicated,
                       const std::vector<machines::Format1Field<Model>>& table) {
  const auto builtin = machines::resolve(name).machine.parameters;
  int compared = 0;
  for (const auto& f : table) {
    const auto it = std::find_if(builtin.begin(), builtin.end(), [&](const auto& p) { return p.first == f.parameter; });
    if (it == builtin.end()) {
      ADD_FAILURE() << name << ": '" << f.parameter << "' is not a parameter of the built-in";
      continue;
    }
    const double v = f.get(dedicated);
    if (std::isnan(v)) continue;  // not given by this file (the 3PTT-2R's optional stroke)
    // the same decimal numbers in both files, one scaling there and back: 4 eps relative
    EXPECT_NEAR(v, it->second, 4 * 2.2e-16 * std::abs(it->second)) << name << " " << f.parameter << " (" << f.key << ")";
    ++compared;
  }
  return compared;
}

}  // namespace

TEST(DedicatedTables, UprPruFileTranslatesIntoTheBuiltinValues) {
  const auto m = machines::upr_pru::load_file(std::string(PKM_SOURCE_DIR) + "/machines/dedicated/2upr-pru.yaml");
  EXPECT_EQ(expect_same_values("2upr-pru", m, machines::upr_pru::format1_fields()), 10);
}

TEST(DedicatedTables, Ptt3FileTranslatesIntoTheBuiltinValues) {
  const auto m = machines::ptt3_2r::load_file(std::string(PKM_SOURCE_DIR) + "/machines/dedicated/3ptt-2r.yaml");
  EXPECT_EQ(expect_same_values("3ptt-2r", m, machines::ptt3_2r::format1_fields()), 35) << "every row but the two of the stroke";
}

TEST(DedicatedTables, UprPruRoundTripThroughFormat1) {
  machines::upr_pru::Model m;
  m.l1 = 141;
  m.l = 560;
  m.pru_section = beam::Section::solid_circle(90);
  m.upr_material.G = 79000;
  const auto p = machines::format1_parameters(m, machines::upr_pru::format1_fields());
  const auto back = machines::model_from_format1(std::vector<std::pair<std::string, double>>(p.begin(), p.end()),
                                                 machines::upr_pru::format1_fields());
  ASSERT_TRUE(back);
  EXPECT_EQ(back->l1, 141);
  EXPECT_EQ(back->l, 560);
  EXPECT_EQ(back->pru_section.A, m.pru_section.A);
  EXPECT_EQ(back->upr_material.G, 79000);
  EXPECT_EQ(back->l2, m.l2);
  // a missing row: no model (the dispatch then gives no accelerator)
  auto partial = std::vector<std::pair<std::string, double>>(p.begin(), p.end());
  partial.pop_back();
  EXPECT_FALSE(machines::model_from_format1(partial, machines::upr_pru::format1_fields()));
}

TEST(DedicatedTables, EveryFormatHasABuiltinOfItsName) {
  for (const auto& f : machines::dedicated_formats()) {
    EXPECT_NO_THROW((void)machines::builtin_text(f.name)) << f.name;
    EXPECT_EQ(machines::find_dedicated_format(f.name), &f);
  }
  EXPECT_EQ(machines::find_dedicated_format("pkm-machine/1"), nullptr);
}
