// io layer: machine files (the loader: builds a mechanism::Machine; README layer table)
#include "yaml_reader.hpp"

#include "machine_text.hpp"

#include <filesystem>

namespace pkm::io::detail {

YamlReader::YamlReader(const std::string& path) : path_(path) {
  root_ = parse_one_document(read_machine_text(path), path);
  if (!root_.IsMap()) throw InvalidInput(fmt::format("{}: a machine file must be a YAML map (key: value)", path));
}

std::string YamlReader::place(const YAML::Node& node) const {
  const auto m = node.Mark();
  if (m.line < 0) return path_;
  return fmt::format("{}:{}:{}", path_, m.line + 1, m.column + 1);
}

void YamlReader::problem(const YAML::Node& node, const std::string& msg) {
  problems_.push_back(fmt::format("{}: {}", place(node), msg));
}

YAML::Node YamlReader::child(const YAML::Node& node, const std::string& where, const std::string& key) {
  const std::string name = where.empty() ? key : where + "." + key;
  if (!node || !node.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  YAML::Node c = node[key];
  if (!c) problem(node, fmt::format("missing key '{}'", name));
  return c;
}

double YamlReader::number(const YAML::Node& node, const std::string& where, const std::string& key, const char* unit,
                          bool positive) {
  const std::string name = where.empty() ? key : where + "." + key;
  YAML::Node c = child(node, where, key);
  if (!c) return std::nan("");
  double v = 0;
  try {
    v = c.as<double>();
  } catch (const YAML::Exception&) {
    problem(c, fmt::format("'{}' must be a number in {}, got '{}'", name, unit, c.IsScalar() ? c.Scalar() : "(not a scalar)"));
    return std::nan("");
  }
  if (!std::isfinite(v))
    problem(c, fmt::format("'{}' must be finite, got {}", name, c.Scalar()));
  else if (positive && !(v > 0))
    problem(c, fmt::format("'{}' must be positive, got {} {}", name, v, unit));
  return v;
}

double YamlReader::number_or(const YAML::Node& node, const std::string& where, const std::string& key, const char* unit,
                             double fallback, bool positive) {
  if (!node || !node.IsMap() || !node[key]) return fallback;
  return number(node, where, key, unit, positive);
}

std::array<double, 3> YamlReader::vec3(const YAML::Node& node, const std::string& where, const std::string& key,
                                       const char* unit) {
  const std::string name = where.empty() ? key : where + "." + key;
  std::array<double, 3> v{std::nan(""), std::nan(""), std::nan("")};
  YAML::Node c = child(node, where, key);
  if (!c) return v;
  if (!c.IsSequence() || c.size() != 3) {
    problem(c, fmt::format("'{}' must be a list of 3 numbers [x, y, z] in {}", name, unit));
    return v;
  }
  for (std::size_t i = 0; i < 3; ++i) {
    try {
      v[i] = c[i].as<double>();
      if (!std::isfinite(v[i])) problem(c[i], fmt::format("'{}[{}]' must be finite", name, i));
    } catch (const YAML::Exception&) {
      problem(c[i], fmt::format("'{}[{}]' must be a number in {}", name, i, unit));
    }
  }
  return v;
}

std::string YamlReader::text(const YAML::Node& node, const std::string& where, const std::string& key) {
  const std::string name = where.empty() ? key : where + "." + key;
  YAML::Node c = child(node, where, key);
  if (!c) return {};
  if (!c.IsScalar()) {
    problem(c, fmt::format("'{}' must be a text value", name));
    return {};
  }
  return c.Scalar();
}

void YamlReader::only_keys(const YAML::Node& node, const std::string& where, const std::vector<std::string>& allowed) {
  if (!node || !node.IsMap()) {
    if (node) problem(node, fmt::format("'{}' must be a map of keys", where.empty() ? "(top level)" : where));
    return;
  }
  for (const auto& kv : node) {
    if (!kv.first.IsScalar()) {  // e.g. "[a]: 1" (as<std::string>() would throw YAML's bad conversion)
      problem(kv.first, fmt::format("'{}': keys must be plain names", where.empty() ? "(top level)" : where));
      continue;
    }
    const std::string k = kv.first.Scalar();
    bool ok = false;
    for (const auto& a : allowed) ok = ok || a == k;
    if (!ok) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      problem(kv.first, fmt::format("unknown key '{}{}' (expected one of: {})", where.empty() ? "" : where + ".", k, list));
    }
  }
}

void YamlReader::finish() const {
  if (problems_.empty()) return;
  std::string msg = fmt::format("invalid machine file {} ({} problem{}):", path_, problems_.size(), problems_.size() > 1 ? "s" : "");
  for (const auto& p : problems_) msg += "\n  " + p;
  throw InvalidInput(msg);
}

}  // namespace pkm::io::detail
