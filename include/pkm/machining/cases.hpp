#pragma once
/// \file The three benchmark machining cases of seed 001 (docs/machining.md, "The benchmark"):
/// nominal (v_f = 3 m/min, w_max = 1 rad/s, 5-axis), fast (12 m/min, 3 rad/s, 5-axis) and
/// 3axis (3 m/min, 1 rad/s, th1 = th2 = 0).
#include <string>
#include <vector>

#include "pkm/machining/cutting_force.hpp"

namespace pkm::machining {

/// Everything that defines one machining run, machine aside.
struct MachiningCase {
  std::string name;
  EvenAsphere surface = EvenAsphere::benchmark();
  SpiralLaw law;
  ToolAxes axes = ToolAxes::five_axis;
  CuttingForceModel force;
};

/// "nominal", "fast" or "3axis"; throws InvalidInput naming the valid names otherwise.
MachiningCase named_case(const std::string& name);

/// The three names in report order.
const std::vector<std::string>& case_names();

}  // namespace pkm::machining
