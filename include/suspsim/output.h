#pragma once
/// @file output.h
/// Files a run writes: the per-sample CSV (unit-suffixed headers) and the JSON summary. Every
/// file is written to a temporary name in the same folder and renamed, so that a failed run
/// never leaves a half-written file.

#include <array>
#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "suspsim/metrics.h"
#include "suspsim/prescribed_performance.h"
#include "suspsim/simulator.h"
#include "suspsim/trajectory.h"

namespace suspsim {

/// The CSV header names in column order (without controller signals).
std::vector<std::string> TrajectoryColumns();

/// The number of TrajectoryColumns().
inline constexpr std::size_t kNumTrajectoryColumns = 38;

/// One sample's values in TrajectoryColumns() order (flags as 0 or 1); the one place that
/// says which field is which column, for the CSV and the Python arrays alike.
std::array<double, kNumTrajectoryColumns> TrajectoryRow(const Sample& s,
                                                        const PerformanceEnvelope& heave,
                                                        const PerformanceEnvelope& pitch);

/// One row per sample; columns are TrajectoryColumns() then the controller's signal names.
/// The envelopes add the bound columns bound_heave_m and bound_pitch_rad (beta_u delta(t)).
std::string TrajectoryCsv(const Trajectory& trajectory, const PerformanceEnvelope& heave,
                          const PerformanceEnvelope& pitch);

/// Everything a run reports besides its trajectory.
struct RunReport {
  std::string scenario;
  std::string controller;
  bool fault_enabled{false};
  SimulationStatus status;
  std::vector<WindowMetrics> windows;
  std::vector<EnvelopeEpisode> envelope_exits;
  double wall_time_s{0.0};
  std::string scenario_toml;  ///< the resolved scenario, when available
  /// Where each value comes from (dotted key -> paper | assumed | measured), repeated from the
  /// scenario so that a reader sees which numbers the paper gave.
  std::map<std::string, std::string> provenance;
};

/// Metrics, status and envelope exits of `result` over `windows`.
RunReport MakeRunReport(const SimulationResult& result, const std::vector<TimeWindow>& windows,
                        const PerformanceEnvelope& heave, const PerformanceEnvelope& pitch);

/// The JSON summary of one run.
std::string RunSummaryJson(const RunReport& report);

/// Names and values of WindowMetrics in a fixed order (for tables and CSV summaries).
std::vector<std::pair<std::string_view, double>> MetricFields(const WindowMetrics& m);

/// Writes `content` to `path` via a temporary file and rename; throws std::runtime_error naming
/// the path on failure (and removes the temporary).
void WriteFileAtomically(const std::filesystem::path& path, std::string_view content);

}  // namespace suspsim
