#include <fmt/format.h>

#include "../../io/yaml_reader.hpp"
#include "pkm/machines/upr_pru/file.hpp"

namespace pkm::machines::upr_pru {

Model load_file(const std::string& path) {
  io::detail::YamlReader r(path);
  const auto& root = r.root();
  r.only_keys(root, "", {"machine", "geometry", "limbs"});
  const std::string type = r.text(root, "", "machine");
  if (!type.empty() && type != kName)
    r.problem(root["machine"], fmt::format("machine is '{}', expected '{}'", type, kName));
  Model m;
  const YAML::Node g = r.child(root, "", "geometry");
  r.only_keys(g, "geometry", {"l1", "l2", "l3", "l"});
  m.l1 = r.number(g, "geometry", "l1", "mm");
  m.l2 = r.number(g, "geometry", "l2", "mm");
  m.l3 = r.number(g, "geometry", "l3", "mm");
  m.l = r.number(g, "geometry", "l", "mm");
  const YAML::Node limbs = r.child(root, "", "limbs");
  r.only_keys(limbs, "limbs", {"upr", "pru"});
  for (const char* name : {"upr", "pru"}) {
    const std::string where = std::string("limbs.") + name;
    const YAML::Node L = r.child(limbs, "limbs", name);
    r.only_keys(L, where, {"d", "E", "G"});
    const double d = r.number(L, where, "d", "mm");
    beam::Material mat{r.number(L, where, "E", "N/mm^2"), r.number(L, where, "G", "N/mm^2")};
    beam::Section sec;
    if (std::isfinite(d) && d > 0) sec = beam::Section::solid_circle(d);
    if (std::string(name) == "upr") {
      m.upr_section = sec;
      m.upr_material = mat;
    } else {
      m.pru_section = sec;
      m.pru_material = mat;
    }
  }
  r.finish_and_validate(m);
  return m;
}

const std::vector<Format1Field<Model>>& format1_fields() {
  static const std::vector<Format1Field<Model>> t{
      {"l1", "geometry.l1", "mm", [](const Model& m) { return m.l1; }, [](Model& m, double v) { m.l1 = v; }},
      {"l2", "geometry.l2", "mm", [](const Model& m) { return m.l2; }, [](Model& m, double v) { m.l2 = v; }},
      {"l3", "geometry.l3", "mm", [](const Model& m) { return m.l3; }, [](Model& m, double v) { m.l3 = v; }},
      {"l", "geometry.l", "mm", [](const Model& m) { return m.l; }, [](Model& m, double v) { m.l = v; }},
      {"d_upr", "limbs.upr.d", "mm", [](const Model& m) { return m.upr_section.d; },
       [](Model& m, double v) { m.upr_section = beam::Section::solid_circle(v); }},
      {"E_upr", "limbs.upr.E", "MPa", [](const Model& m) { return m.upr_material.E; },
       [](Model& m, double v) { m.upr_material.E = v; }},
      {"G_upr", "limbs.upr.G", "MPa", [](const Model& m) { return m.upr_material.G; },
       [](Model& m, double v) { m.upr_material.G = v; }},
      {"d_pru", "limbs.pru.d", "mm", [](const Model& m) { return m.pru_section.d; },
       [](Model& m, double v) { m.pru_section = beam::Section::solid_circle(v); }},
      {"E_pru", "limbs.pru.E", "MPa", [](const Model& m) { return m.pru_material.E; },
       [](Model& m, double v) { m.pru_material.E = v; }},
      {"G_pru", "limbs.pru.G", "MPa", [](const Model& m) { return m.pru_material.G; },
       [](Model& m, double v) { m.pru_material.G = v; }},
  };
  return t;
}

}  // namespace pkm::machines::upr_pru
