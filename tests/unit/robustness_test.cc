// Numerical robustness: extreme but valid parameters either run to the end or stop with a
// clear status (kNonFinite, kStepSizeCollapse, kWallTimeBudget) and the time it happened;
// none may hang, throw or return garbage marked as success. Every run carries a wall-clock
// budget, so a regression shows up as a failed status check here, not as a ctest timeout.
// Each test takes well under a second in the release build (see docs/reliability.md).
#include <chrono>
#include <cmath>
#include <iostream>
#include <string>
#include <utility>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "suspsim/io/builtin_scenarios.h"
#include "suspsim/scenario/scenario.h"
#include "suspsim/simulation/simulator.h"

namespace suspsim {
namespace {

using ::testing::AnyOf;
using ::testing::HasSubstr;
using ::testing::MatchesRegex;

// Generous for ASan (about 10x slower than release); the budget, not the horizon, bounds a run.
constexpr double kBudget_s = 3.0;

struct TimedResult {
  SimulationResult result;
  double wall_s;
};

TimedResult RunTimed(const Plant& plant, const SimulationConfig& config,
                     ControllerKind kind = ControllerKind::kPassive) {
  ControllerConfig controller = BuiltinScenario("paper").controller;
  controller.kind = kind;
  const auto start = std::chrono::steady_clock::now();
  SimulationResult r =
      Simulate(plant, MakeController(controller, plant.truth), config, HalfCarState{});
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return {std::move(r), wall_s};
}

Plant PaperPlant() { return BuildPlant(BuiltinScenario("paper")); }

SimulationConfig Config(double duration_s) {
  SimulationConfig config;
  config.duration_s = duration_s;
  config.wall_time_budget_s = kBudget_s;
  return config;
}

// The contract every run must keep, whatever its outcome.
void ExpectCleanOutcome(const TimedResult& r, const SimulationConfig& config) {
  const SimulationStatus& s = r.result.status;
  std::cout << "[          ] " << TerminationName(s.reason) << " at t = " << s.t_s << " s, "
            << s.steps << " steps, " << r.wall_s << " s wall: " << s.message << "\n";
  EXPECT_FALSE(s.message.empty());
  EXPECT_GE(s.t_s, 0.0);
  EXPECT_LE(s.t_s, config.duration_s * (1.0 + 1e-12));
  EXPECT_LT(r.wall_s, kBudget_s + 2.0) << "the budget did not bound the run";
  if (s.ok()) {
    EXPECT_DOUBLE_EQ(s.t_s, config.duration_s);
  } else {
    // A stop names the time it happened (all messages end "at t = ... s").
    EXPECT_THAT(s.message, HasSubstr("t = ")) << s.message;
  }
  for (const Sample& x : r.result.trajectory.samples) {
    for (double v : x.x) ASSERT_TRUE(std::isfinite(v)) << "t = " << x.t_s << ": " << s.message;
  }
  ASSERT_FALSE(r.result.trajectory.samples.empty());
  EXPECT_LE(r.result.trajectory.samples.back().t_s, s.t_s + 1e-12);
}

TEST(RobustnessTest, VeryStiffTiresRunOrStopCleanly) {
  // 1e9 N/m tires: wheel-hop at sqrt(1e9 / 100) = 3.2e3 rad/s, stiff for an explicit method.
  Plant plant = PaperPlant();
  plant.truth.tire_stiffness_front_N_per_m = 1e9;
  plant.truth.tire_stiffness_rear_N_per_m = 1e9;
  const SimulationConfig config = Config(1.0);
  const TimedResult r = RunTimed(plant, config, ControllerKind::kBacksteppingPpf);
  ExpectCleanOutcome(r, config);
}

TEST(RobustnessTest, TinyMassesRunOrStopCleanly) {
  Plant plant = PaperPlant();
  plant.truth.sprung_mass_kg = 1e-3;
  plant.truth.pitch_inertia_kg_m2 = 1e-3;
  plant.truth.unsprung_mass_front_kg = 1e-4;
  plant.truth.unsprung_mass_rear_kg = 1e-4;
  const SimulationConfig config = Config(0.01);  // ~1e-7 s steps: 1e5 of them
  const TimedResult r = RunTimed(plant, config);
  ExpectCleanOutcome(r, config);
}

TEST(RobustnessTest, HugeRoadAmplitudeRunsOrStopsCleanly) {
  // A 1000 km sine: the linear plant follows it; values are large but finite.
  Plant plant = PaperPlant();
  plant.road = SineRoad{1e6, 2.0, 3.141592653589793};
  const SimulationConfig config = Config(1.0);
  const TimedResult r = RunTimed(plant, config, ControllerKind::kBackstepping);
  ExpectCleanOutcome(r, config);
}

TEST(RobustnessTest, NearOverflowRoadAmplitudeStopsEarly) {
  // A 1e300 m sine: the road velocity (1.3e301 m/s) is still finite, but no step keeps the
  // error in tolerance. Measured: step_size_collapse at t = 0 (the step shrinks to ~1e-149 s);
  // non_finite would be as good, a "reached_end" with such numbers would not.
  Plant plant = PaperPlant();
  plant.road = SineRoad{1e300, 2.0, 0.0};
  const SimulationConfig config = Config(1.0);
  const TimedResult r = RunTimed(plant, config);
  ExpectCleanOutcome(r, config);
  EXPECT_THAT(r.result.status.reason,
              AnyOf(Termination::kNonFinite, Termination::kStepSizeCollapse))
      << r.result.status.message;
}

TEST(RobustnessTest, ZeroDampingRunsToTheEnd) {
  // No damper, no tire damping: an undamped linear oscillator stays bounded and finite.
  Plant plant = PaperPlant();
  plant.truth.damper_front_Ns_per_m = 0.0;
  plant.truth.damper_rear_Ns_per_m = 0.0;
  plant.truth.tire_damping_front_Ns_per_m = 0.0;
  plant.truth.tire_damping_rear_Ns_per_m = 0.0;
  // The undamped rear travels 0.6 m, twice the stroke: a numerics test, so no validity limit.
  plant.physics.validity_deflection_factor = 0.0;
  const SimulationConfig config = Config(3.0);
  const TimedResult r = RunTimed(plant, config);
  ExpectCleanOutcome(r, config);
  EXPECT_TRUE(r.result.status.ok()) << r.result.status.message;
}

TEST(RobustnessTest, StepSizeCollapseIsReportedWithItsTime) {
  // Tiny masses need steps far below 1e-5 s; a floor of 1e-5 s makes that a collapse.
  Plant plant = PaperPlant();
  plant.truth.unsprung_mass_front_kg = 1e-4;
  plant.truth.unsprung_mass_rear_kg = 1e-4;
  SimulationConfig config = Config(1.0);
  config.min_step_s = 1e-5;
  const TimedResult r = RunTimed(plant, config);
  ExpectCleanOutcome(r, config);
  EXPECT_EQ(r.result.status.reason, Termination::kStepSizeCollapse) << r.result.status.message;
  EXPECT_EQ(TerminationName(r.result.status.reason), "step_size_collapse");
  EXPECT_THAT(r.result.status.message,
              MatchesRegex(".*step size .* below min_step_s .* at t = [-+0-9.e]+ s.*"));
}

TEST(RobustnessTest, WallTimeBudgetStopsALongRun) {
  // A horizon of 11.6 days (logged every 10 s, to keep the trajectory small) cannot finish in
  // 0.3 s: the budget stops it, reports when, and keeps the partial trajectory.
  const Plant plant = PaperPlant();
  SimulationConfig config;
  config.duration_s = 1e6;
  config.log_period_s = 10.0;
  config.wall_time_budget_s = 0.3;
  const TimedResult r = RunTimed(plant, config, ControllerKind::kAfppf);
  const SimulationStatus& s = r.result.status;
  EXPECT_EQ(s.reason, Termination::kWallTimeBudget) << s.message;
  EXPECT_THAT(s.message, MatchesRegex("wall-clock budget of 0.3 s exhausted at t = [-+0-9.e]+ s"));
  EXPECT_GT(s.t_s, 0.0);
  EXPECT_LT(s.t_s, config.duration_s);
  EXPECT_LT(r.wall_s, 2.0);
  EXPECT_FALSE(r.result.trajectory.samples.empty());
}

TEST(RobustnessTest, RungeKutta4WithBudgetStopsALongRun) {
  const Plant plant = PaperPlant();
  SimulationConfig config;
  config.integrator = IntegratorKind::kRungeKutta4;
  config.duration_s = 1e6;
  config.log_period_s = 10.0;
  config.wall_time_budget_s = 0.3;
  const TimedResult r = RunTimed(plant, config);
  EXPECT_EQ(r.result.status.reason, Termination::kWallTimeBudget) << r.result.status.message;
  EXPECT_LT(r.wall_s, 2.0);
}

}  // namespace
}  // namespace suspsim
