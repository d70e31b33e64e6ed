#pragma once
/// @file html_time_series.h
/// The paper's figures 3-11 as interactive figures of the HTML report (html_report.h), built
/// from runs in memory: one figure per quantity, one line per controller (the colours and dashes
/// of controller_style.h), the prescribed-performance bounds drawn and each run's envelope exits
/// marked, the fault window shaded.

#include <string>
#include <utility>
#include <vector>

#include "suspsim/analysis/metrics.h"
#include "suspsim/control/prescribed_performance.h"
#include "suspsim/report/html_report.h"
#include "suspsim/simulation/trajectory.h"

namespace suspsim {

/// One run to draw.
struct HtmlRun {
  std::string controller;
  bool fault{false};
  const Trajectory* trajectory{nullptr};  ///< not owned; must outlive the call
  PerformanceEnvelope heave_envelope;
  PerformanceEnvelope pitch_envelope;
  std::vector<EnvelopeEpisode> exits;  ///< marked on figures 3 and 4
};

struct HtmlTimeSeriesOptions {
  std::vector<std::pair<double, double>> fault_windows_s;  ///< shaded on the runs with the fault
  std::string id_prefix;  ///< prefixes every id, so that several chains fit in one report
};

/// Figures 3-10 as one group per fault case present in `runs` (fault off first), and figure 11
/// (the norms of the fuzzy weights, both fault cases in each figure) when a run has them.
/// Throws std::invalid_argument for a run without a trajectory.
std::vector<HtmlFigureGroup> PaperTimeSeries(const std::vector<HtmlRun>& runs,
                                             const HtmlTimeSeriesOptions& options);

}  // namespace suspsim
