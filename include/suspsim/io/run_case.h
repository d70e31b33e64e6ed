#pragma once
/// @file run_case.h
/// One library call per case, for every front end (the CLI's `run`, the paper reproduction,
/// the sweep engine, Python): validate the scenario, build its controller and plant, simulate
/// with every consumer streaming (the window metrics, the envelope exits, the trajectory CSV
/// and HDF5 files if asked for, the stored trajectory if asked for), and report.

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "suspsim/control/controllers/external_controller.h"
#include "suspsim/io/output.h"
#include "suspsim/scenario/scenario.h"
#include "suspsim/simulation/simulator.h"

namespace suspsim {

/// What a case writes and keeps besides its report.
struct CaseOptions {
  /// When not empty, the trajectory CSV streamed to this file (written to a temporary, renamed
  /// into place after the run, also when the run stopped early; removed on an exception).
  std::filesystem::path trajectory_csv;
  /// When not empty, the trajectory as HDF5 streamed to this file, likewise (hdf5_trajectory.h;
  /// its root group names the scenario, the controller and the fault case).
  std::filesystem::path trajectory_hdf5;
  bool keep_trajectory{false};      ///< keep every sample in memory (figures, Python)
  bool embed_scenario_toml{false};  ///< the resolved scenario in the report (summary.json)
  /// When set, the case runs the law this returns (called once per case) as an
  /// ExternalController on the scenario's nominal parameters instead of the scenario's
  /// controller: it drives the actuators, so the faults and the estimator act as for any
  /// actuated controller. Empty: the scenario's controller.
  std::function<std::shared_ptr<ExternalLaw>()> external_law;
  /// The controller's name in the report and the HDF5 attributes when external_law is set.
  std::string external_law_name{"external"};
};

/// A kept trajectory of the quarter or the full car: its columns (vehicle_columns.h) and one
/// row per sample, row-major.
struct ColumnTrajectory {
  std::vector<std::string> columns;
  std::vector<double> values;
  std::size_t num_rows() const noexcept {
    return columns.empty() ? 0 : values.size() / columns.size();
  }
  /// The column `name` over time; throws std::out_of_range naming it when there is none.
  std::vector<double> Column(std::string_view name) const;
};

struct CaseRun {
  SimulationStatus status;
  RunReport report;       ///< names, fault flag, status, metrics, exits, provenance, wall time
  Trajectory trajectory;  ///< the half car's; empty unless options.keep_trajectory
  ColumnTrajectory model_trajectory;  ///< the quarter or full car's, if options.keep_trajectory
};

/// Runs one case. Throws std::invalid_argument / ScenarioError for a scenario that does not
/// validate or whose parts cannot be built (a gain a controller rejects, a road file that does
/// not load), and OutputError (csv_writer.h) when a trajectory file cannot be written.
/// The scenario's plant.model decides the vehicle; the quarter and the full car run the laws
/// of vehicle_laws.h (not an external law: options.external_law must be empty); their CSV and
/// HDF5 trajectories have their columns (vehicle_columns.h).
CaseRun RunCase(const Scenario& scenario, const CaseOptions& options = {});

/// The names of the metrics a run of `scenario` reports per window, in the order of its report:
/// the half car's WindowMetrics fields (MetricFields), or the quarter or full car's
/// ModelWindowMetrics (column_metrics.h: from the model's columns, so they depend on the
/// scenario's physics). For tables that need the names before the runs (a sweep's runs.csv).
std::vector<std::string> WindowMetricNames(const Scenario& scenario);

}  // namespace suspsim
