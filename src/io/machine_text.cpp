// io layer: machine files (the loader: builds a mechanism::Machine; README layer table)
#include "machine_text.hpp"

#include <fmt/format.h>
#include <yaml-cpp/eventhandler.h>

#include <algorithm>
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

namespace {

/// Counts the documents of a YAML stream and notes where each starts (yaml-cpp's event parser).
struct DocumentStarts : YAML::EventHandler {
  std::vector<YAML::Mark> starts;
  void OnDocumentStart(const YAML::Mark& m) override { starts.push_back(m); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

/// True when line `line` (0-based) of `text` starts with whitespace that holds a tab.
bool tab_indented(const std::string& text, int line) {
  std::size_t at = 0;
  for (int l = 0; l < line && at != std::string::npos; ++l) {
    at = text.find('\n', at);
    if (at != std::string::npos) ++at;
  }
  if (at == std::string::npos || line < 0) return false;
  for (; at < text.size() && (text[at] == ' ' || text[at] == '\t'); ++at)
    if (text[at] == '\t') return true;
  return false;
}

std::string invalid_yaml(const std::string& text, const std::string& label, const YAML::Mark& mark,
                         const std::string& what) {
  return fmt::format("{}:{}:{}: not a valid YAML file: {}{}", label, mark.line + 1, mark.column + 1, what,
                     tab_indented(text, mark.line) ? " (this line is indented with a tab: YAML indents with spaces)"
                                                   : "");
}

}  // namespace

YAML::Node parse_one_document(const std::string& text, const std::string& label) {
  if (text.size() > max_machine_file_bytes)
    throw InvalidInput(fmt::format("{}: the machine text has {} bytes; pkm reads machine files of at most {} bytes (1 MiB)",
                                   label, text.size(), max_machine_file_bytes));
  require_utf8(text, label);
  // At most two documents are read, by the event parser, not by YAML::LoadAll: on some invalid
  // text (a ',' where a node should start) yaml-cpp 0.7's LoadAll loops for ever, adding empty
  // documents without reading on (yaml-cpp issue 1040; found by fuzz/format1). There the parser
  // starts the next document where the last one started: no progress, an error at that place.
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    DocumentStarts docs;
    for (int n = 0; n < 2 && parser.HandleNextDocument(docs); ++n) {
    }
    if (docs.starts.size() > 1) {
      const YAML::Mark& first = docs.starts[0];
      const YAML::Mark& second = docs.starts[1];
      if (second.pos == first.pos) {
        const auto at = static_cast<std::size_t>(std::max(first.pos, 0));
        throw InvalidInput(invalid_yaml(text, label, first,
                                        at < text.size() ? fmt::format("unexpected '{}' where a node should start",
                                                                       printable(text.substr(at, 1)))
                                                         : std::string("no node where one should start")));
      }
      throw InvalidInput(fmt::format("{}{}: a second YAML document (after '---'); a machine file holds one document", label,
                                     second.line >= 0 ? fmt::format(":{}:{}", second.line + 1, second.column + 1) : ""));
    }
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InvalidInput(invalid_yaml(text, label, e.mark, e.msg));
  }
}

}  // namespace pkm::io::detail
