// Tests of the simulator: convergence order of both integrators, exact fault windows, the
// passive controller's immunity to faults, failure reporting, the sample clock, validation.
#include "suspsim/simulation/simulator.h"
#include "suspsim/io/builtin_scenarios.h"

#include <array>
#include <cmath>
#include <cstddef>
#include <iostream>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <boost/numeric/odeint.hpp>

#include "suspsim/scenario/scenario.h"

namespace suspsim {
namespace {

namespace odeint = boost::numeric::odeint;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

/// The built-in paper scenario with one controller and horizon.
Scenario Paper(ControllerKind kind, double duration_s) {
  Scenario s = BuiltinScenario("paper");
  s.controller.kind = kind;
  s.simulation.duration_s = duration_s;
  return s;
}

/// Max-norm of the plant-state difference, each component scaled by its own magnitude in the
/// reference (so that displacements and velocities weigh alike).
double ScaledError(const HalfCarState& x, const HalfCarState& ref) {
  double err = 0.0;
  for (int i = 0; i < kNumHalfCarStates; ++i) {
    err = std::max(err, std::abs(x[i] - ref[i]) / std::max(std::abs(ref[i]), 1e-3));
  }
  return err;
}

/// Orders log2(e_k / e_{k+1}) of a sequence of errors at halved steps.
std::vector<double> Orders(const std::vector<double>& errors) {
  std::vector<double> orders;
  for (std::size_t k = 0; k + 1 < errors.size(); ++k) {
    orders.push_back(std::log2(errors[k] / errors[k + 1]));
  }
  return orders;
}

// The asymptotic range of RK4 on this plant is h = 3.2 ms .. 0.2 ms: at the default 0.1 ms
// step and below, the RK4 error (< 1e-12 relative) is already at the reference's own error
// floor (rtol 1e-12: about 7e-13), so halvings there measure the reference, not RK4. Steps
// of 1.6, 0.8, 0.4, 0.2 ms are used instead of 0.4 .. 0.05 ms for that reason.
// Measured (scaled max-norm of the state error at t = 1 s): 3.70e-08, 2.27e-09, 1.41e-10,
// 8.99e-12, ratios 16.25, 16.11, 15.70, orders 4.02, 4.01, 3.97.
TEST(SimulatorTest, RungeKutta4ConvergesAtFourthOrder) {
  Scenario ref_scenario = Paper(ControllerKind::kPassive, 1.0);
  ref_scenario.simulation.relative_tolerance = 1e-12;
  ref_scenario.simulation.absolute_tolerance = 1e-14;
  const SimulationResult ref = Simulate(ref_scenario);
  ASSERT_TRUE(ref.status.ok()) << ref.status.message;
  ASSERT_DOUBLE_EQ(ref.trajectory.samples.back().t_s, 1.0);
  const HalfCarState x_ref = ref.trajectory.samples.back().x;

  const auto rk4_error = [&x_ref](double h) {
    Scenario s = Paper(ControllerKind::kPassive, 1.0);
    s.simulation.integrator = IntegratorKind::kRungeKutta4;
    s.simulation.fixed_step_s = h;
    s.simulation.log_period_s = 0.2;  // a multiple of every step: the step is exactly h
    const SimulationResult r = Simulate(s);
    EXPECT_TRUE(r.status.ok()) << r.status.message;
    EXPECT_DOUBLE_EQ(r.trajectory.samples.back().t_s, 1.0);
    EXPECT_EQ(r.status.steps, std::lround(1.0 / h));
    return ScaledError(r.trajectory.samples.back().x, x_ref);
  };
  std::vector<double> errors;
  for (const double h : {1.6e-3, 8e-4, 4e-4, 2e-4}) errors.push_back(rk4_error(h));
  const std::vector<double> orders = Orders(errors);
  std::cout << fmt::format("[          ] RK4 errors {:.2e}, orders {:.3f}\n",
                           fmt::join(errors, ", "), fmt::join(orders, ", "));
  RecordProperty("rk4_orders", fmt::format("{:.3f}", fmt::join(orders, " ")));
  for (std::size_t k = 0; k < orders.size(); ++k) {
    EXPECT_NEAR(errors[k] / errors[k + 1], 16.0, 4.0) << "halving " << k;
    EXPECT_NEAR(orders[k], 4.0, 0.3) << "halving " << k;
  }
  // At the default step the RK4 error is below 1e-11 relative (the reference floor).
  EXPECT_LT(rk4_error(1e-4), 1e-11);
}

using PlantState = std::array<double, kNumHalfCarStates>;

/// n fixed steps of `stepper` over [0, t_end] of the open-loop plant (paper truth, sine road,
/// zero force), from rest.
template <class Stepper>
PlantState IntegrateFixed(Stepper stepper, double t_end, int n) {
  const HalfCarParams truth = BuiltinScenario("paper").truth;
  const RoadProfile road = SineRoad{};
  const auto plant = [&truth, &road](const PlantState& x, PlantState& dx, double t) {
    dx = CalcDerivatives(truth, MomentArms::kConstant, x, EvaluateRoad(road, t), {});
  };
  PlantState x{};
  const double h = t_end / n;
  for (int i = 0; i < n; ++i) stepper.do_step(plant, x, static_cast<double>(i) * h, h);
  return x;
}

// h = 8, 4, 2, 1, 0.5 ms (|h lambda| <= 0.37 for the fastest wheel-hop pole). Measured: errors
// 6.98e-07, 2.08e-08, 6.24e-10, 1.91e-11, 6.15e-13, orders 5.07, 5.06, 5.03, 4.96.
TEST(SimulatorTest, DormandPrinceConvergesAtFifthOrderAsFixedStepMethod) {
  const double t_end = 1.0;
  // Reference: an independent 8th-order method (Fehlberg 7(8)) at h = 0.25 ms, where its
  // truncation error is far below round-off and few steps keep the round-off small.
  const PlantState x_ref =
      IntegrateFixed(odeint::runge_kutta_fehlberg78<PlantState>(), t_end, 4000);
  std::vector<double> errors;
  for (const int n : {125, 250, 500, 1000, 2000}) {
    const PlantState x = IntegrateFixed(odeint::runge_kutta_dopri5<PlantState>(), t_end, n);
    errors.push_back(ScaledError(x, x_ref));
  }
  const std::vector<double> orders = Orders(errors);
  std::cout << fmt::format("[          ] Dormand-Prince errors {:.2e}, orders {:.3f}\n",
                           fmt::join(errors, ", "), fmt::join(orders, ", "));
  RecordProperty("dopri5_orders", fmt::format("{:.3f}", fmt::join(orders, " ")));
  for (std::size_t k = 0; k < orders.size(); ++k) {
    EXPECT_NEAR(orders[k], 5.0, 0.4) << "halving " << k;
  }
  EXPECT_GT(errors.back(), 1e-13);  // still above round-off
}

TEST(SimulatorTest, ApplyFaultActsExactlyInsideHalfOpenWindow) {
  const std::vector<FaultWindow> windows{{5.0, 10.0, 0.6, 300.0}};
  EXPECT_EQ(ApplyFault(windows, std::nextafter(5.0, 0.0), 1000.0), 1000.0);
  EXPECT_DOUBLE_EQ(ApplyFault(windows, 5.0, 1000.0), 900.0);
  EXPECT_DOUBLE_EQ(ApplyFault(windows, 7.5, -1000.0), -300.0);
  EXPECT_DOUBLE_EQ(ApplyFault(windows, std::nextafter(10.0, 0.0), 1000.0), 900.0);
  EXPECT_EQ(ApplyFault(windows, 10.0, 1000.0), 1000.0);
  EXPECT_EQ(ApplyFault(windows, 12.0, 1000.0), 1000.0);
}

bool InWindow(double t) { return t >= 5.0 && t < 10.0; }

// Eq. (42) is the controller's allocation: it splits its command with the axle distances it
// knows (nominal), while the body recombines the wheel forces with the true ones. The virtual
// faults of eq. (4) act, inside the half-open window [5, 10), on the virtual forces the
// actuators realise on the true body: exactly mu F* + phi when the geometry is the nominal one.
TEST(SimulatorTest, VirtualFaultActsOnTheRealisedForcesOfTheNominalSplit) {
  for (const double true_c_m : {1.2, 1.35}) {  // the nominal geometry, then the cg 15 cm back
    Scenario s = Paper(ControllerKind::kBacksteppingPpf, 10.5);
    s.truth.cg_to_front_axle_m = true_c_m;
    s.truth.cg_to_rear_axle_m = 2.7 - true_c_m;
    const SimulationResult r = Simulate(s);
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    const double c = s.truth.cg_to_front_axle_m;
    const double d = s.truth.cg_to_rear_axle_m;
    int inside = 0;
    bool saw_start = false;
    bool saw_end = false;
    for (const Sample& x : r.trajectory.samples) {
      saw_start |= x.t_s == 5.0;
      saw_end |= x.t_s == 10.0;
      const WheelForces nominal_split =
          SplitForces(x.commanded, s.nominal.cg_to_front_axle_m, s.nominal.cg_to_rear_axle_m);
      const VirtualForces realised = CombineForces(nominal_split, c, d);
      const double tol =
          1e-9 * std::max(1.0, std::abs(x.commanded.heave_N) + std::abs(x.commanded.pitch_Nm));
      if (InWindow(x.t_s)) {
        ++inside;
        ASSERT_NEAR(x.applied.heave_N, 0.6 * realised.heave_N + 300.0, tol) << "t = " << x.t_s;
        ASSERT_NEAR(x.applied.pitch_Nm, 0.6 * realised.pitch_Nm + 100.0, tol) << "t = " << x.t_s;
      } else {
        ASSERT_NEAR(x.wheel_commands.front_N, nominal_split.front_N, tol) << "t = " << x.t_s;
        ASSERT_NEAR(x.wheel_commands.rear_N, nominal_split.rear_N, tol) << "t = " << x.t_s;
        ASSERT_NEAR(x.applied.heave_N, realised.heave_N, tol) << "t = " << x.t_s;
      }
      // what the body gets is the wheel forces recombined with the true distances
      const VirtualForces on_body = CombineForces(x.wheels, c, d);
      ASSERT_NEAR(x.applied.heave_N, on_body.heave_N, tol);
      ASSERT_NEAR(x.applied.pitch_Nm, on_body.pitch_Nm, tol);
    }
    EXPECT_TRUE(saw_start);
    EXPECT_TRUE(saw_end);
    EXPECT_EQ(inside, 5000);  // t = 5.000, 5.001, ..., 9.999
    // The fault is not a no-op: the bias is visible in the applied force.
    const Sample& at5 = r.trajectory.samples[5000];
    ASSERT_EQ(at5.t_s, 5.0);
    EXPECT_GT(std::abs(at5.applied.heave_N - at5.commanded.heave_N), 1.0);
    if (true_c_m != s.nominal.cg_to_front_axle_m) {
      // the geometry matters: the nominal and the true split differ by far more than rounding
      const Sample& x = r.trajectory.samples[1000];
      EXPECT_GT(std::abs(SplitForces(x.commanded, c, d).front_N - x.wheel_commands.front_N), 1.0);
    }
  }
}

TEST(SimulatorTest, PhysicalFrontFaultAppliesExactlyInSimulation) {
  Scenario s = Paper(ControllerKind::kBackstepping, 10.5);
  s.faults = FaultSchedule{};
  s.faults.front = {FaultWindow{5.0, 10.0, 0.6, 300.0}};
  const SimulationResult r = Simulate(s);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const double c = s.truth.cg_to_front_axle_m;
  const double d = s.truth.cg_to_rear_axle_m;
  int inside = 0;
  for (const Sample& x : r.trajectory.samples) {
    const WheelForces cmd = SplitForces(x.commanded, c, d);
    const double tol_f = 1e-9 * std::max(1.0, std::abs(cmd.front_N));
    const double tol_r = 1e-9 * std::max(1.0, std::abs(cmd.rear_N));
    if (InWindow(x.t_s)) {
      ++inside;
      ASSERT_NEAR(x.wheels.front_N, 0.6 * cmd.front_N + 300.0, tol_f) << "t = " << x.t_s;
    } else {
      ASSERT_NEAR(x.wheels.front_N, cmd.front_N, tol_f) << "t = " << x.t_s;
    }
    ASSERT_NEAR(x.wheels.rear_N, cmd.rear_N, tol_r) << "t = " << x.t_s;
    // What reaches the body is the recombination of the physical forces (eq. 2).
    const VirtualForces body = CombineForces(x.wheels, c, d);
    ASSERT_NEAR(x.applied.heave_N, body.heave_N, 1e-9 * std::max(1.0, std::abs(body.heave_N)));
    ASSERT_NEAR(x.applied.pitch_Nm, body.pitch_Nm, 1e-9 * std::max(1.0, std::abs(body.pitch_Nm)));
  }
  EXPECT_EQ(inside, 5000);
  ASSERT_EQ(r.trajectory.samples[5000].t_s, 5.0);
  ASSERT_EQ(r.trajectory.samples[10000].t_s, 10.0);
}

void ExpectIdentical(const Trajectory& a, const Trajectory& b) {
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    const Sample& x = a.samples[i];
    const Sample& y = b.samples[i];
    ASSERT_EQ(x.t_s, y.t_s);
    for (int k = 0; k < kNumHalfCarStates; ++k) ASSERT_EQ(x.x[k], y.x[k]) << "t = " << x.t_s;
    ASSERT_EQ(x.zs_ddot_m_per_s2, y.zs_ddot_m_per_s2);
    ASSERT_EQ(x.applied.heave_N, 0.0);
    ASSERT_EQ(x.applied.pitch_Nm, 0.0);
    ASSERT_EQ(y.applied.heave_N, 0.0);
    ASSERT_EQ(y.wheels.front_N, 0.0);
    ASSERT_EQ(y.wheels.rear_N, 0.0);
  }
}

TEST(SimulatorTest, PassiveIgnoresFaults) {
  for (const IntegratorKind integrator :
       {IntegratorKind::kDormandPrince45, IntegratorKind::kRungeKutta4}) {
    Scenario with_fault = Paper(ControllerKind::kPassive, 12.0);
    with_fault.simulation.integrator = integrator;
    with_fault.faults.front = {FaultWindow{2.0, 3.0, 0.0, 500.0}};
    with_fault.faults.rear = {FaultWindow{2.5, 7.2505, 0.5, -100.0}};  // off the log grid
    ASSERT_FALSE(with_fault.faults.heave.empty());
    Scenario without = with_fault;
    without.faults = FaultSchedule{};
    const SimulationResult a = Simulate(with_fault);
    const SimulationResult b = Simulate(without);
    ASSERT_TRUE(a.status.ok() && b.status.ok());
    ExpectIdentical(a.trajectory, b.trajectory);
    EXPECT_EQ(a.status.steps, b.status.steps);
  }
}

TEST(SimulatorTest, UnstableIntegrationIsReportedAsNonFinite) {
  // RK4 at 0.1 s is far outside its stability region for the wheel-hop modes (|h lambda| about
  // 4.7): the numerical solution grows without bound and overflows.
  Scenario s = Paper(ControllerKind::kPassive, 100.0);
  s.simulation.integrator = IntegratorKind::kRungeKutta4;
  s.simulation.fixed_step_s = 0.1;
  s.simulation.log_period_s = 0.1;
  // The validity limits would stop the growth long before it overflows: off, to see the overflow.
  s.physics.validity_deflection_factor = 0.0;
  s.physics.validity_force_N = 0.0;
  const SimulationResult r = Simulate(s);
  EXPECT_EQ(r.status.reason, Termination::kNonFinite);
  EXPECT_FALSE(r.status.ok());
  EXPECT_GT(r.status.t_s, 0.0);
  EXPECT_LT(r.status.t_s, 100.0);
  EXPECT_THAT(r.status.message, HasSubstr("non-finite"));
  ASSERT_GT(r.trajectory.samples.size(), 10U);
  EXPECT_LT(r.trajectory.samples.size(), 1001U);
  EXPECT_LE(r.trajectory.samples.back().t_s, r.status.t_s);
  for (const Sample& x : r.trajectory.samples) {
    for (double v : x.x) ASSERT_TRUE(std::isfinite(v)) << "t = " << x.t_s;
  }
  // The kept samples really are the blow-up, not a truncated healthy run.
  EXPECT_GT(std::abs(r.trajectory.samples.back().x[kZufDot]), 1e100);
}

TEST(SimulatorTest, NonFiniteRoadIsReportedByDormandPrince) {
  // The road velocity A 2 pi f overflows to infinity: the first step produces Inf/NaN. The
  // adaptive integrator must stop with a status (not hang or throw).
  Plant plant;
  plant.truth = BuiltinScenario("paper").truth;
  plant.road = SineRoad{1e308, 2.0, 0.0};
  SimulationConfig config;
  config.duration_s = 1.0;
  const SimulationResult r = Simulate(plant, AnyController{Passive{}}, config, HalfCarState{});
  std::cout << "[          ] infinite road velocity: " << TerminationName(r.status.reason)
            << " at t = " << r.status.t_s << " s after " << r.trajectory.samples.size()
            << " sample(s): " << r.status.message << "\n";
  // Measured: non_finite at t = 1e-4 s (the first step), with the finite t = 0 sample kept.
  EXPECT_EQ(r.status.reason, Termination::kNonFinite) << r.status.message;
  ASSERT_EQ(r.trajectory.samples.size(), 1U);
  EXPECT_EQ(r.trajectory.samples[0].t_s, 0.0);
  EXPECT_GT(r.status.t_s, 0.0);
  EXPECT_LE(r.status.t_s, 1.0);
  for (const Sample& x : r.trajectory.samples) {
    for (double v : x.x) ASSERT_TRUE(std::isfinite(v)) << "t = " << x.t_s;
  }
}

TEST(SimulatorTest, WallTimeBudgetStopsTheRun) {
  Scenario s = Paper(ControllerKind::kPassive, 15.0);
  s.simulation.wall_time_budget_s = 1e-9;
  const SimulationResult r = Simulate(s);
  EXPECT_EQ(r.status.reason, Termination::kWallTimeBudget);
  EXPECT_EQ(TerminationName(r.status.reason), "wall_time_budget");
  EXPECT_GT(r.status.t_s, 0.0);
  EXPECT_LT(r.status.t_s, 1.0);  // checked every 256 steps of at most 1 ms
  EXPECT_FALSE(r.trajectory.samples.empty());
  EXPECT_LT(r.trajectory.samples.size(), 1000U);
}

TEST(SimulatorTest, SampleClockIsExact) {
  struct Case {
    double duration_s;
    double log_period_s;
    std::size_t samples;
  };
  for (const Case& k :
       {Case{1.0, 1e-3, 1001}, Case{2.0, 4e-3, 501}, Case{0.5, 1e-4, 5001}, Case{1.5, 0.1, 16}}) {
    for (const IntegratorKind integrator :
         {IntegratorKind::kDormandPrince45, IntegratorKind::kRungeKutta4}) {
      Scenario s = Paper(ControllerKind::kBackstepping, k.duration_s);
      s.simulation.log_period_s = k.log_period_s;
      s.simulation.integrator = integrator;
      const SimulationResult r = Simulate(s);
      ASSERT_TRUE(r.status.ok()) << r.status.message;
      ASSERT_EQ(r.trajectory.samples.size(), k.samples) << k.duration_s << "/" << k.log_period_s;
      for (std::size_t i = 0; i < r.trajectory.samples.size(); ++i) {
        ASSERT_EQ(r.trajectory.samples[i].t_s, static_cast<double>(i) * k.log_period_s);
      }
      EXPECT_NEAR(r.status.t_s, k.duration_s, 1e-12);
      EXPECT_EQ(r.status.message, "reached the end of the horizon");
      EXPECT_GT(r.status.steps, 0);
      EXPECT_GE(r.status.rhs_evaluations, 4 * r.status.steps);
    }
  }
}

TEST(SimulatorTest, RungeKutta4AndDormandPrinceAgree) {
  Scenario dopri = Paper(ControllerKind::kPassive, 15.0);
  Scenario rk4 = dopri;
  rk4.simulation.integrator = IntegratorKind::kRungeKutta4;
  const SimulationResult a = Simulate(dopri);
  const SimulationResult b = Simulate(rk4);
  ASSERT_TRUE(a.status.ok() && b.status.ok());
  ASSERT_EQ(a.trajectory.samples.size(), 15001U);
  ASSERT_EQ(b.trajectory.samples.size(), 15001U);
  double worst = 0.0;
  double peak = 0.0;
  for (std::size_t i = 0; i < a.trajectory.samples.size(); ++i) {
    const double zs_dopri = a.trajectory.samples[i].x[kZs];
    const double zs_rk4 = b.trajectory.samples[i].x[kZs];
    worst = std::max(worst, std::abs(zs_dopri - zs_rk4));
    peak = std::max(peak, std::abs(zs_dopri));
  }
  std::cout << "[          ] passive paper run, 15 s: max |z_s(Dormand-Prince) - z_s(RK4)| = "
            << worst << " m, peak |z_s| = " << peak << " m\n";
  EXPECT_LT(worst, 1e-6);
  EXPECT_GT(peak, 1e-3);  // a real response, not two zeros
}

// Dormand-Prince has two ways to produce the 1 kHz samples: with steps no longer than the log
// period it lands a step on every log time and reuses the step's last stage (FSAL) for the
// sample; with a coarser step it interpolates the dense output. Both are rtol 1e-9 solutions of
// the same closed loop, so their samples agree far below any physical resolution.
TEST(SimulatorTest, StepsOntoLogTimesAndDenseOutputAgree) {
  Scenario onto = Paper(ControllerKind::kBacksteppingPpf, 15.0);  // fault 5-10 s included
  Scenario dense = onto;
  dense.simulation.max_step_s = 1.25e-3;  // > log period: the dense-output path
  const SimulationResult a = Simulate(onto);
  const SimulationResult b = Simulate(dense);
  ASSERT_TRUE(a.status.ok()) << a.status.message;
  ASSERT_TRUE(b.status.ok()) << b.status.message;
  ASSERT_EQ(a.trajectory.samples.size(), b.trajectory.samples.size());
  double worst_state = 0.0;
  double worst_force = 0.0;
  double peak_force = 0.0;
  for (std::size_t i = 0; i < a.trajectory.samples.size(); ++i) {
    const Sample& x = a.trajectory.samples[i];
    const Sample& y = b.trajectory.samples[i];
    ASSERT_EQ(x.t_s, y.t_s);
    worst_state = std::max(worst_state, ScaledError(x.x, y.x));
    worst_force = std::max(worst_force, std::abs(x.commanded.heave_N - y.commanded.heave_N));
    peak_force = std::max(peak_force, std::abs(x.commanded.heave_N));
  }
  std::cout << "[          ] back-ppf paper run: onto log times vs dense output: scaled state "
            << worst_state << ", |F_v| " << worst_force << " N of " << peak_force << " N\n";
  EXPECT_LT(worst_state, 1e-6);
  EXPECT_LT(worst_force, 1e-6 * peak_force);
  EXPECT_GT(peak_force, 100.0);  // a real control force, not two zeros
}

// A sample reuses the evaluation of the step that ended on it: its accelerations must be the
// right-hand side at the logged state, road and wheel forces, exactly, on both paths.
TEST(SimulatorTest, LoggedAccelerationsAreTheRightHandSideAtTheLoggedState) {
  for (const double max_step_s : {1e-3, 1.25e-3}) {
    Scenario s = Paper(ControllerKind::kBacksteppingPpf, 6.0);
    s.simulation.max_step_s = max_step_s;
    const SimulationResult r = Simulate(s);
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    for (const Sample& x : r.trajectory.samples) {
      const HalfCarState dx = CalcDerivatives(s.truth, s.arms, x.x, x.road, x.wheels);
      ASSERT_EQ(x.zs_ddot_m_per_s2, dx[kZsDot]) << "t = " << x.t_s << ", max step " << max_step_s;
      ASSERT_EQ(x.pitch_ddot_rad_per_s2, dx[kPitchDot]) << "t = " << x.t_s;
    }
  }
}

struct BadConfig {
  double SimulationConfig::*field;
  const char* name;
  double value;
};

TEST(SimulatorTest, ValidateNamesTheField) {
  EXPECT_NO_THROW(Validate(SimulationConfig{}));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const BadConfig& bad :
       {BadConfig{&SimulationConfig::duration_s, "duration_s", 0.0},
        BadConfig{&SimulationConfig::duration_s, "duration_s", -1.0},
        BadConfig{&SimulationConfig::duration_s, "duration_s", inf},
        BadConfig{&SimulationConfig::fixed_step_s, "fixed_step_s", nan},
        BadConfig{&SimulationConfig::fixed_step_s, "fixed_step_s", -1e-4},
        BadConfig{&SimulationConfig::relative_tolerance, "relative_tolerance", 0.0},
        BadConfig{&SimulationConfig::absolute_tolerance, "absolute_tolerance", -1e-12},
        BadConfig{&SimulationConfig::max_step_s, "max_step_s", nan},
        BadConfig{&SimulationConfig::min_step_s, "min_step_s", 0.0},
        BadConfig{&SimulationConfig::log_period_s, "log_period_s", 0.0},
        BadConfig{&SimulationConfig::log_period_s, "log_period_s", 20.0},   // > duration
        BadConfig{&SimulationConfig::log_period_s, "log_period_s", 1e-10},  // > 1e10 samples
        BadConfig{&SimulationConfig::wall_time_budget_s, "wall_time_budget_s", -1.0},
        BadConfig{&SimulationConfig::wall_time_budget_s, "wall_time_budget_s", nan}}) {
    SimulationConfig c;
    c.*bad.field = bad.value;
    try {
      Validate(c);
      ADD_FAILURE() << bad.name << " = " << bad.value << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_THAT(e.what(), HasSubstr(std::string("simulation.") + bad.name));
    }
  }
  // A run streams its samples: 3.6e7 samples of an hour-long 10 kHz log are allowed, but not
  // kept in memory; the cap on what may be kept names the count and the memory.
  SimulationConfig hour;
  hour.duration_s = 3600.0;
  hour.log_period_s = 1e-4;
  EXPECT_NO_THROW(Validate(hour));
  EXPECT_THAT([&] { ValidateKeptTrajectory(hour); },
              ThrowsMessage<std::invalid_argument>(HasSubstr(fmt::format(
                  "3.6e+07 samples over duration_s = 3600 kept in memory would take {:.3g} GB; "
                  "allowed: at most 1e+07 kept samples",
                  3.6e7 * static_cast<double>(sizeof(Sample)) * 1e-9))));
  EXPECT_THROW(Simulate(Plant{}, AnyController{Passive{}}, hour, HalfCarState{}),
               std::invalid_argument);
  hour.log_period_s = 1e-3;  // 3.6e6 samples: allowed to be kept
  EXPECT_NO_THROW(ValidateKeptTrajectory(hour));
  // The sanity cap of a streamed run: 1e11 samples.
  SimulationConfig ages;
  ages.duration_s = 1e8;
  ages.log_period_s = 1e-3;
  EXPECT_THAT([&] { Validate(ages); },
              ThrowsMessage<std::invalid_argument>(HasSubstr(
                  "1e+11 samples over duration_s = 100000000; allowed: at most 1e+10 samples")));
  // Simulate validates at the boundary too.
  SimulationConfig c;
  c.duration_s = -1.0;
  EXPECT_THROW(Simulate(Plant{}, AnyController{Passive{}}, c, HalfCarState{}),
               std::invalid_argument);
  Plant bad_plant;
  bad_plant.truth.sprung_mass_kg = -1.0;
  EXPECT_THROW(Simulate(bad_plant, AnyController{Passive{}}, SimulationConfig{}, HalfCarState{}),
               std::invalid_argument);
}

}  // namespace
}  // namespace suspsim
