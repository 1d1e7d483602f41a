// io/grid and io/npy: the three forms of a gridded result hold the same doubles, the .npy
// layout is NumPy's documented one, names and shapes are checked. (The forms are also read back
// by numpy.load, h5py and h5dump in tests/cli/map_formats.sh.)
#include <gtest/gtest.h>

#include <algorithm>
#include <charconv>
#include <iterator>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>

#include "pkm/core/error.hpp"
#include "pkm/io/grid.hpp"
#include "pkm/io/npy.hpp"

using namespace pkm;
using namespace pkm::io;

namespace {

std::uint16_t le16(const std::string& b, std::size_t at) {
  return static_cast<std::uint16_t>(static_cast<unsigned char>(b[at]) | static_cast<unsigned char>(b[at + 1]) << 8);
}

GridData small() {
  GridData g;
  g.axes = {{"beta", "deg", {-10, 0, 10}}, {"gamma", "deg", {-5, 5}}};
  g.fields = {{"vsi", "1/(N*mm)", "", {1e-5, 2.5e-6, std::nan(""), 0.1 + 0.2, 1.0 / 3.0, 7}}};
  g.status = {0, 0, 1, 3, 0, 0};
  return g;
}

}  // namespace

TEST(Npy, HeaderIsNumpysFormat1WithA64ByteAlignedDataStart) {
  const double v[6] = {1, 2, 3, 4, 5, 6};
  const std::string b = npy_bytes(v, 6, {2, 3});
  ASSERT_GE(b.size(), 10u);
  EXPECT_EQ(b.substr(0, 6), std::string("\x93NUMPY", 6));
  EXPECT_EQ(b[6], 1);
  EXPECT_EQ(b[7], 0);
  const std::size_t hl = le16(b, 8);
  EXPECT_EQ((10 + hl) % 64, 0u);
  const std::string h = b.substr(10, hl);
  EXPECT_EQ(h.back(), '\n');
  EXPECT_EQ(h.rfind("{'descr': '<f8', 'fortran_order': False, 'shape': (2, 3), }", 0), 0u) << h;
  ASSERT_EQ(b.size(), 10 + hl + 6 * sizeof(double));
  double back[6];
  std::memcpy(back, b.data() + 10 + hl, sizeof back);
  for (int k = 0; k < 6; ++k) EXPECT_EQ(back[k], v[k]);  // little-endian on this host: the bytes themselves
}

TEST(Npy, OneDimensionalShapeHasItsTrailingCommaAndBytesAreU1) {
  const std::uint8_t s[3] = {0, 4, 2};
  const std::string b = npy_bytes(s, 3, {3});
  const std::string h = b.substr(10, le16(b, 8));
  EXPECT_NE(h.find("'descr': '|u1'"), std::string::npos);
  EXPECT_NE(h.find("'shape': (3,)"), std::string::npos);
  EXPECT_EQ(b.substr(b.size() - 3), std::string("\x00\x04\x02", 3));
  EXPECT_THROW(npy_bytes(s, 3, {2, 2}), InvalidInput);  // 3 values for 4 entries
}

TEST(GridCsv, EveryValueReadsBackAsExactlyTheDouble) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> e(-300, 300);
  GridData g;
  g.axes = {{"x", "mm", {}}};
  g.fields = {{"v", "1", "", {}}};
  for (int k = 0; k < 5000; ++k) {
    g.axes[0].values.push_back(k);
    g.fields[0].values.push_back(std::pow(10.0, e(rng) / 10.0) * (k % 2 ? -1 : 1));
    g.status.push_back(0);
  }
  g.fields[0].values[17] = std::numeric_limits<double>::denorm_min();
  g.fields[0].values[18] = std::numeric_limits<double>::max();
  std::string csv;
  for (const auto& b : grid_csv_blocks(g)) csv += b;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "x_mm,v,status");
  for (int k = 0; std::getline(in, line); ++k) {
    const auto c1 = line.find(','), c2 = line.rfind(',');
    const std::string t = line.substr(c1 + 1, c2 - c1 - 1);
    double back = 0;
    std::from_chars(t.data(), t.data() + t.size(), back);
    ASSERT_EQ(back, g.fields[0].values[static_cast<std::size_t>(k)]) << line;
    ASSERT_LE(t.size(), 24u);
  }
}

