// _chutedyn: the extension module chutedyn.py wraps (lib/docs/python.md).
#include "bindings.hpp"

#include "chutedyn/version.hpp"

PYBIND11_MODULE(_chutedyn, m) {
  namespace py = chutedyn::python::py;
  m.doc() = "chutedyn's core and host tools (use the chutedyn module, which wraps this one)";
  m.attr("__version__") = CHUTEDYN_VERSION_STRING;
  py::register_exception<chutedyn::python::CaseError>(m, "CaseError", PyExc_ValueError);
  py::register_exception<chutedyn::python::StepError>(m, "StepError", PyExc_RuntimeError);
  chutedyn::python::bind_case(m);
  chutedyn::python::bind_run(m);
  chutedyn::python::bind_simulator(m);
  chutedyn::python::bind_analyses(m);
}
