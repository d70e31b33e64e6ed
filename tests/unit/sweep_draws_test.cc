// Tests of the values of a study's runs (sweep/draws.h): counter-based draws depend only on
// (seed, run index), not on the order they are computed in or on the other variables; the
// distributions stay in their bounds; grids enumerate their points; and the engine gives the
// same rows with 1 and 2 threads.
#include "suspsim/sweep/draws.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "suspsim/sweep/engine.h"
#include "suspsim/sweep/runs_csv.h"
#include "suspsim/sweep/study.h"

namespace suspsim::sweep {
namespace {

using ::testing::HasSubstr;

double Num(const ScenarioValue& v) { return std::get<double>(v); }

constexpr std::string_view kStudy = R"(
name = "t"
scenario = "paper"
draws = 50
seed = 11
[[vary]]
key = "plant.truth.sprung_mass_kg"
uniform = { min = 1200.0, max = 1600.0 }
[[vary]]
key = "plant.truth.spring_front_N_per_m"
apply = "scale"
truncated_normal = { mean = 1.0, std = 0.1, min = 0.8, max = 1.2 }
[[vary]]
key = "road.amplitude_m"
values = [0.1, 0.2, 0.3]
[[vary]]
key = "faults.heave[0].bias"
normal = { mean = 300.0, std = 50.0 }
[[vary]]
key = "sensors.seed"
uniform_integer = { min = 1, max = 6 }
)";

TEST(SweepDraws, CounterStreamIsReproducibleAndKeyed) {
  CounterStream a(1, 2, "x"), b(1, 2, "x"), c(1, 3, "x"), d(2, 2, "x"), e(1, 2, "y");
  const std::uint64_t first = a.Next();
  EXPECT_EQ(first, b.Next());
  EXPECT_NE(first, c.Next());
  EXPECT_NE(first, d.Next());
  EXPECT_NE(first, e.Next());
  EXPECT_NE(a.Next(), first);  // a stream, not a constant
}

TEST(SweepDraws, UniformAndNormalHaveTheirMoments) {
  CounterStream s(5, 0, "moments");
  constexpr int kN = 200000;
  double sum_u = 0.0, sum_n = 0.0, sum_n2 = 0.0;
  for (int i = 0; i < kN; ++i) {
    const double u = s.Uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum_u += u;
    const double z = s.StandardNormal();
    sum_n += z;
    sum_n2 += z * z;
  }
  EXPECT_NEAR(sum_u / kN, 0.5, 0.005);
  EXPECT_NEAR(sum_n / kN, 0.0, 0.01);
  EXPECT_NEAR(sum_n2 / kN, 1.0, 0.01);
}

TEST(SweepDraws, UniformIntegerCoversItsRangeOnly) {
  CounterStream s(9, 0, "int");
  std::map<long long, int> counts;
  for (int i = 0; i < 6000; ++i) ++counts[s.UniformInteger(-2, 3)];
  ASSERT_EQ(counts.size(), 6u);
  EXPECT_EQ(counts.begin()->first, -2);
  EXPECT_EQ(counts.rbegin()->first, 3);
  for (const auto& [value, n] : counts) EXPECT_NEAR(n, 1000, 150) << value;
}

TEST(SweepDraws, RunValuesDependOnlyOnSeedAndIndex) {
  const Study study = LoadStudyString(kStudy, "t.toml");
  ASSERT_EQ(study.GridSize(), 3);
  ASSERT_EQ(study.NumRuns(), 150);
  std::vector<RunPoint> forward, backward(static_cast<std::size_t>(study.NumRuns()));
  for (long i = 0; i < study.NumRuns(); ++i) forward.push_back(DrawRun(study, i));
  for (long i = study.NumRuns() - 1; i >= 0; --i) {
    backward[static_cast<std::size_t>(i)] = DrawRun(study, i);
  }
  for (long i = 0; i < study.NumRuns(); ++i) {
    const auto& f = forward[static_cast<std::size_t>(i)];
    const auto& b = backward[static_cast<std::size_t>(i)];
    EXPECT_EQ(f.values, b.values) << i;
    EXPECT_EQ(f.draw, i / 3);
    EXPECT_EQ(f.grid_point, i % 3);
  }
  // A different seed gives different values.
  Study other = study;
  other.seed = 12;
  EXPECT_NE(DrawRun(other, 4).values[0], forward[4].values[0]);
}

TEST(SweepDraws, ValuesStayInTheirBoundsAndGridsEnumerate) {
  const Study study = LoadStudyString(kStudy, "t.toml");
  std::set<double> masses, amplitudes, seeds;
  for (long i = 0; i < study.NumRuns(); ++i) {
    const RunPoint p = DrawRun(study, i);
    ASSERT_EQ(p.values.size(), 5u);
    EXPECT_EQ(p.values[0].first, "plant.truth.sprung_mass_kg");
    const double mass = Num(p.values[0].second);
    EXPECT_GE(mass, 1200.0);
    EXPECT_LT(mass, 1600.0);
    masses.insert(mass);
    const double spring = Num(p.values[1].second);  // 16500 N/m x [0.8, 1.2]
    EXPECT_GE(spring, 0.8 * 16500.0 - 1e-9);
    EXPECT_LE(spring, 1.2 * 16500.0 + 1e-9);
    amplitudes.insert(Num(p.values[2].second));
    EXPECT_DOUBLE_EQ(Num(p.values[2].second), 0.1 * static_cast<double>(1 + i % 3));
    const double seed = Num(p.values[4].second);
    EXPECT_EQ(seed, std::floor(seed));
    seeds.insert(seed);
  }
  EXPECT_EQ(amplitudes.size(), 3u);
  EXPECT_EQ(seeds.size(), 6u);
  // Common random numbers: the grid points of one draw share the random values.
  EXPECT_EQ(masses.size(), 50u);
  EXPECT_EQ(DrawRun(study, 3).values[0], DrawRun(study, 5).values[0]);
}

TEST(SweepDraws, OtherVariablesAndTheNumberOfDrawsDoNotChangeAVariable) {
  const Study full = LoadStudyString(kStudy, "t.toml");
  Study fewer = full;
  SetDraws(fewer, 10);  // a prefix of the full study
  for (long i = 0; i < fewer.NumRuns(); ++i) {
    EXPECT_EQ(DrawRun(fewer, i).values, DrawRun(full, i).values);
  }
  Study without = full;
  without.variables.erase(without.variables.begin() + 1);  // drop the spring tolerance
  for (long i = 0; i < 30; ++i) {
    EXPECT_EQ(DrawRun(without, i).values[0], DrawRun(full, i).values[0]);
    EXPECT_EQ(DrawRun(without, i).values[2], DrawRun(full, i).values[3]);
  }
}

TEST(SweepDraws, ScenarioOfARunHasItsValues) {
  const Study study = LoadStudyString(kStudy, "t.toml");
  const RunPoint p = DrawRun(study, 7);
  const Scenario s = BuildRunScenario(study, p);
  for (const auto& [key, value] : p.values) EXPECT_EQ(GetScenarioValue(s, key), value) << key;
  EXPECT_THROW((void)DrawRun(study, study.NumRuns()), std::out_of_range);
}

TEST(SweepDraws, ABadDrawIsARowWithItsCauseNotAnException) {
  // A normal can draw a negative mass: that run is "invalid" with the key named.
  const Study study = LoadStudyString(R"(
name = "bad draws"
scenario = "paper"
controllers = ["passive"]
draws = 40
[set]
"simulation.duration_s" = 0.01
"metrics.windows[0].end_s" = 0.01
"metrics.windows[1].start_s" = 0.0
"metrics.windows[1].end_s" = 0.01
"metrics.windows[2].start_s" = 0.0
"metrics.windows[2].end_s" = 0.01
"metrics.windows[3].start_s" = 0.0
"metrics.windows[3].end_s" = 0.01
[[vary]]
key = "plant.truth.sprung_mass_kg"
normal = { mean = 100.0, std = 200.0 }
)",
                                      "bad.toml");
  int invalid = 0, ok = 0;
  for (long i = 0; i < study.NumRuns(); ++i) {
    const RunResult r = ExecuteRun(study, i);
    ASSERT_EQ(r.cases.size(), 1u);
    const double mass = Num(r.point.values[0].second);
    if (mass > 0.0) {
      EXPECT_EQ(r.cases[0].status, "reached_end") << r.cases[0].cause;
      ++ok;
    } else {
      EXPECT_EQ(r.cases[0].status, kStatusInvalid);
      EXPECT_THAT(r.cases[0].cause, HasSubstr("plant.truth.sprung_mass_kg"));
      EXPECT_FALSE(r.cases[0].has_report);
      ++invalid;
    }
  }
  EXPECT_GT(invalid, 0);
  EXPECT_GT(ok, 0);
}

