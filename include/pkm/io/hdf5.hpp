#pragma once
/// \file A small writer over the HDF5 C API (Debian's libhdf5-dev): datasets of doubles and bytes
/// with string attributes. HDF5's own error printing is off; every failure throws InvalidInput ("cannot write ...") with
/// the file and object named. Not thread-safe (Debian's serial HDF5): call from one thread.
/// io layer: outputs (result writers, above what they report; README layer table)
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace pkm::io {

class Hdf5File {
 public:
  /// Creates (truncates) the file.
  explicit Hdf5File(const std::filesystem::path& path);
  ~Hdf5File();
  Hdf5File(const Hdf5File&) = delete;
  Hdf5File& operator=(const Hdf5File&) = delete;

  /// A dataset `name` at the root (C-order shape), contiguous and uncompressed.
  void dataset(const std::string& name, const double* data, const std::vector<std::size_t>& shape);
  void dataset(const std::string& name, const std::uint8_t* data, const std::vector<std::size_t>& shape);
  /// An extendible 1-D dataset of doubles at the root (in chunks of `chunk_rows`, uncompressed),
  /// grown by append(); returns its index for append().
  std::size_t column(const std::string& name, std::size_t chunk_rows = 8192);
  /// Appends `n` values to column `index`.
  void append(std::size_t index, const double* data, std::size_t n);
  /// A variable-length UTF-8 string attribute on the dataset `object` ("/" for the file's root group).
  void attribute(const std::string& object, const std::string& name, const std::string& value);
  /// Closes the file (also done by the destructor; call it to see a failure).
  void close();

 private:
  std::filesystem::path path_;
  long long file_ = -1;  // hid_t
  std::vector<long long> columns_;    // hid_t of the extendible datasets
  std::vector<std::size_t> lengths_;  // their lengths
  std::vector<std::string> names_;
};

}  // namespace pkm::io
