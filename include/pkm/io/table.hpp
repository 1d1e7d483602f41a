#pragma once
/// \file Tables of doubles (one row per trajectory point or state) written block by block, in
/// bounded memory, as CSV (shortest round-trip digits), a NumPy structured `.npy` (a record
/// array: `np.load(f)["t"]`) or HDF5 (one 1-D dataset per column). The file is staged: it
/// appears complete at commit() or not at all.
/// io layer: outputs (result writers, above what they report; README layer table)
#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "pkm/io/output.hpp"

namespace pkm::io {

enum class TableFormat { csv, npy, hdf5 };

/// `--format` of a command writing one table file: csv, npy or hdf5; empty: from the extension
/// of `out` (.npy, .h5 or .hdf5; anything else CSV). Throws InvalidInput on an unknown name or
/// when the extension names another format than `--format`.
TableFormat table_format(const std::string& option, const std::filesystem::path& out);

struct TableColumn {
  std::string name;  ///< CSV header, npy field, HDF5 dataset
  std::string unit;  ///< HDF5 attribute `units`
};

class Hdf5File;

class TableWriter {
 public:
  /// Opens the staged file. `attributes` go to the HDF5 root group (ignored by the other forms).
  TableWriter(const std::filesystem::path& path, std::vector<TableColumn> columns, TableFormat format,
              std::vector<std::pair<std::string, std::string>> attributes = {});
  ~TableWriter();
  TableWriter(const TableWriter&) = delete;
  TableWriter& operator=(const TableWriter&) = delete;

  /// Appends `n` rows, row-major (n x columns doubles). A NaN is an empty CSV cell.
  void append(const double* rows, std::size_t n);
  /// Completes the file (the npy shape, the HDF5 attributes) and moves it onto its path.
  void commit();
  std::size_t rows() const { return rows_; }

 private:
  std::filesystem::path path_;
  std::vector<TableColumn> columns_;
  TableFormat format_;
  std::vector<std::pair<std::string, std::string>> attributes_;
  AtomicFile file_;
  std::unique_ptr<Hdf5File> h5_;
  std::size_t rows_ = 0;
  std::size_t header_bytes_ = 0;  // npy
  std::string buffer_;
  std::vector<double> column_buffer_;
};

/// The header of a structured `.npy` of float64 fields `names` and `rows` records, padded to
/// `min_bytes` (so that a placeholder can be overwritten by the final one). Format 1.0 for ASCII
/// names, 3.0 (UTF-8 header) otherwise.
std::string npy_table_header(const std::vector<std::string>& names, std::size_t rows, std::size_t min_bytes = 0);

}  // namespace pkm::io
