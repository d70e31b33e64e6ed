// suspsim._suspsim: the compiled half of the Python package `suspsim` (python/suspsim/).
// Library errors become Python exceptions with the library's message, the one the CLI prints:
// ScenarioError -> suspsim.ScenarioError (a ValueError), std::invalid_argument -> ValueError,
// other std::runtime_error -> RuntimeError.

#include <pybind11/pybind11.h>

#include "bindings.h"
#include "suspsim/io/scenario_io.h"

PYBIND11_MODULE(_suspsim, m) {
  m.doc() = "suspsim: half-car active suspension simulator (compiled core)";
  m.attr("__version__") = SUSPSIM_VERSION;
  pybind11::register_exception<suspsim::ScenarioError>(m, "ScenarioError", PyExc_ValueError);
  suspsim::python::BindScenario(m);
  suspsim::python::BindSimulate(m);
  suspsim::python::BindPaper(m);
  suspsim::python::BindSweep(m);
}
