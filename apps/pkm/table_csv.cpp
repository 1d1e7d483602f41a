#include "table_csv.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "pkm/core/error.hpp"
#include "pkm/io/text.hpp"

namespace pkm::cli {

namespace {

std::string_view trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

/// Most columns a table may have (a states file of a 20-coordinate machine has about 70).
constexpr std::size_t kMaxColumns = 1000;

}  // namespace

TableReader::TableReader(std::string path, std::string flag) : path_(std::move(path)), flag_(std::move(flag)), f_(path_) {
  if (!f_) throw InvalidInput(fmt::format("{}: cannot open '{}'", flag_, path_));
  if (!std::getline(f_, line_)) throw InvalidInput(fmt::format("{}: empty file (expected a header of column names)", path_));
  line_no_ = 1;
  if (line_.rfind("\xEF\xBB\xBF", 0) == 0) line_.erase(0, 3);  // a UTF-8 byte-order mark (spreadsheet "CSV UTF-8")
  header_ = std::string(trim(line_));
  if (io::first_invalid_utf8(header_) != std::string::npos)
    throw InvalidInput(fmt::format("{}:1: the header is not UTF-8 text", path_));
  std::size_t pos = 0;
  while (true) {
    const auto comma = header_.find(',', pos);
    const std::string name(trim(std::string_view(header_).substr(pos, comma == std::string::npos ? std::string::npos : comma - pos)));
    if (name.empty())
      throw InvalidInput(fmt::format("{}:1: column {} has no name (header '{}')", path_, names_.size() + 1,
                                     io::printable(header_, 80)));
    if (std::find(names_.begin(), names_.end(), name) != names_.end())
      throw InvalidInput(fmt::format("{}:1: column '{}' is given twice", path_, io::printable(name, 40)));
    names_.push_back(name);
    if (names_.size() > kMaxColumns) throw InvalidInput(fmt::format("{}:1: more than {} columns", path_, kMaxColumns));
    if (comma == std::string::npos) break;
    pos = comma + 1;
  }
}

int TableReader::column(std::string_view name) const {
  const auto it = std::find(names_.begin(), names_.end(), name);
  return it == names_.end() ? -1 : static_cast<int>(it - names_.begin());
}

bool TableReader::next(std::vector<double>& values, std::vector<int>& lines, std::size_t max_rows) {
  values.clear();
  lines.clear();
  const std::size_t n = names_.size();
  while (lines.size() < max_rows && std::getline(f_, line_)) {
    if (line_no_ == std::numeric_limits<int>::max()) throw InvalidInput(fmt::format("{}: more than {} lines", path_, line_no_));
    ++line_no_;
    const std::string_view s = trim(line_);
    if (s.empty()) continue;
    const auto commas = static_cast<std::size_t>(std::count(s.begin(), s.end(), ','));
    if (commas + 1 != n)
      throw InvalidInput(fmt::format("{}:{}: expected {} comma-separated values, got {}", path_, line_no_, n, commas + 1));
    std::size_t pos = 0;
    for (std::size_t c = 0; c < n; ++c) {
      const auto comma = s.find(',', pos);
      const std::string t(trim(s.substr(pos, comma == std::string_view::npos ? std::string_view::npos : comma - pos)));
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(t.c_str(), &end);
      if (t.empty() || end != t.c_str() + t.size())
        throw InvalidInput(fmt::format("{}:{}: column {} ({}) is not a number: '{}'", path_, line_no_, c + 1, names_[c],
                                       io::printable(t, 40)));
      if (!std::isfinite(v))
        throw InvalidInput(fmt::format("{}:{}: column {} ({}) must be finite, got '{}'", path_, line_no_, c + 1, names_[c], t));
      values.push_back(v);
      pos = comma + 1;
    }
    lines.push_back(line_no_);
  }
  count_ += lines.size();
  return !lines.empty();
}

}  // namespace pkm::cli
