#pragma once
/// @file sweep/statistics.h
/// Sample statistics of one metric over the runs of a case.

#include <span>
#include <vector>

namespace suspsim::sweep {

struct Statistics {
  long count{0};
  double mean{0.0};
  double std_dev{0.0};  ///< sample standard deviation (n - 1); 0 for one value
  double p5{0.0}, p50{0.0}, p95{0.0};
  double worst{0.0};   ///< the largest value (every metric is "larger is worse")
  long worst_run{-1};  ///< the run index of `worst` (the first one on a tie)
};

/// Percentile p in [0, 100] of sorted values, by linear interpolation between closest ranks
/// (Hyndman-Fan type 7, numpy's default): position (n - 1) p / 100. Requires n >= 1.
double Percentile(std::span<const double> sorted, double p);

/// Statistics of `values` (runs[i] is the run index of values[i]); non-finite values are left
/// out. Count 0 and NaN fields for no finite value.
Statistics Summarize(std::span<const double> values, std::span<const long> runs);

}  // namespace suspsim::sweep
