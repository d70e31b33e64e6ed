#pragma once
// The parts of the extension module suspsim._suspsim, one file each.

#include <pybind11/pybind11.h>

namespace suspsim::python {

/// Scenario class, builtin_scenario, load_scenario, load_scenario_string, resolve_scenario,
/// scenario_names.
void BindScenario(pybind11::module_& m);
/// simulate(), trajectory_columns(), controller_names().
void BindSimulate(pybind11::module_& m);
/// run_paper().
void BindPaper(pybind11::module_& m);
/// sweep(), when the sweep engine (include/suspsim/sweep/) is present.
void BindSweep(pybind11::module_& m);

}  // namespace suspsim::python
