// Fuzz harness: the named-column CSV tables of `pkm inverse-dynamics` for any machine
// (apps/pkm/table_csv.cpp): the header's names are unique and non-empty, every row read has one
// finite value per column, rows come in file order.
#include <algorithm>
#include <cmath>

#include "harness.hpp"
#include "table_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = pkm::fuzz::temp_file(data, size, ".csv");
  pkm::fuzz::expect_clean([&] {
    pkm::cli::TableReader t(path, "--states");
    const auto& names = t.columns();
    pkm::fuzz::require(!names.empty(), "a header has a column");
    for (std::size_t i = 0; i < names.size(); ++i) {
      pkm::fuzz::require(!names[i].empty(), "column names are not empty");
      pkm::fuzz::require(std::count(names.begin(), names.end(), names[i]) == 1, "column names are unique");
      pkm::fuzz::require(t.column(names[i]) == static_cast<int>(i), "a column is found by its name");
    }
    std::vector<double> values;
    std::vector<int> lines;
    int last = 1;
    while (t.next(values, lines, 7)) {  // small chunks: the chunk boundaries are exercised too
      pkm::fuzz::require(values.size() == lines.size() * names.size(), "one value per column in every row");
      for (int l : lines) {
        pkm::fuzz::require(l > last, "rows in file order");
        last = l;
      }
      for (double v : values) pkm::fuzz::require(std::isfinite(v), "every cell read is finite");
    }
  });
  return 0;
}
