#pragma once
// Conversions between Python values and the library's, shared by the binding files. Every
// function validates what it is given and throws pkm::InvalidInput with a message naming the
// argument (the CLI's messages, with the argument's name in place of the flag): nothing a
// caller passes reaches the library unchecked, so no input can crash the interpreter.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>
#include <string>
#include <vector>

#include "pkm/io/grid.hpp"
#include "pkm/io/task_text.hpp"
#include "pkm/machines/registry.hpp"
#include "pkm/spatial/types.hpp"

namespace pkm::python {

namespace py = pybind11;

/// A resolved machine and what every call needs of it, constant once built.
struct MachineHandle {
  machines::Resolved r;
  std::string source;  ///< as given (name or path; "<yaml text>" for text)
  double size = 1;     ///< mechanism::machine_size, mm
};
using MachinePtr = std::shared_ptr<const MachineHandle>;

// the library's task coordinates in file units and its rounding of axis values, as the CLI's
using io::describe_task;
using io::round_significant;
using io::task_scale;
using io::task_unit;


/// A finite number from a Python number (int, float, NumPy scalar); InvalidInput naming `what`
/// for None, a string, a bool, NaN or inf.
double to_finite(py::handle v, const std::string& what);

/// The task values (internal units, Machine::task order) of `pose`: a dict name -> value in mm
/// and deg (every task coordinate except those in `free`, which take their home value), or a
/// sequence of m.task.size() numbers in the order of Machine.task. A value outside the file's
/// range is a Python warning (or, with `strict`, pkm.Unreachable with status limit).
std::vector<double> task_values(const mechanism::Machine& m, py::handle pose, const std::string& what,
                                const std::vector<std::string>& free = {}, bool strict = false);

/// Task coordinate i at `value` against the file's range: the CLI's message as a Python
/// warning, or PoseError (limit) with `strict`.
void check_range(const mechanism::Machine& m, std::size_t i, double value, bool strict, const std::string& what);

/// A wrench [Fx Fy Fz Mx My Mz] (N, N*mm): six finite numbers, not all zero, within the
/// magnitudes of the CLI's --wrench.
Vec6 to_wrench(py::handle w, const std::string& what);



/// A C-contiguous float64 array of `v` (a copy: the caller owns it).
py::array_t<double> to_array(const double* v, std::vector<py::ssize_t> shape);

/// Raises a Python warning (UserWarning) with `text`; throws error_already_set when warnings are errors.
void warn(const std::string& text);

}  // namespace pkm::python
