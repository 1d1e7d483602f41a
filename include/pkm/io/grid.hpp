#pragma once
/// \file Gridded results (maps and volumes over 1 to 3 task coordinates) and the three forms
/// they are written in: CSV rows (shortest round-trip digits), NumPy `.npy` arrays and one
/// HDF5 file. Every form holds the same doubles: a CSV value read back equals the binary one.
/// io layer: outputs (result writers, above what they report; README layer table)
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "pkm/io/output.hpp"

namespace pkm::io {

/// One grid coordinate: its task coordinate's name, unit ("mm", "deg") and values in that unit.
struct GridAxis {
  std::string name, unit;
  std::vector<double> values;
};

/// One value per grid point, in C order over the axes (the last axis fastest); NaN where the
/// point has no value (its status says why).
struct GridField {
  std::string name;  ///< CSV column, `.npy` file stem and HDF5 dataset name
  std::string unit;  ///< e.g. "1/(N*mm)", "kg", "1" (HDF5 attribute `units`)
  std::string description;  ///< HDF5 attribute `description`
  std::vector<double> values;
};

/// A grid of results: 1..3 axes (the first slowest), fields, a status per point (the codes of
/// pkm::PoseStatus: 0 ok, 1 unreachable, 2 singular, 3 ill-conditioned, 4 limit) and text
/// attributes (machine, pose, wrench, version, ...) kept by HDF5 and listed in CSV by nobody.
struct GridData {
  std::vector<GridAxis> axes;
  std::vector<GridField> fields;
  std::vector<std::uint8_t> status;
  std::vector<std::pair<std::string, std::string>> attributes;
  std::size_t size() const;
  /// Throws Error unless every field and the status have size() entries and 1..3 axes.
  void check() const;
};

/// The output forms of a map or table command (`--format`).
struct Formats {
  bool csv = true, npy = false, hdf5 = false;
};
/// Parses `--format`: a comma-separated list of csv, npy, hdf5 (e.g. "npy,hdf5"). Throws InvalidInput.
Formats parse_formats(const std::string& text);

/// `v` rounded to `digits` significant decimal digits (the double nearest its %.{digits}g text):
/// grid coordinates converted from radians to degrees lose their last-bit noise (10.000000000000002
/// becomes 10) before they are written in every form.
double round_significant(double v, int digits = 15);

/// Appends the shortest text that reads back as exactly `v` (std::to_chars); "" for NaN.
void append_shortest(std::string& out, double v);

/// CSV text: header `<axis>_<unit>,...,<field>,...,status`, then one row per point in C order
/// (shortest round-trip digits; a NaN value is an empty cell; status as text: ok, unreachable,
/// singular, ill-conditioned, limit). Rows are formatted in parallel, in blocks.
std::vector<std::string> grid_csv_blocks(const GridData& g);
/// Writes grid_csv_blocks() to `path` (a staged output: no partial file survives an error).
void write_grid_csv(const std::filesystem::path& path, const GridData& g);

/// `.npy` files into `dir`: `<field><suffix>.npy` (float64, shape of the grid), `<status_name><suffix>.npy`
/// (uint8), and one 1-D float64 `<axis>.npy` per axis. NumPy's format 1.0.
void write_grid_npy(const std::filesystem::path& dir, const GridData& g, const std::string& status_name = "status",
                    const std::string& suffix = "");

/// One HDF5 file: a dataset per axis (1-D), per field and `status` (shape of the grid), attributes
/// `units`/`description` on each, the grid's attributes on the root group and `axes` (the axis names
/// in order). Throws InvalidInput if HDF5 fails (a message, not HDF5's error stack).
void write_grid_hdf5(const std::filesystem::path& path, const GridData& g);

/// Writes the requested forms; CSV to `<csv_stem>.csv`, npy via write_grid_npy, HDF5 to `<h5_stem>.h5`.
/// Returns the file names written (relative to `dir`).
std::vector<std::string> write_grid(const std::filesystem::path& dir, const GridData& g, const Formats& f,
                                    const std::string& csv_stem, const std::string& h5_stem,
                                    const std::string& status_name = "status", const std::string& suffix = "");

}  // namespace pkm::io
