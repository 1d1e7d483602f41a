// pkm.Machine: a resolved machine and the calls of `pkm stiffness`, `pkm vsi-map`,
// `pkm inverse-dynamics` and `pkm machine check` over it, NumPy in and out.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <unistd.h>

#include "bindings.hpp"
#include "pkm/core/error.hpp"
#include "pkm/core/units.hpp"
#include "pkm/dynamics/machine.hpp"
#include "pkm/io/json.hpp"
#include "pkm/mechanism/chain.hpp"
#include "pkm/mechanism/closure.hpp"
#include "pkm/mechanism/limbs.hpp"
#include "pkm/mechanism/mobility.hpp"
#include "pkm/mechanism/pose.hpp"
#include "pkm/stiffness/assembly.hpp"
#include "pkm/stiffness/indices.hpp"
#include "pkm/workspace/vsi_map.hpp"

namespace pkm::python {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string type_name(py::handle v) { return py::str(py::type::handle_of(v).attr("__name__")).cast<std::string>(); }

io::Parameters to_parameters(py::handle set) {
  io::Parameters p;
  if (set.is_none()) return p;
  if (!PyDict_Check(set.ptr()) && !py::hasattr(set, "keys"))
    throw InvalidInput(fmt::format("set: expected a dict of parameter values name -> number (file units), got {}",
                                   type_name(set)));
  for (auto item : py::dict(py::reinterpret_borrow<py::object>(set))) {
    if (!PyUnicode_Check(item.first.ptr()))
      throw InvalidInput(fmt::format("set: the keys are parameter names, got {}", type_name(item.first)));
    const std::string name = item.first.cast<std::string>();
    if (name.empty()) throw InvalidInput("set: a name is empty");
    p[name] = to_finite(item.second, "set " + name);
  }
  return p;
}

/// A private temporary file holding YAML text, removed with the object.
struct TempFile {
  std::string path;
  explicit TempFile(const std::string& text) {
    std::string tmpl = (std::filesystem::temp_directory_path() / "pkm_python_XXXXXX.yaml").string();
    const int fd = ::mkstemps(tmpl.data(), 5);
    if (fd < 0) throw InvalidInput("pkm.Machine: cannot write the YAML text to a temporary file");
    ::close(fd);
    path = tmpl;
    std::ofstream f(path, std::ios::binary);
    f << text;
    if (!f) throw InvalidInput("pkm.Machine: cannot write the YAML text to a temporary file");
  }
  ~TempFile() {
    std::error_code ec;
    std::filesystem::remove(path, ec);
  }
};

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t p = 0; !from.empty() && (p = s.find(from, p)) != std::string::npos; p += to.size()) s.replace(p, from.size(), to);
  return s;
}

MachinePtr make_machine(py::handle source, py::handle set) {
  if (!PyUnicode_Check(source.ptr()) && !py::isinstance(source, py::module_::import("os").attr("PathLike")))
    throw InvalidInput(fmt::format("pkm.Machine: source must be a built-in name, a path or YAML text, got {}",
                                   type_name(source)));
  const std::string src = py::str(py::module_::import("os").attr("fspath")(source)).cast<std::string>();
  if (src.empty()) throw InvalidInput("pkm.Machine: source is empty: give a built-in name, a path or YAML text");
  if (src.find('\0') != std::string::npos) throw InvalidInput("pkm.Machine: source holds a NUL character");
  const auto params = to_parameters(set);
  auto h = std::make_shared<MachineHandle>();
  // YAML text: more than one line, or a mapping on one; a name or a path is neither
  if (src.find('\n') != std::string::npos || src.find(": ") != std::string::npos) {
    TempFile f(src);
    try {
      h->r = machines::resolve(f.path, params);
    } catch (const InvalidInput& e) {
      throw InvalidInput(replace_all(e.what(), f.path, "<yaml text>"));
    }
    h->r.origin = replace_all(h->r.origin, f.path, "<yaml text>");
    h->r.machine.file.clear();
    h->source = "<yaml text>";
  } else {
    h->r = machines::resolve(src, params);
    h->source = src;
  }
  h->size = mechanism::machine_size(h->r.machine);
  return h;
}

const char* joint_unit(mechanism::JointType t, int freedom) {
  using mechanism::JointType;
  if (t == JointType::P || (t == JointType::C && freedom == 1)) return "mm";
  return "deg";
}

/// One stiffness evaluation, kept in the library's types; converted on access.
struct StiffnessResult {
  MachinePtr machine;
  mechanism::PoseData d;
  std::vector<std::string> limb_names;
  std::vector<Eigen::Index> limb_wrenches;
  stiffness::Result res;
  bool has_wrench = true;
  PoseStatus status = PoseStatus::ok;
  std::string reason;
};

const std::vector<std::string>& result_keys() {
  static const std::vector<std::string> k = {"machine", "pose", "actuators", "point_mm", "wrench_at_o", "compliance",
                                             "stiffness", "deformation", "vsi", "limbs", "stiffness_eigenvalues",
                                             "status", "status_reason", "eigenvalue_span_decades", "soft_direction"};
  return k;
}

py::object result_item(const StiffnessResult& r, const std::string& key) {
  const auto& m = r.machine->r.machine;
  if (key == "machine") return py::str(m.name);
  if (key == "pose") return pose_dict(m, r.d);
  if (key == "actuators") return actuator_dict(m, r.d);
  if (key == "point_mm") return to_array(r.res.o.data(), {3});
  if (key == "wrench_at_o") return r.has_wrench ? py::object(to_array(r.res.W_o.data(), {6})) : py::none();
  if (key == "compliance") return mat6_array(r.res.C_o);
  if (key == "stiffness") return mat6_array(r.res.K_o);
  if (key == "deformation") return r.has_wrench ? py::object(to_array(r.res.D_o.data(), {6})) : py::none();
  if (key == "vsi") return r.has_wrench ? py::object(py::float_(r.res.vsi)) : py::none();
  if (key == "limbs") {
    py::list L;
    for (std::size_t i = 0; i < r.limb_names.size(); ++i) {
      py::dict e;
      e["name"] = r.limb_names[i];
      e["wrenches"] = r.limb_wrenches[i];
      const auto& f = r.res.limb_wrench_magnitudes.at(i);
      e["magnitudes"] = r.has_wrench ? py::object(to_array(f.data(), {f.size()})) : py::none();
      L.append(e);
    }
    return L;
  }
  if (key == "stiffness_eigenvalues") {
    const auto ci = stiffness::classic_indices(r.res.K_o);
    py::dict e;
    e["translational_N_per_mm"] = to_array(ci.translational_eigenvalues.data(), {3});
    e["rotational_Nmm_per_rad"] = to_array(ci.rotational_eigenvalues.data(), {3});
    return e;
  }
  if (key == "status") return py::str(to_string(r.status));
  if (key == "status_reason") return r.status == PoseStatus::ok ? py::object(py::none()) : py::object(py::str(r.reason));
  if (key == "eigenvalue_span_decades") return py::float_(std::log10(r.res.conditioning.span));
  if (key == "soft_direction") return py::str(stiffness::soft_direction_text(r.res.conditioning));
  throw py::key_error(key);
}

