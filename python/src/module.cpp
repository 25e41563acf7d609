// The compiled half of the Python package: varplan._varplan. Every call releases the GIL
// while it loads or plans, and answers in JSON text that varplan/__init__.py wraps.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "planner_session.h"
#include "queries.h"
#include "varplan/plugin/errors.h"
#include "varplan/plugin/plugin_registry.h"

namespace py = pybind11;
using varplan::python::ProblemSource;

namespace {

PyObject* g_invalid_input = nullptr;   // varplan.InvalidInput (a ValueError)
PyObject* g_planning_error = nullptr;  // varplan.PlanningError (a RuntimeError)

void translateErrors(std::exception_ptr error) {
  try {
    if (error) std::rethrow_exception(error);
  } catch (const varplan::InputError& e) {
    PyErr_SetString(g_invalid_input, e.what());
  } catch (const py::error_already_set&) {
    throw;  // a Python error raised inside: pybind11's own translation
  } catch (const py::builtin_exception&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& e) {
    PyErr_SetString(g_planning_error, e.what());
  }
}

/** Runs body with the GIL released: planning takes seconds and touches no Python object. */
template <typename Body>
auto withoutGil(Body&& body) {
  py::gil_scoped_release release;
  return body();
}

ProblemSource source(const std::string& file, const std::string& text, const std::string& folder,
                     const std::vector<std::string>& sets) {
  return ProblemSource{file, text, folder, sets};
}

void addErrors(py::module_& m) {
  g_invalid_input = PyErr_NewException("varplan.InvalidInput", PyExc_ValueError, nullptr);
  g_planning_error = PyErr_NewException("varplan.PlanningError", PyExc_RuntimeError, nullptr);
  m.add_object("InvalidInput", py::handle(g_invalid_input));
  m.add_object("PlanningError", py::handle(g_planning_error));
  py::register_exception_translator(translateErrors);
}

void addQueries(py::module_& m) {
  m.def("plan", [](const std::string& file, const std::string& text, const std::string& folder,
                   const std::vector<std::string>& sets, bool trajectory) {
    return withoutGil(
        [&] { return varplan::python::planJson(source(file, text, folder, sets), trajectory); });
  });
  m.def("check", [](const std::string& file, const std::string& text, const std::string& folder,
                    const std::vector<std::string>& sets) {
    return withoutGil([&] { return varplan::python::checkJson(source(file, text, folder, sets)); });
  });
  m.def("distance", [](const std::string& file, const std::string& text, const std::string& folder,
                       const std::vector<std::string>& sets, const std::vector<double>& q) {
    return withoutGil([&] { return varplan::python::distanceJson(source(file, text, folder, sets), q); });
  });
  m.def("audit", [](const std::string& file, const std::string& text, const std::string& folder,
                    const std::vector<std::string>& sets, const std::vector<std::vector<double>>& path) {
    return withoutGil([&] { return varplan::python::auditJson(source(file, text, folder, sets), path); });
  });
  m.def("view",
        [](const std::string& file, const std::string& text, const std::string& folder,
           const std::vector<std::string>& sets, const std::string& result, const std::string& output) {
          withoutGil([&] { varplan::python::writeView(source(file, text, folder, sets), result, output); });
        });
  m.def("cli_path", [] {  // the varplan executable installed with this module's core library
    return (varplan::PluginRegistry::coreLibraryDirectory() / VARPLAN_CLI_FROM_LIBDIR)
        .lexically_normal()
        .string();
  });
  m.def("plugins", [] { return withoutGil([] { return varplan::python::pluginsJson(); }); });
}

void addPlanner(py::module_& m) {
  using varplan::python::PlannerSession;
  py::class_<PlannerSession>(m, "PlannerSession")
      .def(py::init([](const std::string& file, const std::string& text, const std::string& folder,
                       const std::vector<std::string>& sets) {
        return withoutGil([&] { return std::make_unique<PlannerSession>(source(file, text, folder, sets)); });
      }))
      .def(
          "plan",
          [](const PlannerSession& session, const std::vector<double>& start, const std::vector<double>& goal,
             bool trajectory) { return withoutGil([&] { return session.plan(start, goal, trajectory); }); })
      .def_property_readonly("dof", &PlannerSession::dof)
      .def_property_readonly("joint_names", &PlannerSession::jointNames);
}

}  // namespace

PYBIND11_MODULE(_varplan, m) {
  m.doc() = "varplan's compiled core; use the varplan package";
  addErrors(m);
  addQueries(m);
  addPlanner(m);
}
