// pkm.fe_check: the CalculiX check of `pkm fe-check` (fe::compare), its JSON keys as a dict.
#include <pybind11/stl.h>

#include <fmt/format.h>

#include <filesystem>

#include "bindings.hpp"
#include "pkm/core/error.hpp"
#include "pkm/fe/check.hpp"
#include "pkm/mechanism/chain.hpp"
#include "pkm/mechanism/limbs.hpp"

namespace pkm::python {

namespace {

py::dict side(const Mat6& C, const Vec6& D) {
  py::dict s;
  s["compliance"] = mat6_array(C);
  s["deformation"] = to_array(D.data(), {6});
  return s;
}

std::string text_arg(py::handle v, const std::string& what) {
  if (!PyUnicode_Check(v.ptr())) throw InvalidInput(fmt::format("{}: expected a string", what));
  return v.cast<std::string>();
}

py::dict fe_check(const std::shared_ptr<MachineHandle>& h, py::handle pose, py::handle wrench, py::handle model,
                  py::handle mesh, py::handle coupling, py::handle workdir, py::handle tolerance, int threads) {
  if (!h) throw InvalidInput("fe_check: machine is None; give a pkm.Machine");
  const auto& m = h->r.machine;
  const auto task = task_values(m, pose, "pose");
  const Vec6 W = to_wrench(wrench, "wrench");
  fe::Options fo;
  fo.model = fe::parse_model(text_arg(model, "model"));
  fo.mesh = fe::parse_mesh(text_arg(mesh, "mesh"));
  fo.coupling = fe::parse_coupling(text_arg(coupling, "coupling"));
  require(threads >= 0, fmt::format("threads: expected a count >= 0, got {}", threads));
  fo.ccx.threads = threads;
  const double tol = tolerance.is_none() ? fe::default_tolerance(fo.model) : to_finite(tolerance, "tolerance");
  require(tol > 0, fmt::format("tolerance: expected a relative error > 0, got {}", tol));
  const auto d = io::solve_pose_checked(m, task);
  const auto limbs = mechanism::stiffness_limbs(m, d);
  const Vec3 o_B = mechanism::reference_point(m, d);
  fe::find_ccx(fo.ccx);  // InvalidInput (exit 2) before anything is written when ccx is missing
  namespace fs = std::filesystem;
  fs::path dir;
  bool temporary = workdir.is_none();
  if (temporary) {
    std::string tmpl = (fs::temp_directory_path() / "pkm_fe_XXXXXX").string();
    if (!::mkdtemp(tmpl.data())) throw InvalidInput("fe_check: cannot create a temporary folder");
    dir = tmpl;
  } else {
    dir = py::str(py::module_::import("os").attr("fspath")(workdir)).cast<std::string>();
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw InvalidInput(fmt::format("workdir: cannot create {}: {}", dir.string(), ec.message()));
  }
  fe::Comparison c;
  try {
    py::gil_scoped_release release;
    c = fe::compare(limbs, o_B, W, fo, dir);
  } catch (...) {
    std::error_code ec;
    if (temporary) fs::remove_all(dir, ec);
    throw;
  }
  if (temporary) {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  const fe::WorstEntry worst = fe::worst_entry(c);
  py::dict j;
  j["machine"] = m.name;
  j["pose"] = pose_dict(m, d);
  j["actuators"] = actuator_dict(m, d);
  j["point_mm"] = to_array(o_B.data(), {3});
  j["wrench_at_o"] = to_array(W.data(), {6});
  j["model"] = fe::to_string(fo.model);
  j["fe"] = side(c.fe.C_o, c.fe.D_o);
  j["analytic"] = side(c.analytic.C_o, c.analytic.D_o);
  j["relative_error"] = side(c.C_rel, c.D_rel);
  py::dict mx;
  mx["compliance"] = c.max_C_rel;
  mx["deformation"] = c.max_D_rel;
  j["max_relative_error"] = mx;
  j["scaled_error"] = mat6_array(c.C_scaled);
  py::dict w;
  w["name"] = worst.name();
  w["fe"] = worst.fe;
  w["analytic"] = worst.analytic;
  w["scaled_error"] = worst.scaled;
  w["relative_error"] = worst.relative;
  j["worst_entry"] = w;
  j["tolerance"] = tol;
  j["agrees"] = worst.scaled <= tol;
  j["nodes"] = c.fe.nodes;
  j["elements"] = c.fe.elements;
  j["equations"] = c.fe.equations;
  j["solver_seconds"] = c.fe.solver_seconds;
  j["constraint_residual"] = c.fe.constraint_residual;
  j["workdir"] = temporary ? py::object(py::none()) : py::object(py::str(dir.string()));
  return j;
}

}  // namespace

void bind_fe(py::module_& mod) {
  mod.def("fe_check", &fe_check, py::arg("machine"), py::arg("pose"), py::arg("wrench"), py::arg("model") = "beam",
          py::arg("mesh") = "medium", py::arg("coupling") = "distributing", py::arg("workdir") = py::none(),
          py::arg("tolerance") = py::none(), py::arg("threads") = 0,
          R"(The finite-element check of `pkm fe-check` (CalculiX ccx; gmsh for model="solid") at one pose.
Returns the CLI's JSON keys as a dict: fe and analytic ({compliance 6x6 at o: mm/N, 1/N,
rad/(N*mm); deformation [mm, rad]}), relative_error, max_relative_error, scaled_error,
worst_entry, agrees (worst scaled error <= tolerance; not raised), nodes, elements, ...
`workdir`: where the deck and the results stay (None: a temporary folder, removed).
Raises pkm.InvalidInput when ccx is missing, pkm.Unreachable when the solve fails.)");
}

}  // namespace pkm::python
