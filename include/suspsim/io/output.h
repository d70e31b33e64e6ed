#pragma once
/// @file output.h
/// Files a run writes: the per-sample CSV (unit-suffixed headers) and the JSON summary. Every
/// file is written to a temporary name in the same folder and renamed (csv_writer.h), so that a
/// failed run never leaves a half-written file.

#include <array>
#include <cstddef>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "suspsim/analysis/column_metrics.h"
#include "suspsim/analysis/metrics.h"
#include "suspsim/analysis/saturation_episodes.h"
#include "suspsim/control/prescribed_performance.h"
#include "suspsim/scenario/scenario.h"
#include "suspsim/simulation/csv_writer.h"
#include "suspsim/simulation/simulator.h"
#include "suspsim/simulation/trajectory.h"
#include "suspsim/simulation/trajectory_columns.h"

namespace suspsim {

/// The CSV header names in column order, without controller signals (HalfCarColumns of
/// trajectory_columns.h, the one declaration).
std::vector<std::string> TrajectoryColumns();

/// The number of TrajectoryColumns() (checked against the declaration by TrajectoryColumns).
inline constexpr std::size_t kNumTrajectoryColumns = 38;

/// One sample's values in TrajectoryColumns() order (flags as 0 or 1), for the Python arrays and
/// the figures.
std::array<double, kNumTrajectoryColumns> TrajectoryRow(const Sample& s,
                                                        const PerformanceEnvelope& heave,
                                                        const PerformanceEnvelope& pitch);

/// The trajectory CSV of a stored trajectory as text, exactly what the streaming writer
/// (TrajectoryCsvWriter) writes: one row per sample; columns are TrajectoryColumns() then the
/// controller's signal names.
std::string TrajectoryCsv(const Trajectory& trajectory, const PerformanceEnvelope& heave,
                          const PerformanceEnvelope& pitch, ExtraColumns extra = {});

/// The optional columns a scenario's runs have: the plant physics' when it changes the
/// dynamics, the estimate's with output feedback of an actuated controller.
ExtraColumns ExtraColumnsOf(const Scenario& scenario) noexcept;

/// Streams the trajectory CSV into a file (written to a temporary and renamed by Commit()).
class TrajectoryCsvWriter final : public SampleSink {
 public:
  TrajectoryCsvWriter(const std::filesystem::path& path, const PerformanceEnvelope& heave,
                      const PerformanceEnvelope& pitch, ExtraColumns extra = {});
  void Begin(const StreamInfo& info) override { writer_.Begin(info); }
  void Consume(const Sample& s) override { writer_.Consume(s); }
  void Commit() { writer_.Commit(); }

 private:
  CsvWriter<Sample, HalfCarColumns> writer_;
};

/// Everything a run reports besides its trajectory.
struct RunReport {
  std::string scenario;
  std::string controller;
  bool fault_enabled{false};
  SimulationStatus status;
  /// The half car's metrics per window (plant.model = half).
  std::vector<WindowMetrics> windows;
  /// The vehicle model; for the quarter and the full car the metrics per window are
  /// `model_windows` (column_metrics.h) and `windows` is empty.
  VehicleModelKind model{VehicleModelKind::kHalf};
  std::vector<ModelWindowMetrics> model_windows;
  std::vector<EnvelopeEpisode> envelope_exits;
  /// The actuators' saturation episodes, when they have a force limit (actuators.max_force_N).
  std::optional<std::vector<SaturationEpisode>> saturation_episodes;
  double wall_time_s{0.0};
  std::string scenario_toml;  ///< the resolved scenario, when available
  /// Where each value comes from (dotted key -> paper | assumed | measured), repeated from the
  /// scenario so that a reader sees which numbers the paper gave.
  std::map<std::string, std::string> provenance;
  /// Lift-off and end-stop events, when the plant has real-car physics.
  std::optional<PlantEvents> plant_events;
  /// The estimation error, with output feedback (sensors.feedback = estimated).
  std::optional<EstimationErrors> estimation;
};

/// Metrics, status and envelope exits of `result` over `windows`.
RunReport MakeRunReport(const SimulationResult& result, const std::vector<TimeWindow>& windows,
                        const PerformanceEnvelope& heave, const PerformanceEnvelope& pitch);

/// The JSON summary of one run.
std::string RunSummaryJson(const RunReport& report);

/// Names and values of WindowMetrics in VisitMetricFields order (for tables and CSV summaries).
std::vector<std::pair<std::string_view, double>> MetricFields(const WindowMetrics& m);

}  // namespace suspsim
