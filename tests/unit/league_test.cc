// The league of `suspsim compare`: ranks per metric (lower is better, a stopped run last),
// mean ranks, and the three tables.
#include <gtest/gtest.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "suspsim/io/builtin_scenarios.h"
#include "suspsim/sweep/league.h"

namespace suspsim::sweep {
namespace {

TEST(League, RanksEachMetricAndPutsAStoppedRunLast) {
  Scenario paper = BuiltinScenario("paper");
  paper.simulation.duration_s = 6.0;
  paper.metric_windows = {TimeWindow{"2-6s", 2.0, 6.0}};
  Scenario stiff = paper;  // the same case under another name: the mean ranks are the ranks
  stiff.name = "stiff";
  const std::vector<LeagueScenario> scenarios{{"paper", paper}, {"stiff", stiff}};
  const std::vector<ControllerKind> kinds{ControllerKind::kPassive, ControllerKind::kBackstepping,
                                          ControllerKind::kSkyhook};
  const LeagueResult league = RunLeague(scenarios, kinds, 2);
  ASSERT_EQ(league.entries.size(), 6u);
  EXPECT_EQ(league.controllers, (std::vector<std::string>{"passive", "backstepping", "skyhook"}));
  const std::size_t rms = 0;  // rms_zs_ddot_m_per_s2
  const std::size_t force = 5;
  for (std::size_t s = 0; s < 2; ++s) {
    const LeagueEntry& passive = league.entries[3 * s];
    const LeagueEntry& backstepping = league.entries[3 * s + 1];
    const LeagueEntry& skyhook = league.entries[3 * s + 2];
    EXPECT_EQ(passive.status, "reached_end");
    EXPECT_EQ(passive.window, "2-6s");
    // the paper's sine road: backstepping holds the body, skyhook damps it, passive neither
    EXPECT_LT(backstepping.values[rms], skyhook.values[rms]);
    EXPECT_LT(skyhook.values[rms], passive.values[rms]);
    EXPECT_EQ(backstepping.ranks[rms], 1);
    EXPECT_EQ(skyhook.ranks[rms], 2);
    EXPECT_EQ(passive.ranks[rms], 3);
    // no force is the least force
    EXPECT_EQ(passive.values[force], 0.0);
    EXPECT_EQ(passive.ranks[force], 1);
  }
  // both scenarios are the same: the mean ranks are the ranks
  EXPECT_DOUBLE_EQ(league.mean_ranks[1][rms], 1.0);
  EXPECT_DOUBLE_EQ(league.mean_ranks[0][rms], 3.0);

  const std::string csv = LeagueCsv(league);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 7);
  EXPECT_EQ(csv.rfind("scenario,window,controller,status,rms_zs_ddot_m_per_s2,", 0), 0u);
  const auto json = nlohmann::json::parse(LeagueJson(league));
  EXPECT_EQ(json["runs"].size(), 6u);
  EXPECT_EQ(json["mean_ranks"]["backstepping"]["rms_zs_ddot_m_per_s2"], 1.0);
  // the rank matrix for the figure: controllers as rows, scenarios as columns
  const std::string matrix = LeagueRankMatrixCsv(league, rms);
  EXPECT_EQ(matrix, "controller,paper,stiff\npassive,3,3\nbackstepping,1,1\nskyhook,2,2\n");
  const std::string means = LeagueMeanRanksCsv(league);
  EXPECT_EQ(means.rfind("controller,overall,rms_zs_ddot_m_per_s2,", 0), 0u);
  EXPECT_NE(LeagueGnuplotScript(league).find("'league_ranks.csv' matrix rowheaders columnheaders"),
            std::string::npos);
  const std::string md = LeagueMarkdown(league);
  EXPECT_NE(md.find("| backstepping |"), std::string::npos);
  EXPECT_NE(md.find("## stiff (window 2-6s)"), std::string::npos);
}

TEST(League, AStoppedRunRanksLastOnEveryMetric) {
  Scenario paper = BuiltinScenario("paper");
  paper.simulation.duration_s = 3.0;
  paper.simulation.control_period_s = 1e-3;
  paper.metric_windows = {TimeWindow{"0-3s", 0.0, 3.0}};
  // a plugin whose step fails from 0.5 s (tests/plugin/faulty_plugin.c, FAULT 4)
  paper.controller.plugin.path =
      std::filesystem::path(SUSPSIM_PLUGIN_DIR) / "libfaulty_plugin_4.so";
  const LeagueResult league =
      RunLeague({{"paper", paper}}, {ControllerKind::kPlugin, ControllerKind::kPassive}, 1);
  ASSERT_EQ(league.entries.size(), 2u);
  const LeagueEntry& plugin = league.entries[0];
  EXPECT_EQ(plugin.status, "controller_error");
  EXPECT_NE(plugin.cause.find("failed at t = 0.5 s"), std::string::npos) << plugin.cause;
  // last on every metric, even on those where its partial run looks better (its force)
  for (int r : plugin.ranks) EXPECT_EQ(r, 2);
  for (int r : league.entries[1].ranks) EXPECT_EQ(r, 1);
}

TEST(League, ShippedSetHasFifteenScenarios) {
  const auto set = ShippedLeagueScenarios(std::filesystem::path(SUSPSIM_SOURCE_DIR) / "scenarios");
  ASSERT_EQ(set.size(), 15u);
  EXPECT_EQ(set[0].name, "paper");
  EXPECT_EQ(set[2].name, "iso8608_b_50kmh");
  const auto& road = std::get<Iso8608Spec>(set[10].scenario.road);  // D at 100 km/h
  EXPECT_EQ(set[10].name, "iso8608_d_100kmh");
  EXPECT_EQ(road.road_class, 'D');
  EXPECT_NEAR(road.speed_m_per_s, 100.0 / 3.6, 1e-12);
  EXPECT_GE(road.length_m, road.speed_m_per_s * set[10].scenario.simulation.duration_s);
  EXPECT_EQ(set[14].name.rfind("deployment/", 0), 0u);
}

}  // namespace
}  // namespace suspsim::sweep
