#pragma once
/// \file Text checks for messages and outputs: UTF-8 validity, and a printable, bounded form
/// of any user-given text (a name, a path, an expression) so that a message stays a few lines
/// and JSON never receives invalid UTF-8.
/// io layer: machine files (the loader: builds a mechanism::Machine; README layer table)
#include <cstddef>
#include <string>
#include <string_view>

namespace pkm::io {

/// Index of the first byte of `s` that does not start a valid UTF-8 sequence (overlong forms,
/// surrogates and code points above U+10FFFF are invalid), or std::string::npos.
std::size_t first_invalid_utf8(std::string_view s);
inline bool is_utf8(std::string_view s) { return first_invalid_utf8(s) == std::string::npos; }

/// `s` with every invalid UTF-8 byte and control character written as \xNN, cut to at most
/// `max_chars` characters (then "... (N bytes)" is appended).
std::string printable(std::string_view s, std::size_t max_chars = 120);

}  // namespace pkm::io
