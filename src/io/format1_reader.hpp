#pragma once
// Private helper of the format-1 loader (machine_format1*.cpp): reads numbers (plain or
// expressions over the file's parameters), vectors, names and flags from a YAML tree, and
// collects every problem as "file:line:column: message" instead of stopping at the first.
// Readers return std::nullopt after recording a problem, so later checks do not cascade.
// io layer: machine files (the loader: builds a mechanism::Machine; README layer table)
#include <yaml-cpp/yaml.h>

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "pkm/io/expression.hpp"
#include "pkm/mechanism/model.hpp"

namespace pkm::io::detail {

/// What a number must satisfy besides being finite.
enum class Sign { any, positive, nonnegative };

class Format1Reader {
 public:
  explicit Format1Reader(std::string label) : label_(std::move(label)) {}

  /// Parameter values known so far (file order is kept by the caller).
  Parameters params;
  /// Every parameter name of the file (for the hint "defined later") and those whose value
  /// failed (an expression using one is not reported again).
  std::set<std::string> later_params, failed_params;

  /// Place of `node` in the file (1-based line and column; 0 when unknown).
  mechanism::Place place(const YAML::Node& node) const;
  /// Records a problem at `node` (or at the file when `node` has no mark).
  void problem(const YAML::Node& node, const std::string& msg);
  /// Records a problem at a place recorded earlier (a limb's, a joint's).
  void problem(const mechanism::Place& at, const std::string& msg);
  /// Records a problem that has no place in the file (e.g. a --set override).
  void problem(const std::string& msg);
  bool ok() const { return problems_.empty(); }
  /// True once keys() has found a key given twice (the file's later keys would be read from the
  /// first of them: what follows is not worth reporting).
  bool duplicate_keys = false;

  /// Checks that `node` is a map whose keys are all in `allowed` (no duplicates) and that every
  /// key of `required` is present. Returns false (problem recorded) if `node` is not a map.
  bool keys(const YAML::Node& node, const std::string& where, const std::vector<std::string>& allowed,
            const std::vector<std::string>& required = {});

  /// A finite number from a scalar: a YAML number or an expression over `params`.
  std::optional<double> number(const YAML::Node& node, const std::string& where, Sign sign = Sign::any,
                               const char* unit = "");
  /// A list of exactly 3 numbers.
  std::optional<Vec3> vec3(const YAML::Node& node, const std::string& where, const char* unit = "");
  /// A list of exactly `n` numbers.
  std::optional<std::vector<double>> numbers(const YAML::Node& node, const std::string& where, std::size_t n,
                                             const char* unit = "");
  /// A non-empty scalar text.
  std::optional<std::string> text(const YAML::Node& node, const std::string& where);
  /// true / false.
  std::optional<bool> boolean(const YAML::Node& node, const std::string& where);

  /// Throws InvalidInput listing every recorded problem (sorted by place), if any.
  void finish() const;

 private:
  struct Problem {
    int line, column;
    std::string text;
  };
  std::string label_;
  std::vector<Problem> problems_;
};

/// At most this many problems are listed in one message (the count says how many there are).
inline constexpr std::size_t max_problems_shown = 20;

/// "did you mean a, b? <what>: ..." for an unknown `name` among `names`: up to three close ones
/// by edit distance and the first six names, never the whole list.
std::string near_names(const std::string& name, const std::vector<std::string>& names, const std::string& what);

/// True for [A-Za-z_][A-Za-z0-9_]*.
bool is_identifier(const std::string& s);

}  // namespace pkm::io::detail
