// io layer: outputs (result writers, above what they report; README layer table)
#include "pkm/io/table.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>

#include "pkm/core/error.hpp"
#include "pkm/io/hdf5.hpp"

namespace pkm::io {

TableFormat table_format(const std::string& option, const std::filesystem::path& out) {
  std::string ext = out.extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const TableFormat by_ext = ext == ".npy" ? TableFormat::npy
                             : ext == ".h5" || ext == ".hdf5" ? TableFormat::hdf5
                                                              : TableFormat::csv;
  if (option.empty()) return by_ext;
  TableFormat f;
  if (option == "csv") f = TableFormat::csv;
  else if (option == "npy") f = TableFormat::npy;
  else if (option == "hdf5" || option == "h5") f = TableFormat::hdf5;
  else throw InvalidInput(fmt::format("--format: '{}' is not a format: give csv, npy or hdf5", option));
  const bool named = ext == ".npy" || ext == ".h5" || ext == ".hdf5" || ext == ".csv";
  if (named && f != by_ext)
    throw InvalidInput(fmt::format("--format {} but --out {} names another format by its extension", option, out.string()));
  return f;
}

namespace {

/// A Python string literal of `s` (single quotes; quote, backslash and control bytes escaped).
std::string py_literal(const std::string& s) {
  std::string o = "'";
  for (unsigned char c : s) {
    if (c == '\'' || c == '\\') {
      o += '\\';
      o += static_cast<char>(c);
    } else if (c < 0x20 || c == 0x7f) {
      o += fmt::format("\\x{:02x}", c);
    } else {
      o += static_cast<char>(c);
    }
  }
  return o + "'";
}

}  // namespace

std::string npy_table_header(const std::vector<std::string>& names, std::size_t rows, std::size_t min_bytes) {
  bool ascii = true;
  std::string descr = "[";
  for (std::size_t k = 0; k < names.size(); ++k) {
    for (unsigned char c : names[k]) ascii = ascii && c < 0x80;
    descr += fmt::format("{}({}, '<f8')", k ? ", " : "", py_literal(names[k]));
  }
  descr += "]";
  // the row count right-aligned in 20 characters: the final header has the placeholder's size
  std::string h = fmt::format("{{'descr': {}, 'fortran_order': False, 'shape': ({:>20},), }}", descr, rows);
  const std::size_t pre = ascii ? 10 : 12;  // format 1.0: 2-byte length; 3.0 (UTF-8): 4-byte length
  std::size_t total = (pre + h.size() + 1 + 63) / 64 * 64;
  while (total < min_bytes) total += 64;
  h.append(total - pre - h.size() - 1, ' ');
  h += '\n';
  std::string out("\x93NUMPY", 6);
  out.push_back(static_cast<char>(ascii ? 1 : 3));
  out.push_back(0);
  const std::size_t len = h.size();
  require(!ascii || len < 65536, "npy: too many columns for a format 1.0 header");
  for (std::size_t b = 0; b < (ascii ? 2u : 4u); ++b) out.push_back(static_cast<char>((len >> (8 * b)) & 0xff));
  return out + h;
}

TableWriter::TableWriter(const std::filesystem::path& path, std::vector<TableColumn> columns, TableFormat format,
                         std::vector<std::pair<std::string, std::string>> attributes)
    : path_(path), columns_(std::move(columns)), format_(format), attributes_(std::move(attributes)), file_(path) {
  require(!columns_.empty(), "table: no columns");
  std::vector<std::string> names;
  for (const auto& c : columns_) names.push_back(c.name);
  if (format_ == TableFormat::csv) {
    std::string h;
    for (std::size_t k = 0; k < names.size(); ++k) h += (k ? "," : "") + names[k];
    file_.write(h + "\n");
  } else if (format_ == TableFormat::npy) {
    const std::string h = npy_table_header(names, 0);
    header_bytes_ = h.size();
    file_.write(h);
  } else {
    for (std::size_t k = 0; k < names.size(); ++k)
      for (std::size_t j = 0; j < k; ++j)
        if (names[j] == names[k]) throw InvalidInput(fmt::format("{}: two columns are named '{}'", path.string(), names[k]));
    for (const auto& c : columns_)
      if (c.name.empty() || c.name.find('/') != std::string::npos || c.name == ".")
        throw InvalidInput(fmt::format("{}: the column name '{}' cannot name an HDF5 dataset", path.string(), c.name));
    h5_ = std::make_unique<Hdf5File>(file_.hand_over());  // the columns come with the first rows
  }
}

TableWriter::~TableWriter() = default;

void TableWriter::append(const double* rows, std::size_t n) {
  const std::size_t nc = columns_.size();
  if (n == 0) return;
  if (format_ == TableFormat::csv) {
    // in blocks of rows: the text buffer stays small whatever the chunk
    constexpr std::size_t kRows = 2048;
    buffer_.resize(std::min(n, kRows) * nc * 25 + 16);
    for (std::size_t r0 = 0; r0 < n; r0 += kRows) {
      char* p = buffer_.data();
      for (std::size_t r = r0; r < std::min(n, r0 + kRows); ++r) {
        for (std::size_t c = 0; c < nc; ++c) {
          if (c) *p++ = ',';
          const double v = rows[r * nc + c];
          if (!std::isnan(v)) p = std::to_chars(p, p + 24, v).ptr;
        }
        *p++ = '\n';
      }
      file_.write(std::string_view(buffer_.data(), static_cast<std::size_t>(p - buffer_.data())));
    }
  } else if (format_ == TableFormat::npy) {
    // records of float64 fields, little-endian, packed: the row-major values themselves
    static_assert(sizeof(double) == 8);
    file_.write(std::string_view(reinterpret_cast<const char*>(rows), n * nc * sizeof(double)));
  } else {
    if (rows_ == 0)  // chunks the size of the first block (a short table stays small), 64 .. 65536 rows
      for (const auto& c : columns_) h5_->column(c.name, std::clamp<std::size_t>(n, 64, 65536));
    std::vector<double>& col = column_buffer_;
    col.resize(n);
    for (std::size_t c = 0; c < nc; ++c) {
      for (std::size_t r = 0; r < n; ++r) col[r] = rows[r * nc + c];
      h5_->append(c, col.data(), n);
    }
  }
  rows_ += n;
}

void TableWriter::commit() {
  if (format_ == TableFormat::npy) {
    std::vector<std::string> names;
    for (const auto& c : columns_) names.push_back(c.name);
    const std::string h = npy_table_header(names, rows_, header_bytes_);
    require(h.size() == header_bytes_, "npy: the final header does not fit its placeholder");
    file_.rewrite(0, h);
  } else if (format_ == TableFormat::hdf5) {
    if (rows_ == 0)
      for (const auto& c : columns_) h5_->column(c.name, 64);
    std::string names;
    for (const auto& c : columns_) names += (names.empty() ? "" : ",") + c.name;
    h5_->attribute("/", "columns", names);
    for (const auto& c : columns_) h5_->attribute(c.name, "units", c.unit);
    for (const auto& [k, v] : attributes_) h5_->attribute("/", k, v);
    h5_->close();
  }
  file_.commit();
}

}  // namespace pkm::io
