#pragma once
// A CSV table whose columns are found by name (the states of `pkm inverse-dynamics` for any
// machine, tool paths): one header line of names, then rows of finite numbers. Read in chunks
// of bounded size, so that memory does not grow with the file.
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

namespace pkm::cli {

class TableReader {
 public:
  /// Opens `path` (given with the flag `flag`, for messages) and reads its header: names
  /// separated by commas, spaces around them ignored. Throws InvalidInput: cannot open, empty
  /// file, an empty or repeated name (naming its column).
  TableReader(std::string path, std::string flag);

  const std::vector<std::string>& columns() const { return names_; }
  /// The column named `name`, or -1.
  int column(std::string_view name) const;
  /// The header line as written (trimmed).
  const std::string& header() const { return header_; }

  /// Replaces `values` by the next up to `max_rows` rows (row-major, columns().size() per row) and
  /// `lines` by their line numbers (1 = header); blank lines are skipped. Returns false at the end.
  /// Throws InvalidInput "<path>:<line>: column <c> (<name>) is not a number: '...'" (or not
  /// finite), or "<path>:<line>: expected <n> comma-separated values, got <m>".
  bool next(std::vector<double>& values, std::vector<int>& lines, std::size_t max_rows);
  std::size_t count() const { return count_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_, flag_, line_, header_;
  std::vector<std::string> names_;
  std::ifstream f_;
  int line_no_ = 0;
  std::size_t count_ = 0;
};

}  // namespace pkm::cli
