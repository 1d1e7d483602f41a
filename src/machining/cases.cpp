#include "pkm/machining/cases.hpp"

#include <fmt/format.h>

#include "pkm/core/error.hpp"

namespace pkm::machining {

const std::vector<std::string>& case_names() {
  static const std::vector<std::string> names{"nominal", "fast", "3axis"};
  return names;
}

MachiningCase named_case(const std::string& name) {
  MachiningCase c;
  c.name = name;
  const double m_per_min = 1000.0 / 60.0;  // 1 m/min in mm/s
  if (name == "nominal") {
    c.law.feed = 3 * m_per_min;
    c.law.c_rate_max = 1.0;
  } else if (name == "fast") {
    c.law.feed = 12 * m_per_min;
    c.law.c_rate_max = 3.0;
  } else if (name == "3axis") {
    c.law.feed = 3 * m_per_min;
    c.law.c_rate_max = 1.0;
    c.axes = ToolAxes::three_axis;
  } else {
    throw InvalidInput(fmt::format("unknown machining case '{}': expected nominal, fast or 3axis", name));
  }
  return c;
}

}  // namespace pkm::machining