StiffnessResult stiffness_at(const MachinePtr& h, py::handle pose, py::handle wrench, bool strict) {
  const auto& m = h->r.machine;
  StiffnessResult out;
  out.machine = h;
  const auto task = task_values(m, pose, "pose", {}, strict);
  out.has_wrench = !wrench.is_none();
  // without a wrench: C and K only (a unit force along z computes them; its D and VSI are not shown)
  const Vec6 W = out.has_wrench ? to_wrench(wrench, "wrench") : Vec6::UnitZ();
  out.d = io::solve_pose_checked(m, task);
  const auto limbs = mechanism::stiffness_limbs(m, out.d);
  try {
    out.res = stiffness::evaluate(limbs, mechanism::reference_point(m, out.d), W);
  } catch (const PoseError& e) {  // name the machine and the pose, as the CLI does
    throw PoseError(e.status(), fmt::format("{}: pose {}: {}", m.name, describe_task(m, task), e.what()));
  }
  const Vec6 D = out.has_wrench ? out.res.D_o : Vec6::Zero();
  out.status = stiffness::conditioning_status(out.res.conditioning.span, D, h->size);
  if (out.status == PoseStatus::ill_conditioned) {
    out.reason = stiffness::ill_conditioned_reason(out.res.conditioning, D, h->size);
    warn(fmt::format("ill-conditioned: {}: {}; the linear results need care", describe_task(m, task), out.reason));
  }
  for (const auto& l : limbs) {
    out.limb_names.push_back(l.name);
    out.limb_wrenches.push_back(l.W_O.cols());
  }
  return out;
}

py::dict solve_at(const MachinePtr& h, py::handle pose, bool strict) {
  const auto& m = h->r.machine;
  const auto task = task_values(m, pose, "pose", {}, strict);
  const auto d = io::solve_pose_checked(m, task);
  py::dict out;
  out["pose"] = pose_dict(m, d);
  out["actuators"] = actuator_dict(m, d);
  py::dict joints;
  for (std::size_t i = 0; i < m.limbs.size(); ++i) {
    const auto& limb = m.limbs[i];
    py::dict lj;
    std::size_t f = 0;
    for (const auto& j : limb.joints) {
      const int n = mechanism::freedoms(j.type);
      py::list v;
      for (int c = 0; c < n; ++c, ++f) {
        const double q = d.q[i][f];
        v.append(std::string(joint_unit(j.type, c)) == "deg" ? q / units::deg : q);
      }
      lj[py::str(j.name)] = n == 1 ? py::object(v[0]) : py::object(py::tuple(v));
    }
    joints[py::str(limb.name)] = lj;
  }
  out["joints"] = joints;
  out["point_mm"] = [&] {
    const Vec3 o = mechanism::reference_point(m, d);
    return to_array(o.data(), {3});
  }();
  out["iterations"] = d.iterations;
  return out;
}

/// The (N, k) task values (internal units) of `poses`: an (N, k) array in Machine.task order,
/// or a dict of N-arrays by name. Warns once per coordinate outside the file's range.
std::vector<double> batch_tasks(const mechanism::Machine& m, py::handle poses, std::size_t& n, bool strict) {
  const std::size_t k = m.task.size();
  std::vector<double> t;
  auto column = [&](py::handle v, const std::string& what) {
    py::array_t<double, py::array::c_style | py::array::forcecast> a;
    try {
      if (v.is_none()) throw InvalidInput(what + ": None");
      a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(v);
    } catch (const py::error_already_set&) {
    }
    if (!a) {
      PyErr_Clear();
      throw InvalidInput(fmt::format("{}: expected an array of numbers, got {}", what, type_name(v)));
    }
    return a;
  };
  if (poses.is_none()) throw InvalidInput("poses: None; give an (N, k) array in the order of Machine.task, or a dict of N-arrays");
  if (PyDict_Check(poses.ptr()) || py::hasattr(poses, "keys")) {
    const auto d = py::dict(py::reinterpret_borrow<py::object>(poses));
    for (auto item : d) {
      if (!PyUnicode_Check(item.first.ptr()) || m.task_index(item.first.cast<std::string>()) < 0)
        throw InvalidInput(fmt::format("poses: '{}' is not a task coordinate of {} (task coordinates: {})",
                                       py::str(item.first).cast<std::string>(), m.name, [&] {
                                         std::string s;
                                         for (const auto& c : m.task) s += (s.empty() ? "" : ", ") + c.name;
                                         return s;
                                       }()));
    }
    std::vector<py::array_t<double, py::array::c_style | py::array::forcecast>> cols;
    for (std::size_t i = 0; i < k; ++i) {
      const auto& name = m.task[i].name;
      if (!d.contains(name)) throw InvalidInput(fmt::format("poses: missing the column {} ({})", name, task_unit(m, i)));
      cols.push_back(column(d[py::str(name)], "poses " + name));
      if (cols.back().ndim() != 1)
        throw InvalidInput(fmt::format("poses {}: expected a 1-D array, got {} dimensions", name, cols.back().ndim()));
      if (i > 0 && cols.back().shape(0) != cols[0].shape(0))
        throw InvalidInput(fmt::format("poses: the columns have different lengths ({} has {}, {} has {})", m.task[0].name,
                                       cols[0].shape(0), name, cols.back().shape(0)));
    }
    n = k ? static_cast<std::size_t>(cols[0].shape(0)) : 0;
    t.resize(n * k);
    for (std::size_t i = 0; i < k; ++i)
      for (std::size_t p = 0; p < n; ++p) t[p * k + i] = cols[i].data()[p];
  } else {
    const auto a = column(poses, "poses");
    if (a.ndim() != 2 || static_cast<std::size_t>(a.shape(1)) != k)
      throw InvalidInput(fmt::format("poses: expected an (N, {}) array (columns in the order of Machine.task), got shape ({})",
                                     k, [&] {
                                       std::string s;
                                       for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
                                       return s;
                                     }()));
    n = static_cast<std::size_t>(a.shape(0));
    t.assign(a.data(), a.data() + n * k);
  }
  std::vector<std::size_t> outside(k, 0);
  std::vector<double> first(k, 0);
  for (std::size_t p = 0; p < n; ++p)
    for (std::size_t i = 0; i < k; ++i) {
      double& v = t[p * k + i];
      if (!std::isfinite(v))
        throw InvalidInput(fmt::format("poses: row {}, {}: '{}' is not a finite number", p, m.task[i].name, v));
      v *= task_scale(m, i);
      const auto& c = m.task[i];
      if (c.has_range && !(v >= c.min && v <= c.max) && outside[i]++ == 0) first[i] = v;
    }
  for (std::size_t i = 0; i < k; ++i)
    if (outside[i] > 0) {
      if (strict) check_range(m, i, first[i], true, "poses");
      warn(fmt::format("poses: {} of {} rows have {} outside the range of the machine file, [{:g}, {:g}] {}", outside[i], n,
                       m.task[i].name, m.task[i].min / task_scale(m, i), m.task[i].max / task_scale(m, i), task_unit(m, i)));
    }
  return t;
}

