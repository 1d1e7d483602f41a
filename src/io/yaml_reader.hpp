#pragma once
// Private helper for machine-file loaders: reads typed, unit-checked values from a YAML tree
// and collects every problem with its place in the file (line:column), instead of stopping at
// the first one.
// io layer: machine files (the loader: builds a mechanism::Machine; README layer table)
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fmt/format.h>
#include <string>
#include <vector>

#include "pkm/core/error.hpp"

namespace pkm::io::detail {

class YamlReader {
 public:
  /// Parses `path`; throws InvalidInput if the file is missing or is not YAML.
  explicit YamlReader(const std::string& path);

  const YAML::Node& root() const { return root_; }
  const std::string& path() const { return path_; }

  /// Child `key` of map `node` at `where` (dotted name, for messages); records a problem and
  /// returns an undefined node when it is missing.
  YAML::Node child(const YAML::Node& node, const std::string& where, const std::string& key);

  /// A finite number. `positive`: must be > 0. `unit` appears in messages.
  double number(const YAML::Node& node, const std::string& where, const std::string& key, const char* unit,
                bool positive = true);
  /// Like number() but optional: returns `fallback` when the key is absent.
  double number_or(const YAML::Node& node, const std::string& where, const std::string& key, const char* unit,
                   double fallback, bool positive = true);
  /// A 3-vector [x, y, z].
  std::array<double, 3> vec3(const YAML::Node& node, const std::string& where, const std::string& key, const char* unit);
  std::string text(const YAML::Node& node, const std::string& where, const std::string& key);

  /// Records a problem at `node`'s place.
  void problem(const YAML::Node& node, const std::string& msg);
  /// Rejects keys of `node` that are not in `allowed` (catches typos).
  void only_keys(const YAML::Node& node, const std::string& where, const std::vector<std::string>& allowed);

  /// Throws InvalidInput listing every recorded problem, if any.
  void finish() const;

  /// finish(), then the model's own validate(), its message prefixed with the file name.
  template <class Model>
  void finish_and_validate(const Model& m) const {
    finish();
    try {
      m.validate();
    } catch (const InvalidInput& e) {
      throw InvalidInput(fmt::format("{}: {}", path_, e.what()));
    }
  }

 private:
  std::string place(const YAML::Node& node) const;
  std::string path_;
  YAML::Node root_;
  std::vector<std::string> problems_;
};

}  // namespace pkm::io::detail
