#pragma once
/// @file sweep/league.h
/// `suspsim compare`: controllers x scenarios -> a league table. Every pair is one run (the
/// scenario as it is, its faults included), scored over the scenario's last metric window on
/// metrics where lower is better; each controller gets a rank per metric and scenario (a run that
/// stopped early ranks last on every metric), and its mean rank over the scenarios. The runs go
/// in parallel with oneTBB, like a sweep.

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "suspsim/control/controller_config.h"
#include "suspsim/scenario/scenario.h"

namespace suspsim::sweep {

/// A scenario of the league and the window it is scored on.
struct LeagueScenario {
  std::string name;
  Scenario scenario;
};

/// The shipped set: the built-in paper case, scenarios/bump.toml, ISO 8608 classes B, C and D
/// at 50, 72 and 100 km/h (iso8608_c_72kmh.toml with the class and the speed changed, the road
/// long enough for the run), scenarios/physical_fault.toml and the three of
/// scenarios/deployment/. `scenarios_dir` is the shipped `scenarios` folder. Throws what
/// LoadScenarioFile throws.
std::vector<LeagueScenario> ShippedLeagueScenarios(const std::filesystem::path& scenarios_dir);

/// One scored metric; lower is better.
struct LeagueMetric {
  std::string_view key;  ///< column name, with its unit
  std::string_view title;
};
/// rms_zs_ddot_m_per_s2, wk_rms_zs_ddot_m_per_s2, rms_pitch_ddot_rad_per_s2, peak_abs_rsd,
/// peak_abs_rtf_wheel, rms_force_N (the larger axle), envelope_exits.
std::span<const LeagueMetric> LeagueMetrics() noexcept;

struct LeagueEntry {
  std::string scenario;
  std::string window;  ///< the window scored, e.g. "5.5-10s"
  std::string controller;
  std::string status;          ///< TerminationName
  std::string cause;           ///< empty when the run reached its end
  std::vector<double> values;  ///< LeagueMetrics() order
  std::vector<int> ranks;      ///< 1 = best among the controllers on this scenario
  double wall_time_s{0.0};
};

struct LeagueResult {
  std::vector<std::string> scenarios;
  std::vector<std::string> controllers;
  std::vector<LeagueEntry> entries;  ///< scenario-major, then controller, as listed
  /// Per controller (controllers order), the mean rank over the scenarios per metric, and
  /// over every metric.
  std::vector<std::vector<double>> mean_ranks;
  std::vector<double> overall_mean_rank;
  double wall_time_s{0.0};
};

/// Progress: runs done, runs in all.
using LeagueProgress = std::function<void(int done, int total)>;

/// Runs every controller on every scenario (the controller's own table of each scenario: the
/// plugin's too, when the list has "plugin"), `threads` at once (0: all cores). Throws
/// std::invalid_argument for an empty list, a scenario without metric windows or a controller
/// that cannot be built.
LeagueResult RunLeague(const std::vector<LeagueScenario>& scenarios,
                       const std::vector<ControllerKind>& controllers, int threads,
                       const LeagueProgress& progress = {});

/// league.csv: one row per scenario and controller (long format, for pandas or a spreadsheet),
/// the values and their ranks.
std::string LeagueCsv(const LeagueResult& league);
/// league.md: the mean ranks, then one table per scenario.
std::string LeagueMarkdown(const LeagueResult& league);
/// league.json: the same as the CSV, nested.
std::string LeagueJson(const LeagueResult& league);
/// league_ranks.csv: the rank matrix of metric `metric` (LeagueMetrics() index), controllers as
/// rows and scenarios as columns, with both headers (gnuplot's `matrix rowheaders
/// columnheaders`, or a spreadsheet).
std::string LeagueRankMatrixCsv(const LeagueResult& league, std::size_t metric);
/// league.gp: draws league.png from league_ranks.csv and league_mean_ranks.csv next to it (run
/// it in that folder: gnuplot league.gp): the rank of every controller on every scenario on the
/// W_k-weighted heave acceleration, and each controller's mean rank per metric.
std::string LeagueGnuplotScript(const LeagueResult& league);
/// league_mean_ranks.csv: controller, overall, then the mean rank per metric.
std::string LeagueMeanRanksCsv(const LeagueResult& league);

}  // namespace suspsim::sweep