/// The loop of stiffness_batch over n poses (internal units, row-major n x k) on all cores,
/// into caller-owned buffers (C, K: n x 36 row-major; D: n x 6; vsi: n; actuators: n x na
/// (mm, deg); status: n). Needs no Python (runs with the GIL released). An InvalidInput of the
/// machine (the same at every pose) is returned in `invalid`.
void batch_loop(const MachineHandle& h, const std::vector<double>& tasks, std::size_t n, const Vec6& W, bool has_wrench,
                bool warm_start, double* pC, double* pK, double* pD, double* pv, double* pa, std::uint8_t* ps,
                std::string& invalid) {
  const auto& m = h.r.machine;
  const std::size_t k = m.task.size();
  const auto na = static_cast<std::size_t>(m.actuator_count());
  const long nl = static_cast<long>(n);
#pragma omp parallel
  {
    mechanism::PoseData d;
    mechanism::reset_to_home(m, d);
    std::vector<double> task(k);
#pragma omp for schedule(static)
    for (long p = 0; p < nl; ++p) {
      const auto u = static_cast<std::size_t>(p);
      std::copy(tasks.begin() + static_cast<long>(u * k), tasks.begin() + static_cast<long>((u + 1) * k), task.begin());
      stiffness::Result r;
      // warm start: from the pose before (in this thread's contiguous block), from home when that
      // fails; otherwise from home, as one stiffness() call: its numbers to the last digit
      if (!warm_start) mechanism::reset_to_home(m, d);
      PoseStatus s = mechanism::close_loops(m, task, d);
      if (warm_start && s != PoseStatus::ok) {
        mechanism::reset_to_home(m, d);
        s = mechanism::close_loops(m, task, d);
      }
      if (s == PoseStatus::ok) {
        try {
          const auto limbs = mechanism::stiffness_limbs(m, d);
          r = stiffness::evaluate(limbs, mechanism::reference_point(m, d), W);
          s = stiffness::conditioning_status(r.conditioning.span, has_wrench ? r.D_o : Vec6::Zero(), h.size);
        } catch (const PoseError& e) {
          s = e.status();
        } catch (const std::exception& e) {
#pragma omp critical(pkm_python_batch)
          if (invalid.empty()) invalid = e.what();
          s = PoseStatus::singular;
        }
      }
      ps[u] = static_cast<std::uint8_t>(s);
      const bool ok = s == PoseStatus::ok || s == PoseStatus::ill_conditioned;
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) {
          pC[u * 36 + static_cast<std::size_t>(6 * i + j)] = ok ? r.C_o(i, j) : kNaN;
          pK[u * 36 + static_cast<std::size_t>(6 * i + j)] = ok ? r.K_o(i, j) : kNaN;
        }
      for (int i = 0; i < 6; ++i) pD[u * 6 + static_cast<std::size_t>(i)] = ok && has_wrench ? r.D_o(i) : kNaN;
      pv[u] = ok && has_wrench ? r.vsi : kNaN;
      if (ok) {
        const auto a = mechanism::actuator_values(m, d);
        std::size_t q = 0;
        for (const auto& limb : m.limbs) {
          if (limb.actuated < 0) continue;
          const auto& j = limb.joints[static_cast<std::size_t>(limb.actuated)];
          pa[u * na + q] = j.type == mechanism::JointType::R ? a[q] / units::deg : a[q];
          ++q;
        }
      } else {
        for (std::size_t q = 0; q < na; ++q) pa[u * na + q] = kNaN;
        if (warm_start) mechanism::reset_to_home(m, d);
      }
    }
  }
}

py::dict stiffness_batch(const MachinePtr& h, py::handle poses, py::handle wrench, bool warm_start, bool strict) {
  const auto& m = h->r.machine;
  std::size_t n = 0;
  const auto tasks = batch_tasks(m, poses, n, strict);
  const bool has_wrench = !wrench.is_none();
  const Vec6 W = has_wrench ? to_wrench(wrench, "wrench") : Vec6::UnitZ();
  const auto na = static_cast<py::ssize_t>(m.actuator_count());
  const auto N = static_cast<py::ssize_t>(n);
  py::array_t<double> C({N, py::ssize_t{6}, py::ssize_t{6}}), K({N, py::ssize_t{6}, py::ssize_t{6}}), D({N, py::ssize_t{6}});
  py::array_t<double> vsi(N), act({N, na});
  py::array_t<std::uint8_t> status(N);
  std::string invalid;
  {
    py::gil_scoped_release release;
    batch_loop(*h, tasks, n, W, has_wrench, warm_start, C.mutable_data(), K.mutable_data(), D.mutable_data(),
               vsi.mutable_data(), act.mutable_data(), status.mutable_data(), invalid);
  }
  if (!invalid.empty()) throw InvalidInput(invalid);
  py::dict out;
  out["compliance"] = C;
  out["stiffness"] = K;
  out["deformation"] = D;
  out["vsi"] = vsi;
  out["status"] = status;
  out["actuators"] = act;
  return out;
}

/// bench/bench_python.py: the same work as one stiffness() call, `repeat` times in C++ (from a
/// task vector in internal units to the evaluated result and its status); seconds per call.
double time_stiffness(const MachinePtr& h, py::handle pose, py::handle wrench, int repeat) {
  const auto& m = h->r.machine;
  const auto task = task_values(m, pose, "pose");
  const Vec6 W = to_wrench(wrench, "wrench");
  require(repeat >= 1, "repeat: expected >= 1");
  py::gil_scoped_release release;
  double sink = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < repeat; ++i) {
    const auto d = io::solve_pose_checked(m, task);
    const auto limbs = mechanism::stiffness_limbs(m, d);
    const auto r = stiffness::evaluate(limbs, mechanism::reference_point(m, d), W);
    sink += r.vsi + static_cast<double>(stiffness::conditioning_status(r.conditioning.span, r.D_o, h->size));
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!(sink > 0)) throw InvalidInput("time_stiffness: no result");
  return s / repeat;
}

