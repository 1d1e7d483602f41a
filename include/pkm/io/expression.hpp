#pragma once
/// \file Numbers and expressions of machine files (format pkm-machine/1): `+ - * / ^` (power,
/// right-associative), unary minus, parentheses, the constants `pi` and `deg` (= pi/180), and
/// the functions sqrt abs sin cos tan asin acos atan atan2(y, x) hypot(a, b) min(a, b)
/// max(a, b), over named parameters. Trigonometry in radians. A recursive-descent parser with a
/// nesting limit: hostile input ends in an error, never a crash.
/// io layer: machine files (the loader: builds a mechanism::Machine; README layer table)
#include <map>
#include <string>

namespace pkm::io {

/// Parameter values by name (already evaluated).
using Parameters = std::map<std::string, double>;

/// The result of evaluating one expression: a finite value, or an error message that names the
/// problem and the character position (0-based) where it was found.
struct ExpressionResult {
  bool ok = false;
  double value = 0;
  std::string error;  ///< e.g. "unknown name 'l4' at character 5"
  std::size_t position = 0;
};

/// Evaluates `text` over `params`. Fails (never throws) on a syntax error, an unknown name, a
/// wrong argument count, a non-finite result (division by zero, sqrt(-1), overflow), or nesting
/// deeper than `max_depth`.
ExpressionResult evaluate_expression(const std::string& text, const Parameters& params, int max_depth = 200);

/// True when `name` may name a parameter: an identifier ([A-Za-z_][A-Za-z0-9_]*) other than
/// pi, deg and the function names.
bool is_parameter_name(const std::string& name);

}  // namespace pkm::io
