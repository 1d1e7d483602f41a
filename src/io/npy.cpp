// io layer: outputs (result writers, above what they report; README layer table)
#include "pkm/io/npy.hpp"

#include <fmt/format.h>

#include <bit>
#include <cstdio>
#include <cstring>

#include "pkm/core/error.hpp"

namespace pkm::io {

namespace {

static_assert(std::endian::native == std::endian::little || std::endian::native == std::endian::big);

std::string header(const char* descr, const std::vector<std::size_t>& shape) {
  std::string s = "(";
  for (std::size_t k = 0; k < shape.size(); ++k) s += fmt::format("{}{}", k ? ", " : "", shape[k]);
  if (shape.size() == 1) s += ",";
  s += ")";
  return fmt::format("{{'descr': '{}', 'fortran_order': False, 'shape': {}, }}", descr, s);
}

/// Magic, version 1.0, the header length and the header, padded with spaces and ending in
/// '\n' to a multiple of 64 bytes (the alignment NumPy itself writes); a shape of up to three
/// dimensions keeps the header far below format 1.0's 65535 bytes.
std::string preamble(const char* descr, const std::vector<std::size_t>& shape) {
  std::string h = header(descr, shape);
  const std::size_t pre = 10;
  require(h.size() < 60000, "npy: header too long for format 1.0");
  const std::size_t total = (pre + h.size() + 1 + 63) / 64 * 64;
  h.append(total - pre - h.size() - 1, ' ');
  h += '\n';
  std::string out("\x93NUMPY", 6);
  out.push_back(1);
  out.push_back(0);
  const std::size_t len = h.size();
  for (std::size_t b = 0; b < 2; ++b) out.push_back(static_cast<char>((len >> (8 * b)) & 0xff));
  return out + h;
}

std::size_t count_of(const std::vector<std::size_t>& shape) {
  std::size_t count = 1;
  for (auto d : shape) count *= d;
  return count;
}

template <class T>
std::string bytes(const char* descr, const T* data, std::size_t n, const std::vector<std::size_t>& shape) {
  require(count_of(shape) == n, fmt::format("npy: {} values for a shape of {} entries", n, count_of(shape)));
  std::string out = preamble(descr, shape);
  const std::size_t off = out.size();
  out.resize(off + n * sizeof(T));
  if (n) std::memcpy(out.data() + off, data, n * sizeof(T));
  if constexpr (sizeof(T) > 1) {
    if (std::endian::native == std::endian::big)
      for (std::size_t k = 0; k < n; ++k) {
        char* p = out.data() + off + k * sizeof(T);
        for (std::size_t i = 0, j = sizeof(T) - 1; i < j; ++i, --j) std::swap(p[i], p[j]);
      }
  }
  return out;
}

template <class T>
void write(const std::filesystem::path& path, const char* descr, const T* data, std::size_t n,
           const std::vector<std::size_t>& shape) {
  require(count_of(shape) == n, fmt::format("npy: {} values for a shape of {} entries", n, count_of(shape)));
  const std::string head = sizeof(T) > 1 && std::endian::native == std::endian::big ? bytes(descr, data, n, shape)
                                                                                     : preamble(descr, shape);
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw InvalidInput(fmt::format("cannot write {}: check the folder exists and is writable", path.string()));
  bool ok = std::fwrite(head.data(), 1, head.size(), f) == head.size();
  if (ok && head.size() == preamble(descr, shape).size() && n)  // the data itself, little-endian in memory
    ok = std::fwrite(data, sizeof(T), n, f) == n;
  const bool closed = std::fclose(f) == 0;
  if (!ok || !closed) throw InvalidInput(fmt::format("cannot write {} (disk full?)", path.string()));
}

}  // namespace

std::string npy_bytes(const double* data, std::size_t n, const std::vector<std::size_t>& shape) {
  return bytes("<f8", data, n, shape);
}

std::string npy_bytes(const std::uint8_t* data, std::size_t n, const std::vector<std::size_t>& shape) {
  return bytes("|u1", data, n, shape);
}

void write_npy(const std::filesystem::path& path, const double* data, std::size_t n, const std::vector<std::size_t>& shape) {
  write(path, "<f8", data, n, shape);
}

void write_npy(const std::filesystem::path& path, const std::uint8_t* data, std::size_t n,
               const std::vector<std::size_t>& shape) {
  write(path, "|u1", data, n, shape);
}

}  // namespace pkm::io
