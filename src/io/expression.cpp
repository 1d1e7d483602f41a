// io layer: machine files (the loader: builds a mechanism::Machine; README layer table)
#include "pkm/io/expression.hpp"
#include "pkm/io/text.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <fmt/format.h>
#include <numbers>
#include <vector>

// Grammar (recursive descent, one function per level):
//   expr    := term  { ('+' | '-') term }
//   term    := unary { ('*' | '/') unary }
//   unary   := '-' unary | power
//   power   := primary [ '^' unary ]            (right-associative: 2^3^2 = 2^9)
//   primary := number | name | name '(' expr { ',' expr } ')' | '(' expr ')'
// Unary minus binds looser than '^' (the usual mathematical reading): -2^2 = -(2^2) = -4, while
// 2^-1 = 0.5 (the exponent is a unary). Every nesting (parenthesis, argument, unary minus,
// exponent) passes through unary(), which counts depth, so "((((...", "-----..." and
// "2^2^2^..." stop at max_depth with an error instead of overflowing the stack.

namespace pkm::io {
namespace {

struct Function {
  const char* name;
  int arity;
  double (*f)(const double*);
};

const std::array<Function, 12> kFunctions{{
    {"sqrt", 1, [](const double* a) { return std::sqrt(a[0]); }},
    {"abs", 1, [](const double* a) { return std::abs(a[0]); }},
    {"sin", 1, [](const double* a) { return std::sin(a[0]); }},
    {"cos", 1, [](const double* a) { return std::cos(a[0]); }},
    {"tan", 1, [](const double* a) { return std::tan(a[0]); }},
    {"asin", 1, [](const double* a) { return std::asin(a[0]); }},
    {"acos", 1, [](const double* a) { return std::acos(a[0]); }},
    {"atan", 1, [](const double* a) { return std::atan(a[0]); }},
    {"atan2", 2, [](const double* a) { return std::atan2(a[0], a[1]); }},
    {"hypot", 2, [](const double* a) { return std::hypot(a[0], a[1]); }},
    {"min", 2, [](const double* a) { return std::min(a[0], a[1]); }},
    {"max", 2, [](const double* a) { return std::max(a[0], a[1]); }},
}};

const Function* find_function(const std::string& name) {
  for (const auto& f : kFunctions)
    if (name == f.name) return &f;
  return nullptr;
}

bool is_ident_start(char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_ident_char(char c) { return is_ident_start(c) || is_digit(c); }

/// Thrown inside the parser only; evaluate_expression turns it into a result.
struct Failure {
  std::string message;
  std::size_t position;
};

class Parser {
 public:
  Parser(const std::string& text, const Parameters& params, int max_depth)
      : s_(text), params_(params), max_depth_(max_depth) {}

  double parse() {
    skip();
    if (pos_ == s_.size()) fail("empty expression", pos_);
    const double v = expr();
    skip();
    if (pos_ != s_.size()) fail(fmt::format("unexpected '{}'", s_[pos_]), pos_);
    return v;
  }

 private:
  [[noreturn]] static void fail(const std::string& msg, std::size_t at) { throw Failure{msg, at}; }

  void skip() {
    while (pos_ < s_.size() && (s_[pos_] == ' ' || s_[pos_] == '\t' || s_[pos_] == '\n' || s_[pos_] == '\r')) ++pos_;
  }
  bool eat(char c) {
    skip();
    if (pos_ < s_.size() && s_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  /// A finite result of the operation that started at `at`, else an error naming it.
  static double finite(double v, const std::string& what, std::size_t at) {
    if (!std::isfinite(v)) fail(fmt::format("{} is not a finite number", what), at);
    return v;
  }

  double expr() {
    double v = term();
    for (;;) {
      skip();
      const std::size_t at = pos_;
      if (eat('+'))
        v = finite(v + term(), "sum", at);
      else if (eat('-'))
        v = finite(v - term(), "difference", at);
      else
        return v;
    }
  }

  double term() {
    double v = unary();
    for (;;) {
      skip();
      const std::size_t at = pos_;
      if (eat('*')) {
        v = finite(v * unary(), "product", at);
      } else if (eat('/')) {
        const double d = unary();
        if (d == 0.0) fail("division by zero", at);
        v = finite(v / d, "quotient", at);
      } else {
        return v;
      }
    }
  }

  double unary() {
    struct Guard {
      int& d;
      explicit Guard(int& x) : d(++x) {}
      ~Guard() { --d; }
    } guard(depth_);
    skip();
    if (depth_ > max_depth_) fail(fmt::format("expression nested deeper than {} levels", max_depth_), pos_);
    if (eat('-')) return -unary();
    return power();
  }

  double power() {
    const double base = primary();
    skip();
    const std::size_t at = pos_;
    if (!eat('^')) return base;
    const double e = unary();
    return finite(std::pow(base, e), fmt::format("{}^{}", base, e), at);
  }

  double primary() {
    skip();
    const std::size_t at = pos_;
    if (pos_ == s_.size()) fail("expression ends where a number, name or '(' was expected", at);
    const char c = s_[pos_];
    if (c == '(') {
      ++pos_;
      const double v = expr();
      if (!eat(')')) fail("missing ')'", pos_);
      return v;
    }
    if (is_digit(c) || c == '.') return number();
    if (is_ident_start(c)) return name();
    fail(fmt::format("unexpected '{}' where a number, name or '(' was expected", c), at);
  }

  // digits [ '.' digits ] | '.' digits, then optional [eE] [+-] digits. "2." and ".5" are fine.
  double number() {
    const std::size_t at = pos_;
    std::size_t i = pos_, digits = 0;
    while (i < s_.size() && is_digit(s_[i])) ++i, ++digits;
    if (i < s_.size() && s_[i] == '.') {
      ++i;
      while (i < s_.size() && is_digit(s_[i])) ++i, ++digits;
    }
    if (digits == 0) fail("'.' is not a number", at);
    if (i < s_.size() && (s_[i] == 'e' || s_[i] == 'E')) {
      std::size_t j = i + 1;
      if (j < s_.size() && (s_[j] == '+' || s_[j] == '-')) ++j;
      if (j == s_.size() || !is_digit(s_[j])) fail("exponent of a number needs digits", j);
      while (j < s_.size() && is_digit(s_[j])) ++j;
      i = j;
    }
    double v = 0;
    const auto r = std::from_chars(s_.data() + at, s_.data() + i, v);
    if (r.ec != std::errc() || r.ptr != s_.data() + i)
      fail(fmt::format("number '{}' is out of the range of a double", s_.substr(at, i - at)), at);
    pos_ = i;
    return finite(v, "number", at);
  }

  double name() {
    const std::size_t at = pos_;
    while (pos_ < s_.size() && is_ident_char(s_[pos_])) ++pos_;
    const std::string id = s_.substr(at, pos_ - at);
    skip();
    const bool call = pos_ < s_.size() && s_[pos_] == '(';
    if (const Function* f = find_function(id)) {
      if (!call) fail(fmt::format("function '{}' needs its argument{} in parentheses", id, f->arity > 1 ? "s" : ""), at);
      ++pos_;
      std::vector<double> args;
      skip();
      if (pos_ < s_.size() && s_[pos_] == ')') {
        ++pos_;
      } else {
        for (;;) {
          args.push_back(expr());
          if (eat(',')) continue;
          if (eat(')')) break;
          fail(fmt::format("expected ',' or ')' in the arguments of '{}'", id), pos_);
        }
      }
      if (static_cast<int>(args.size()) != f->arity)
        fail(fmt::format("'{}' takes {} argument{}, got {}", id, f->arity, f->arity > 1 ? "s" : "", args.size()), at);
      std::string call_text = id + "(";
      for (std::size_t k = 0; k < args.size(); ++k) call_text += fmt::format("{}{}", k ? ", " : "", args[k]);
      return finite(f->f(args.data()), call_text + ")", at);
    }
    if (call) fail(fmt::format("unknown function '{}'", id), at);
    if (id == "pi") return std::numbers::pi;
    if (id == "deg") return std::numbers::pi / 180.0;
    const auto it = params_.find(id);
    if (it == params_.end()) fail(fmt::format("unknown name '{}'", id), at);
    return finite(it->second, fmt::format("parameter '{}'", id), at);
  }

  const std::string& s_;
  const Parameters& params_;
  int max_depth_;
  int depth_ = 0;
  std::size_t pos_ = 0;
};

}  // namespace

ExpressionResult evaluate_expression(const std::string& text, const Parameters& params, int max_depth) {
  ExpressionResult r;
  try {
    r.value = Parser(text, params, max_depth).parse();
    r.ok = true;
  } catch (const Failure& f) {
    r.ok = false;
    r.position = f.position;
    r.error = fmt::format("{} at character {}", printable(f.message, 160), f.position);
  }
  return r;
}

bool is_parameter_name(const std::string& name) {
  if (name.empty() || !is_ident_start(name[0])) return false;
  for (char c : name)
    if (!is_ident_char(c)) return false;
  return name != "pi" && name != "deg" && find_function(name) == nullptr;
}

}  // namespace pkm::io