TEST(GridCsv, RowsInCOrderWithEmptyCellsAndStatusText) {
  std::string csv;
  for (const auto& b : grid_csv_blocks(small())) csv += b;
  EXPECT_EQ(csv,
            "beta_deg,gamma_deg,vsi,status\n"
            "-10,-5,1e-05,ok\n"
            "-10,5,2.5e-06,ok\n"
            "0,-5,,unreachable\n"
            "0,5,0.30000000000000004,ill-conditioned\n"
            "10,-5,0.3333333333333333,ok\n"
            "10,5,7,ok\n");
}

TEST(Grid, ThreeAxesRunTheLastFastest) {
  GridData g;
  g.axes = {{"z", "mm", {1, 2}}, {"a", "deg", {3, 4}}, {"b", "deg", {5, 6, 7}}};
  g.fields = {{"f", "1", "", {}}};
  for (int k = 0; k < 12; ++k) {
    g.fields[0].values.push_back(k);
    g.status.push_back(0);
  }
  std::string csv;
  for (const auto& b : grid_csv_blocks(g)) csv += b;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "z_mm,a_deg,b_deg,f,status");
  std::getline(in, line);
  EXPECT_EQ(line, "1,3,5,0,ok");
  for (int k = 0; k < 6; ++k) std::getline(in, line);
  EXPECT_EQ(line, "2,3,5,6,ok");
  for (int k = 0; k < 5; ++k) std::getline(in, line);
  EXPECT_EQ(line, "2,4,7,11,ok");
}

TEST(Grid, RejectsInconsistentSizesAndNamesThatCannotBeFiles) {
  GridData g = small();
  g.status.pop_back();
  EXPECT_THROW(g.check(), InvalidInput);
  g = small();
  g.fields[0].values.push_back(1);
  EXPECT_THROW(g.check(), InvalidInput);
  g = small();
  g.fields[0].name = "beta";  // an axis's name: two files named beta.npy
  EXPECT_THROW(g.check(), InvalidInput);
  g = small();
  g.fields[0].name = "status";
  EXPECT_THROW(g.check(), InvalidInput);
  g = small();
  g.axes[0].name = "../x";
  EXPECT_THROW(g.check(), InvalidInput);
  g = small();
  g.axes.push_back({"c", "mm", {1}});
  g.axes.push_back({"d", "mm", {1}});
  EXPECT_THROW(g.check(), InvalidInput);  // four axes
  EXPECT_NO_THROW(small().check());
}

TEST(Grid, FormatsParseAsAListAndRejectTheRest) {
  const Formats f = parse_formats("npy,hdf5");
  EXPECT_FALSE(f.csv);
  EXPECT_TRUE(f.npy);
  EXPECT_TRUE(f.hdf5);
  EXPECT_TRUE(parse_formats("csv").csv);
  EXPECT_THROW(parse_formats(""), InvalidInput);
  EXPECT_THROW(parse_formats("csv,"), InvalidInput);
  EXPECT_THROW(parse_formats("xlsx"), InvalidInput);
  EXPECT_THROW(parse_formats("csv,csv"), InvalidInput);
}

TEST(Grid, RoundSignificantRemovesUnitConversionNoiseOnly) {
  const double deg = M_PI / 180.0;
  EXPECT_EQ(round_significant((10.0 * deg) / deg), 10.0);
  EXPECT_EQ(round_significant(0.1 + 0.2), 0.3);
  EXPECT_EQ(round_significant(123.456789012345), 123.456789012345);
  EXPECT_EQ(round_significant(0.0), 0.0);
  EXPECT_TRUE(std::isnan(round_significant(std::nan(""))));
  EXPECT_NEAR(round_significant(1.0 / 3.0), 1.0 / 3.0, 1e-15);
}

TEST(Grid, WritesNpyFilesForEveryAxisAndField) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("pkm_grid_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  fs::create_directories(dir);
  Formats f{false, true, true};
  const auto names = write_grid(dir, small(), f, "vsi", "vsi");
  for (const char* n : {"beta.npy", "gamma.npy", "vsi.npy", "status.npy", "vsi.h5"}) {
    EXPECT_TRUE(fs::exists(dir / n)) << n;
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
  }
  std::ifstream in(dir / "vsi.npy", std::ios::binary);
  const std::string b((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t hl = le16(b, 8);
  EXPECT_NE(b.substr(10, hl).find("'shape': (3, 2)"), std::string::npos);
  double third = 0;
  std::memcpy(&third, b.data() + 10 + hl + 2 * sizeof(double), sizeof third);
  EXPECT_TRUE(std::isnan(third));  // no value where the pose is unreachable
  // HDF5 into a folder that does not exist: a message, not HDF5's error stack
  EXPECT_THROW(write_grid_hdf5(dir / "no" / "such" / "x.h5", small()), InvalidInput);
  fs::remove_all(dir);
}
