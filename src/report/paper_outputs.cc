// The files of `suspsim paper` (and of suspsim.paper(out_dir=...) in Python).

#include <filesystem>
#include <string>
#include <vector>

#include "suspsim/io/hdf5_trajectory.h"
#include "suspsim/io/output.h"
#include "suspsim/io/scenario_io.h"
#include "suspsim/report/figures.h"
#include "suspsim/report/paper.h"

namespace suspsim {

std::vector<std::filesystem::path> WritePaperOutputs(const std::filesystem::path& out,
                                                     const std::vector<PaperCase>& cases,
                                                     const Scenario& scenario,
                                                     const PaperOutputOptions& options) {
  const auto run_file = [&out](const PaperCase& c, const char* extension) {
    return out / "runs" / (PaperCaseStem(c) + extension);
  };
  const auto run_csv = [&](const PaperCase& c) { return run_file(c, ".csv"); };
  PaperRunFiles files;
  files.hdf5 = options.trajectories == TrajectoryFormat::kHdf5;
  files.csv = !files.hdf5 || options.figures;  // the figures' scripts read the CSVs
  std::filesystem::create_directories(out / "runs");
  for (const PaperCase& c : cases) {
    // the case's own scenario: its columns (the deployment chain's stop forces, lift-off and
    // estimate, when it is on) and, in HDF5, its controller and fault case
    Scenario of_case = scenario;
    of_case.controller.kind = c.controller;
    if (!c.fault) of_case.faults = FaultSchedule{};
    const ExtraColumns extra = ExtraColumnsOf(of_case);
    if (files.csv) {
      WriteFileAtomically(run_csv(c), TrajectoryCsv(c.result.trajectory, scenario.heave_envelope,
                                                    scenario.pitch_envelope, extra));
    }
    if (files.hdf5) {
      WriteTrajectoryHdf5(run_file(c, ".h5"), c.result.trajectory,
                          HalfCarColumns(scenario.heave_envelope, scenario.pitch_envelope, extra),
                          CaseAttributes(of_case));
    }
  }
  WriteFileAtomically(out / "scenario.toml", SaveScenarioToString(scenario));
  WriteFileAtomically(out / "summary.csv", PaperSummaryCsv(cases));
  WriteFileAtomically(out / "summary.md", PaperSummaryMarkdown(cases, scenario));
  WriteFileAtomically(out / "summary.json", PaperSummaryJson(cases, scenario, files));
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
