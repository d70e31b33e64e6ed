// run_paper(): the reproduction of `suspsim paper`, with its files when out_dir is given.

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "bindings.h"
#include "result_dict.h"
#include "suspsim/figures.h"
#include "suspsim/output.h"
#include "suspsim/paper.h"
#include "suspsim/scenario_io.h"

namespace py = pybind11;

namespace suspsim::python {
namespace {

void WritePaperFiles(const std::filesystem::path& out, const std::vector<PaperCase>& cases,
                     const Scenario& scenario, bool figures) {
  std::filesystem::create_directories(out / "runs");
  for (const PaperCase& c : cases) {
    WriteFileAtomically(
        out / "runs" / (PaperCaseStem(c) + ".csv"),
        TrajectoryCsv(c.result.trajectory, scenario.heave_envelope, scenario.pitch_envelope));
  }
  WriteFileAtomically(out / "scenario.toml", SaveScenarioToString(scenario));
  WriteFileAtomically(out / "summary.csv", PaperSummaryCsv(cases));
  WriteFileAtomically(out / "summary.md", PaperSummaryMarkdown(cases, scenario));
  WriteFileAtomically(out / "summary.json", PaperSummaryJson(cases, scenario));
  if (!figures) return;
  std::vector<FigureRun> runs;
  for (const PaperCase& c : cases) {
    runs.push_back({std::string(ControllerName(c.controller)), c.fault,
                    out / "runs" / (PaperCaseStem(c) + ".csv")});
  }
  FigureOptions options;
  if (!scenario.faults.heave.empty()) {
    options.fault_start_s = scenario.faults.heave.front().start_s;
    options.fault_end_s = scenario.faults.heave.front().end_s;
  }
  WritePaperFigures(out, runs, options);
}

py::dict RunPaper(const std::optional<Scenario>& given,
                  const std::optional<std::filesystem::path>& out_dir, bool figures) {
  const Scenario scenario = given ? *given : BuiltinScenario("paper");
  std::vector<PaperCase> cases;
  py::dict d;
  {
    py::gil_scoped_release release;
    cases = RunPaperCases(scenario);
    if (out_dir) WritePaperFiles(*out_dir, cases, scenario, figures);
  }
  d["summary_json"] = PaperSummaryJson(cases, scenario);
  d["summary_markdown"] = PaperSummaryMarkdown(cases, scenario);
  d["summary_csv"] = PaperSummaryCsv(cases);
  py::dict runs;
  for (const PaperCase& c : cases)
    runs[py::str(PaperCaseStem(c))] = ResultDict(c.result, c.report, scenario);
  d["cases"] = runs;
  return d;
}

}  // namespace

void BindPaper(py::module_& m) {
  m.def("run_paper", &RunPaper, py::arg("scenario") = py::none(), py::arg("out_dir") = py::none(),
        py::arg("figures") = false,
        "Every controller with the fault off and on (suspsim paper); files when out_dir is set.");
}

}  // namespace suspsim::python
