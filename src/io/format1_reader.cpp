// io layer: machine files (the loader: builds a mechanism::Machine; README layer table)
#include "format1_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fmt/format.h>
#include <set>

#include "pkm/core/error.hpp"
#include "pkm/io/text.hpp"

namespace pkm::io::detail {

bool is_identifier(const std::string& s) {
  const auto start = [](char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_'; };
  if (s.empty() || !start(s[0])) return false;
  return std::all_of(s.begin(), s.end(), [&](char c) { return start(c) || (c >= '0' && c <= '9'); });
}

mechanism::Place Format1Reader::place(const YAML::Node& node) const {
  mechanism::Place p;
  p.file = label_;
  if (node.IsDefined()) {
    const auto m = node.Mark();
    if (m.line >= 0) {
      p.line = m.line + 1;
      p.column = m.column + 1;
    }
  }
  return p;
}

std::string near_names(const std::string& name, const std::vector<std::string>& names, const std::string& what) {
  if (names.empty()) return fmt::format("{}: none", what);
  // Levenshtein distance, bounded work: names are short
  auto distance = [](const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
      std::size_t diag = row[0];
      row[0] = i;
      for (std::size_t j = 1; j <= b.size(); ++j) {
        const std::size_t up = row[j];
        row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
        diag = up;
      }
    }
    return row[b.size()];
  };
  std::vector<std::pair<std::size_t, std::size_t>> best;  // (distance, index)
  for (std::size_t k = 0; k < names.size(); ++k)
    if (names[k].size() < 64 && name.size() < 64) best.emplace_back(distance(name, names[k]), k);
  std::stable_sort(best.begin(), best.end());
  std::string close;
  for (std::size_t k = 0; k < best.size() && k < 3 && best[k].first <= std::max<std::size_t>(1, name.size() / 3) && best[k].first < name.size(); ++k)
    close += fmt::format("{}{}", close.empty() ? "" : ", ", printable(names[best[k].second], 40));
  std::string some;
  for (std::size_t k = 0; k < names.size() && k < 6; ++k) some += fmt::format("{}{}", k ? ", " : "", printable(names[k], 40));
  if (names.size() > 6) some += fmt::format(", ... ({} in all)", names.size());
  return close.empty() ? fmt::format("{}: {}", what, some) : fmt::format("did you mean {}? {}: {}", close, what, some);
}

void Format1Reader::problem(const YAML::Node& node, const std::string& msg) {
  const auto p = place(node);
  problems_.push_back({p.line, p.column, fmt::format("{}: {}", p.str(), msg)});
}

void Format1Reader::problem(const mechanism::Place& at, const std::string& msg) {
  problems_.push_back({at.line, at.column, fmt::format("{}: {}", at.str().empty() ? label_ : at.str(), msg)});
}

void Format1Reader::problem(const std::string& msg) { problems_.push_back({0, 0, fmt::format("{}: {}", label_, msg)}); }

bool Format1Reader::keys(const YAML::Node& node, const std::string& where, const std::vector<std::string>& allowed,
                         const std::vector<std::string>& required) {
  if (!node.IsMap()) {
    problem(node, fmt::format("'{}' must be a map of keys (key: value)", where));
    return false;
  }
  std::set<std::string> seen;
  for (const auto& kv : node) {
    if (!kv.first.IsScalar()) {
      problem(kv.first, fmt::format("'{}': keys must be plain names", where));
      continue;
    }
    const std::string k = kv.first.Scalar();
    if (!seen.insert(k).second) {
      problem(kv.first, fmt::format("'{}.{}' is given twice", where, k));
      duplicate_keys = true;
    }
    if (std::find(allowed.begin(), allowed.end(), k) == allowed.end()) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      problem(kv.first, fmt::format("unknown key '{}' in '{}' (expected one of: {})", k, where, list));
    }
  }
  for (const auto& r : required)
    if (!seen.count(r)) problem(node, fmt::format("'{}' is missing the key '{}'", where, r));
  return true;
}

