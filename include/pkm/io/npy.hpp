#pragma once
/// \file NumPy's `.npy` format (format 1.0), written
/// without a library, little-endian: numpy.load reads it (https://numpy.org/doc/stable/reference/generated/numpy.lib.format.html).
/// io layer: outputs (result writers, above what they report; README layer table)
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace pkm::io {

/// The bytes of a `.npy` file holding `n` doubles (`<f8`) of C-order shape `shape`.
std::string npy_bytes(const double* data, std::size_t n, const std::vector<std::size_t>& shape);
/// The same for unsigned bytes (`|u1`).
std::string npy_bytes(const std::uint8_t* data, std::size_t n, const std::vector<std::size_t>& shape);

/// Writes such a file straight from memory (no copy of the data). Throws InvalidInput.
void write_npy(const std::filesystem::path& path, const double* data, std::size_t n, const std::vector<std::size_t>& shape);
void write_npy(const std::filesystem::path& path, const std::uint8_t* data, std::size_t n,
               const std::vector<std::size_t>& shape);

}  // namespace pkm::io