/// bench/bench_python.py: stiffness_batch's loop from C++ (inputs already in a C++ vector,
/// outputs into C++ vectors, no Python object): seconds for the whole batch.
double time_batch(const MachinePtr& h, py::handle poses, py::handle wrench, bool warm_start) {
  const auto& m = h->r.machine;
  std::size_t n = 0;
  const auto tasks = batch_tasks(m, poses, n, false);
  const Vec6 W = to_wrench(wrench, "wrench");
  const auto na = static_cast<std::size_t>(m.actuator_count());
  std::vector<double> C(n * 36), K(n * 36), D(n * 6), v(n), a(n * na);
  std::vector<std::uint8_t> st(n);
  std::string invalid;
  py::gil_scoped_release release;
  const auto t0 = std::chrono::steady_clock::now();
  batch_loop(*h, tasks, n, W, true, warm_start, C.data(), K.data(), D.data(), v.data(), a.data(), st.data(), invalid);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// One axis of a map: (from, to, n) in mm or deg, n alone (over the file's range) or None (the
/// file's range, 41 points), as the CLI's --grid NAME=FROM:TO:N, NAME=N, NAME.
std::vector<double> grid_axis(const mechanism::Machine& m, std::size_t i, py::handle spec, bool strict) {
  const auto& t = m.task[i];
  const std::string what = "grid " + t.name;
  auto whole = [&](double n, double lo, double hi) {
    if (!(n >= lo && n <= hi && n == std::floor(n)))
      throw InvalidInput(fmt::format("{}: the number of points must be a whole number from {:g} to {:g}, got {:g}", what, lo, hi, n));
    return static_cast<std::size_t>(n);
  };
  std::vector<double> v;
  if (spec.is_none() || (!PySequence_Check(spec.ptr()) && !PyUnicode_Check(spec.ptr()))) {
    if (!t.has_range)
      throw InvalidInput(fmt::format("{}: the machine file gives no range for {}; give ({}_from, {}_to, n)", what, t.name,
                                     t.name, t.name));
    const std::size_t n = spec.is_none() ? 41 : whole(to_finite(spec, what + " (points)"), 2, 1e6);
    const double s = task_scale(m, i);
    // the CLI's formula to the last digit (apps/pkm/machine_args.cpp, parse_grid)
    for (std::size_t j = 0; j < n; ++j)
      v.push_back((t.min + (t.max - t.min) * static_cast<double>(j) / (static_cast<double>(n) - 1)) / s);
  } else {
    if (PyUnicode_Check(spec.ptr()))
      throw InvalidInput(fmt::format("{}: expected (from, to, n) in {}, got a string", what, task_unit(m, i)));
    const auto seq = py::reinterpret_borrow<py::sequence>(spec);
    if (seq.size() != 3) throw InvalidInput(fmt::format("{}: expected (from, to, n), got {} values", what, seq.size()));
    const double a = to_finite(seq[0], what + " from"), b = to_finite(seq[1], what + " to");
    const std::size_t n = whole(to_finite(seq[2], what + " n"), 2, 1e5);
    if (!(b > a)) throw InvalidInput(fmt::format("{}: to must be greater than from, got ({:g}, {:g}, {})", what, a, b, n));
    if (!std::isfinite(b - a)) throw InvalidInput(fmt::format("{}: the span to - from is too large for a double", what));
    // the CLI's formula to the last digit (apps/pkm/common.cpp, parse_range)
    for (std::size_t j = 0; j < n; ++j) v.push_back(a + (b - a) * (static_cast<double>(j) / static_cast<double>(n - 1)));
  }
  for (double& x : v) x *= task_scale(m, i);
  for (double x : {v.front(), v.back()}) check_range(m, i, x, strict, "grid");
  return v;
}

/// A map (two grid coordinates) or a volume (three: the first the slowest axis, one map of the
/// other two per value, as `pkm vsi-map` with --grid three times).
py::dict vsi_map(const MachinePtr& h, py::handle grid, py::handle pose, py::handle wrench, bool strict) {
  const auto& m = h->r.machine;
  if (grid.is_none() || (!PyDict_Check(grid.ptr()) && !py::hasattr(grid, "keys")))
    throw InvalidInput(fmt::format("grid: expected a dict of two (a map) or three (a volume) task coordinates -> "
                                   "(from, to, n), got {}",
                                   grid.is_none() ? std::string("None") : type_name(grid)));
  const auto g = py::dict(py::reinterpret_borrow<py::object>(grid));
  if (g.size() != 2 && g.size() != 3)
    throw InvalidInput(fmt::format("grid: give two task coordinates (a map, the first the rows) or three (a volume, "
                                   "the first the slowest axis), got {}",
                                   g.size()));
  const bool volume = g.size() == 3;
  std::vector<std::string> names;
  std::vector<int> index;
  std::vector<std::vector<double>> values;
  for (auto item : g) {
    if (!PyUnicode_Check(item.first.ptr())) throw InvalidInput("grid: the keys are task coordinate names");
    const std::string name = item.first.cast<std::string>();
    const int i = m.task_index(name);
    if (i < 0) {
      std::vector<std::string> all;
      for (const auto& t : m.task) all.push_back(t.name);
      throw InvalidInput(fmt::format("grid: '{}' is not a task coordinate of {} (task coordinates: {})", name, m.name,
                                     fmt::join(all, ", ")));
    }
    values.push_back(grid_axis(m, static_cast<std::size_t>(i), item.second, strict));
    index.push_back(i);
    names.push_back(name);
  }
  double poses = 1;
  for (const auto& v : values) poses *= static_cast<double>(v.size());
  if (poses > 1e8) {
    std::vector<std::size_t> n;
    for (const auto& v : values) n.push_back(v.size());
    throw InvalidInput(fmt::format("grid: {} poses is more than the 1e8 one call computes; split the map",
                                   fmt::join(n, " x ")));
  }
  const std::size_t f = volume ? 1 : 0;  // the first of the map's two axes
  workspace::VsiMapRequest req;
  req.outer = index[f];
  req.inner = index[f + 1];
  req.outer_values = values[f];
  req.inner_values = values[f + 1];
  req.task = task_values(m, pose, "pose", names, strict);
  req.W_o = to_wrench(wrench, "wrench");
  const std::vector<double> layers = volume ? values[0] : std::vector<double>{0.0};
  const auto nl = static_cast<py::ssize_t>(layers.size());
  const auto no = static_cast<py::ssize_t>(req.outer_values.size()), ni = static_cast<py::ssize_t>(req.inner_values.size());
  std::vector<double> vsi;
  std::vector<std::uint8_t> status;
  vsi.reserve(static_cast<std::size_t>(nl * no * ni));
  status.reserve(vsi.capacity());
  {
    py::gil_scoped_release release;
    for (double layer : layers) {  // one map a layer, as the CLI's volume (each from home)
      if (volume) req.task[static_cast<std::size_t>(index[0])] = layer;
      const workspace::Map2D map = workspace::vsi_map(m, req, {}, h->r.accelerator.get());
      vsi.insert(vsi.end(), map.value.begin(), map.value.end());
      for (auto c : map.status) status.push_back(static_cast<std::uint8_t>(c));
    }
  }
  auto file_units = [&](std::vector<double> v, int i) {
    // as the CLI's axis files (<axis>.npy): file units to 15 significant digits (no 29.999999999999996 deg)
    for (double& x : v) x = round_significant(x / task_scale(m, static_cast<std::size_t>(i)));
    return to_array(v.data(), {static_cast<py::ssize_t>(v.size())});
  };
  std::vector<py::ssize_t> shape = {no, ni};
  if (volume) shape.insert(shape.begin(), nl);
  py::array_t<std::uint8_t> st(shape);
  std::copy(status.begin(), status.end(), st.mutable_data());
  py::dict out;
  out["axes"] = volume ? py::make_tuple(names[0], names[1], names[2]) : py::make_tuple(names[0], names[1]);
  for (std::size_t k = 0; k < names.size(); ++k) out[py::str(names[k])] = file_units(values[k], index[k]);
  out["vsi"] = to_array(vsi.data(), shape);
  out["status"] = st;
  return out;
}

/// The columns of `states` (a dict of arrays, a pandas DataFrame, a NumPy structured array:
/// anything indexable by column name) as float64 arrays, all the same length.
py::array_t<double, py::array::c_style | py::array::forcecast> state_column(py::handle states, const std::string& name,
                                                                           std::size_t n_expected, bool required) {
  py::object v;
  try {
    v = py::reinterpret_borrow<py::object>(states)[py::str(name)];
  } catch (const py::error_already_set&) {
    if (required) throw;
    return {};
  }
  py::array_t<double, py::array::c_style | py::array::forcecast> a;
  try {
    a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(v);
  } catch (const py::error_already_set&) {
  }
  if (!a || a.ndim() != 1) {
    PyErr_Clear();
    throw InvalidInput(fmt::format("states {}: expected a 1-D array of numbers", name));
  }
  if (n_expected != static_cast<std::size_t>(-1) && static_cast<std::size_t>(a.shape(0)) != n_expected)
    throw InvalidInput(fmt::format("states {}: {} values, but t has {}", name, a.shape(0), n_expected));
  return a;
}

bool has_column(py::handle states, const std::string& name) {
  if (py::hasattr(states, "__contains__")) {
    try {
      if (py::reinterpret_borrow<py::object>(states).attr("__contains__")(name).cast<bool>()) return true;
    } catch (const py::error_already_set&) {
    }
  }
  // a NumPy structured array: its dtype names
  if (py::hasattr(states, "dtype")) {
    py::object names = states.attr("dtype").attr("names");
    if (!names.is_none())
      for (auto x : names)
        if (py::str(x).cast<std::string>() == name) return true;
  }
  return false;
}

py::dict inverse_dynamics(const MachinePtr& h, py::handle states) {
  const auto& m = h->r.machine;
  const dynamics::MachineModel model = dynamics::dynamics_model(m);
  const int k = model.k;
  const auto ku = static_cast<std::size_t>(k);
  if (states.is_none() || PyUnicode_Check(states.ptr()) || !py::hasattr(states, "__getitem__"))
    throw InvalidInput(fmt::format("states: expected a dict of arrays (or a DataFrame) with the columns t, and for each "
                                   "task coordinate c: c, c_vel, c_acc; got {}",
                                   states.is_none() ? std::string("None") : type_name(states)));
  std::vector<std::string> missing;
  auto need = [&](const std::string& c) {
    if (!has_column(states, c)) missing.push_back(c);
  };
  need("t");
  for (const auto& t : m.task) {
    need(t.name);
    need(t.name + "_vel");
    need(t.name + "_acc");
  }
  if (!missing.empty()) {
    std::string units;
    for (std::size_t i = 0; i < m.task.size(); ++i) units += fmt::format("{}{} ({})", i ? ", " : "", m.task[i].name, task_unit(m, i));
    throw InvalidInput(fmt::format(
        "states: missing column{} {}\n  the states of machine {} have t (s), then for each task coordinate c "
        "the columns c, c_vel, c_acc (per s, per s^2): {}; optionally Fx, Fy, Fz (N), Mx, My, Mz (N mm)",
        missing.size() > 1 ? "s" : "", fmt::join(missing, ", "), m.name, units));
  }
  const auto t = state_column(states, "t", static_cast<std::size_t>(-1), true);
  const auto n = static_cast<std::size_t>(t.shape(0));
  if (n == 0) throw InvalidInput("states: no states (t is empty)");
  std::vector<py::array_t<double, py::array::c_style | py::array::forcecast>> x, xd, xdd, w(6);
  std::vector<double> scale;
  for (std::size_t i = 0; i < ku; ++i) {
    const auto& name = m.task[i].name;
    x.push_back(state_column(states, name, n, true));
    xd.push_back(state_column(states, name + "_vel", n, true));
    xdd.push_back(state_column(states, name + "_acc", n, true));
    scale.push_back(task_scale(m, i));
  }
  static const char* wn[6] = {"Fx", "Fy", "Fz", "Mx", "My", "Mz"};
  // (a default py::array_t is an empty array, not a null handle: the flags say which are given)
  std::array<bool, 6> has_w{};
  for (int c = 0; c < 6; ++c)
    if ((has_w[static_cast<std::size_t>(c)] = has_column(states, wn[c])))
      w[static_cast<std::size_t>(c)] = state_column(states, wn[c], n, true);
  // every value finite, time increasing (the CLI's checks, rows numbered from 0)
  auto finite = [&](const py::array_t<double, py::array::c_style | py::array::forcecast>& a, const std::string& name) {
    for (std::size_t r = 0; r < n; ++r)
      if (!std::isfinite(a.data()[r]))
        throw InvalidInput(fmt::format("states {}: row {}: '{}' is not a finite number", name, r, a.data()[r]));
  };
  finite(t, "t");
  for (std::size_t i = 0; i < ku; ++i) {
    finite(x[i], m.task[i].name);
    finite(xd[i], m.task[i].name + "_vel");
    finite(xdd[i], m.task[i].name + "_acc");
  }
  for (int c = 0; c < 6; ++c)
    if (has_w[static_cast<std::size_t>(c)]) finite(w[static_cast<std::size_t>(c)], wn[c]);
  for (std::size_t r = 1; r < n; ++r)
    if (!(t.data()[r] > t.data()[r - 1]))
      throw InvalidInput(fmt::format("states t: row {}: time {} s does not increase (row {} has {} s)", r, t.data()[r],
                                     r - 1, t.data()[r - 1]));
  for (std::size_t i = 0; i < ku; ++i) {
    const auto& tc = m.task[i];
    if (!tc.has_range) continue;
    std::size_t outside = 0, first = 0;
    const double tol = 1e-9 * std::max(1.0, std::abs(tc.max - tc.min));
    for (std::size_t r = 0; r < n; ++r) {
      const double v = x[i].data()[r] * scale[i];
      if ((v < tc.min - tol || v > tc.max + tol) && outside++ == 0) first = r;
    }
    if (outside)
      warn(fmt::format("states: {} state{} with {} outside the machine file's range [{:g}, {:g}] {} (first at row {})", outside,
                       outside > 1 ? "s" : "", tc.name, tc.min / scale[i], tc.max / scale[i], task_unit(m, i), first));
  }
  // chunks of the CLI's size, each in parallel with a static schedule, warm-started along the
  // states of a thread: the CLI's partition, so its numbers to the last digit
  constexpr std::size_t kChunkRows = 65536;
  std::vector<double> out(n * 6 * ku, 0.0);
  std::vector<PoseStatus> status(n, PoseStatus::ok);
  std::vector<std::string> message(n);
  {
    py::gil_scoped_release release;
    for (std::size_t c0 = 0; c0 < n; c0 += kChunkRows) {
      const long nc = static_cast<long>(std::min(kChunkRows, n - c0));
#pragma omp parallel
      {
        mechanism::PoseData pd;
        mechanism::reset_to_home(m, pd);
        dynamics::Workspace ws;
        dynamics::reset(m, model, pd, ws);
        dynamics::Efforts e;
        Eigen::VectorXd q;
        std::vector<double> xs(ku), xds(ku), xdds(ku);
#pragma omp for schedule(static)
        for (long ii = 0; ii < nc; ++ii) {
          const std::size_t r = c0 + static_cast<std::size_t>(ii);
          for (std::size_t i = 0; i < ku; ++i) {
            xs[i] = x[i].data()[r] * scale[i];
            xds[i] = xd[i].data()[r] * scale[i];
            xdds[i] = xdd[i].data()[r] * scale[i];
          }
          Vec6 W = Vec6::Zero();
          for (int c = 0; c < 6; ++c)
            if (has_w[static_cast<std::size_t>(c)]) W(c) = w[static_cast<std::size_t>(c)].data()[r];
          status[r] = dynamics::state_efforts(m, model, pd, ws, xs, xds.data(), xdds.data(), W, e, q, &out[r * 6 * ku],
                                              message[r]);
        }
      }
    }
  }
  for (std::size_t r = 0; r < n; ++r) {
    if (status[r] != PoseStatus::ok)
      throw PoseError(status[r], fmt::format("states row {}: state at t = {} s: {}", r, t.data()[r], message[r]));
    const double* o6 = &out[r * 6 * ku];
    if (!std::all_of(o6, o6 + 6 * k, [](double v) { return std::isfinite(v); }))
      throw InvalidInput(fmt::format("states row {}: state at t = {} s: the efforts overflow (not finite numbers): the "
                                     "rates, accelerations, wrench or masses are far too large",
                                     r, t.data()[r]));
  }
  // the CLI's columns and units: t (s); <name> (mm or deg), <name>_effort (N or N m); then the parts
  py::dict cols;
  const auto N = static_cast<py::ssize_t>(n);
  cols["t"] = to_array(t.data(), {N});
  auto column = [&](int part, int a, double unit) {
    py::array_t<double> c(N);
    for (std::size_t r = 0; r < n; ++r) c.mutable_data()[r] = out[r * 6 * ku + static_cast<std::size_t>(part * k + a)] / unit;
    return c;
  };
  for (int a = 0; a < k; ++a) {
    const auto& A = model.actuators[static_cast<std::size_t>(a)];
    cols[py::str(A.name)] = column(0, a, A.angular ? units::deg : 1.0);
    cols[py::str(A.name + "_effort")] = column(1, a, A.angular ? units::N_m : 1.0);
  }
  const char* parts[4] = {"gravity", "inertial", "velocity", "tool"};
  for (int p = 0; p < 4; ++p)
    for (int a = 0; a < k; ++a) {
      const auto& A = model.actuators[static_cast<std::size_t>(a)];
      cols[py::str(fmt::format("{}_{}", A.name, parts[p]))] = column(2 + p, a, A.angular ? units::N_m : 1.0);
    }
  return cols;
}

py::array_t<double> mass_matrix(const MachinePtr& h, py::handle pose, bool strict) {
  const auto& m = h->r.machine;
  const dynamics::MachineModel model = dynamics::dynamics_model(m);
  const auto task = task_values(m, pose, "pose", {}, strict);
  const auto d = io::solve_pose_checked(m, task);
  dynamics::Workspace ws;
  dynamics::reset(m, model, d, ws);
  const std::vector<double> zero(task.size(), 0.0);
  if (dynamics::task_terms(m, model, d, zero.data(), zero.data(), Vec6::Zero(), ws) != PoseStatus::ok)
    throw PoseError(PoseStatus::singular, fmt::format("{}: pose {}: the actuators do not fix the task rates here (an "
                                                      "actuation singularity)",
                                                      m.name, describe_task(m, task)));
  const auto& M = ws.terms.M;
  const auto k = static_cast<py::ssize_t>(M.rows());
  py::array_t<double> a({k, k});
  // internal t, t*mm, t*mm^2 (task lengths mm, angles rad) -> kg, kg*m, kg*m^2
  for (py::ssize_t i = 0; i < k; ++i)
    for (py::ssize_t j = 0; j < k; ++j) {
      const bool ai = m.task[static_cast<std::size_t>(i)].angular, aj = m.task[static_cast<std::size_t>(j)].angular;
      const double unit = ai && aj ? units::kg_m2 : (ai || aj ? units::kg * units::m : units::kg);
      a.mutable_data()[i * k + j] = M(i, j) / unit;
    }
  return a;
}

}  // namespace

