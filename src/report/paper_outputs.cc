// The files of `suspsim paper` (and of suspsim.paper(out_dir=...) in Python).

#include <filesystem>
#include <string>
#include <vector>

#include "suspsim/io/output.h"
#include "suspsim/io/scenario_io.h"
#include "suspsim/report/figures.h"
#include "suspsim/report/paper.h"

namespace suspsim {

std::vector<std::filesystem::path> WritePaperOutputs(const std::filesystem::path& out,
                                                     const std::vector<PaperCase>& cases,
                                                     const Scenario& scenario,
                                                     const PaperOutputOptions& options) {
  const auto run_csv = [&out](const PaperCase& c) {
    return out / "runs" / (PaperCaseStem(c) + ".csv");
  };
  std::filesystem::create_directories(out / "runs");
  for (const PaperCase& c : cases) {
    // the deployment chain's columns (stop forces, lift-off, the estimate) when it is on
    Scenario of_case = scenario;
    of_case.controller.kind = c.controller;
    WriteFileAtomically(run_csv(c),
                        TrajectoryCsv(c.result.trajectory, scenario.heave_envelope,
                                      scenario.pitch_envelope, ExtraColumnsOf(of_case)));
  }
  WriteFileAtomically(out / "scenario.toml", SaveScenarioToString(scenario));
  WriteFileAtomically(out / "summary.csv", PaperSummaryCsv(cases));
  WriteFileAtomically(out / "summary.md", PaperSummaryMarkdown(cases, scenario));
  WriteFileAtomically(out / "summary.json", PaperSummaryJson(cases, scenario));
  if (!options.figures) return {};
  if (options.before_figures && !options.before_figures()) return {};

  std::vector<FigureRun> runs;
  runs.reserve(cases.size());
  for (const PaperCase& c : cases) {
    runs.push_back({std::string(ControllerName(c.controller)), c.fault, run_csv(c),
                    &c.result.trajectory, scenario.heave_envelope, scenario.pitch_envelope});
  }
  FigureOptions figure_options;
  if (!scenario.faults.heave.empty()) {
    figure_options.fault_start_s = scenario.faults.heave.front().start_s;
    figure_options.fault_end_s = scenario.faults.heave.front().end_s;
  }
  return WritePaperFigures(out, runs, figure_options);
}

}  // namespace suspsim
