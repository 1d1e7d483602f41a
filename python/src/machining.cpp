// pkm.machining_states: the task states of seed 001's machining benchmark (the tool path on the
// free-form surface, the tool pose to the 3PTT-2R's platform and head state, the cutting
// force), as inputs of Machine("3ptt-2r").inverse_dynamics: the path of `pkm machining`.
#include <pybind11/stl.h>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "bindings.hpp"
#include "pkm/core/units.hpp"
#include "pkm/machines/ptt3_2r/machining.hpp"
#include "pkm/machining/cases.hpp"

namespace pkm::python {

namespace {

py::dict machining_states(py::handle name) {
  if (!PyUnicode_Check(name.ptr()))
    throw InvalidInput(fmt::format("case: expected one of {}", fmt::join(machining::case_names(), ", ")));
  const auto mc = machining::named_case(name.cast<std::string>());
  std::vector<machines::ptt3_2r::Sample> s;
  {
    py::gil_scoped_release release;
    s = machines::ptt3_2r::simulate(machines::ptt3_2r::Model::defaults(), mc);
  }
  const auto n = static_cast<py::ssize_t>(s.size());
  py::dict out;
  auto col = [&](const std::string& key, auto get) {
    py::array_t<double> a(n);
    for (py::ssize_t i = 0; i < n; ++i) a.mutable_data()[i] = get(s[static_cast<std::size_t>(i)]);
    out[py::str(key)] = a;
  };
  col("t", [](const machines::ptt3_2r::Sample& x) { return x.path.t; });
  const char* names[5] = {"x", "y", "z", "C", "A"};
  for (int c = 0; c < 5; ++c) {
    const double u = c < 3 ? 1.0 : units::deg;  // mm, or rad -> deg
    col(names[c], [c, u](const machines::ptt3_2r::Sample& x) { return x.x(c) / u; });
    col(std::string(names[c]) + "_vel", [c, u](const machines::ptt3_2r::Sample& x) { return x.x_dot(c) / u; });
    col(std::string(names[c]) + "_acc", [c, u](const machines::ptt3_2r::Sample& x) { return x.x_ddot(c) / u; });
  }
  const char* f[3] = {"Fx", "Fy", "Fz"};
  for (int c = 0; c < 3; ++c) col(f[c], [c](const machines::ptt3_2r::Sample& x) { return x.force.total(c); });
  return out;
}

}  // namespace

void bind_machining(py::module_& mod) {
  mod.def("machining_states", &machining_states, py::arg("case") = "nominal",
          R"(The task states of seed 001's machining benchmark on the 3PTT-2R (`pkm machining --case`):
'nominal', 'fast' or '3axis'. Returns a dict of arrays, the states format of
Machine.inverse_dynamics: t (s); x, y, z (mm), C, A (deg) of the platform and head, each with
_vel (per s) and _acc (per s^2); Fx, Fy, Fz (N), the cutting force of the workpiece on the tool
tip, base axes.)");
}

}  // namespace pkm::python
