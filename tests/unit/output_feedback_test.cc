// Output feedback in the closed loop: the production sensors and the Kalman filter as the
// loop's sensor and estimator blocks (half_car_blocks.h), on an ISO 8608 class C road at 20 m/s
// (the road the filter assumes) with the true car equal to the nominal one and ideal actuators.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "suspsim/io/output.h"
#include "suspsim/io/run_case.h"
#include "suspsim/io/scenario_io.h"

namespace suspsim {
namespace {

Scenario EstimatedIsoRoad(ControllerKind kind) {
  Scenario s =
      LoadScenarioFile(std::string(SUSPSIM_SOURCE_DIR) + "/scenarios/iso8608_c_72kmh.toml");
  s.truth = s.nominal;
  s.controller.kind = kind;
  s.simulation.duration_s = 8.0;
  s.simulation.control_period_s = 1e-3;
  s.sensors.feedback = Feedback::kEstimated;
  s.sensors.vehicle.wheel_accelerometers = true;
  return s;
}

struct ErrorRatios {
  HalfCarState rms_error{};
  HalfCarState ratio{};  // RMS error / RMS of the true state
  double deflection_front_ratio{};
};

ErrorRatios Measure(const Scenario& s) {
  CaseOptions options;
  options.keep_trajectory = true;
  const CaseRun run = RunCase(s, options);
  EXPECT_TRUE(run.status.ok()) << run.status.message;
  ErrorRatios r;
  HalfCarState sum_e{}, sum_x{};
  double sum_defl = 0.0, sum_defl_e = 0.0;
  const double c = s.nominal.cg_to_front_axle_m;
  for (const Sample& x : run.trajectory.samples) {
    for (std::size_t i = 0; i < kNumHalfCarStates; ++i) {
      sum_e[i] += (x.given[i] - x.x[i]) * (x.given[i] - x.x[i]);
      sum_x[i] += x.x[i] * x.x[i];
    }
    const double estimated_defl = x.given[kZs] - c * x.given[kPitch] - x.given[kZuf];
    sum_defl += x.out.suspension.deflection_front_m * x.out.suspension.deflection_front_m;
    sum_defl_e += (estimated_defl - x.out.suspension.deflection_front_m) *
                  (estimated_defl - x.out.suspension.deflection_front_m);
  }
  const auto n = static_cast<double>(run.trajectory.samples.size());
  for (std::size_t i = 0; i < kNumHalfCarStates; ++i) {
    r.rms_error[i] = std::sqrt(sum_e[i] / n);
    r.ratio[i] = std::sqrt(sum_e[i] / sum_x[i]);
  }
  r.deflection_front_ratio = std::sqrt(sum_defl_e / sum_defl);
  // the summary's estimation error is the same number
  EXPECT_TRUE(run.report.estimation.has_value());
  if (run.report.estimation) {
    EXPECT_NEAR(run.report.estimation->rms[kZufDot], r.rms_error[kZufDot],
                1e-12 + 1e-9 * r.rms_error[kZufDot]);
  }
  return r;
}

// With the true car equal to the model and ideal actuators the estimation error does not
// depend on the control (the separation property of a linear filter that knows its input):
// two very different laws see the same error. The true kinematics (sin psi in the deflections,
// the pitch rate's centripetal term in the accelerometers) break the linearity by an error
// quadratic in the motion: measured outside the loop, 1e-5 relative at 200 N of command and
// 7e-2 at 2000 N; these two laws, with forces of some kN, differ by up to 1.3 %.
TEST(OutputFeedback, EstimationErrorIsIndependentOfTheController) {
  const ErrorRatios a = Measure(EstimatedIsoRoad(ControllerKind::kBackstepping));
  const ErrorRatios b = Measure(EstimatedIsoRoad(ControllerKind::kBacksteppingPpf));
  for (std::size_t i = 0; i < kNumHalfCarStates; ++i) {
    EXPECT_NEAR(a.rms_error[i], b.rms_error[i], 0.02 * a.rms_error[i]) << kStateKeys[i];
  }
}

// What the sensors let the filter know: the deflections (measured) to about 1 %, the wheels'
// velocities (their accelerometers) to a few percent, the body's velocities to about 10 %;
// but not the absolute heave and pitch, which no sensor sees: their error is as large as the
// motion itself (docs/estimation.md).
TEST(OutputFeedback, DeflectionsAndVelocitiesAreKnownButNotTheAbsoluteHeave) {
  const ErrorRatios r = Measure(EstimatedIsoRoad(ControllerKind::kBackstepping));
  EXPECT_LT(r.deflection_front_ratio, 0.02);
  EXPECT_LT(r.ratio[kZufDot], 0.05);
  EXPECT_LT(r.ratio[kZurDot], 0.05);
  EXPECT_LT(r.ratio[kZsDot], 0.15);
  EXPECT_LT(r.ratio[kPitchDot], 0.15);
  EXPECT_GT(r.ratio[kZs], 0.5);
  EXPECT_GT(r.ratio[kPitch], 0.5);
}

TEST(OutputFeedback, TheTrajectoryCsvHasTheEstimateColumns) {
  Scenario s = EstimatedIsoRoad(ControllerKind::kBackstepping);
  s.simulation.duration_s = 0.01;
  const ExtraColumns extra = ExtraColumnsOf(s);
  EXPECT_TRUE(extra.estimate);
  CaseOptions options;
  options.keep_trajectory = true;
  const CaseRun run = RunCase(s, options);
  const std::string csv = TrajectoryCsv(run.trajectory, s.heave_envelope, s.pitch_envelope, extra);
  const std::string header = csv.substr(0, csv.find('\n'));
  for (std::string_view key : kEstimateKeys) {
    EXPECT_NE(header.find(std::string(key)), std::string::npos) << key;
  }
  // state feedback: no such column
  s.sensors.feedback = Feedback::kState;
  EXPECT_FALSE(ExtraColumnsOf(s).estimate);
}

}  // namespace
}  // namespace suspsim
