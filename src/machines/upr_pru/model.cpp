#include "pkm/machines/upr_pru/model.hpp"

#include <cmath>
#include <fmt/format.h>
#include <vector>

#include "pkm/core/error.hpp"

namespace pkm::machines::upr_pru {

void Model::validate() const {
  std::vector<std::string> problems;
  auto length = [&](double v, const char* name) {
    if (!std::isfinite(v) || v <= 0) problems.push_back(fmt::format("geometry.{} must be a positive length in mm, got {}", name, v));
  };
  length(l1, "l1");
  length(l2, "l2");
  length(l3, "l3");
  length(l, "l");
  auto check = [&](auto&& f) {
    try {
      f();
    } catch (const InvalidInput& e) {
      problems.emplace_back(e.what());
    }
  };
  check([&] { upr_section.validate("limbs.upr"); });
  check([&] { upr_material.validate("limbs.upr"); });
  check([&] { pru_section.validate("limbs.pru"); });
  check([&] { pru_material.validate("limbs.pru"); });
  if (problems.empty()) return;
  std::string msg = "invalid 2-UPR-PRU machine:";
  for (const auto& p : problems) msg += "\n  - " + p;
  throw InvalidInput(msg);
}

}  // namespace pkm::machines::upr_pru
