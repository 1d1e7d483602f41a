// Format 1: the top level, parameters, pose, home and task coordinates.
// io layer: machine files (the loader: builds a mechanism::Machine; README layer table)
#include "pkm/io/machine_format1.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

#include "format1_parts.hpp"
#include "machine_text.hpp"
#include "pkm/io/text.hpp"
#include "pkm/core/error.hpp"
#include "pkm/core/units.hpp"

namespace pkm::io {

using detail::Format1Reader;
using detail::Sign;
using mechanism::Machine;

namespace {

/// `parameters:` in file order; `overrides` replace values before evaluation.
void read_parameters(Format1Reader& r, const YAML::Node& node, const Parameters& overrides, Machine& m) {
  std::set<std::string> in_file;
  std::vector<std::string> list;  // the file's parameter names, in file order
  if (node && node.IsMap()) {
    for (const auto& kv : node)
      if (kv.first.IsScalar() && r.later_params.insert(kv.first.Scalar()).second) list.push_back(kv.first.Scalar());
  } else if (node) {
    r.problem(node, "'parameters' must be a map name: value");
  }
  if (node && node.IsMap()) {
    for (const auto& kv : node) {
      if (!kv.first.IsScalar()) {
        r.problem(kv.first, "parameter names must be plain names");
        continue;
      }
      const std::string name = kv.first.Scalar();
      if (!in_file.insert(name).second) {
        r.problem(kv.first, fmt::format("parameter '{}' is given twice", name));
        continue;
      }
      if (!is_parameter_name(name)) {
        r.problem(kv.first, fmt::format("'{}' cannot name a parameter (an identifier other than pi, deg and the function "
                                        "names)", name));
        r.failed_params.insert(name);
        continue;
      }
      std::optional<double> v;
      if (const auto o = overrides.find(name); o != overrides.end()) {
        if (std::isfinite(o->second))
          v = o->second;
        else
          r.problem(fmt::format("--set {}={}: the value must be a finite number", name, o->second));
      } else {
        v = r.number(kv.second, "parameters." + name);
      }
      if (!v) {
        r.failed_params.insert(name);
        continue;
      }
      r.params[name] = *v;
      m.parameters.emplace_back(name, *v);
    }
  }
  for (const auto& [name, value] : overrides) {
    if (in_file.count(name)) continue;
    r.problem(fmt::format("--set {}: '{}' is not a parameter of this file ({})", printable(name, 60),
                          printable(name, 60), detail::near_names(name, list, "its parameters")));
  }
}

/// `pose.rotation`: three [name, axis] pairs.
bool read_rotation(Format1Reader& r, const YAML::Node& node, Machine& m) {
  if (!node.IsSequence() || node.size() != 3) {
    r.problem(node, "'pose.rotation' must be three [name, axis] pairs, e.g. [[a, x], [b, y], [c, z]]");
    return false;
  }
  bool good = true;
  for (std::size_t k = 0; k < 3; ++k) {
    const YAML::Node p = node[k];
    const std::string where = fmt::format("pose.rotation[{}]", k);
    if (!p.IsSequence() || p.size() != 2 || !p[0].IsScalar() || !p[1].IsScalar()) {
      r.problem(p, fmt::format("'{}' must be a pair [name, axis]", where));
      good = false;
      continue;
    }
    const std::string name = p[0].Scalar(), axis = p[1].Scalar();
    if (!detail::is_identifier(name) || name == "x" || name == "y" || name == "z") {
      r.problem(p[0], fmt::format("'{}': the angle name '{}' must be an identifier other than x, y, z", where, name));
      good = false;
    } else {
      for (std::size_t q = 0; q < k; ++q)
        if (m.coordinate_names[3 + q] == name) {
          r.problem(p[0], fmt::format("'{}': the angle name '{}' is used twice", where, name));
          good = false;
        }
    }
    m.coordinate_names[3 + k] = name;
    const int a = axis == "x" ? 0 : axis == "y" ? 1 : axis == "z" ? 2 : -1;
    if (a < 0) {
      r.problem(p[1], fmt::format("'{}': the axis must be x, y or z, got '{}'", where, axis));
      good = false;
    } else if (k > 0 && a == m.rotation_axes[k - 1]) {
      r.problem(p[1], fmt::format("'{}': two consecutive rotations about the same axis '{}'", where, axis));
      good = false;
    }
    m.rotation_axes[k] = a;
  }
  return good;
}

/// `home:` x, y, z (mm) and the three angles (deg), all required.
void read_home(Format1Reader& r, const YAML::Node& node, bool rotation_ok, Machine& m) {
  std::vector<std::string> names(m.coordinate_names.begin(), m.coordinate_names.end());
  if (!rotation_ok) names.resize(3);  // the angle names are unknown: check x, y, z only
  if (rotation_ok) {
    if (!r.keys(node, "home", names, names)) return;
  } else if (!node.IsMap()) {
    r.problem(node, "'home' must be a map {x: ..., y: ..., z: ..., <angles>: ...}");
    return;
  }
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (!node[names[k]]) continue;
    const bool angle = k >= 3;
    const auto v = r.number(node[names[k]], "home." + names[k], Sign::any, angle ? "deg" : "mm");
    m.home(static_cast<Eigen::Index>(k)) = v.value_or(0) * (angle ? units::deg : 1.0);
  }
}

/// `pose.task` (pose coordinates, then head joints) and `pose.ranges`.
void read_task(Format1Reader& r, const YAML::Node& pose, bool rotation_ok, Machine& m) {
  const YAML::Node t = pose["task"];
  if (!t) return;
  if (!t.IsSequence() || t.size() == 0) {
    r.problem(t, "'pose.task' must be a non-empty list of pose coordinates and head joints");
    return;
  }
  bool head_seen = false;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (!t[k].IsScalar()) {
      r.problem(t[k], fmt::format("'pose.task[{}]' must be a name", k));
      continue;
    }
    mechanism::TaskCoordinate c;
    c.name = t[k].Scalar();
    c.pose_index = m.coordinate_index(c.name);
    for (std::size_t h = 0; h < m.head.joints.size(); ++h)
      if (m.head.joints[h].name == c.name) c.head_joint = static_cast<int>(h);
    if (m.task_index(c.name) >= 0) {
      r.problem(t[k], fmt::format("'pose.task': '{}' is listed twice", c.name));
      continue;
    }
    if (c.pose_index >= 0) {
      c.angular = c.pose_index >= 3;
      if (head_seen)
        r.problem(t[k], fmt::format("'pose.task': pose coordinate '{}' comes after a head joint (head joints come last)", c.name));
    } else if (c.head_joint >= 0) {
      head_seen = true;
      c.angular = m.head.joints[static_cast<std::size_t>(c.head_joint)].type == mechanism::JointType::R;
    } else {
      if (rotation_ok)
        r.problem(t[k], fmt::format("'pose.task': '{}' is neither a pose coordinate (x, y, z, {}, {}, {}) nor a head joint",
                                    c.name, m.coordinate_names[3], m.coordinate_names[4], m.coordinate_names[5]));
      continue;
    }
    m.task.push_back(c);
  }
  for (const auto& j : m.head.joints)
    if (!j.name.empty() && m.task_index(j.name) < 0)
      r.problem(t, fmt::format("'pose.task' does not list the head joint '{}' (every head joint is a task coordinate)", j.name));