std::optional<double> Format1Reader::number(const YAML::Node& node, const std::string& where, Sign sign,
                                            const char* unit) {
  if (!node.IsScalar()) {
    problem(node, fmt::format("'{}' must be a number{}{} or an expression", where, *unit ? " in " : "", unit));
    return std::nullopt;
  }
  const std::string& s = node.Scalar();
  const ExpressionResult r = evaluate_expression(s, params);
  double v = r.value;
  if (!r.ok) {
    // YAML spellings the expression grammar does not know (+5, .inf, .nan): take YAML's reading.
    bool yaml_number = false;
    if (node.Tag() == "?") {
      try {
        v = node.as<double>();
        yaml_number = true;
      } catch (const YAML::Exception&) {
      }
    }
    if (!yaml_number) {
      // The name the expression stopped at, if it stopped at one.
      std::size_t e = r.position;
      while (e < s.size() && (std::isalnum(static_cast<unsigned char>(s[e])) || s[e] == '_')) ++e;
      const std::string id = s.substr(r.position, e - r.position);
      if (failed_params.count(id)) return std::nullopt;  // its own problem is already reported
      std::string hint;
      if (later_params.count(id) && !params.count(id))
        hint = fmt::format(" (parameter '{}' is defined later; a parameter may use only earlier ones)", id);
      problem(node, fmt::format("'{}': cannot evaluate '{}': {}{}", where, printable(s, 80), r.error, hint));
      return std::nullopt;
    }
    if (!std::isfinite(v)) {
      problem(node, fmt::format("'{}' must be a finite number, got '{}'", where, s));
      return std::nullopt;
    }
  }
  const char* sep = *unit ? " " : "";
  // a value from an expression names it, so that a bad parameter is found where it is defined
  auto from = [&]() -> std::string {
    char* end = nullptr;
    (void)std::strtod(s.c_str(), &end);
    if (end && *end == '\0' && end != s.c_str()) return "";
    return fmt::format(" (the value of '{}')", printable(s, 80));
  };
  if (sign == Sign::positive && !(v > 0)) {
    problem(node, fmt::format("'{}' must be positive, got {}{}{}{}", where, v, sep, unit, from()));
    return std::nullopt;
  }
  if (sign == Sign::nonnegative && !(v >= 0)) {
    problem(node, fmt::format("'{}' must not be negative, got {}{}{}{}", where, v, sep, unit, from()));
    return std::nullopt;
  }
  return v;
}

std::optional<std::vector<double>> Format1Reader::numbers(const YAML::Node& node, const std::string& where,
                                                          std::size_t n, const char* unit) {
  if (!node.IsSequence() || node.size() != n) {
    problem(node, fmt::format("'{}' must be a list of {} numbers{}{}", where, n, *unit ? " in " : "", unit));
    return std::nullopt;
  }
  std::vector<double> v(n);
  bool good = true;
  for (std::size_t i = 0; i < n; ++i) {
    const auto x = number(node[i], fmt::format("{}[{}]", where, i), Sign::any, unit);
    if (x)
      v[i] = *x;
    else
      good = false;
  }
  if (!good) return std::nullopt;
  return v;
}

std::optional<Vec3> Format1Reader::vec3(const YAML::Node& node, const std::string& where, const char* unit) {
  const auto v = numbers(node, where, 3, unit);
  if (!v) return std::nullopt;
  return Vec3((*v)[0], (*v)[1], (*v)[2]);
}

std::optional<std::string> Format1Reader::text(const YAML::Node& node, const std::string& where) {
  if (!node.IsScalar() || node.Scalar().empty()) {
    problem(node, fmt::format("'{}' must be a non-empty text", where));
    return std::nullopt;
  }
  return node.Scalar();
}

std::optional<bool> Format1Reader::boolean(const YAML::Node& node, const std::string& where) {
  bool b = false;
  if (node.IsScalar() && YAML::convert<bool>::decode(node, b)) return b;
  problem(node, fmt::format("'{}' must be true or false", where));
  return std::nullopt;
}

void Format1Reader::finish() const {
  if (problems_.empty()) return;
  std::vector<Problem> sorted = problems_;
  std::stable_sort(sorted.begin(), sorted.end(), [](const Problem& a, const Problem& b) {
    return a.line != b.line ? a.line < b.line : a.column < b.column;
  });
  std::string msg = fmt::format("invalid machine file {} ({} problem{}):", label_, sorted.size(), sorted.size() > 1 ? "s" : "");
  const std::size_t shown = std::min(sorted.size(), max_problems_shown);
  for (std::size_t i = 0; i < shown; ++i) msg += "\n  " + printable(sorted[i].text, 400);
  if (sorted.size() > shown) msg += fmt::format("\n  ... and {} more", sorted.size() - shown);
  throw InvalidInput(msg);
}

}  // namespace pkm::io::detail
