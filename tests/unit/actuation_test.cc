// Realistic actuation and sensing: actuator lag, saturation, sensor noise and delay, and the
// zero-order hold of sampled-data control.
#include "suspsim/actuation/actuation.h"
#include "suspsim/io/builtin_scenarios.h"

#include <algorithm>
#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "suspsim/scenario/scenario.h"
#include "suspsim/simulation/half_car_blocks.h"

namespace suspsim {
namespace {

using ::testing::HasSubstr;

/// The paper plant driven only by fault biases: mu = 0 on both virtual channels, so the
/// actuators see a pure step of `step_N` in F_v at t = 0.5 s, whatever the controller says.
Scenario StepScenario(double step_N) {
  Scenario s = BuiltinScenario("paper");
  s.road = FlatRoad{};
  s.controller.kind = ControllerKind::kBackstepping;
  s.faults = FaultSchedule{};
  s.faults.heave = {FaultWindow{0.0, 0.5, 0.0, 0.0}, FaultWindow{0.5, 15.0, 0.0, step_N}};
  s.faults.pitch = {FaultWindow{0.0, 15.0, 0.0, 0.0}};
  s.simulation.duration_s = 1.0;
  s.simulation.relative_tolerance = 1e-11;
  return s;
}

/// The front wheel's share of a pure heave step of step_N by eq. (42) (the true geometry).
double FrontShareOfHeaveStep(const Scenario& s, double step_N) {
  const double c = s.truth.cg_to_front_axle_m, d = s.truth.cg_to_rear_axle_m;
  return step_N * d / (c + d);
}

/// Expects every sample's front force to be the lag's step response, 0 before onset_s and
/// final_N (1 - e^(-(t - onset_s)/tau_s)) after, within relative_tolerance of final_N; returns
/// the number of samples checked.
int CheckFrontLagStep(const SimulationResult& r, double final_N, double onset_s, double tau_s,
                      double relative_tolerance) {
  int checked = 0;
  for (const Sample& smp : r.trajectory.samples) {
    const double expected =
        smp.t_s < onset_s ? 0.0 : final_N * (1.0 - std::exp(-(smp.t_s - onset_s) / tau_s));
    EXPECT_NEAR(smp.wheels.front_N, expected, relative_tolerance * final_N) << "t = " << smp.t_s;
    ++checked;
  }
  return checked;
}

TEST(ActuatorLag, StepResponseHasTheTimeConstantOfItsBandwidth) {
  Scenario s = StepScenario(1000.0);
  s.actuators.bandwidth_Hz = 5.0;
  const double tau = 1.0 / (2.0 * kPi * 5.0);
  const SimulationResult r = Simulate(s);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const double front_final = FrontShareOfHeaveStep(s, 1000.0);
  EXPECT_EQ(CheckFrontLagStep(r, front_final, 0.5, tau, 1e-6), 1001);
  // One time constant after the step the force is at 1 - 1/e of its final value.
  const Sample& at_tau =
      r.trajectory.samples[static_cast<std::size_t>(std::lround((0.5 + tau) * 1e3))];
  EXPECT_NEAR(at_tau.wheels.front_N / front_final, 1.0 - std::exp(-(at_tau.t_s - 0.5) / tau), 1e-6);
}

TEST(ActuatorLag, RateLimitBoundsTheSlope) {
  Scenario s = StepScenario(5000.0);
  s.actuators.bandwidth_Hz = 20.0;
  s.actuators.max_rate_N_per_s = 10000.0;
  const SimulationResult r = Simulate(s);
  ASSERT_TRUE(r.status.ok());
  const auto& smp = r.trajectory.samples;
  double worst = 0.0;
  for (std::size_t i = 1; i < smp.size(); ++i) {
    worst = std::max(worst, std::abs(smp[i].wheels.front_N - smp[i - 1].wheels.front_N) / 1e-3);
  }
  EXPECT_LE(worst, 10000.0 * (1.0 + 1e-6));
  EXPECT_GT(worst, 9000.0);  // the limit is reached, not merely respected
}

/// F(tau) of dF/dt = ActuatorForceRate(a, command, F), F(0) = force, by classical RK4 with
/// 2e5 steps over tau (independent of the closed form; the kink where the rate limit lets go
/// costs it second order there, far below the tolerance below).
double IntegratedLag(const ActuatorConfig& a, double command, double force, double tau) {
  const int n = 200000;
  const double h = tau / n;
  double f = force;
  for (int i = 0; i < n; ++i) {
    const double k1 = ActuatorForceRate(a, command, f);
    const double k2 = ActuatorForceRate(a, command, f + 0.5 * h * k1);
    const double k3 = ActuatorForceRate(a, command, f + 0.5 * h * k2);
    const double k4 = ActuatorForceRate(a, command, f + h * k3);
    f += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return f;
}

TEST(HeldLag, IsTheSolutionOfTheLagWithAndWithoutItsRateLimit) {
  struct Case {
    double bandwidth_Hz, max_rate_N_per_s, command_N, force_N;
  };
  const Case cases[] = {
      {30.0, 0.0, 1000.0, 0.0},      // pure exponential
      {30.0, 1e5, 400.0, -100.0},    // within the rate limit from the start
      {30.0, 1e5, 5000.0, -200.0},   // ramps first, then the exponential
      {20.0, 1e4, -3000.0, 2000.0},  // ramps down
      {5.0, 2e3, 6000.0, 6000.0},    // at rest
  };
  int checked = 0;
  for (const Case& c : cases) {
    ActuatorConfig a;
    a.bandwidth_Hz = c.bandwidth_Hz;
    a.max_rate_N_per_s = c.max_rate_N_per_s;
    const HeldLag lag(a, c.command_N, c.force_N);
    EXPECT_EQ(lag.ForceAt(0.0), c.force_N);  // exactly
    for (const double tau : {1e-4, 1e-3, 5e-3, 0.02, 0.1}) {
      EXPECT_NEAR(lag.ForceAt(tau), IntegratedLag(a, c.command_N, c.force_N, tau), 1e-8 * 6000.0)
          << "bandwidth " << c.bandwidth_Hz << " Hz, rate " << c.max_rate_N_per_s << ", tau "
          << tau;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 25);
  // the ramp is at the limit exactly while it lasts: 5200 N to go at 1e5 N/s, free below
  // 1e5 / (2 pi 30) = 530.5 N, so it ramps for (5200 - 530.5) / 1e5 = 46.7 ms
  ActuatorConfig a;
  a.bandwidth_Hz = 30.0;
  a.max_rate_N_per_s = 1e5;
  const HeldLag ramp(a, 5000.0, -200.0);
  EXPECT_NEAR(ramp.ForceAt(0.01), -200.0 + 1e5 * 0.01, 1e-9);
  EXPECT_NEAR(ramp.ForceAt(0.04), -200.0 + 1e5 * 0.04, 1e-9);
}

// In sampled-data control the loop advances the lag by its closed form, so the step response
// is exact to rounding (the continuous-control test above allows 1e-6), also from a fault edge
// between two control instants, where a segment starts with the command still held.
TEST(ActuatorLag, SampledDataStepResponseIsExactFromAnEdgeBetweenInstants) {
  Scenario s = StepScenario(1000.0);
  s.faults.heave = {FaultWindow{0.0, 0.5005, 0.0, 0.0}, FaultWindow{0.5005, 15.0, 0.0, 1000.0}};
  s.actuators.bandwidth_Hz = 5.0;
  s.simulation.control_period_s = 1e-3;
  s.simulation.relative_tolerance = 1e-9;
  const double tau = 1.0 / (2.0 * kPi * 5.0);
  const SimulationResult r = Simulate(s);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(CheckFrontLagStep(r, FrontShareOfHeaveStep(s, 1000.0), 0.5005, tau, 1e-12), 1001);
}

TEST(ActuatorSaturation, NeverExceedsItsLimitAndReportsTheTime) {
  Scenario s = BuiltinScenario("paper");
  s.controller.kind = ControllerKind::kBacksteppingPpf;
  s.actuators.max_force_N = 2500.0;
  const SimulationResult r = Simulate(s);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  bool saturated = false;
  for (const Sample& smp : r.trajectory.samples) {
    // The physical fault schedule is empty, so the delivered force is the saturated command.
    EXPECT_LE(std::abs(smp.wheels.front_N), 2500.0 * (1.0 + 1e-12));
    EXPECT_LE(std::abs(smp.wheels.rear_N), 2500.0 * (1.0 + 1e-12));
    saturated = saturated || smp.saturated_front || smp.saturated_rear;
  }
  EXPECT_TRUE(saturated);
  const WindowMetrics m = ComputeWindowMetrics(r.trajectory, {"all", 0.0, 15.0});
  EXPECT_GT(m.saturation_time_front_s + m.saturation_time_rear_s, 0.1);
}

TEST(ActuatorServo, StepResponseIsTheSecondOrderOne) {
  // F'' = w^2 (u - F) - 2 zeta w F' from rest, u a step of U at t0:
  // F = U [1 - exp(-zeta w tau) (cos(w_d tau) + zeta / sqrt(1 - zeta^2) sin(w_d tau))].
  Scenario s = StepScenario(1000.0);
  s.actuators.natural_frequency_Hz = 8.0;
  s.actuators.damping_ratio = 0.4;
  const double w = 2.0 * kPi * 8.0;
  const double zeta = 0.4;
  const double wd = w * std::sqrt(1.0 - zeta * zeta);
  const SimulationResult r = Simulate(s);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const double c = s.truth.cg_to_front_axle_m, d = s.truth.cg_to_rear_axle_m;
  const double front_final = 1000.0 * d / (c + d);
  double peak = 0.0;
  for (const Sample& smp : r.trajectory.samples) {
    const double tau = smp.t_s - 0.5;
    const double expected =
        tau < 0.0
            ? 0.0
            : front_final * (1.0 - std::exp(-zeta * w * tau) *
                                       (std::cos(wd * tau) +
                                        zeta / std::sqrt(1.0 - zeta * zeta) * std::sin(wd * tau)));
    ASSERT_NEAR(smp.wheels.front_N, expected, 1e-6 * front_final) << "t = " << smp.t_s;
    peak = std::max(peak, smp.wheels.front_N);
  }
  // The overshoot of a second-order system: exp(-pi zeta / sqrt(1 - zeta^2)) = 25.4 %.
  EXPECT_NEAR(peak / front_final - 1.0, std::exp(-kPi * zeta / std::sqrt(1.0 - zeta * zeta)), 2e-3);
}

TEST(ActuatorServo, RateLimitBoundsTheSlopeWithoutWindUp) {
  Scenario s = StepScenario(5000.0);
  s.actuators.natural_frequency_Hz = 20.0;
  s.actuators.damping_ratio = 0.2;
  s.actuators.max_rate_N_per_s = 20000.0;
  const SimulationResult r = Simulate(s);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const auto& smp = r.trajectory.samples;
  double worst = 0.0;
  for (std::size_t i = 1; i < smp.size(); ++i) {
    worst = std::max(worst, std::abs(smp[i].wheels.front_N - smp[i - 1].wheels.front_N) / 1e-3);
  }
  EXPECT_LE(worst, 20000.0 * (1.0 + 1e-6));
  EXPECT_GT(worst, 19000.0);  // the limit is reached
  // No wind-up: the force settles on its command with little overshoot.
  const double front_final =
      5000.0 * s.truth.cg_to_rear_axle_m / (s.truth.cg_to_front_axle_m + s.truth.cg_to_rear_axle_m);
  double peak = 0.0;
  for (const Sample& x : smp) peak = std::max(peak, x.wheels.front_N);
  // Measured: 4.0 % overshoot with the back-calculation, 13 % without it (the rate state winds
  // up while the force creeps at the limit).
  EXPECT_LT(peak, 1.07 * front_final);
  EXPECT_NEAR(smp.back().wheels.front_N, front_final, 1e-3 * front_final);
}

TEST(ActuatorServo, ExcludesTheLagAndNeedsAPositiveDamping) {
  ActuatorConfig a;
  a.natural_frequency_Hz = 10.0;
  a.bandwidth_Hz = 30.0;
  EXPECT_THROW(Validate(a), std::invalid_argument);
  a.bandwidth_Hz = 0.0;
  a.damping_ratio = 0.0;
  EXPECT_THROW(Validate(a), std::invalid_argument);
  a.damping_ratio = 0.7;
  a.max_rate_N_per_s = 1e4;
  EXPECT_NO_THROW(Validate(a));  // the servo carries the rate limit
}

Scenario NoisyScenario(std::uint64_t seed) {
  Scenario s = BuiltinScenario("paper");
  s.controller.kind = ControllerKind::kBacksteppingPpf;
  s.simulation.duration_s = 2.0;
  s.simulation.control_period_s = 1e-3;
  s.sensors.noise_std[kZs] = 1e-4;
  s.sensors.noise_std[kZsDot] = 1e-3;
  s.sensors.seed = seed;
  return s;
}

TEST(SensorNoise, SameSeedGivesTheSameRunAndAnotherSeedDoesNot) {
  const SimulationResult a = Simulate(NoisyScenario(7));
  const SimulationResult b = Simulate(NoisyScenario(7));
  const SimulationResult c = Simulate(NoisyScenario(8));
  ASSERT_TRUE(a.status.ok() && b.status.ok() && c.status.ok());
  ASSERT_EQ(a.trajectory.samples.size(), b.trajectory.samples.size());
  double diff_same = 0.0, diff_other = 0.0;
  for (std::size_t i = 0; i < a.trajectory.samples.size(); ++i) {
    diff_same = std::max(diff_same, std::abs(a.trajectory.samples[i].commanded.heave_N -
                                             b.trajectory.samples[i].commanded.heave_N));
    diff_other = std::max(diff_other, std::abs(a.trajectory.samples[i].commanded.heave_N -
                                               c.trajectory.samples[i].commanded.heave_N));
  }
  EXPECT_EQ(diff_same, 0.0);
  EXPECT_GT(diff_other, 1.0);
}

TEST(SensorNoise, DrawsHaveTheRequestedStandardDeviation) {
  SensorConfig cfg;
  cfg.noise_std[kPitch] = 0.5;
  SensorNoise noise(cfg);
  double sum = 0.0, sum_sq = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    HalfCarState x{};
    noise.Corrupt(x);
    EXPECT_EQ(x[kZs], 0.0);
    sum += x[kPitch];
    sum_sq += x[kPitch] * x[kPitch];
  }
  const double mean = sum / n;
  const double sd = std::sqrt(sum_sq / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 5.0 * 0.5 / std::sqrt(n));      // 5 sigma of the sample mean
  EXPECT_NEAR(sd, 0.5, 5.0 * 0.5 / std::sqrt(2.0 * n));  // 5 sigma of the sample sd
}

TEST(ZeroOrderHold, CommandIsHeldOverEachControlPeriod) {
  Scenario s = BuiltinScenario("paper");
  s.controller.kind = ControllerKind::kAfppf;
  s.simulation.duration_s = 1.0;
  s.simulation.control_period_s = 0.01;
  const SimulationResult r = Simulate(s);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const auto& smp = r.trajectory.samples;
  int changes = 0;
  for (std::size_t i = 1; i < smp.size(); ++i) {
    if (smp[i].commanded.heave_N != smp[i - 1].commanded.heave_N) {
      ++changes;
      EXPECT_EQ(i % 10, 0u) << "command changed inside a period at t = " << smp[i].t_s;
    }
  }
  EXPECT_EQ(changes, 99);
}

// A fault edge between two control instants starts an integration segment; the controller
// must not run there: its command stays held until the next instant k * period.
TEST(ZeroOrderHold, FaultEdgesOffTheControlGridDoNotRunTheController) {
  Scenario s = BuiltinScenario("paper");
  s.controller.kind = ControllerKind::kAfppf;
  s.simulation.duration_s = 1.0;
  s.simulation.control_period_s = 0.01;
  s.faults = FaultSchedule{};
  s.faults.heave = {FaultWindow{0.505, 0.805, 0.6, 300.0}};
  const SimulationResult r = Simulate(s);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const auto& smp = r.trajectory.samples;
  int changes = 0;
  bool fault_seen = false;
  for (std::size_t i = 1; i < smp.size(); ++i) {
    if (smp[i].commanded.heave_N != smp[i - 1].commanded.heave_N) {
      ++changes;
      EXPECT_EQ(i % 10, 0u) << "command changed between instants at t = " << smp[i].t_s;
    }
    fault_seen |= smp[i].applied.heave_N != smp[i].commanded.heave_N;
  }
  EXPECT_EQ(changes, 99);
  EXPECT_TRUE(fault_seen);  // the window did act, at its own edges
}

TEST(SensorDelay, ControllerSeesTheStateOfTwoPeriodsAgo) {
  Scenario s = BuiltinScenario("paper");
  s.controller.kind = ControllerKind::kBackstepping;  // stateless: its command is a function of y
  s.faults = FaultSchedule{};
  s.simulation.duration_s = 0.5;
  s.simulation.control_period_s = 1e-3;
  s.sensors.delay_s = 2e-3;
  const SimulationResult r = Simulate(s);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const Backstepping controller(s.controller.backstepping, s.nominal);
  const auto& smp = r.trajectory.samples;
  for (std::size_t k = 2; k < smp.size(); k += 17) {
    Backstepping::State cs{}, ds{};
    const ControlOutput expected =
        controller.Compute(Measurement{smp[k].t_s, smp[k - 2].x}, cs, ds);
    EXPECT_NEAR(smp[k].commanded.heave_N, expected.command.heave_N,
                1e-9 * std::abs(expected.command.heave_N) + 1e-9);
  }
}

TEST(SensorQuantisation, ReadingsAreMultiplesOfTheResolutionWithinHalfOfIt) {
  // A 1 mm ride-height ADC on z_s and a 0.01 rad/s gyro step on psi_dot; the other states exact.
  SensorConfig config;
  config.resolution[kZs] = 1e-3;
  config.resolution[kPitchDot] = 1e-2;
  HalfCarStateSensors sensors(config, 1e-3);
  HalfCarState x{};
  sensors.Start(x);
  double worst_zs = 0.0;
  for (int k = 0; k < 1000; ++k) {
    x[kZs] = 0.0137 * std::sin(0.01 * k) + 1e-7 * k;
    x[kPitchDot] = -0.3 * std::cos(0.013 * k);
    x[kZuf] = 1e-5 * k;
    const HalfCarState y = sensors.Measure(1e-3 * k, x);
    const double steps = y[kZs] / 1e-3;
    ASSERT_NEAR(steps, std::round(steps), 1e-9) << k;
    ASSERT_LE(std::abs(y[kZs] - x[kZs]), 0.5e-3 + 1e-15) << k;
    ASSERT_LE(std::abs(y[kPitchDot] - x[kPitchDot]), 0.5e-2 + 1e-15) << k;
    ASSERT_EQ(y[kZuf], x[kZuf]) << k;
    worst_zs = std::max(worst_zs, std::abs(y[kZs] - x[kZs]));
  }
  EXPECT_GT(worst_zs, 0.45e-3);              // the whole half-quantum is used: it really rounds
  EXPECT_EQ(Quantise(0.0025, 1e-3), 0.003);  // halves away from zero
  EXPECT_EQ(Quantise(-0.0025, 1e-3), -0.003);
  EXPECT_EQ(Quantise(0.123456, 0.0), 0.123456);
}

TEST(SensorQuantisation, ACoarseHeightSensorChangesTheRunAndNeedsSampling) {
  Scenario s = BuiltinScenario("paper");
  s.controller.kind = ControllerKind::kBackstepping;
  s.simulation.duration_s = 1.0;
  s.sensors.resolution[kZs] = 1e-3;
  EXPECT_THROW((void)Simulate(s), std::invalid_argument);  // no control period
  s.simulation.control_period_s = 1e-3;
  const SimulationResult coarse = Simulate(s);
  s.sensors.resolution[kZs] = 0.0;
  const SimulationResult exact = Simulate(s);
  ASSERT_TRUE(coarse.status.ok() && exact.status.ok());
  double largest_difference = 0.0;
  for (std::size_t k = 0; k < coarse.trajectory.samples.size(); ++k) {
    largest_difference =
        std::max(largest_difference, std::abs(coarse.trajectory.samples[k].commanded.heave_N -
                                              exact.trajectory.samples[k].commanded.heave_N));
  }
  EXPECT_GT(largest_difference, 1.0);  // N: the quantised height enters the command
}

TEST(ActuationValidation, RejectsBadValuesWithTheFieldName) {
  ActuatorConfig a;
  a.max_rate_N_per_s = 100.0;  // needs a lag
  try {
    Validate(a);
    ADD_FAILURE() << "rate limit without a lag accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("actuators.max_rate_N_per_s"));
  }
  a = ActuatorConfig{};
  a.bandwidth_Hz = -1.0;
  EXPECT_THROW(Validate(a), std::invalid_argument);

  Scenario s = BuiltinScenario("paper");
  s.sensors.noise_std[kZs] = 1e-3;  // noise without sampled-data control
  try {
    (void)Simulate(s);
    ADD_FAILURE() << "noise without a control period accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("control_period_s"));
  }
  s = BuiltinScenario("paper");
  s.simulation.control_period_s = 1e-3;
  s.sensors.delay_s = 1.5e-3;
  try {
    (void)Simulate(s);
    ADD_FAILURE() << "fractional delay accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("sensors.delay_s = 0.0015"));
  }
}

}  // namespace
}  // namespace suspsim
