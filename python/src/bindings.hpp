#pragma once
// The parts of the module, one file each: pkm.Machine (machine.cpp), pkm.fe_check (fe.cpp),
// pkm.machining_states (machining.cpp).
#include <pybind11/pybind11.h>

#include <vector>

#include "convert.hpp"
#include "pkm/mechanism/pose.hpp"
#include "pkm/spatial/types.hpp"

namespace pkm::python {

void bind_machine(py::module_& m);
void bind_fe(py::module_& m);
void bind_machining(py::module_& m);

/// A 6x6 matrix as a row-major (6, 6) float64 array.
py::array_t<double> mat6_array(const Mat6& M);
/// The pose coordinates (mm, deg) and head joints of a solved pose, by name (io::pose_readings).
py::dict pose_dict(const mechanism::Machine& m, const mechanism::PoseData& d);
/// The actuator values by joint name, mm or deg, offset applied (io::actuator_readings).
py::dict actuator_dict(const mechanism::Machine& m, const mechanism::PoseData& d);

}  // namespace pkm::python
