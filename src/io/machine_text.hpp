#pragma once
// Private helper of the machine-file loaders (format 1 and the dedicated ones): reads a file's
// text within the documented size limit, checks that it is UTF-8, and parses it as exactly one
// YAML document. Every failure is InvalidInput naming the file (and line:column where there
// is one); nothing here throws a std::filesystem or YAML exception.
// io layer: machine files (the loader: builds a mechanism::Machine; README layer table)
#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <string>

namespace pkm::io::detail {

/// Largest machine file pkm reads (docs/machine-format.md, "Limits on inputs"): a machine is a
/// few kB; the limit bounds the YAML parser's memory and time on hostile files.
inline constexpr std::size_t max_machine_file_bytes = 1u << 20;

/// The text of the machine file `path`: InvalidInput when it is missing, not a regular file,
/// unreadable (a symlink loop, a name too long), larger than max_machine_file_bytes.
std::string read_machine_text(const std::string& path);

/// InvalidInput at the line and column of the first byte sequence of `text` that is not UTF-8.
void require_utf8(const std::string& text, const std::string& label);

/// `text` parsed as YAML: InvalidInput when it is not UTF-8, not YAML, or holds more than one
/// document (a second document after `---` would otherwise be silently ignored).
YAML::Node parse_one_document(const std::string& text, const std::string& label);

}  // namespace pkm::io::detail
