#pragma once
/// @file column_metrics.h
/// Window metrics of any vehicle model, derived from its list of trajectory columns
/// (vehicle_columns.h) rather than written per model: for every column of a physical output,
/// its RMS and the peak of its absolute value over each window; for every column `rtf*`, the
/// time with RTF >= 1 (the wheel would lift off); the time with `saturated` set; and the
/// ISO 2631-1 weighted RMS of the body's accelerations (comfort.h): Wk on z_s'' (with its
/// vibration dose value), We on the rotational ones (theta'', phi''). Windows are half-open as
/// in window_stats.h; the comfort filters run from the first row over the whole stream.

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "suspsim/analysis/comfort.h"
#include "suspsim/analysis/window_stats.h"

namespace suspsim {

/// The metrics of one window, by name (rms_<column>, peak_<column>, liftoff_time_<wheel>_s, ...).
struct ModelWindowMetrics {
  TimeWindow window;
  int num_samples{0};
  std::vector<std::pair<std::string, double>> values;
  /// The value of `name`; throws std::out_of_range naming it when there is none.
  double At(std::string_view name) const;
};

/// Streams rows of the named columns (the first is t_s).
class ColumnMetrics {
 public:
  ColumnMetrics(std::vector<TimeWindow> windows, std::vector<std::string> columns);
  void Add(std::span<const double> row);
  /// Takes in the last row and returns every window's metrics, in order. Call once.
  std::vector<ModelWindowMetrics> Finish();

 private:
  struct Weighted {
    std::size_t column;
    Iso2631Weighting weighting;
    std::string name;  ///< of its RMS
    std::optional<WeightingFilter> filter;
  };
  struct Accumulators {
    int n{0};
    std::vector<RmsPeak> columns;
    std::vector<double> liftoff_s;
    double saturation_s{0.0};
    std::vector<double> sum_w2, sum_w4;
  };
  void Process(std::span<const double> row, const double* next_t);

  std::vector<TimeWindow> windows_;
  std::vector<std::string> columns_;
  std::vector<std::size_t> stats_;  // the columns with RMS and peak
  std::vector<std::size_t> rtf_;    // the rtf columns
  std::optional<std::size_t> saturated_;
  std::vector<Weighted> weighted_;
  std::vector<double> weighted_values_;  // of the row being processed
  std::vector<Accumulators> acc_;
  std::vector<double> pending_;
  bool has_pending_{false};
  bool started_{false};
  double dt_{0.0};
};

}  // namespace suspsim
