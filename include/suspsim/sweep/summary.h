#pragma once
/// @file sweep/summary.h
/// The summary of a study per case (controller x fault): statistics of every metric over the
/// runs that reached their end, and the shares of runs that left the performance envelope,
/// exceeded the RSD limit (|relative suspension deflection| > 1 in some window), exceeded the
/// RTF limit (per-wheel relative tire force > 1, errata E7), failed numerically, or had values
/// the scenario rejected. Computed from runs.csv, so a resumed study summarises all its rows.

#include <string>
#include <utility>
#include <vector>

#include "suspsim/sweep/runs_csv.h"
#include "suspsim/sweep/statistics.h"
#include "suspsim/sweep/study.h"

namespace suspsim::sweep {

struct CaseSummary {
  std::string controller;
  std::string fault;  ///< "on" | "off"
  long runs{0};       ///< rows of the case
  long ok{0};         ///< reached the end
  long failed{0};     ///< stopped early (non-finite, step-size collapse, wall-clock budget)
  long invalid{0};    ///< values rejected
  long envelope_exit{0}, rsd_exceeded{0}, rtf_exceeded{0};  ///< runs, of all `runs`
  /// Every metric column of runs.csv ("METRIC@WINDOW" and the envelope columns), over the ok runs.
  std::vector<std::pair<std::string, Statistics>> metrics;
  double Share(long n) const {
    return runs > 0 ? static_cast<double>(n) / static_cast<double>(runs) : 0.0;
  }
};

/// One summary per case in the order of first appearance in the table.
std::vector<CaseSummary> SummarizeRuns(const RunsTable& table);

std::string SweepSummaryJson(const Study& study, const std::vector<CaseSummary>& cases);
std::string SweepSummaryMarkdown(const Study& study, const std::vector<CaseSummary>& cases);

}  // namespace suspsim::sweep