  const YAML::Node rg = pose["ranges"];
  if (!rg) return;
  if (!rg.IsMap()) {
    r.problem(rg, "'pose.ranges' must be a map {name: [min, max], ...}");
    return;
  }
  std::set<std::string> seen;
  for (const auto& kv : rg) {
    if (!kv.first.IsScalar()) continue;
    const std::string name = kv.first.Scalar();
    if (!seen.insert(name).second) {
      r.problem(kv.first, fmt::format("'pose.ranges.{}' is given twice", name));
      continue;
    }
    const int i = m.task_index(name);
    if (i < 0) {
      r.problem(kv.first, fmt::format("'pose.ranges': '{}' is not a task coordinate", name));
      continue;
    }
    auto& c = m.task[static_cast<std::size_t>(i)];
    const auto v = r.numbers(kv.second, "pose.ranges." + name, 2, c.angular ? "deg" : "mm");
    if (!v) continue;
    if (!((*v)[0] < (*v)[1])) {
      r.problem(kv.second, fmt::format("'pose.ranges.{}' must be [min, max] with min < max, got [{}, {}]", name, (*v)[0], (*v)[1]));
      continue;
    }
    const double f = c.angular ? units::deg : 1.0;
    c.has_range = true;
    c.min = (*v)[0] * f;
    c.max = (*v)[1] * f;
  }
}

YAML::Node parse_yaml(const std::string& text, const std::string& label) { return detail::parse_one_document(text, label); }

std::string read_text(const std::string& path) { return detail::read_machine_text(path); }

}  // namespace

