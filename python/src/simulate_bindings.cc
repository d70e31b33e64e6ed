// simulate(): one run, as `suspsim run` does it (same overrides, same files with out_dir).

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "bindings.h"
#include "python_controller.h"
#include "result_dict.h"
#include "suspsim/io/output.h"
#include "suspsim/io/run_case.h"
#include "suspsim/io/scenario_io.h"
#include "suspsim/scenario/scenario.h"

namespace py = pybind11;

namespace suspsim::python {
namespace {

/// The scenario of the run: `controller` replaces the kind, fault False removes the faults,
/// fault True requires some (as `suspsim run --controller NAME --fault on|off`).
Scenario RunScenario(const Scenario& base, const std::optional<std::string>& controller,
                     std::optional<bool> fault) {
  Scenario s = base;
  if (controller) s.controller.kind = ParseControllerKind(*controller);
  if (fault && !*fault) RemoveFaults(s);
  if (fault && *fault && !HasFaults(s)) {
    throw std::invalid_argument(
        fmt::format("fault=True: scenario '{}' has no fault schedule", s.name));
  }
  s.provenance = ScenarioProvenance(s);
  return s;
}

/// The `controller` argument: None, a controller name, or a Python law (python_controller.h).
struct ControllerChoice {
  std::optional<std::string> name;
  std::shared_ptr<PythonLaw> law;
};

ControllerChoice ChooseController(const py::object& controller) {
  ControllerChoice choice;
  if (controller.is_none()) return choice;
  if (py::isinstance<py::str>(controller)) {
    choice.name = controller.cast<std::string>();
  } else if (IsPythonLaw(controller)) {
    choice.law = std::make_shared<PythonLaw>(controller);
  } else {
    throw py::type_error(fmt::format(
        "controller must be a name (suspsim.controller_names()), a function f(t, y) -> [front, "
        "rear] or an object with step(t, y); got {}",
        py::type::handle_of(controller).attr("__name__").cast<std::string>()));
  }
  return choice;
}

py::dict SimulateScenario(const Scenario& base, const py::object& controller_arg,
                          std::optional<bool> fault,
                          const std::optional<std::filesystem::path>& out_dir) {
  const ControllerChoice controller = ChooseController(controller_arg);
  const Scenario scenario = RunScenario(base, controller.name, fault);
  Validate(scenario);
  CaseOptions options;
  options.keep_trajectory = true;
  options.embed_scenario_toml = true;
  if (controller.law) {
    // with the GIL, before the run: an exception of reset() is the caller's, as it is raised
    controller.law->Reset();
    options.external_law = [law = controller.law] { return law; };
    options.external_law_name = "python";
  }
  CaseRun run;
  {
    py::gil_scoped_release release;
    if (out_dir) {
      std::filesystem::create_directories(*out_dir);
      options.trajectory_csv = *out_dir / "trajectory.csv";
    }
    run = RunCase(scenario, options);
    if (out_dir) {
      WriteFileAtomically(*out_dir / "summary.json", RunSummaryJson(run.report));
      WriteFileAtomically(*out_dir / "scenario.toml", run.report.scenario_toml);
    }
  }
  if (controller.law) controller.law->RaisePendingInterrupt();
  if (scenario.model != VehicleModelKind::kHalf) return ModelResultDict(run);
  const SimulationResult result{std::move(run.trajectory), run.status};
  const RunReport& report = run.report;
  return ResultDict(result, report, scenario);
}

}  // namespace

void BindSimulate(py::module_& m) {
  m.def("simulate", &SimulateScenario, py::arg("scenario"), py::arg("controller") = py::none(),
        py::arg("fault") = py::none(), py::arg("out_dir") = py::none(),
        "Validates and simulates; returns the run as a dict (see suspsim.Result).");
  m.def("trajectory_columns", &TrajectoryColumns,
        "The trajectory CSV columns before the controller's signals.");
  m.def("controller_names", [] {
    std::vector<std::string> names;
    for (const ControllerInfo& info : ControllerCatalogue()) names.emplace_back(info.name);
    return names;
  });
}

}  // namespace suspsim::python
