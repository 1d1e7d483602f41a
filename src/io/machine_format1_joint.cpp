// Format 1: one joint (limb or head) and one rigid body.
// io layer: machine files (the loader: builds a mechanism::Machine; README layer table)
#include <Eigen/Eigenvalues>
#include <cmath>
#include <fmt/format.h>

#include "format1_parts.hpp"
#include "pkm/core/units.hpp"

namespace pkm::io::detail {

using mechanism::Body;
using mechanism::Joint;
using mechanism::JointType;

std::optional<Body> read_body(Format1Reader& r, const YAML::Node& node, const std::string& where) {
  if (!r.keys(node, where, {"mass", "com", "inertia"}, {"mass", "com"})) return std::nullopt;
  Body b;
  bool good = true;
  if (node["mass"]) {
    const auto mass = r.number(node["mass"], where + ".mass", Sign::nonnegative, "kg");
    good = good && mass.has_value();
    b.mass = mass.value_or(0) * units::kg;
  }
  if (node["com"]) {
    const auto com = r.vec3(node["com"], where + ".com", "mm");
    good = good && com.has_value();
    b.com = com.value_or(Vec3::Zero());
  }
  if (node["inertia"]) {
    // [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] kg*m^2, products as CAD gives them (Ixy = +int xy dm), so
    // the tensor's off-diagonal entries are -Ixy, -Ixz, -Iyz.
    const YAML::Node n = node["inertia"];
    const auto v = r.numbers(n, where + ".inertia", 6, "kg*m^2");
    if (v) {
      const auto& I = *v;
      Mat3 T;
      T << I[0], -I[3], -I[4], -I[3], I[1], -I[5], -I[4], -I[5], I[2];
      const Vec3 l = Eigen::SelfAdjointEigenSolver<Mat3>(T, Eigen::EigenvaluesOnly).eigenvalues();  // ascending
      const double tol = 1e-9 * (std::abs(l(0)) + std::abs(l(1)) + std::abs(l(2)));
      if (l(0) < -tol) {
        r.problem(n, fmt::format("'{}.inertia' is not a physical inertia: principal moments {:.6g}, {:.6g}, {:.6g} kg*m^2, "
                                 "one is negative", where, l(0), l(1), l(2)));
        good = false;
      } else if (l(2) > l(0) + l(1) + tol) {
        r.problem(n, fmt::format("'{}.inertia' is not a physical inertia: principal moments {:.6g}, {:.6g}, {:.6g} kg*m^2 "
                                 "break the triangle inequality (largest > sum of the others)", where, l(0), l(1), l(2)));
        good = false;
      }
      b.inertia = T * units::kg_m2;
    } else {
      good = false;
    }
  }
  if (!good) return std::nullopt;
  return b;
}

namespace {

std::optional<JointType> joint_type(const std::string& s) {
  if (s == "R") return JointType::R;
  if (s == "P") return JointType::P;
  if (s == "U") return JointType::U;
  if (s == "S") return JointType::S;
  if (s == "C") return JointType::C;
  return std::nullopt;
}

/// A non-zero axis, normalised.
std::optional<Vec3> axis(Format1Reader& r, const YAML::Node& node, const std::string& where) {
  const auto a = r.vec3(node, where);
  if (!a) return std::nullopt;
  // scaled by its largest component first, so that [0, 1e300, 0] and [0, 1e-200, 0] are the
  // y axis (their norm would overflow or underflow)
  const double big = a->cwiseAbs().maxCoeff();
  if (!(big > 0)) {
    r.problem(node, fmt::format("'{}' must not be the zero vector", where));
    return std::nullopt;
  }
  const Vec3 b = *a / big;
  return b / b.norm();
}

/// `[min, max]` (file units; min <= max) -> internal units.
bool interval(Format1Reader& r, const YAML::Node& node, const std::string& where, const char* unit, double scale,
              double& lo, double& hi) {
  if (!node.IsSequence() || node.size() != 2 || !node[0].IsScalar() || !node[1].IsScalar()) {
    r.problem(node, fmt::format("'{}' must be a list [min, max] ({})", where, unit));
    return false;
  }
  const auto v = r.numbers(node, where, 2, unit);
  if (!v) return false;
  if ((*v)[0] > (*v)[1]) {
    r.problem(node, fmt::format("'{}': min {:g} is greater than max {:g} {}", where, (*v)[0], (*v)[1], unit));
    return false;
  }
  lo = (*v)[0] * scale;
  hi = (*v)[1] * scale;
  return true;
}

/// `limits` of a joint of type `type` (see mechanism::JointLimits).
mechanism::JointLimits read_limits(Format1Reader& r, const YAML::Node& node, const std::string& where, JointType type) {
  mechanism::JointLimits l;
  bool good = true;
  switch (type) {
    case JointType::R:
    case JointType::P: {
      const bool ang = type == JointType::R;
      good = interval(r, node, where, ang ? "deg" : "mm", ang ? units::deg : 1.0, l.min[0], l.max[0]);
      break;
    }
    case JointType::U:
    case JointType::C: {
      const bool u = type == JointType::U;
      const char* shape = u ? "[[min1, max1], [min2, max2]] (deg, the two angles from home)"
                            : "[[amin, amax], [smin, smax]] (angle deg, slide mm, from home)";
      if (!node.IsSequence() || node.size() != 2 || !node[0].IsSequence() || !node[1].IsSequence()) {
        r.problem(node, fmt::format("'{}' of a {} joint must be {}", where, to_string(type), shape));
        good = false;
        break;
      }
      good = interval(r, node[0], where + "[0]", "deg", units::deg, l.min[0], l.max[0]);
      good = interval(r, node[1], where + "[1]", u ? "deg" : "mm", u ? units::deg : 1.0, l.min[1], l.max[1]) && good;
      break;
    }
    case JointType::S: {
      if (!node.IsMap()) {
        r.problem(node, fmt::format("'{}' of an S joint must be {{axis: [x, y, z], cone: A}} (A in deg)", where));
        good = false;
        break;
      }
      if (!r.keys(node, where, {"axis", "cone"}, {"axis", "cone"})) {
        good = false;
        break;
      }
      if (node["axis"]) {
        const auto a = axis(r, node["axis"], where + ".axis");
        good = a.has_value();
        l.axis = a.value_or(Vec3::UnitZ());
      } else {
        good = false;
      }
      if (node["cone"]) {
        const auto c = r.number(node["cone"], where + ".cone", Sign::any, "deg");
        if (c && !(*c > 0 && *c <= 180)) {
          r.problem(node["cone"], fmt::format("'{}.cone' must be in (0, 180] deg, got {:g}", where, *c));
          good = false;
        } else if (c) {
          l.cone = *c * units::deg;
        } else {
          good = false;
        }
      } else {
        good = false;
      }
      break;
    }
  }
  l.present = good;
  return l;
}

}  // namespace

// long-function: reads one joint's keys in the format's order (docs/machine-format.md), each with
// its own message; the checks between keys need the ones read before.
Joint read_joint(Format1Reader& r, const YAML::Node& node, const std::string& list_where, std::size_t index, bool head,
                 bool* point_ok) {
  bool ok_point = false;
  struct Report {  // writes *point_ok on every return
    bool* out;
    const bool& v;
    ~Report() {
      if (out) *out = v;
    }
  } report{point_ok, ok_point};
  Joint j;
  j.place = r.place(node);
  if (!node.IsMap()) {
    r.problem(node, fmt::format("'{}[{}]' must be a map {{name: ..., type: ..., ...}}", list_where, index));
    return j;
  }
  if (node["name"]) j.name = r.text(node["name"], fmt::format("{}[{}].name", list_where, index)).value_or("");
  const std::string where = j.name.empty() ? fmt::format("{}[{}]", list_where, index) : fmt::format("{}[{}]", list_where, j.name);

  std::optional<JointType> type;
  if (node["type"]) {
    const auto t = r.text(node["type"], where + ".type");
    if (t) {
      type = joint_type(*t);
      if (!type)
        r.problem(node["type"], fmt::format("'{}.type' must be one of R, P, U, S, C, got '{}'", where, *t));
      else if (head && *type != JointType::R && *type != JointType::P) {
        r.problem(node["type"], fmt::format("'{}.type' is {}: head joints must be R or P", where, *t));
        type.reset();
      }
    }
  }
  if (!type) {  // still flag a missing name or type; the type-specific keys cannot be checked
    if (!node["name"]) r.problem(node, fmt::format("'{}' is missing the key 'name'", where));
    if (!node["type"]) r.problem(node, fmt::format("'{}' is missing the key 'type'", where));
    return j;
  }
  j.type = *type;

  std::vector<std::string> allowed{"name", "type", "body", "actuated", "offset", "stiffness", "drive", "limits"};
  std::vector<std::string> required{"name", "type"};
  const auto need = [&](const char* k) {
    allowed.emplace_back(k);
    required.emplace_back(k);
  };
  switch (j.type) {
    case JointType::R: need("at"); need("axis"); break;
    case JointType::P: need("axis"); break;
    case JointType::U: need("at"); need("axes"); break;
    case JointType::S: need("at"); break;
    case JointType::C: need("at"); need("axis"); break;
  }
  r.keys(node, where, allowed, required);

  if (node["at"]) {
    const auto at = r.vec3(node["at"], where + ".at", "mm");
    ok_point = at.has_value();
    j.at = at.value_or(Vec3::Zero());
  }
  if (node["axis"]) j.axis = axis(r, node["axis"], where + ".axis").value_or(Vec3::UnitZ());
  if (const YAML::Node a = node["axes"]) {
    if (!a.IsSequence() || a.size() != 2) {
      r.problem(a, fmt::format("'{}.axes' must be a list of two axes [[x, y, z], [x, y, z]]", where));
    } else {
      const auto a1 = axis(r, a[0], where + ".axes[0]");
      const auto a2 = axis(r, a[1], where + ".axes[1]");
      if (a1 && a2) {
        j.axis = *a1;
        j.axis2 = *a2;
        // sine of the angle between the unit axes
        if (a1->cross(*a2).norm() < 1e-9)
          r.problem(a, fmt::format("'{}.axes': the two axes of a U joint must not be parallel", where));
      }
    }
  }

  const bool can_actuate = j.type == JointType::R || j.type == JointType::P;
  if (head) j.actuated = true;
  if (const YAML::Node n = node["actuated"]) {
    const auto b = r.boolean(n, where + ".actuated");
    if (b && *b && !can_actuate)
      r.problem(n, fmt::format("'{}' is a {} joint: only R or P joints can be actuated", where, to_string(j.type)));
    else if (b && !*b && head)
      r.problem(n, fmt::format("'{}': head joints are all actuated; 'actuated: false' is not allowed", where));
    else if (b && !head)
      j.actuated = *b;
  }
  const bool angular = j.type == JointType::R;
  const auto only_actuated = [&](const char* key) {
    if (j.actuated) return true;
    r.problem(node[key], fmt::format("'{}.{}' is only for actuated joints (add 'actuated: true' or remove it)", where, key));
    return false;
  };
  if (node["offset"] && only_actuated("offset")) {
    const auto v = r.number(node["offset"], where + ".offset", Sign::any, angular ? "deg" : "mm");
    j.offset = v.value_or(0) * (angular ? units::deg : 1.0);
  }
  if (node["stiffness"] && only_actuated("stiffness"))
    j.stiffness = r.number(node["stiffness"], where + ".stiffness", Sign::positive, angular ? "N*mm/rad" : "N/mm").value_or(0);
  if (node["drive"] && only_actuated("drive")) {
    const YAML::Node d = node["drive"];
    if (r.keys(d, where + ".drive", {"inertia"}, {"inertia"}) && d["inertia"]) {
      const auto v = r.number(d["inertia"], where + ".drive.inertia", Sign::nonnegative, angular ? "kg*m^2" : "kg");
      j.drive_inertia = v.value_or(0) * (angular ? units::kg_m2 : units::kg);
    }
  }
  if (node["body"]) j.body = read_body(r, node["body"], where + ".body");
  if (node["limits"]) j.limits = read_limits(r, node["limits"], where + ".limits", j.type);
  return j;
}

}  // namespace pkm::io::detail
