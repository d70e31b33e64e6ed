// The deployment chain (docs/deployment.md): the scenario files of scenarios/deployment/ are the
// chain DeployedVariant builds, every controller runs every one of them to the end or to a named
// stop, and no force beyond the actuators' limit ever reaches the plant.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "suspsim/io/builtin_scenarios.h"
#include "suspsim/io/run_case.h"
#include "suspsim/io/scenario_io.h"
#include "suspsim/scenario/field_list.h"

namespace suspsim {
namespace {

const std::string kScenarios = std::string(SUSPSIM_SOURCE_DIR) + "/scenarios/";

// What the file's values are, apart from the words and the provenance tags.
Scenario Values(Scenario s) {
  s.name.clear();
  s.description.clear();
  s.provenance.clear();
  return s;
}

TEST(DeploymentScenarios, FilesAreTheDeploymentChainOfTheirIdealScenarios) {
  EXPECT_EQ(Values(LoadScenarioFile(kScenarios + "deployment/paper.toml")),
            Values(DeployedVariant(BuiltinScenario("paper"))));
  EXPECT_EQ(Values(LoadScenarioFile(kScenarios + "deployment/bump.toml")),
            Values(DeployedVariant(LoadScenarioFile(kScenarios + "bump.toml"))));
  Scenario iso = DeployedVariant(LoadScenarioFile(kScenarios + "iso8608_c_72kmh.toml"));
  iso.faults.front = {FaultWindow{5.0, 10.0, 0.5, 200.0}};
  EXPECT_EQ(Values(LoadScenarioFile(kScenarios + "deployment/iso8608_c_72kmh_front_fault.toml")),
            Values(iso));
}

TEST(DeploymentScenarios, TheChainIsOnAndThePaperIsUntouched) {
  const Scenario paper = BuiltinScenario("paper");
  const Scenario deployed = DeployedVariant(paper);
  EXPECT_EQ(paper.sensors.feedback, Feedback::kState);
  EXPECT_EQ(paper.simulation.control_period_s, 0.0);
  EXPECT_EQ(deployed.sensors.feedback, Feedback::kEstimated);
  EXPECT_EQ(deployed.simulation.control_period_s, 1e-3);
  EXPECT_EQ(deployed.simulation.computation_delay_periods, 1u);
  EXPECT_EQ(deployed.physics.tire, TireContact::kUnilateral);
  EXPECT_EQ(deployed.physics.end_stops, EndStops::kProgressive);
  EXPECT_EQ(deployed.actuators.max_force_N, 6000.0);
  EXPECT_EQ(deployed.provenance.at("actuators.max_force_N"), "assumed");
}

// 6 controllers x 3 scenarios; the longest runs are 15 s of simulated time.
TEST(DeploymentScenarios, EveryControllerEndsOrStopsByNameAndNoForceBeyondTheLimitActs) {
  int runs = 0;
  for (const char* file : {"deployment/paper.toml", "deployment/bump.toml",
                           "deployment/iso8608_c_72kmh_front_fault.toml"}) {
    const Scenario base = LoadScenarioFile(kScenarios + file);
    const double limit = base.actuators.max_force_N;
    ASSERT_GT(limit, 0.0);
    for (const auto& kind : kControllerKindNames) {
      Scenario s = base;
      s.controller.kind = kind.value;
      // the example plugin: the skyhook law from a shared library
      if (kind.value == ControllerKind::kPlugin) s.controller.plugin.path = SUSPSIM_SKYHOOK_PLUGIN;
      CaseOptions options;
      options.keep_trajectory = true;
      const CaseRun run = RunCase(s, options);
      ++runs;
      const SimulationStatus& status = run.status;
      SCOPED_TRACE(std::string(file) + " " + std::string(kind.name) + ": " + status.message);
      // the end, or a stop the loop detected, with its time and cause (a wall-time budget is
      // not set here, so it cannot be the reason)
      EXPECT_NE(status.reason, Termination::kWallTimeBudget);
      if (status.ok()) {
        EXPECT_NEAR(status.t_s, s.simulation.duration_s, 1e-9);
      } else {
        EXPECT_FALSE(status.message.empty());
        EXPECT_GT(status.t_s, 0.0);
      }
      ASSERT_FALSE(run.trajectory.samples.empty());
      double peak = 0.0;
      for (const Sample& x : run.trajectory.samples) {
        peak = std::max({peak, std::abs(x.wheels.front_N), std::abs(x.wheels.rear_N)});
      }
      // a first-order lag fed a saturated command stays within the limit (the physical fault
      // of the ISO case, 0.5 F + 200 N, acts after the actuator and stays within it too)
      EXPECT_LE(peak, limit * (1.0 + 1e-12));
    }
  }
  EXPECT_EQ(runs, static_cast<int>(3 * kControllerKindNames.size()));
}

}  // namespace
}  // namespace suspsim
