// Format 1: limbs (joints and elastic segments) and the head.
// io layer: machine files (the loader: builds a mechanism::Machine; README layer table)
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>
#include <set>

#include "format1_parts.hpp"
#include "pkm/core/error.hpp"
#include "pkm/io/machine_format1.hpp"

namespace pkm::io::detail {

using mechanism::Joint;
using mechanism::Limb;
using mechanism::Machine;
using mechanism::Segment;
using mechanism::SegmentEnd;

namespace {

std::string owner(const Machine& m, const JointRef& ref) {
  if (ref.limb < 0) return "head";
  const auto& l = m.limbs[static_cast<std::size_t>(ref.limb)];
  return l.name.empty() ? fmt::format("limbs[{}]", ref.limb) : fmt::format("limbs[{}]", l.name);
}

/// Registers joint names (unique in the whole file).
void register_name(Format1Reader& r, const YAML::Node& node, const Machine& m, JointNames& names, const Joint& j,
                   JointRef ref) {
  if (j.name.empty()) return;
  const auto [it, fresh] = names.emplace(j.name, ref);
  if (!fresh)
    r.problem(node["name"], fmt::format("joint name '{}' is already used in {} (joint names are unique in the file)", j.name,
                                        owner(m, it->second)));
}

/// One end of a segment: a joint of this limb that has a point, or {platform: [x, y, z]}.
/// Returns the end and its home point in B.
std::optional<std::pair<SegmentEnd, Vec3>> read_end(Format1Reader& r, const YAML::Node& node, const std::string& where,
                                                    const Machine& m, const Limb& limb, const JointNames& names) {
  SegmentEnd e;
  if (node.IsScalar()) {
    const std::string n = node.Scalar();
    for (std::size_t k = 0; k < limb.joints.size(); ++k) {
      if (limb.joints[k].name != n) continue;
      if (!limb.joints[k].has_point()) {
        r.problem(node, fmt::format("'{}': joint '{}' is prismatic and has no point (use an R, U, S or C joint)", where, n));
        return std::nullopt;
      }
      e.joint = static_cast<int>(k);
      return std::pair{e, limb.joints[k].at};
    }
    const auto it = names.find(n);
    if (it != names.end())
      r.problem(node, fmt::format("'{}': joint '{}' belongs to {}, not to this limb", where, n, owner(m, it->second)));
    else
    {
      std::string list;
      for (const auto& J : limb.joints)
        if (J.has_point()) list += (list.empty() ? "" : ", ") + J.name;
      r.problem(node, fmt::format("'{}': no joint named '{}' in this limb (its joints with a point: {}; a "
                                  "segment joins two points of its own limb)",
                                  where, n, list.empty() ? "none" : list));
    }
    return std::nullopt;
  }
  if (node.IsMap()) {
    if (!r.keys(node, where, {"platform"}, {"platform"}) || !node["platform"]) return std::nullopt;
    const auto p = r.vec3(node["platform"], where + ".platform", "mm");
    if (!p) return std::nullopt;
    e.platform_point = *p;
    const Mat3 R = mechanism::platform_rotation(m, m.home.tail<3>());
    return std::pair{e, Vec3(m.home.head<3>() + R * *p)};
  }
  r.problem(node, fmt::format("'{}' must be a joint name of this limb or {{platform: [x, y, z]}}", where));
  return std::nullopt;
}

constexpr const char* kSectionKinds =
    "{d: D}, {d: D, t: T}, {A: ..., I: ..., J: ...}, {b: B, h: H, y: [...]}, {b: B, h: H, t: T, y: [...]} or "
    "{A: ..., Iy: ..., Iz: ..., J: ..., y: [...]}";

/// A section as read: its properties and, if given, its y direction (B at home, not yet
/// checked against the segment).
struct SectionRead {
  beam::Section section;
  bool oriented = false;     ///< rectangle, box or {A, Iy, Iz, J}: needs y
  std::optional<Vec3> y;     ///< as given
  YAML::Node y_node;
};

/// `section:` {d}, {d, t} or {A, I, J} (axisymmetric), {b, h}, {b, h, t} or {A, Iy, Iz, J}
/// (oriented by y), each with optional shear_area (both shear directions) or, when oriented,
/// shear_area_y and shear_area_z. In the beam's frame (beam z along the segment, beam x the
/// section's y, beam y its z): Ix = Iy of the file, Iy = Iz, Asx = shear_area_y, Asy = shear_area_z.
/// long-function: the section forms of the format in one table-like dispatch (each form's keys, its
/// derived values and its messages side by side).
std::optional<SectionRead> read_section(Format1Reader& r, const YAML::Node& node, const std::string& where) {
  if (!node.IsMap()) {
    r.problem(node, fmt::format("'{}' must be {}", where, kSectionKinds));
    return std::nullopt;
  }
  const bool rect = node["b"] || node["h"];
  const bool round = node["d"] || (node["t"] && !rect);
  const bool general = node["A"] || node["I"] || node["J"] || node["Iy"] || node["Iz"];
  if (int(round) + int(rect) + int(general) > 1) {
    const char* kinds[3] = {"d (and t)", "b and h (and t)", "A, I (or Iy and Iz) and J"};
    const int first = round ? 0 : 1, second = general ? 2 : 1;
    r.problem(node, fmt::format("'{}' takes either {} or {}, not both", where, kinds[first], kinds[second]));
    return std::nullopt;
  }
  if (!round && !rect && !general) {
    r.problem(node, fmt::format("'{}' must be {}", where, kSectionKinds));
    return std::nullopt;
  }
  if (general && node["I"] && (node["Iy"] || node["Iz"])) {
    r.problem(node, fmt::format("'{}' takes either I (both bending axes) or Iy and Iz, not both", where));
    return std::nullopt;
  }
  SectionRead out;
  beam::Section& s = out.section;
  out.oriented = rect || (general && !node["I"]);
  bool good = true;
  const auto get = [&](const char* k, const char* unit) {
    if (!node[k]) return 0.0;
    const auto v = r.number(node[k], fmt::format("{}.{}", where, k), Sign::positive, unit);
    good = good && v.has_value();
    return v.value_or(0.0);
  };
  const std::vector<std::string> shear = out.oriented
                                             ? std::vector<std::string>{"shear_area", "shear_area_y", "shear_area_z", "y"}
                                             : std::vector<std::string>{"shear_area", "y"};
  const auto allowed = [&](std::vector<std::string> k) {
    k.insert(k.end(), shear.begin(), shear.end());
    return k;
  };
  if (round) {
    r.keys(node, where, allowed({"d", "t"}), {"d"});
    const double D = get("d", "mm");
    const double T = get("t", "mm");
    if (!good || D == 0) return std::nullopt;
    if (!node["t"]) {
      s = beam::Section::solid_circle(D);
    } else {
      if (!(T < D / 2)) {
        r.problem(node["t"], fmt::format("'{}.t' must be less than d/2 = {} mm (a tube wall), got {} mm", where, D / 2, T));
        return std::nullopt;
      }
      s = beam::Section::tube(D, T);  // d stays 0: not a solid circle
    }
  } else if (rect) {
    r.keys(node, where, allowed({"b", "h", "t"}), {"b", "h"});
    const double B = get("b", "mm"), H = get("h", "mm"), T = get("t", "mm");
    if (!good || !node["b"] || !node["h"]) return std::nullopt;
    if (!node["t"]) {
      s = beam::Section::rectangle(B, H);
    } else {
      if (!(2 * T < std::min(B, H))) {
        r.problem(node["t"], fmt::format("'{}.t' must be less than min(b, h)/2 = {} mm (a box wall), got {} mm", where,
                                         std::min(B, H) / 2, T));
        return std::nullopt;
      }
      s = beam::Section::box(B, H, T);
    }
  } else if (!out.oriented) {
    r.keys(node, where, allowed({"A", "I", "J"}), {"A", "I", "J"});
    s.A = get("A", "mm^2");
    s.Ix = s.Iy = get("I", "mm^4");
    s.J = get("J", "mm^4");
    s.Asx = s.Asy = s.A;
    if (!good || !node["A"] || !node["I"] || !node["J"]) return std::nullopt;
  } else {
    r.keys(node, where, allowed({"A", "Iy", "Iz", "J"}), {"A", "Iy", "Iz", "J"});
    s.A = get("A", "mm^2");
    s.Ix = get("Iy", "mm^4");  // the file's Iy (about the section's y = beam x)
    s.Iy = get("Iz", "mm^4");  // the file's Iz (about the section's z = beam y)
    s.J = get("J", "mm^4");
    s.Asx = s.Asy = s.A;
    if (!good || !node["A"] || !node["Iy"] || !node["Iz"] || !node["J"]) return std::nullopt;
  }
  if (node["shear_area"] && (node["shear_area_y"] || node["shear_area_z"])) {
    r.problem(node, fmt::format("'{}' takes either shear_area (both directions) or shear_area_y and shear_area_z, not both",
                                where));
    return std::nullopt;
  }
  if (node["shear_area"]) {
    const double As = get("shear_area", "mm^2");
    if (!good) return std::nullopt;
    s.Asx = s.Asy = As;
  }
  if (out.oriented) {
    if (node["shear_area_y"]) s.Asx = get("shear_area_y", "mm^2");
    if (node["shear_area_z"]) s.Asy = get("shear_area_z", "mm^2");
    if (!good) return std::nullopt;
  }
  if (node["y"]) {
    out.y_node = node["y"];
    out.y = r.vec3(node["y"], where + ".y");
    if (!out.y) return std::nullopt;
  } else if (out.oriented) {
    r.problem(node, fmt::format("'{}' needs y: [x, y, z], the direction (B, at home) of the section's y axis, across "
                                "the segment: a {} section has two bending axes",
                                where, rect ? (node["t"] ? "box" : "rectangular") : "{A, Iy, Iz, J}"));
    return std::nullopt;
  }
  return out;
}

std::optional<beam::Material> read_material(Format1Reader& r, const YAML::Node& node, const std::string& where) {
  if (!r.keys(node, where, {"E", "G"}, {"E", "G"}) || !node["E"] || !node["G"]) return std::nullopt;
  const auto E = r.number(node["E"], where + ".E", Sign::positive, "MPa");
  const auto G = r.number(node["G"], where + ".G", Sign::positive, "MPa");
  if (!E || !G) return std::nullopt;
  beam::Material mat{*E, *G};
  try {
    mat.validate(where);
  } catch (const InvalidInput& e) {  // Poisson's ratio outside (-1, 0.5)
    r.problem(node, e.what());
    return std::nullopt;
  }
  return mat;
}

void read_segment(Format1Reader& r, const YAML::Node& node, const std::string& where, const Machine& m, Limb& limb,
                  const JointNames& names, const std::vector<bool>& points_ok) {
  Segment s;
  s.place = r.place(node);
  if (!r.keys(node, where, {"from", "to", "section", "material"}, {"from", "to", "section", "material"})) return;
  bool good = true;
  std::optional<std::pair<SegmentEnd, Vec3>> from, to;
  std::optional<Vec3> axis;  // unit from -> to at home, when both ends are known
  if (node["from"]) from = read_end(r, node["from"], where + ".from", m, limb, names);
  if (node["to"]) to = read_end(r, node["to"], where + ".to", m, limb, names);
  if (from && to) {
    s.from = from->first;
    s.to = to->first;
    // an end beyond the coordinates' limit is named as such (machine_format1.cpp), not also
    // as a segment of zero length (its length is lost in the rounding of its coordinates)
    const auto near = [](const Vec3& x) { return x.cwiseAbs().maxCoeff() <= max_coordinate_mm; };
    const auto known = [&](const SegmentEnd& e) {
      return e.joint < 0 || points_ok[static_cast<std::size_t>(e.joint)];
    };
    const double L = (to->second - from->second).norm();
    // relative to the ends' distances from the base origin (the rounding of their coordinates),
    // not 1e-9 mm: a segment of a machine scaled down to 1 um is still a segment
    if (known(s.from) && known(s.to) && near(from->second) && near(to->second) && !(L > 1e-9 * std::max(to->second.norm(), from->second.norm()))) {
      r.problem(node, fmt::format("'{}' has zero length at home (from and to are the same point)", where));
      good = false;
    } else if (known(s.from) && known(s.to) && L > 0) {
      axis = (to->second - from->second) / L;
    }
  } else {
    good = false;
  }
  if (node["section"]) {
    const auto sec = read_section(r, node["section"], where + ".section");
    good = good && sec.has_value();
    if (sec) {
      s.section = sec->section;
      if (sec->oriented && axis) {
        const Vec3 x = *axis;
        const double y_big = sec->y->cwiseAbs().maxCoeff();  // scaled first: no over- or underflow
        const Vec3 y = y_big > 0 ? Vec3(*sec->y / y_big) : *sec->y;
        const Vec3 yn = y - y.dot(x) * x;
        // across the segment by more than 1e-6 rad (a y within that of the segment has no
        // meaningful normal part)
        if (!(y_big > 0)) {
          r.problem(sec->y_node, fmt::format("'{}.section.y' must not be the zero vector", where));
          good = false;
        } else if (!(yn.norm() > 1e-6 * y.norm())) {
          r.problem(sec->y_node, fmt::format("'{}.section.y' [{}, {}, {}] is along the segment (direction [{:.6g}, "
                                             "{:.6g}, {:.6g}] at home); give a direction across it",
                                             where, (*sec->y)(0), (*sec->y)(1), (*sec->y)(2), x(0), x(1), x(2)));
          good = false;
        } else {
          s.y = yn.normalized();
        }
      }
    }
  }
  if (node["material"]) {
    const auto mat = read_material(r, node["material"], where + ".material");
    good = good && mat.has_value();
    if (mat) s.material = *mat;
  }
  if (good && node["section"] && node["material"]) limb.segments.push_back(s);
}

}  // namespace

void read_limbs(Format1Reader& r, const YAML::Node& node, Machine& m, JointNames& names) {
  if (!node.IsSequence() || node.size() == 0) {
    r.problem(node, "'limbs' must be a non-empty list of limbs");
    return;
  }
  std::set<std::string> limb_names;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const YAML::Node ln = node[i];
    Limb limb;
    limb.place = r.place(ln);
    std::string where = fmt::format("limbs[{}]", i);
    if (!r.keys(ln, where, {"name", "joints", "segments"}, {"name", "joints"})) {
      m.limbs.push_back(limb);
      continue;
    }
    if (ln["name"]) {
      limb.name = r.text(ln["name"], where + ".name").value_or("");
      if (!limb.name.empty()) {
        where = fmt::format("limbs[{}]", limb.name);
        if (!limb_names.insert(limb.name).second)
          r.problem(ln["name"], fmt::format("limb name '{}' is used twice", limb.name));
      }
    }
    const YAML::Node jn = ln["joints"];
    if (jn && (!jn.IsSequence() || jn.size() == 0)) r.problem(jn, fmt::format("'{}.joints' must be a non-empty list", where));
    m.limbs.push_back(limb);  // so that owner() can name this limb while its joints are read
    Limb& l = m.limbs.back();
    std::vector<bool> points_ok;  // per joint: its point was read without a problem
    if (jn && jn.IsSequence()) {
      for (std::size_t k = 0; k < jn.size(); ++k) {
        bool point_ok = false;
        Joint j = read_joint(r, jn[k], where + ".joints", k, false, &point_ok);
        points_ok.push_back(point_ok);
        register_name(r, jn[k], m, names, j, {static_cast<int>(i), static_cast<int>(k)});
        if (j.actuated) {
          if (l.actuated >= 0)
            r.problem(jn[k], fmt::format("'{}' has two actuated joints, '{}' and '{}' (at most one per limb)", where,
                                         l.joints[static_cast<std::size_t>(l.actuated)].name, j.name));
          else
            l.actuated = static_cast<int>(k);
        }
        l.joints.push_back(j);
      }
    }
    if (const YAML::Node sn = ln["segments"]) {
      if (!sn.IsSequence()) {
        r.problem(sn, fmt::format("'{}.segments' must be a list", where));
      } else {
        for (std::size_t k = 0; k < sn.size(); ++k)
          read_segment(r, sn[k], fmt::format("{}.segments[{}]", where, k), m, l, names, points_ok);
      }
    }
  }
}

void read_head(Format1Reader& r, const YAML::Node& node, Machine& m, JointNames& names) {
  if (!r.keys(node, "head", {"joints", "tool"}, {"joints", "tool"})) return;
  const YAML::Node jn = node["joints"];
  if (jn && (!jn.IsSequence() || jn.size() == 0)) r.problem(jn, "'head.joints' must be a non-empty list");
  if (jn && jn.IsSequence()) {
    for (std::size_t k = 0; k < jn.size(); ++k) {
      Joint j = read_joint(r, jn[k], "head.joints", k, true);
      register_name(r, jn[k], m, names, j, {-1, static_cast<int>(k)});
      if (!j.name.empty() && m.coordinate_index(j.name) >= 0)
        r.problem(jn[k]["name"], fmt::format("head joint '{}' has the name of a pose coordinate", j.name));
      m.head.joints.push_back(j);
    }
  }
  if (node["tool"]) m.head.tool = r.vec3(node["tool"], "head.tool", "mm").value_or(Vec3::Zero());
}

}  // namespace pkm::io::detail
