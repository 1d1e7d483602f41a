// Loader of dedicated 3PTT-2R machine files (keys: include/pkm/machines/ptt3_2r/file.hpp).
#include <fmt/format.h>

#include <limits>

#include "pkm/core/units.hpp"
#include "../../io/yaml_reader.hpp"
#include "pkm/machines/ptt3_2r/file.hpp"

namespace pkm::machines::ptt3_2r {
namespace {

Vec3 to_vec(const std::array<double, 3>& a, double scale = 1.0) { return Vec3(a[0], a[1], a[2]) * scale; }

}  // namespace

Model load_file(const std::string& path) {
  namespace ptt = machines::ptt3_2r;
  io::detail::YamlReader r(path);
  const auto& root = r.root();
  r.only_keys(root, "", {"machine", "geometry", "masses", "head", "gravity", "limits", "drives"});
  const std::string type = r.text(root, "", "machine");
  if (!type.empty() && type != ptt::kName)
    r.problem(root["machine"], fmt::format("machine is '{}', expected '{}'", type, ptt::kName));
  ptt::Model m;

  // nonnegative number (zero allowed)
  auto nonneg = [&](const YAML::Node& node, const std::string& where, const std::string& key, const char* unit,
                    double fallback, bool optional) {
    const double v = optional ? r.number_or(node, where, key, unit, fallback, false) : r.number(node, where, key, unit, false);
    if (std::isfinite(v) && v < 0 && node && node[key])
      r.problem(node[key], fmt::format("'{}.{}' must be >= 0 ({}), got {}", where, key, unit, v));
    return v;
  };
  auto nonneg3 = [&](const YAML::Node& node, const std::string& where, const std::string& key, const char* unit) {
    const auto v = r.vec3(node, where, key, unit);
    for (std::size_t i = 0; i < 3; ++i)
      if (std::isfinite(v[i]) && v[i] < 0)
        r.problem(node[key], fmt::format("'{}.{}[{}]' must be >= 0 ({}), got {}", where, key, i, unit, v[i]));
    return v;
  };

  const YAML::Node g = r.child(root, "", "geometry");
  r.only_keys(g, "geometry",
              {"screw_angles", "screw_radius", "saddle_offset", "platform_radius", "link_length", "link_spacing",
               "link_radius"});
  const auto ang = r.vec3(g, "geometry", "screw_angles", "deg");
  for (std::size_t i = 0; i < 3; ++i) m.screw_angle[i] = ang[i] * units::deg;
  m.screw_radius = r.number(g, "geometry", "screw_radius", "mm");
  m.saddle_offset = nonneg(g, "geometry", "saddle_offset", "mm", 0, false);
  m.platform_radius = r.number(g, "geometry", "platform_radius", "mm");
  m.link_length = r.number(g, "geometry", "link_length", "mm");
  m.link_spacing = nonneg(g, "geometry", "link_spacing", "mm", 0, false);
  m.link_radius = r.number(g, "geometry", "link_radius", "mm");

  const YAML::Node ms = r.child(root, "", "masses");
  r.only_keys(ms, "masses", {"saddle", "link", "platform"});
  m.saddle_mass = r.number(ms, "masses", "saddle", "kg") * units::kg;
  m.link_mass = r.number(ms, "masses", "link", "kg") * units::kg;
  m.platform_mass = r.number(ms, "masses", "platform", "kg") * units::kg;

  const YAML::Node h = r.child(root, "", "head");
  r.only_keys(h, "head", {"h1_mass", "h1_com", "h1_inertia", "d2", "h2_mass", "h2_com", "h2_inertia", "d_tip"});
  m.h1_mass = r.number(h, "head", "h1_mass", "kg") * units::kg;
  m.h1_com = to_vec(r.vec3(h, "head", "h1_com", "mm"));
  m.h1_inertia = to_vec(nonneg3(h, "head", "h1_inertia", "kg m^2"), units::kg_m2);
  m.d2 = to_vec(r.vec3(h, "head", "d2", "mm"));
  m.h2_mass = r.number(h, "head", "h2_mass", "kg") * units::kg;
  m.h2_com = to_vec(r.vec3(h, "head", "h2_com", "mm"));
  m.h2_inertia = to_vec(nonneg3(h, "head", "h2_inertia", "kg m^2"), units::kg_m2);
  m.d_tip = to_vec(r.vec3(h, "head", "d_tip", "mm"));

  m.gravity = Vec3(0, 0, -r.number(root, "", "gravity", "m/s^2") * units::m);

  const YAML::Node l = r.child(root, "", "limits");
  r.only_keys(l, "limits", {"hooke_limit", "workspace_radius", "stroke_length", "stroke"});
  m.hooke_limit = r.number(l, "limits", "hooke_limit", "deg") * units::deg;
  m.workspace_radius = r.number(l, "limits", "workspace_radius", "mm");
  m.stroke_length = r.number(l, "limits", "stroke_length", "mm");
  if (l && l.IsMap() && l["stroke"]) {
    const YAML::Node s = l["stroke"];
    if (!s.IsSequence() || s.size() != 2) {
      r.problem(s, "'limits.stroke' must be a list [min, max] in mm");
    } else {
      try {
        m.stroke_min = s[0].as<double>();
        m.stroke_max = s[1].as<double>();
        m.has_stroke = true;
        if (!std::isfinite(m.stroke_min) || !std::isfinite(m.stroke_max) || m.stroke_min >= m.stroke_max)
          r.problem(s, fmt::format("'limits.stroke' must be [min, max] with min < max (mm), got [{}, {}]", m.stroke_min,
                                   m.stroke_max));
      } catch (const YAML::Exception&) {
        r.problem(s, "'limits.stroke' must be a list of two numbers [min, max] in mm");
      }
    }
  }

  if (root["drives"]) {
    const YAML::Node d = root["drives"];
    r.only_keys(d, "drives", {"screw_reflected_mass", "rotor_inertia_C", "rotor_inertia_A"});
    m.screw_reflected_mass = nonneg(d, "drives", "screw_reflected_mass", "kg", 0, true) * units::kg;
    m.rotor_inertia_C = nonneg(d, "drives", "rotor_inertia_C", "kg m^2", 0, true) * units::kg_m2;
    m.rotor_inertia_A = nonneg(d, "drives", "rotor_inertia_A", "kg m^2", 0, true) * units::kg_m2;
  }
  r.finish_and_validate(m);
  return m;
}

const std::vector<Format1Field<Model>>& format1_fields() {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  static const std::vector<Format1Field<Model>> t{
      {"a1", "geometry.screw_angles[0]", "deg", [](const Model& m) { return m.screw_angle[0] / units::deg; },
       [](Model& m, double v) { m.screw_angle[0] = v * units::deg; }},
      {"a2", "geometry.screw_angles[1]", "deg", [](const Model& m) { return m.screw_angle[1] / units::deg; },
       [](Model& m, double v) { m.screw_angle[1] = v * units::deg; }},
      {"a3", "geometry.screw_angles[2]", "deg", [](const Model& m) { return m.screw_angle[2] / units::deg; },
       [](Model& m, double v) { m.screw_angle[2] = v * units::deg; }},
      {"screw_radius", "geometry.screw_radius", "mm", [](const Model& m) { return m.screw_radius; },
       [](Model& m, double v) { m.screw_radius = v; }},
      {"saddle_offset", "geometry.saddle_offset", "mm", [](const Model& m) { return m.saddle_offset; },
       [](Model& m, double v) { m.saddle_offset = v; }},
      {"platform_radius", "geometry.platform_radius", "mm", [](const Model& m) { return m.platform_radius; },
       [](Model& m, double v) { m.platform_radius = v; }},
      {"link_length", "geometry.link_length", "mm", [](const Model& m) { return m.link_length; },
       [](Model& m, double v) { m.link_length = v; }},
      {"link_radius", "geometry.link_radius", "mm", [](const Model& m) { return m.link_radius; },
       [](Model& m, double v) { m.link_radius = v; }},
      {"d2_x", "head.d2[0]", "mm", [](const Model& m) { return m.d2.x(); },
       [](Model& m, double v) { m.d2.x() = v; }},
      {"d2_y", "head.d2[1]", "mm", [](const Model& m) { return m.d2.y(); },
       [](Model& m, double v) { m.d2.y() = v; }},
      {"d2_z", "head.d2[2]", "mm", [](const Model& m) { return m.d2.z(); },
       [](Model& m, double v) { m.d2.z() = v; }},
      {"tip_x", "head.d_tip[0]", "mm", [](const Model& m) { return m.d_tip.x(); },
       [](Model& m, double v) { m.d_tip.x() = v; }},
      {"tip_y", "head.d_tip[1]", "mm", [](const Model& m) { return m.d_tip.y(); },
       [](Model& m, double v) { m.d_tip.y() = v; }},
      {"tip_z", "head.d_tip[2]", "mm", [](const Model& m) { return m.d_tip.z(); },
       [](Model& m, double v) { m.d_tip.z() = v; }},
      {"saddle_mass", "masses.saddle", "kg", [](const Model& m) { return m.saddle_mass / units::kg; },
       [](Model& m, double v) { m.saddle_mass = v * units::kg; }},
      {"link_mass", "masses.link", "kg", [](const Model& m) { return m.link_mass / units::kg; },
       [](Model& m, double v) { m.link_mass = v * units::kg; }},
      {"platform_mass", "masses.platform", "kg", [](const Model& m) { return m.platform_mass / units::kg; },
       [](Model& m, double v) { m.platform_mass = v * units::kg; }},
      {"h1_mass", "head.h1_mass", "kg", [](const Model& m) { return m.h1_mass / units::kg; },
       [](Model& m, double v) { m.h1_mass = v * units::kg; }},
      {"h2_mass", "head.h2_mass", "kg", [](const Model& m) { return m.h2_mass / units::kg; },
       [](Model& m, double v) { m.h2_mass = v * units::kg; }},
      {"h1_com_x", "head.h1_com[0]", "mm", [](const Model& m) { return m.h1_com.x(); },
       [](Model& m, double v) { m.h1_com.x() = v; }},
      {"h1_com_y", "head.h1_com[1]", "mm", [](const Model& m) { return m.h1_com.y(); },
       [](Model& m, double v) { m.h1_com.y() = v; }},
      {"h1_com_z", "head.h1_com[2]", "mm", [](const Model& m) { return m.h1_com.z(); },
       [](Model& m, double v) { m.h1_com.z() = v; }},
      {"h1_Ixx", "head.h1_inertia[0]", "kg m^2", [](const Model& m) { return m.h1_inertia.x() / units::kg_m2; },
       [](Model& m, double v) { m.h1_inertia.x() = v * units::kg_m2; }},
      {"h1_Iyy", "head.h1_inertia[1]", "kg m^2", [](const Model& m) { return m.h1_inertia.y() / units::kg_m2; },
       [](Model& m, double v) { m.h1_inertia.y() = v * units::kg_m2; }},
      {"h1_Izz", "head.h1_inertia[2]", "kg m^2", [](const Model& m) { return m.h1_inertia.z() / units::kg_m2; },
       [](Model& m, double v) { m.h1_inertia.z() = v * units::kg_m2; }},
      {"h2_com_x", "head.h2_com[0]", "mm", [](const Model& m) { return m.h2_com.x(); },
       [](Model& m, double v) { m.h2_com.x() = v; }},
      {"h2_com_y", "head.h2_com[1]", "mm", [](const Model& m) { return m.h2_com.y(); },
       [](Model& m, double v) { m.h2_com.y() = v; }},
      {"h2_com_z", "head.h2_com[2]", "mm", [](const Model& m) { return m.h2_com.z(); },
       [](Model& m, double v) { m.h2_com.z() = v; }},
      {"h2_Ixx", "head.h2_inertia[0]", "kg m^2", [](const Model& m) { return m.h2_inertia.x() / units::kg_m2; },
       [](Model& m, double v) { m.h2_inertia.x() = v * units::kg_m2; }},
      {"h2_Iyy", "head.h2_inertia[1]", "kg m^2", [](const Model& m) { return m.h2_inertia.y() / units::kg_m2; },
       [](Model& m, double v) { m.h2_inertia.y() = v * units::kg_m2; }},
      {"h2_Izz", "head.h2_inertia[2]", "kg m^2", [](const Model& m) { return m.h2_inertia.z() / units::kg_m2; },
       [](Model& m, double v) { m.h2_inertia.z() = v * units::kg_m2; }},
      {"screw_drive", "drives.screw_reflected_mass", "kg", [](const Model& m) { return m.screw_reflected_mass / units::kg; },
       [](Model& m, double v) { m.screw_reflected_mass = v * units::kg; }},
      {"rotor_C", "drives.rotor_inertia_C", "kg m^2", [](const Model& m) { return m.rotor_inertia_C / units::kg_m2; },
       [](Model& m, double v) { m.rotor_inertia_C = v * units::kg_m2; }},
      {"rotor_A", "drives.rotor_inertia_A", "kg m^2", [](const Model& m) { return m.rotor_inertia_A / units::kg_m2; },
       [](Model& m, double v) { m.rotor_inertia_A = v * units::kg_m2; }},
      {"g", "gravity", "m/s^2", [](const Model& m) { return -m.gravity.z() / units::m; },
       [](Model& m, double v) { m.gravity = Vec3(0, 0, -v * units::m); }},
      // the stroke only when the file gives one (optional there); stroke_min is set first
      {"stroke_min", "limits.stroke[0]", "mm", [](const Model& m) { return m.has_stroke ? m.stroke_min : kNaN; },
       [](Model& m, double v) {
         m.stroke_min = v;
         m.has_stroke = true;
       }},
      {"stroke", "limits.stroke[1] - limits.stroke[0]", "mm",
       [](const Model& m) { return m.has_stroke ? m.stroke_max - m.stroke_min : kNaN; },
       [](Model& m, double v) {
         m.stroke_max = m.stroke_min + v;
         m.has_stroke = true;
       }},
  };
  return t;
}

}  // namespace pkm::machines::ptt3_2r
