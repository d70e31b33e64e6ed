// sweep(): the runs of a study (`suspsim sweep`, include/suspsim/sweep/), in parallel threads.
// Compiled only when the sweep engine's headers are present.

#include "bindings.h"

#if __has_include("suspsim/sweep/engine.h")

#include <pybind11/stl.h>

#include <algorithm>
#include <numeric>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "result_dict.h"
#include "suspsim/sweep/engine.h"
#include "suspsim/sweep/runs_csv.h"
#include "suspsim/sweep/study.h"

namespace py = pybind11;

namespace suspsim::python {
namespace {

py::object Value(const ScenarioValue& v) {
  if (const double* d = std::get_if<double>(&v)) return py::float_(*d);
  return py::str(std::get<std::string>(v));
}

py::dict RunDict(const sweep::RunResult& r) {
  py::dict values;
  for (const auto& [key, value] : r.point.values) values[py::str(key)] = Value(value);
  py::dict cases;
  for (const sweep::CaseResult& c : r.cases) {
    py::dict d;
    d["status"] = c.status;
    d["cause"] = c.cause;
    d["t_end_s"] = c.t_end_s;
    d["metrics"] = c.has_report ? MetricsDict(c.report) : py::dict();
    d["envelope_exit_heave_s"] = c.envelope_exit_heave_s;
    d["envelope_exit_pitch_s"] = c.envelope_exit_pitch_s;
    d["envelope_worst_ratio"] = c.envelope_worst_ratio;
    cases[py::str(sweep::CaseName(c.study_case))] = d;
  }
  py::dict d;
  d["run"] = r.point.run;
  d["draw"] = r.point.draw;
  d["grid_point"] = r.point.grid_point;
  d["values"] = values;
  d["cases"] = cases;
  return d;
}

/// `study` is a study file path, or TOML text when it contains a newline.
py::dict Sweep(const std::string& study_ref, int threads, std::optional<long> draws) {
  sweep::Study study = study_ref.find('\n') != std::string::npos
                           ? sweep::LoadStudyString(study_ref, "<string>")
                           : sweep::LoadStudyFile(study_ref);
  if (draws) sweep::SetDraws(study, *draws);
  std::vector<long> runs(static_cast<std::size_t>(study.NumRuns()));
  std::iota(runs.begin(), runs.end(), 0L);
  std::vector<sweep::RunResult> results;
  {
    py::gil_scoped_release release;
    sweep::RunSweep(study, runs, threads, [&](sweep::RunResult&& r) {
      results.push_back(std::move(r));
      return true;
    });
  }
  std::sort(results.begin(), results.end(),
            [](const auto& a, const auto& b) { return a.point.run < b.point.run; });
  std::string csv = sweep::RunsCsvHeader(study);
  py::list out;
  for (const sweep::RunResult& r : results) {
    csv += sweep::RunsCsvRows(study, r);
    out.append(RunDict(r));
  }
  py::dict d;
  d["name"] = study.name;
  d["varied_keys"] = study.VariedKeys();
  d["runs"] = out;
  d["runs_csv"] = csv;
  return d;
}

}  // namespace

void BindSweep(py::module_& m) {
  m.def("sweep", &Sweep, py::arg("study"), py::arg("threads") = 0, py::arg("draws") = py::none(),
        "Every run of a study file (or TOML text) on `threads` threads (0: all cores).");
}

}  // namespace suspsim::python

#else

namespace suspsim::python {
void BindSweep(pybind11::module_&) {}  // no suspsim/sweep/engine.h here: no sweep()
}  // namespace suspsim::python

#endif
