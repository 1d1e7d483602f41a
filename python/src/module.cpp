// pkm._pkm: the Python face of the library, over the same calls as the CLI (apps/pkm): the
// one dispatch point machines::resolve, mechanism::Machine / PoseData, stiffness::evaluate,
// workspace::vsi_map, dynamics::state_efforts and fe::compare. Nothing here computes a number
// the library does not; the bindings convert, validate and arrange the results in the CLI's
// units (mm, deg, N, N*mm; docs/python.md).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <fmt/format.h>

#include <filesystem>

#include "bindings.hpp"
#include "convert.hpp"
#include "pkm/core/error.hpp"
#include "pkm/core/interrupt.hpp"

namespace py = pybind11;

namespace pkm::python {
namespace {

PyObject* g_error = nullptr;
PyObject* g_invalid = nullptr;
PyObject* g_unreachable = nullptr;

// the exception instance with a `status` attribute ("unreachable", "singular", "limit", ...)
void set_error(PyObject* type, const char* what, const char* status) {
  PyObject* inst = PyObject_CallFunction(type, "s", what);
  if (!inst) return;  // the call set an error (out of memory)
  if (status) {
    PyObject* s = PyUnicode_FromString(status);
    if (s) {
      PyObject_SetAttrString(inst, "status", s);
      Py_DECREF(s);
    }
  }
  PyErr_SetObject(type, inst);
  Py_DECREF(inst);
}

}  // namespace
}  // namespace pkm::python

PYBIND11_MODULE(_pkm, mod) {
  using namespace pkm::python;
  mod.doc() = "pkm: design analysis of parallel kinematic machine tools (the compiled part; import pkm)";
  mod.attr("__version__") = PKM_VERSION;

  g_error = PyErr_NewExceptionWithDoc("pkm.Error", "Any pkm error (a ValueError): InvalidInput or Unreachable.",
                                      PyExc_ValueError, nullptr);
  g_invalid = PyErr_NewExceptionWithDoc(
      "pkm.InvalidInput",
      "Invalid input (the CLI's exit 2): a bad argument (wrong type, shape, NaN, unknown name), a malformed or "
      "physically impossible machine file, a failed mobility check; a missing external tool (ccx, gmsh).",
      g_error, nullptr);
  g_unreachable = PyErr_NewExceptionWithDoc(
      "pkm.Unreachable",
      "A pose that cannot be evaluated (the CLI's exit 3): outside the workspace, singular, outside a joint's limits "
      "(or the file's ranges with strict_ranges=True), or a failed FE solve. Its attribute `status` says which: "
      "'unreachable', 'singular', 'limit' (or 'tool' for the FE solver).",
      g_error, nullptr);
  mod.add_object("Error", py::handle(g_error));
  mod.add_object("InvalidInput", py::handle(g_invalid));
  mod.add_object("Unreachable", py::handle(g_unreachable));

  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const pkm::InvalidInput& e) {
      set_error(g_invalid, e.what(), nullptr);
    } catch (const pkm::PoseError& e) {
      set_error(g_unreachable, e.what(), pkm::to_string(e.status()));
    } catch (const pkm::ToolError& e) {
      // the CLI's exit codes: 2 the tool is missing (invalid setup), 3 the solve failed
      if (e.exit_code() == 3)
        set_error(g_unreachable, e.what(), "tool");
      else
        set_error(g_invalid, e.what(), nullptr);
    } catch (const pkm::Interrupted&) {
      PyErr_SetNone(PyExc_KeyboardInterrupt);
    } catch (const std::filesystem::filesystem_error& e) {  // a path the system refuses: the CLI's exit 2
      set_error(g_invalid, fmt::format("cannot use the path '{}': {}", e.path1().string(), e.code().message()).c_str(),
                nullptr);
    }
  });

  bind_machine(mod);
  bind_fe(mod);
  bind_machining(mod);
}
