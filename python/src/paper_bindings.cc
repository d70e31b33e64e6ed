// run_paper(): the reproduction of `suspsim paper`, with its files when out_dir is given.

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "bindings.h"
#include "result_dict.h"
#include "suspsim/io/scenario_io.h"
#include "suspsim/report/html_reports.h"
#include "suspsim/report/paper.h"

namespace py = pybind11;

namespace suspsim::python {
namespace {

py::dict RunPaper(const std::optional<Scenario>& given,
                  const std::optional<std::filesystem::path>& out_dir, bool figures, bool html) {
  if (html && !out_dir) throw py::value_error("html=True needs out_dir: report.html is a file");
  if (html && !HtmlReportAvailable()) throw std::runtime_error(HtmlUnavailableMessage());
  const Scenario scenario = given ? *given : BuiltinScenario("paper");
  std::vector<PaperCase> cases;
  py::dict d;
  {
    py::gil_scoped_release release;
    cases = RunPaperCases(scenario);
    if (out_dir) {
      PaperOutputOptions options;
      options.figures = figures;
      WritePaperOutputs(*out_dir, cases, scenario, options);
      if (html) WriteHtmlReport(*out_dir / "report.html", PaperHtmlReport(cases, scenario, ""));
    }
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
        py::arg("figures") = false, py::arg("html") = false,
        "Every controller with the fault off and on (suspsim paper); files when out_dir is set, "
        "report.html with html=True.");
}

}  // namespace suspsim::python