py::array_t<double> mat6_array(const Mat6& M) {
  py::array_t<double> a({py::ssize_t{6}, py::ssize_t{6}});
  double* p = a.mutable_data();
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) p[6 * i + j] = M(i, j);
  return a;
}

py::dict pose_dict(const mechanism::Machine& m, const mechanism::PoseData& d) {
  py::dict p;
  for (const auto& x : io::pose_readings(m, d)) p[py::str(x.name)] = x.value;
  return p;
}

py::dict actuator_dict(const mechanism::Machine& m, const mechanism::PoseData& d) {
  py::dict a;
  for (const auto& x : io::actuator_readings(m, d)) a[py::str(x.name)] = x.value;
  return a;
}

void bind_machine(py::module_& mod) {
  py::class_<StiffnessResult>(mod, "StiffnessResult",
                              "The stiffness of a machine at one pose (Machine.stiffness): the keys and values of "
                              "`pkm stiffness --json`, as attributes and by r['key'].")
      .def_property_readonly("machine", [](const StiffnessResult& r) { return result_item(r, "machine"); },
                             "the machine's name")
      .def_property_readonly("pose", [](const StiffnessResult& r) { return result_item(r, "pose"); },
                             "the six pose coordinates (x, y, z mm; angles deg) and the head joints (deg or mm), by name")
      .def_property_readonly("actuators", [](const StiffnessResult& r) { return result_item(r, "actuators"); },
                             "actuator values by joint name: mm (P) or deg (R), offset applied")
      .def_property_readonly("point_mm", [](const StiffnessResult& r) { return result_item(r, "point_mm"); },
                             "the reference point o in the base frame B, mm, shape (3,)")
      .def_property_readonly("wrench_at_o", [](const StiffnessResult& r) { return result_item(r, "wrench_at_o"); },
                             "the applied wrench [Fx Fy Fz (N), Mx My Mz (N*mm)] about o, B's axes; None without one")
      .def_property_readonly("compliance", [](const StiffnessResult& r) { return result_item(r, "compliance"); },
                             "6x6 compliance C at o, rows/cols x y z rx ry rz, B's axes: mm/N, 1/N, rad/(N*mm)")
      .def_property_readonly("stiffness", [](const StiffnessResult& r) { return result_item(r, "stiffness"); },
                             "6x6 stiffness K at o (inverse of C): N/mm, N, N*mm/rad")
      .def_property_readonly("deformation", [](const StiffnessResult& r) { return result_item(r, "deformation"); },
                             "D = C W at o: [dx dy dz] mm, [rx ry rz] rad, B's axes; None without a wrench")
      .def_property_readonly("vsi", [](const StiffnessResult& r) { return result_item(r, "vsi"); },
                             "the VSI 1 / (W^T C W), 1/(N*mm); None without a wrench")
      .def_property_readonly("limbs", [](const StiffnessResult& r) { return result_item(r, "limbs"); },
                             "per limb: name, wrenches (basis size), magnitudes (the actuation wrench first: N or "
                             "N*mm; then constraint forces N / couples N*mm; None without a wrench)")
      .def_property_readonly("stiffness_eigenvalues",
                             [](const StiffnessResult& r) { return result_item(r, "stiffness_eigenvalues"); },
                             "eig(K_tt) N/mm and eig(K_rr) N*mm/rad")
      .def_property_readonly("status", [](const StiffnessResult& r) { return result_item(r, "status"); },
                             "'ok' or 'ill-conditioned' (evaluated; a warning says why)")
      .def_property_readonly("status_reason", [](const StiffnessResult& r) { return result_item(r, "status_reason"); })
      .def_property_readonly("eigenvalue_span_decades",
                             [](const StiffnessResult& r) { return result_item(r, "eigenvalue_span_decades"); })
      .def_property_readonly("soft_direction", [](const StiffnessResult& r) { return result_item(r, "soft_direction"); })
      .def("__getitem__", [](const StiffnessResult& r, const std::string& k) { return result_item(r, k); })
      .def("__contains__", [](const StiffnessResult&, const std::string& k) {
        const auto& ks = result_keys();
        return std::find(ks.begin(), ks.end(), k) != ks.end();
      })
      .def("keys", [](const StiffnessResult&) { return result_keys(); })
      .def("to_dict",
           [](const StiffnessResult& r) {
             py::dict d;
             for (const auto& k : result_keys()) d[py::str(k)] = result_item(r, k);
             return d;
           },
           "every key and value as a plain dict")
      .def("__repr__", [](const StiffnessResult& r) {
        return fmt::format("<pkm.StiffnessResult {} at {}: vsi {}, status {}>", r.machine->r.machine.name,
                           py::repr(result_item(r, "pose")).cast<std::string>(),
                           r.has_wrench ? fmt::format("{:.6g} 1/(N*mm)", r.res.vsi) : std::string("(no wrench)"),
                           to_string(r.status));
      });

  py::class_<MachineHandle, std::shared_ptr<MachineHandle>>(mod, "Machine", R"(A machine: its model and the analyses over it.

Machine(source, set=None)
  source: a built-in name (pkm.builtin_names()), a path to a machine file (format 1 or a
          dedicated file), or the YAML text of a format-1 file.
  set:    parameter values by name (file units), as the CLI's --set.
Raises pkm.InvalidInput (unknown name, unreadable or invalid file, failed mobility check).

Units are the CLI's: task coordinates in mm and deg, wrenches in N and N*mm at the reference
point o (the file's `point`, moment about o, base-frame axes), results as `pkm stiffness
--json` gives them.)")
      .def(py::init([](py::handle source, py::handle set) {
             return std::const_pointer_cast<MachineHandle>(make_machine(source, set));
           }),
           py::arg("source"), py::arg("set") = py::none())
      .def_property_readonly("name", [](const MachineHandle& h) { return h.r.machine.name; }, "the file's name")
      .def_property_readonly("origin", [](const MachineHandle& h) { return h.r.origin; },
                             "where it came from: 'built-in 3-prs', 'format-1 file m.yaml', ...")
      .def_property_readonly("description", [](const MachineHandle& h) { return h.r.machine.description; })
      .def_property_readonly("task",
                             [](const MachineHandle& h) {
                               std::vector<std::string> n;
                               for (const auto& t : h.r.machine.task) n.push_back(t.name);
                               return n;
                             },
                             "task coordinate names, in order (the columns of stiffness_batch)")
      .def_property_readonly("units",
                             [](const MachineHandle& h) {
                               py::dict u;
                               for (std::size_t i = 0; i < h.r.machine.task.size(); ++i)
                                 u[py::str(h.r.machine.task[i].name)] = task_unit(h.r.machine, i);
                               return u;
                             },
                             "unit of each task coordinate: 'mm' or 'deg'")
      .def_property_readonly("ranges",
                             [](const MachineHandle& h) {
                               py::dict r;
                               const auto& m = h.r.machine;
                               for (std::size_t i = 0; i < m.task.size(); ++i)
                                 if (m.task[i].has_range)
                                   r[py::str(m.task[i].name)] =
                                       py::make_tuple(round_significant(m.task[i].min / task_scale(m, i)),
                                                     round_significant(m.task[i].max / task_scale(m, i)));
                               return r;
                             },
                             "name -> (from, to) in mm or deg, for the task coordinates the file gives a range")
      .def_property_readonly("home",
                             [](const MachineHandle& h) {
                               py::dict r;
                               const auto& m = h.r.machine;
                               for (std::size_t i = 0; i < m.task.size(); ++i) {
                                 const auto& t = m.task[i];
                                 r[py::str(t.name)] = (t.pose_index >= 0 ? m.home(t.pose_index) : 0.0) / task_scale(m, i);
                               }
                               return r;
                             },
                             "task coordinates at home (mm, deg)")
      .def_property_readonly("actuators",
                             [](const MachineHandle& h) {
                               std::vector<std::string> n;
                               for (const auto& l : h.r.machine.limbs)
                                 if (l.actuated >= 0) n.push_back(l.joints[static_cast<std::size_t>(l.actuated)].name);
                               return n;
                             },
                             "the actuated limb joints, in limb order (the columns of stiffness_batch's actuators)")
      .def_property_readonly("limbs",
                             [](const MachineHandle& h) {
                               std::vector<std::string> n;
                               for (const auto& l : h.r.machine.limbs) n.push_back(l.name);
                               return n;
                             })
      .def_property_readonly("parameters",
                             [](const MachineHandle& h) {
                               py::dict p;
                               for (const auto& [k, v] : h.r.machine.parameters) p[py::str(k)] = v;
                               return p;
                             },
                             "the file's parameters after `set`, file units")
      .def_property_readonly("size_mm", [](const MachineHandle& h) { return h.size; },
                             "the machine's size: largest distance of a joint from the platform origin at home, mm")
      .def("mobility",
           [](const MachineHandle& h) {
             const auto mob = mechanism::mobility(h.r.machine);
             py::dict d;
             d["constraint_rank"] = mob.constraint_rank;
             d["mobility"] = mob.mobility;
             d["task"] = mob.task;
             d["actuators"] = mob.actuators;
             d["ok"] = mob.ok();
             return d;
           },
           "the mobility check (pkm machine check): 6 - rank of the constraint wrenches at home, against the "
           "parallel task coordinates and the actuated joints")
      .def(
          "solve",
          [](const std::shared_ptr<MachineHandle>& h, py::handle pose, bool strict) { return solve_at(h, pose, strict); },
          py::arg("pose"), py::arg("strict_ranges") = false,
          R"(Closes the loops at `pose` (dict name -> mm/deg, or a sequence in the order of `task`).
Returns a dict: pose (the six pose coordinates and head joints, mm/deg), actuators (mm/deg by
joint name), joints (limb -> joint -> value, or a tuple for U (2, deg), C (deg, mm), S (a
rotation vector, 3, deg)), point_mm (o in B), iterations. Raises pkm.Unreachable.)")
      .def(
          "stiffness",
          [](const std::shared_ptr<MachineHandle>& h, py::handle pose, py::handle wrench, bool strict) {
            return stiffness_at(h, pose, wrench, strict);
          },
          py::arg("pose"), py::arg("wrench") = py::none(), py::arg("strict_ranges") = false,
          R"(The stiffness at `pose`, as `pkm stiffness --json`: a StiffnessResult with compliance and
stiffness (6x6 at o), deformation (6), vsi, point_mm, actuators, limbs, ... `wrench`:
[Fx Fy Fz (N), Mx My Mz (N*mm)] at o, B's axes; without it deformation, vsi and the limb
magnitudes are None. Raises pkm.Unreachable (unreachable, singular, limit), pkm.InvalidInput.)")
      .def(
          "stiffness_batch",
          [](const std::shared_ptr<MachineHandle>& h, py::handle poses, py::handle wrench, bool warm, bool strict) {
            return stiffness_batch(h, poses, wrench, warm, strict);
          },
          py::arg("poses"), py::arg("wrench") = py::none(), py::arg("warm_start") = false,
          py::arg("strict_ranges") = false,
          R"(Many stiffness evaluations on all cores, the GIL released. `poses`: an (N, k) array in the
order of `task` (mm, deg), or a dict of N-arrays by name. Returns a dict: compliance and
stiffness (N, 6, 6), deformation (N, 6), vsi (N,), actuators (N, len(actuators)), status (N,)
uint8 (0 ok, 1 unreachable, 2 singular, 3 ill-conditioned, 4 limit; pkm.STATUS); NaN where the
status is neither ok nor ill-conditioned. Each pose starts from home (the numbers of
stiffness() to the last digit); warm_start=True starts from the pose before (faster along a
path, equal to ~1e-12).)")
      .def(
          "vsi_map",
          [](const std::shared_ptr<MachineHandle>& h, py::handle grid, py::handle pose, py::handle wrench, bool strict) {
            return vsi_map(h, grid, pose, wrench, strict);
          },
          py::arg("grid"), py::arg("pose") = py::none(), py::arg("wrench") = py::none(), py::arg("strict_ranges") = false,
          R"(The VSI map of `pkm vsi-map`, on all cores with the GIL released. `grid`: a dict of two task
coordinates -> (from, to, n) in mm/deg, or n, or None (the file's range, 41 points); the first
is the rows. Three coordinates make a volume (as --grid three times): the first is the slowest
axis, one map of the other two per value. `pose`: the other task coordinates (dict; missing
ones at home). `wrench` at o (N, N*mm). Returns a dict: axes (the names), one 1-D array per name
(mm/deg), vsi (rows, cols; or layers, rows, cols) in 1/(N*mm) with NaN where the status is
neither ok nor ill-conditioned, status (uint8, as stiffness_batch), the shapes of vsi.npy and
status.npy.)")
      .def(
          "inverse_dynamics",
          [](const std::shared_ptr<MachineHandle>& h, py::handle states) { return inverse_dynamics(h, states); },
          py::arg("states"),
          R"(The actuator efforts of `pkm inverse-dynamics` along task states. `states`: a dict of arrays
or a pandas DataFrame with t (s, increasing) and, per task coordinate c, c, c_vel, c_acc (mm or
deg, per s, per s^2); optionally Fx Fy Fz (N), Mx My Mz (N*mm): the wrench of the workpiece on
the tool at the tool tip, B's axes. Returns a dict of arrays named as the CLI's CSV columns:
t; per actuator <name> (mm/deg) and <name>_effort (N or N*m); <name>_gravity, _inertial,
_velocity, _tool (N or N*m). Raises pkm.InvalidInput for a machine without masses.)")
      .def(
          "mass_matrix",
          [](const std::shared_ptr<MachineHandle>& h, py::handle pose, bool strict) { return mass_matrix(h, pose, strict); },
          py::arg("pose"), py::arg("strict_ranges") = false,
          R"(The task-space mass matrix M(x) at `pose` (k x k, the task coordinates with angles in rad):
kg between two lengths, kg*m between a length and an angle, kg*m^2 between two angles; the
reflected drive inertias included.)")
      .def("__repr__", [](const MachineHandle& h) {
        std::vector<std::string> n;
        for (const auto& t : h.r.machine.task) n.push_back(t.name);
        return fmt::format("<pkm.Machine '{}' ({}), task {}>", h.r.machine.name, h.r.origin, fmt::join(n, ", "));
      });

  mod.def("_time_stiffness",
          [](const std::shared_ptr<MachineHandle>& h, py::handle p, py::handle w, int r) { return time_stiffness(h, p, w, r); }, py::arg("machine"), py::arg("pose"), py::arg("wrench"),
          py::arg("repeat") = 1000, "bench/bench_python.py: seconds per stiffness evaluation in C++ alone");
  mod.def("_time_batch",
          [](const std::shared_ptr<MachineHandle>& h, py::handle p, py::handle w, bool warm) { return time_batch(h, p, w, warm); }, py::arg("machine"), py::arg("poses"), py::arg("wrench"),
          py::arg("warm_start") = false, "bench/bench_python.py: seconds of stiffness_batch's loop from C++ alone");
  mod.def("builtin_names", &machines::builtin_names, "the built-in machine names (the gallery machines/*.yaml)");
  mod.def("builtin_text", &machines::builtin_text, py::arg("name"), "the format-1 YAML text of a built-in machine");
}

}  // namespace pkm::python
