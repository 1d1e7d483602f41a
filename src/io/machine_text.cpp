// io layer: machine files (the loader: builds a mechanism::Machine; README layer table)
#include "machine_text.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "pkm/core/error.hpp"
#include "pkm/io/text.hpp"

namespace fs = std::filesystem;

namespace pkm::io::detail {

std::string read_machine_text(const std::string& path) {
  const std::string shown = printable(path);
  std::error_code ec;
  const auto st = fs::status(path, ec);
  if (ec && ec != std::errc::no_such_file_or_directory)
    throw InvalidInput(fmt::format("machine file {} cannot be read: {}", shown, ec.message()));
  if (!fs::exists(st)) throw InvalidInput(fmt::format("machine file {} does not exist", shown));
  if (!fs::is_regular_file(st)) throw InvalidInput(fmt::format("machine file {} is not a regular file", shown));
  const auto size = fs::file_size(path, ec);
  if (ec) throw InvalidInput(fmt::format("machine file {} cannot be read: {}", shown, ec.message()));
  if (size > max_machine_file_bytes)
    throw InvalidInput(fmt::format("machine file {} has {} bytes; pkm reads machine files of at most {} bytes (1 MiB)",
                                   shown, size, max_machine_file_bytes));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InvalidInput(fmt::format("machine file {} cannot be read (missing or not readable)", shown));
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void require_utf8(const std::string& text, const std::string& label) {
  const std::size_t bad = first_invalid_utf8(text);
  if (bad == std::string::npos) return;
  int line = 1, column = 1;
  for (std::size_t i = 0; i < bad; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) {
      ++column;  // count characters, not continuation bytes
    }
  }
  throw InvalidInput(fmt::format("{}:{}:{}: the file is not UTF-8 text (byte 0x{:02X} here); names and every other "
                                 "text must be valid UTF-8",
                                 label, line, column, static_cast<unsigned char>(text[bad])));
}

YAML::Node parse_one_document(const std::string& text, const std::string& label) {
  if (text.size() > max_machine_file_bytes)
    throw InvalidInput(fmt::format("{}: the machine text has {} bytes; pkm reads machine files of at most {} bytes (1 MiB)",
                                   label, text.size(), max_machine_file_bytes));
  require_utf8(text, label);
  std::vector<YAML::Node> docs;
  try {
    docs = YAML::LoadAll(text);
  } catch (const YAML::Exception& e) {
    throw InvalidInput(fmt::format("{}:{}:{}: not a valid YAML file: {}", label, e.mark.line + 1, e.mark.column + 1, e.msg));
  }
  if (docs.size() > 1) {
    const auto mark = docs[1].Mark();
    throw InvalidInput(fmt::format("{}{}: a second YAML document (after '---'); a machine file holds one document", label,
                                   mark.line >= 0 ? fmt::format(":{}:{}", mark.line + 1, mark.column + 1) : ""));
  }
  return docs.empty() ? YAML::Node() : docs.front();
}

}  // namespace pkm::io::detail