namespace {
Machine parse_tree(const YAML::Node& root, const std::string& label, const Parameters& overrides) {
  if (!root.IsMap()) throw InvalidInput(fmt::format("{}: a machine file must be a YAML map (key: value)", label));
  Format1Reader r(label);
  Machine m;
  r.keys(root, "(top level)",
         {"format", "name", "description", "source", "parameters", "pose", "home", "point", "limbs", "platform", "head", "gravity"},
         {"format", "name", "pose", "home", "limbs"});
  // a top-level key given twice: yaml-cpp reads the first, so every expression over the other
  // (a second 'parameters:') would fail as well; the duplicate alone is the message
  if (r.duplicate_keys) r.finish();
  if (root["format"]) {
    const auto f = r.text(root["format"], "format");
    if (f && *f != kFormat1) r.problem(root["format"], fmt::format("format is '{}', this loader reads '{}'", *f, kFormat1));
  }
  if (root["name"]) m.name = r.text(root["name"], "name").value_or("");
  for (const char* k : {"description", "source"})
    if (root[k]) {
      if (!root[k].IsScalar())
        r.problem(root[k], fmt::format("'{}' must be a text", k));
      else
        (std::string(k) == "description" ? m.description : m.source) = root[k].Scalar();
    }

  if (const YAML::Node ps = root["parameters"]; ps && ps.IsMap() && ps.size() > max_parameters)
    throw InvalidInput(fmt::format("{}: {} parameters; pkm reads at most {} (docs/machine-format.md, \"Limits on inputs\")",
                                   r.place(ps).str(), ps.size(), max_parameters));
  read_parameters(r, root["parameters"], overrides, m);

  const YAML::Node pose = root["pose"];
  bool rotation_ok = false;
  if (pose && r.keys(pose, "pose", {"rotation", "task", "ranges"}, {"rotation", "task"}) && pose["rotation"])
    rotation_ok = read_rotation(r, pose["rotation"], m);
  if (root["home"]) read_home(r, root["home"], rotation_ok, m);
  if (root["point"]) m.point = r.vec3(root["point"], "point", "mm").value_or(Vec3::Zero());
  if (root["gravity"]) m.gravity = r.vec3(root["gravity"], "gravity", "m/s^2").value_or(Vec3::Zero()) * units::m;
  if (const YAML::Node p = root["platform"]) {
    if (r.keys(p, "platform", {"body"}, {"body"}) && p["body"]) m.platform_body = detail::read_body(r, p["body"], "platform.body");
  }
  detail::JointNames names;
  if (const YAML::Node ls = root["limbs"]) {
    if (ls.IsSequence() && ls.size() > max_limbs)
      throw InvalidInput(fmt::format("{}: {} limbs; pkm reads at most {} (docs/machine-format.md, \"Limits on inputs\")",
                                     r.place(ls).str(), ls.size(), max_limbs));
    detail::read_limbs(r, ls, m, names);
  }
  // positions beyond what a machine (and the floating-point products of the model) can have:
  // a joint at 1e300 mm would otherwise fail later as a "mobility check" or a NaN
  {
    const auto far = [](const Vec3& x) { return !(x.cwiseAbs().maxCoeff() <= max_coordinate_mm); };
    double size = 1;
    const Vec3 p_home = m.home.head<3>();
    for (const auto& L : m.limbs)
      for (const auto& J : L.joints) {
        if (J.has_point() && far(J.at))
          r.problem(J.place, fmt::format("joint {}: its point is beyond {:g} mm from the base origin; a machine file "
                                         "gives positions in mm", J.name, max_coordinate_mm));
        else if (J.has_point())
          size = std::max(size, (J.at - p_home).norm());
      }
    if (far(p_home)) r.problem(root["home"], fmt::format("the home position is beyond {:g} mm", max_coordinate_mm));
    if (!(m.point.stableNorm() <= max_point_distance * size))
      r.problem(root["point"], fmt::format("the reference point o lies {:.3g} mm from the platform origin, more than "
                                           "{:g} times the machine's size ({:.4g} mm)",
                                           m.point.stableNorm(), max_point_distance, size));
  }
  for (const auto& L : m.limbs) {
    int n = 0;
    for (const auto& J : L.joints) n += mechanism::freedoms(J.type);
    if (n > mechanism::max_limb_freedoms)
      r.problem(L.place, fmt::format("limb {} has {} joint freedoms in {} joints; pkm supports at most {} a limb", L.name,
                                     n, L.joints.size(), mechanism::max_limb_freedoms));
  }
  if (root["head"]) detail::read_head(r, root["head"], m, names);
  if (pose && pose.IsMap()) read_task(r, pose, rotation_ok, m);
  r.finish();
  return m;
}
}  // namespace

Machine parse_format1(const std::string& text, const std::string& label, const Parameters& overrides) {
  const YAML::Node root = parse_yaml(text, label);
  try {
    return parse_tree(root, label, overrides);
  } catch (const YAML::Exception& e) {  // a shape of YAML the checks above did not foresee
    throw InvalidInput(fmt::format("{}:{}:{}: unexpected YAML structure: {}", label, e.mark.line + 1, e.mark.column + 1, e.msg));
  }
}

Machine load_format1(const std::string& path, const Parameters& overrides) {
  Machine m = parse_format1(read_text(path), path, overrides);
  m.file = path;
  return m;
}

std::string machine_file_kind(const std::string& path) {
  const YAML::Node root = parse_yaml(read_text(path), path);
  if (!root.IsMap()) return "";
  for (const char* k : {"format", "machine"})
    if (const YAML::Node v = root[k]) {
      if (!v.IsScalar()) throw InvalidInput(fmt::format("{}: '{}' must be a text", path, k));
      return v.Scalar();
    }
  return "";
}

}  // namespace pkm::io
