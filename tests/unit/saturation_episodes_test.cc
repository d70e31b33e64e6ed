// Saturation episodes (saturation_episodes.h): the stretches with a command beyond the force
// limit, per actuator, checked against the samples' own flags and commands on every model, and
// the rule that attributes an envelope exit to one.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "suspsim/analysis/saturation_episodes.h"
#include "suspsim/io/builtin_scenarios.h"
#include "suspsim/io/output.h"
#include "suspsim/io/run_case.h"
#include "suspsim/io/scenario_io.h"
#include "suspsim/scenario/scenario.h"

namespace suspsim {
namespace {

TEST(SaturationTracker, OneEpisodePerStretchWithItsPeakCommand) {
  SaturationTracker tracker("front");
  std::vector<SaturationEpisode> out;
  const bool flags[] = {false, true, true, false, true, true, true};
  const double commands[] = {100.0, -7000.0, -8000.0, 500.0, 6100.0, 9000.0, 6500.0};
  for (int i = 0; i < 7; ++i) tracker.Add(0.001 * i, flags[i], commands[i], out);
  ASSERT_EQ(out.size(), 1u);  // the second is still open
  tracker.Close(out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].actuator, "front");
  EXPECT_DOUBLE_EQ(out[0].start_s, 0.001);
  EXPECT_DOUBLE_EQ(out[0].end_s, 0.002);
  EXPECT_DOUBLE_EQ(out[0].peak_command_N, 8000.0);  // |F|, whatever the sign
  EXPECT_DOUBLE_EQ(out[1].start_s, 0.004);
  EXPECT_DOUBLE_EQ(out[1].end_s, 0.006);
  EXPECT_DOUBLE_EQ(out[1].peak_command_N, 9000.0);
  tracker.Close(out);  // closing twice adds nothing
  EXPECT_EQ(out.size(), 2u);
}

TEST(DuringSaturation, AnExitBelongsToAnEpisodeItBeginsInOrJustAfter) {
  const std::vector<SaturationEpisode> episodes{{"rear", 1.0, 1.2, 7000.0}};
  const auto exit_from = [](double start_s, double end_s) {
    return EnvelopeEpisode{"heave", start_s, end_s, 0.0, 1.5};
  };
  EXPECT_TRUE(DuringSaturation(exit_from(1.0, 1.1), episodes));   // at the start
  EXPECT_TRUE(DuringSaturation(exit_from(1.15, 3.0), episodes));  // inside
  EXPECT_TRUE(DuringSaturation(exit_from(1.2 + kSaturationSettle_s, 3.0), episodes));
  EXPECT_FALSE(DuringSaturation(exit_from(1.2 + 1.5 * kSaturationSettle_s, 3.0), episodes));
  // a drift that began before the episode was not caused by it, though it spans it
  EXPECT_FALSE(DuringSaturation(exit_from(0.5, 2.0), episodes));
  EXPECT_FALSE(DuringSaturation(exit_from(1.1, 1.3), {}));
  const std::vector<EnvelopeEpisode> exits{exit_from(0.5, 2.0), exit_from(1.1, 1.3),
                                           exit_from(4.0, 4.1)};
  EXPECT_EQ(ExitsOutsideSaturation(exits, episodes), 2u);
}

/// Every saturated sample lies in exactly one episode of its actuator, and no unsaturated one
/// does; each episode's peak is the largest |command| of its samples and is beyond the limit.
void ExpectEpisodesMatchTheSamples(const std::vector<double>& t_s,
                                   const std::vector<bool>& saturated,
                                   const std::vector<double>& command_N,
                                   const std::vector<SaturationEpisode>& episodes,
                                   const std::string& actuator, double limit_N) {
  std::size_t flagged = 0;
  std::size_t covered = 0;
  for (std::size_t k = 0; k < t_s.size(); ++k) {
    flagged += saturated[k] ? 1 : 0;
    int containing = 0;
    for (const SaturationEpisode& e : episodes) {
      if (e.actuator == actuator && t_s[k] >= e.start_s && t_s[k] <= e.end_s) ++containing;
    }
    ASSERT_EQ(containing, saturated[k] ? 1 : 0) << actuator << " at t = " << t_s[k];
    covered += static_cast<std::size_t>(containing);
  }
  EXPECT_EQ(covered, flagged);
  int count = 0;
  for (const SaturationEpisode& e : episodes) {
    if (e.actuator != actuator) continue;
    ++count;
    double peak = 0.0;
    for (std::size_t k = 0; k < t_s.size(); ++k) {
      if (t_s[k] >= e.start_s && t_s[k] <= e.end_s) peak = std::max(peak, std::abs(command_N[k]));
    }
    EXPECT_DOUBLE_EQ(e.peak_command_N, peak);
    EXPECT_GT(e.peak_command_N, limit_N);
  }
  EXPECT_GT(count, 1) << actuator << ": the case is meant to saturate in several episodes";
}

// The paper's case with a 2.5 kN limit: back-ppf asks for more at the start and at the fault.
TEST(SaturationEpisodes, HalfCarEpisodesAreTheSamplesFlags) {
  Scenario s = BuiltinScenario("paper");
  s.controller.kind = ControllerKind::kBacksteppingPpf;
  s.actuators.max_force_N = 2500.0;
  CaseOptions keep;
  keep.keep_trajectory = true;
  const CaseRun run = RunCase(s, keep);
  ASSERT_TRUE(run.report.saturation_episodes.has_value());
  const std::vector<SaturationEpisode>& episodes = *run.report.saturation_episodes;
  EXPECT_TRUE(std::is_sorted(episodes.begin(), episodes.end(),
                             [](const SaturationEpisode& a, const SaturationEpisode& b) {
                               return a.start_s < b.start_s;
                             }));
  std::vector<double> t;
  std::vector<bool> front;
  std::vector<bool> rear;
  std::vector<double> front_N;
  std::vector<double> rear_N;
  for (const Sample& x : run.trajectory.samples) {
    t.push_back(x.t_s);
    front.push_back(x.saturated_front);
    rear.push_back(x.saturated_rear);
    front_N.push_back(x.wheel_commands.front_N);
    rear_N.push_back(x.wheel_commands.rear_N);
  }
  ExpectEpisodesMatchTheSamples(t, front, front_N, episodes, "front", 2500.0);
  ExpectEpisodesMatchTheSamples(t, rear, rear_N, episodes, "rear", 2500.0);

  // summary.json lists them and marks each exit by the rule
  const nlohmann::json json = nlohmann::json::parse(RunSummaryJson(run.report));
  ASSERT_EQ(json.at("saturation_episodes").size(), episodes.size());
  for (std::size_t i = 0; i < episodes.size(); ++i) {
    const nlohmann::json& e = json["saturation_episodes"][i];
    EXPECT_EQ(e.at("actuator"), episodes[i].actuator);
    EXPECT_EQ(e.at("start_s").get<double>(), episodes[i].start_s);
    EXPECT_EQ(e.at("peak_command_N").get<double>(), episodes[i].peak_command_N);
  }
  const std::vector<EnvelopeEpisode>& exits = run.report.envelope_exits;
  ASSERT_FALSE(exits.empty()) << "the case is meant to leave the envelope while saturated";
  ASSERT_EQ(json.at("envelope_exits").size(), exits.size());
  std::size_t during = 0;
  for (std::size_t i = 0; i < exits.size(); ++i) {
    const bool expected = DuringSaturation(exits[i], episodes);
    EXPECT_EQ(json["envelope_exits"][i].at("during_saturation").get<bool>(), expected) << i;
    during += expected ? 1 : 0;
  }
  EXPECT_GT(during, 0u) << "no exit begins in an episode: the flag is not exercised";
}

// Without a force limit there is nothing to saturate: the report and its JSON are as before
// (the paper's summary does not change).
TEST(SaturationEpisodes, NoLimitNoEpisodesAndNoKey) {
  Scenario s = BuiltinScenario("paper");
  s.simulation.duration_s = 1.0;
  s.metric_windows = {TimeWindow{"all", 0.0, 1.0}};
  const CaseRun run = RunCase(s, {});
  EXPECT_FALSE(run.report.saturation_episodes.has_value());
  const std::string json = RunSummaryJson(run.report);
  EXPECT_EQ(json.find("saturation_episodes"), std::string::npos);
  EXPECT_EQ(json.find("during_saturation"), std::string::npos);
}

/// The kept columns' values by name.
std::vector<double> ColumnOf(const CaseRun& run, const std::string& name) {
  return run.model_trajectory.Column(name);
}

// The quarter and the full car: the episodes per actuator against the force asked, the rule of
// the actuation (|F_cmd| > limit), and together against the samples' one saturation flag.
TEST(SaturationEpisodes, QuarterAndFullCarEpisodesArePerActuator) {
  const double limit_N = 1200.0;
  for (const char* model : {"quarter", "full"}) {
    SCOPED_TRACE(model);
    Scenario s =
        LoadScenarioFile(std::string(SUSPSIM_SOURCE_DIR) + "/scenarios/" + model + "/paper.toml");
    s.controller.kind = ControllerKind::kBacksteppingPpf;
    s.actuators.max_force_N = limit_N;
    CaseOptions keep;
    keep.keep_trajectory = true;
    const CaseRun run = RunCase(s, keep);
    ASSERT_TRUE(run.report.saturation_episodes.has_value());
    const std::vector<SaturationEpisode>& episodes = *run.report.saturation_episodes;
    const std::vector<double> t = ColumnOf(run, "t_s");
    const std::vector<double> any = ColumnOf(run, "saturated");
    std::vector<bool> any_actuator(t.size(), false);
    const bool full = std::string(model) == "full";
    const std::vector<std::string> actuators =
        full ? std::vector<std::string>{"fl", "fr", "rl", "rr"}
             : std::vector<std::string>{"actuator"};
    for (const std::string& a : actuators) {
      const std::vector<double> command = ColumnOf(run, full ? "F_cmd_" + a + "_N" : "F_cmd_N");
      std::vector<bool> saturated;
      for (std::size_t k = 0; k < t.size(); ++k) {
        saturated.push_back(std::abs(command[k]) > limit_N);
        if (saturated.back()) any_actuator[k] = true;
      }
      ExpectEpisodesMatchTheSamples(t, saturated, command, episodes, a, limit_N);
    }
    for (std::size_t k = 0; k < t.size(); ++k) {
      ASSERT_EQ(any[k] != 0.0, any_actuator[k]) << "t = " << t[k];
    }
  }
}

}  // namespace
}  // namespace suspsim