TEST(SweepEngine, OneAndTwoThreadsGiveTheSameRows) {
  const Study study = LoadStudyString(R"(
name = "threads"
scenario = "paper"
controllers = ["passive", "backstepping"]
faults = ["on", "off"]
draws = 6
seed = 3
[set]
"simulation.duration_s" = 0.2
"faults.heave[0].start_s" = 0.05
"faults.heave[0].end_s" = 0.15
"faults.pitch[0].start_s" = 0.05
"faults.pitch[0].end_s" = 0.15
"metrics.windows[0].end_s" = 0.2
"metrics.windows[1].start_s" = 0.0
"metrics.windows[1].end_s" = 0.2
"metrics.windows[2].start_s" = 0.0
"metrics.windows[2].end_s" = 0.1
"metrics.windows[3].start_s" = 0.1
"metrics.windows[3].end_s" = 0.2
[[vary]]
key = "road.frequency_Hz"
values = [1.0, 3.0]
[[vary]]
key = "plant.truth.sprung_mass_kg"
uniform = { min = 1200.0, max = 1600.0 }
)",
                                      "threads.toml");
  std::vector<long> runs;
  for (long i = 0; i < study.NumRuns(); ++i) runs.push_back(i);
  auto collect = [&](int threads) {
    std::string text = RunsCsvHeader(study);
    const long n = RunSweep(study, runs, threads, [&](RunResult&& r) {
      text += RunsCsvRows(study, r);
      return true;
    });
    EXPECT_EQ(n, study.NumRuns());
    return SortRunsCsv(text);
  };
  const std::string one = collect(1);
  const std::string two = collect(2);
  EXPECT_EQ(one, two);
  EXPECT_EQ(ParseRunsCsv(one).rows.size(), 12u * 4u);
  // Stopping early reports only the runs before the stop.
  long seen = 0;
  const long n = RunSweep(study, runs, 2, [&](RunResult&&) { return ++seen < 3; });
  EXPECT_EQ(n, 3);
  EXPECT_EQ(seen, 3);
}

}  // namespace
}  // namespace suspsim::sweep
