#include "convert.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cmath>
#include <cstring>

#include "pkm/core/error.hpp"
#include "pkm/core/units.hpp"

namespace pkm::python {

namespace {
std::string type_name(py::handle v) { return py::str(py::type::handle_of(v).attr("__name__")).cast<std::string>(); }

std::string task_names(const mechanism::Machine& m) {
  std::vector<std::string> n;
  for (std::size_t i = 0; i < m.task.size(); ++i) n.push_back(fmt::format("{} ({})", m.task[i].name, task_unit(m, i)));
  return fmt::format("{}", fmt::join(n, ", "));
}

bool is_mapping(py::handle v) { return PyDict_Check(v.ptr()) || py::hasattr(v, "keys"); }

/// to_finite(v, what + " " + name), the message formatted only on error (a call stays cheap).
double finite_named(py::handle v, const std::string& what, const std::string& name) {
  if (PyFloat_CheckExact(v.ptr())) {
    const double x = PyFloat_AS_DOUBLE(v.ptr());
    if (std::isfinite(x)) return x;
  }
  return to_finite(v, what + " " + name);
}
}  // namespace


double to_finite(py::handle v, const std::string& what) {
  if (v.is_none()) throw InvalidInput(fmt::format("{}: expected a number, got None", what));
  // bool is an int in Python; a True where a length belongs is a mistake
  if (PyBool_Check(v.ptr()) || PyUnicode_Check(v.ptr()) || PyBytes_Check(v.ptr()))
    throw InvalidInput(fmt::format("{}: expected a number, got {} {}", what, type_name(v), py::repr(v).cast<std::string>()));
  const double x = PyFloat_AsDouble(v.ptr());
  if (x == -1.0 && PyErr_Occurred()) {
    PyErr_Clear();
    throw InvalidInput(fmt::format("{}: expected a number, got {}", what, type_name(v)));
  }
  if (!std::isfinite(x)) throw InvalidInput(fmt::format("{}: '{}' is not a finite number", what, x));
  return x;
}

void warn(const std::string& text) {
  if (PyErr_WarnEx(PyExc_UserWarning, text.c_str(), 2) < 0) throw py::error_already_set();
}

void check_range(const mechanism::Machine& m, std::size_t i, double value, bool strict, const std::string& what) {
  const std::string msg = io::range_violation(m, i, value, what);
  if (msg.empty()) return;
  if (strict) throw PoseError(PoseStatus::limit, msg + " (strict_ranges=True)");
  warn(msg);
}

std::vector<double> task_values(const mechanism::Machine& m, py::handle pose, const std::string& what,
                                const std::vector<std::string>& free, bool strict) {
  const std::size_t k = m.task.size();
  std::vector<double> task(k, 0.0);
  std::vector<bool> set(k, false);
  if (pose.is_none()) {
    if (free.size() < k) {
      if (free.empty())
        throw InvalidInput(fmt::format("{}: None; give the task coordinates of {} as a dict: {}", what, m.name, task_names(m)));
      std::vector<std::string> missing;  // a map's pose: the coordinates off the grid, as the CLI's --pose
      for (std::size_t i = 0; i < k; ++i)
        if (std::find(free.begin(), free.end(), m.task[i].name) == free.end())
          missing.push_back(fmt::format("{} ({}, home {:g})", m.task[i].name, task_unit(m, i),
                                        (m.task[i].pose_index >= 0 ? m.home(m.task[i].pose_index) : 0.0) / task_scale(m, i)));
      throw InvalidInput(fmt::format("{}: None; give the task coordinates off the grid of {} as a dict: {}", what, m.name,
                                     fmt::join(missing, ", ")));
    }
  } else if (is_mapping(pose)) {
    py::dict d;
    try {  // a dict as it is; another mapping copied into one
      d = PyDict_Check(pose.ptr()) ? py::reinterpret_borrow<py::dict>(pose) : py::dict(py::reinterpret_borrow<py::object>(pose));
    } catch (const py::error_already_set&) {
      throw InvalidInput(fmt::format("{}: expected a dict of task coordinates, got {}", what, type_name(pose)));
    }
    for (auto item : d) {
      if (!PyUnicode_Check(item.first.ptr()))
        throw InvalidInput(fmt::format("{}: the keys are task coordinate names ({}), got {} {}", what, task_names(m),
                                       type_name(item.first), py::repr(item.first).cast<std::string>()));
      const std::string name = item.first.cast<std::string>();
      const int i = m.task_index(name);
      if (i < 0) {
        const int c = m.coordinate_index(name);
        throw InvalidInput(fmt::format("{}: '{}' is not a task coordinate of {}{}; give {}", what, name, m.name,
                                       c >= 0 ? " (it follows from the limbs: parasitic motion)" : "", task_names(m)));
      }
      if (std::find(free.begin(), free.end(), name) != free.end())
        throw InvalidInput(fmt::format("{}: '{}' is a grid coordinate here; leave it out of {}", what, name, what));
      const auto u = static_cast<std::size_t>(i);
      task[u] = finite_named(item.second, what, name) * task_scale(m, u);
      set[u] = true;
    }
  } else {
    if (!free.empty())
      throw InvalidInput(fmt::format("{}: give the fixed task coordinates as a dict name -> value, got {}", what,
                                     type_name(pose)));
    py::sequence s;
    if (!PySequence_Check(pose.ptr()) || PyUnicode_Check(pose.ptr()))
      throw InvalidInput(fmt::format("{}: expected a dict name -> value (mm, deg) or a sequence of {} numbers in the "
                                     "order {}, got {}",
                                     what, k, task_names(m), type_name(pose)));
    s = py::reinterpret_borrow<py::sequence>(pose);
    if (s.size() != k)
      throw InvalidInput(fmt::format("{}: expected {} numbers in the order {}, got {}", what, k, task_names(m), s.size()));
    for (std::size_t i = 0; i < k; ++i) {
      task[i] = finite_named(s[i], what, m.task[i].name) * task_scale(m, i);
      set[i] = true;
    }
  }
  std::vector<std::string> missing;
  for (std::size_t i = 0; i < k; ++i) {
    const auto& t = m.task[i];
    const double home = t.pose_index >= 0 ? m.home(t.pose_index) : 0.0;
    if (set[i]) {
      check_range(m, i, task[i], strict, what);
      continue;
    }
    if (std::find(free.begin(), free.end(), t.name) != free.end()) {
      task[i] = home;
      continue;
    }
    missing.push_back(fmt::format("{} ({}, home {:g})", t.name, task_unit(m, i), home / task_scale(m, i)));
  }
  if (!missing.empty())
    throw InvalidInput(fmt::format("{}: missing {} of {}; its task coordinates are {}", what, fmt::join(missing, ", "),
                                   m.name, task_names(m)));
  return task;
}

Vec6 to_wrench(py::handle w, const std::string& what) {
  if (w.is_none()) throw InvalidInput(fmt::format("{}: None; give [Fx, Fy, Fz, Mx, My, Mz] (N, N*mm) at o", what));
  if (!PySequence_Check(w.ptr()) || PyUnicode_Check(w.ptr()))
    throw InvalidInput(fmt::format("{}: expected 6 numbers [Fx, Fy, Fz, Mx, My, Mz] (N, N*mm), got {}", what, type_name(w)));
  const auto s = py::reinterpret_borrow<py::sequence>(w);
  if (s.size() != 6) throw InvalidInput(fmt::format("{}: expected 6 numbers [Fx, Fy, Fz, Mx, My, Mz], got {}", what, s.size()));
  static const char* names[6] = {"Fx", "Fy", "Fz", "Mx", "My", "Mz"};
  Vec6 v;
  for (int i = 0; i < 6; ++i) v(i) = finite_named(s[static_cast<std::size_t>(i)], what, names[i]);
  if (v.cwiseAbs().maxCoeff() == 0)
    throw InvalidInput(fmt::format("{}: the wrench is zero; give Fx,Fy,Fz (N),Mx,My,Mz (N*mm)", what));
  // the limits of the CLI's --wrench (apps/pkm/common.hpp: kMinWrench, kMaxWrench)
  constexpr double lo = 1e-100, hi = 1e100;
  for (int i = 0; i < 6; ++i)
    if (v(i) != 0 && !(std::abs(v(i)) >= lo && std::abs(v(i)) <= hi))
      throw InvalidInput(fmt::format("{}: {} = {:g} {} is outside the magnitudes pkm computes with, {:g} to {:g} (a "
                                     "deformation or VSI from it would vanish or overflow); rescale the wrench",
                                     what, names[i], v(i), i < 3 ? "N" : "N*mm", lo, hi));
  return v;
}

py::array_t<double> to_array(const double* v, std::vector<py::ssize_t> shape) {
  py::array_t<double> a(shape);
  std::memcpy(a.mutable_data(), v, static_cast<std::size_t>(a.size()) * sizeof(double));
  return a;
}

}  // namespace pkm::python
