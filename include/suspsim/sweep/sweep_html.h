#pragma once
/// @file sweep/sweep_html.h
/// The HTML reports (html_report.h) of a study (`suspsim sweep --html`: the summary per case,
/// box plots of the acceleration metrics per case and window, the failed and the worst runs with
/// their drawn values, the study file and the base scenario) and of a league (`suspsim compare
/// --html`: the mean ranks, their spread over the scenarios, every run).

#include <string>
#include <vector>

#include "suspsim/report/html_report.h"
#include "suspsim/sweep/league.h"
#include "suspsim/sweep/runs_csv.h"
#include "suspsim/sweep/study.h"
#include "suspsim/sweep/summary.h"

namespace suspsim::sweep {

/// `scenario_toml`: the resolved base scenario (the study folder's scenario.toml).
HtmlReport SweepHtmlReport(const Study& study, const RunsTable& table,
                           const std::vector<CaseSummary>& cases, const std::string& scenario_toml);

/// `frontier_csv`: frontier.csv of --frontier, or empty.
HtmlReport LeagueHtmlReport(const LeagueResult& league, const std::string& frontier_csv);

}  // namespace suspsim::sweep
