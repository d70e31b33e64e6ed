// The smooth saturation of eta (PerformanceEnvelope::eta_knee_fraction) in closed loop: two
// cases of the paper's robustness study (studies/paper-robustness.toml) in which the clamp's
// discontinuous eta_dot stops the integrator with a step-size collapse, and which run to the end
// with the saturation (docs/errata.md, disagreement 9).
#include <string>

#include <gtest/gtest.h>

#include "suspsim/io/builtin_scenarios.h"
#include "suspsim/io/run_case.h"

namespace suspsim {
namespace {

struct Draw {
  ControllerKind kind;
  double sprung_mass_kg, spring_front, spring_rear, damper_front, damper_rear;
  double effectiveness, heave_bias_N;
  double collapse_s;  ///< where the clamp's run stops
};

Scenario ScenarioOf(const Draw& d, double knee) {
  Scenario s = BuiltinScenario("paper");
  s.controller.kind = d.kind;
  s.truth.sprung_mass_kg = d.sprung_mass_kg;
  s.truth.spring_front_N_per_m = d.spring_front;
  s.truth.spring_rear_N_per_m = d.spring_rear;
  s.truth.damper_front_Ns_per_m = d.damper_front;
  s.truth.damper_rear_Ns_per_m = d.damper_rear;
  s.faults.heave[0].effectiveness = d.effectiveness;
  s.faults.pitch[0].effectiveness = d.effectiveness;
  s.faults.heave[0].bias = d.heave_bias_N;
  s.controller.afppf.heave.eta_knee_fraction = knee;
  s.controller.afppf.pitch.eta_knee_fraction = knee;
  return s;
}

class SmoothSaturation : public ::testing::TestWithParam<Draw> {};

TEST_P(SmoothSaturation, RunsToTheEndWhereTheClampCollapses) {
  const Draw& d = GetParam();
  const CaseRun clamp = RunCase(ScenarioOf(d, 0.0));
  EXPECT_EQ(clamp.status.reason, Termination::kStepSizeCollapse) << clamp.status.message;
  EXPECT_NEAR(clamp.status.t_s, d.collapse_s, 1e-3);
  const CaseRun smooth = RunCase(ScenarioOf(d, 0.9));
  EXPECT_TRUE(smooth.status.ok()) << smooth.status.message;
}

// draws 3 and 4 of the study's seed (values as runs.csv gives them)
INSTANTIATE_TEST_SUITE_P(
    PaperRobustnessDraws, SmoothSaturation,
    ::testing::Values(Draw{ControllerKind::kAfppf, 1338.1128128148534, 15691.570869554509,
                           14365.739540366529, 1424.911140101169, 1723.330845715661,
                           0.34986719626635243, 563.1786494709139, 5.6145},
                      Draw{ControllerKind::kAfppfPrinted, 1231.6280458215488, 12266.925364331099,
                           17728.582693877055, 1333.295503213271, 1432.5799462513946,
                           0.6538368962336316, 109.51387954327629, 8.1785}));

}  // namespace
}  // namespace suspsim
