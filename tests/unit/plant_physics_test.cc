// The physical plant (plant_physics.h): tires that push and never pull, progressive end stops
// beyond the stroke, and the validity limits that stop a run the model no longer describes.
// Each test states the physics it checks; the runs are short (a few seconds of simulated time).
#include "suspsim/vehicle/plant_physics.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "suspsim/base/validation_error.h"
#include "suspsim/io/builtin_scenarios.h"
#include "suspsim/io/run_case.h"
#include "suspsim/scenario/scenario.h"
#include "suspsim/vehicle/detail/half_car_inline.h"

namespace suspsim {
namespace {

using ::testing::HasSubstr;

// A 0.15 m cosine bump 2 m long at 72 km/h: short and steep enough to throw both wheels of the
// passive paper car (their dynamic tire force exceeds the static load for tens of ms).
Scenario ThrowingBump(TireContact contact) {
  Scenario s = BuiltinScenario("paper");
  s.road = BumpRoad{.height_m = 0.15, .length_m = 2.0, .speed_m_per_s = 20.0, .start_s = 0.5};
  s.faults = FaultSchedule{};
  s.controller.kind = ControllerKind::kPassive;
  s.simulation.duration_s = 2.0;
  s.physics.tire = contact;
  return s;
}

CaseRun RunKept(const Scenario& s) {
  CaseOptions options;
  options.keep_trajectory = true;
  return RunCase(s, options);
}

TEST(PlantPhysics, PaperScenarioHasNoneOfIt) {
  const Scenario s = BuiltinScenario("paper");
  EXPECT_FALSE(s.physics.changes_dynamics());
  EXPECT_EQ(s.physics, PlantPhysics{});
  const CaseRun r = RunCase(s);
  EXPECT_FALSE(r.report.plant_events.has_value());
}

TEST(PlantPhysics, StaticLoadsFollowFromTheTrueMassesAndAxleDistances) {
  const HalfCarParams p = BuiltinScenario("paper").truth;
  const WheelForces w = StaticWheelLoads(p);
  const double l = p.cg_to_front_axle_m + p.cg_to_rear_axle_m;
  const double g = p.gravity_m_per_s2;
  // The body's weight splits by the lever rule; each wheel carries its own mass.
  EXPECT_NEAR(w.front_N,
              g * (p.sprung_mass_kg * p.cg_to_rear_axle_m / l + p.unsprung_mass_front_kg), 1e-9);
  EXPECT_NEAR(w.rear_N, g * (p.sprung_mass_kg * p.cg_to_front_axle_m / l + p.unsprung_mass_rear_kg),
              1e-9);
}

TEST(PlantPhysics, AnAirborneWheelFeelsNoRoad) {
  // With the wheel well above the road (tire extended beyond its static compression), the
  // wheel's acceleration is that of a free mass under its suspension and actuator: lowering the
  // road further changes nothing, while with bilateral contact the tire keeps pulling.
  const HalfCarParams p = BuiltinScenario("paper").truth;
  const WheelForces load = StaticWheelLoads(p);
  HalfCarState x{};
  x[kZuf] = 0.1;  // 0.1 m above the road: 15 kN of extension against a 7.5 kN static load
  const WheelForces u{.front_N = 500.0, .rear_N = -300.0};
  RoadInput road{};
  PlantPhysics unilateral;
  unilateral.tire = TireContact::kUnilateral;
  const HalfCarState a =
      detail::PhysicalDerivativesOf(p, unilateral, load, MomentArms::kConstant, x, road, u);
  road.z_front_m = -0.05;
  const HalfCarState b =
      detail::PhysicalDerivativesOf(p, unilateral, load, MomentArms::kConstant, x, road, u);
  EXPECT_EQ(a[kZufDot], b[kZufDot]);
  // Free fall of the wheel: -g relative to static equilibrium, plus suspension and actuator.
  const SuspensionForces susp = detail::SuspensionForcesOf(p, x);
  EXPECT_NEAR(a[kZufDot], (-u.front_N - load.front_N + susp.front_N) / p.unsprung_mass_front_kg,
              1e-12);
  const HalfCarState bilateral =
      detail::PhysicalDerivativesOf(p, PlantPhysics{}, load, MomentArms::kConstant, x, road, u);
  EXPECT_LT(bilateral[kZufDot], b[kZufDot] - 50.0);
  // The rear wheel, on the road, is untouched by the contact model.
  EXPECT_EQ(a[kZurDot],
            detail::DerivativesOf(p, MomentArms::kConstant, x, RoadInput{}, u)[kZurDot]);
}

TEST(PlantPhysics, LiftOffTireNeverPullsAndAirborneTimeIsTheTimeWithoutForce) {
  const Scenario s = ThrowingBump(TireContact::kUnilateral);
  const CaseRun r = RunKept(s);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  ASSERT_TRUE(r.report.plant_events.has_value());
  const WheelForces load = StaticWheelLoads(s.truth);
  const double dt = s.simulation.log_period_s;
  std::size_t zero_force_front = 0;
  std::size_t zero_force_rear = 0;
  for (const Sample& x : r.trajectory.samples) {
    const double total_front_N = load.front_N - x.out.tire_front_N;
    const double total_rear_N = load.rear_N - x.out.tire_rear_N;
    ASSERT_GE(total_front_N, 0.0) << "t = " << x.t_s;
    ASSERT_GE(total_rear_N, 0.0) << "t = " << x.t_s;
    ASSERT_LE(x.out.rtf_front, 1.0) << "t = " << x.t_s;
    EXPECT_EQ(x.airborne_front, total_front_N == 0.0) << "t = " << x.t_s;
    EXPECT_EQ(x.airborne_rear, total_rear_N == 0.0) << "t = " << x.t_s;
    zero_force_front += total_front_N == 0.0 ? 1 : 0;
    zero_force_rear += total_rear_N == 0.0 ? 1 : 0;
  }
  const PlantEvents& e = *r.report.plant_events;
  EXPECT_GT(e.front.airborne_time_s, 0.0);
  EXPECT_GT(e.rear.airborne_time_s, 0.0);
  EXPECT_NEAR(e.front.airborne_time_s, static_cast<double>(zero_force_front) * dt, 1e-9);
  EXPECT_NEAR(e.rear.airborne_time_s, static_cast<double>(zero_force_rear) * dt, 1e-9);
  EXPECT_GE(e.front.liftoff_episodes, 1);
  EXPECT_GE(e.rear.liftoff_episodes, 1);
  EXPECT_EQ(e.front.stop_time_s, 0.0);  // no end stops in this run
}

TEST(PlantPhysics, WithoutLiftOffTheSameRunPullsTheWheelDown) {
  // Until the first lift-off both models are the same equations, so the runs agree to the bit;
  // from that sample on, the bilateral tire reports RTF >= 1 (it would have to pull) for a time
  // of the same order as the unilateral wheel's flight.
  const CaseRun with = RunKept(ThrowingBump(TireContact::kUnilateral));
  const CaseRun without = RunKept(ThrowingBump(TireContact::kBilateral));
  ASSERT_TRUE(with.status.ok() && without.status.ok());
  const auto& a = with.trajectory.samples;
  const auto& b = without.trajectory.samples;
  ASSERT_EQ(a.size(), b.size());
  std::size_t first = a.size();
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].airborne_front) {
      first = i;
      break;
    }
  }
  ASSERT_LT(first, a.size());
  for (std::size_t i = 0; i < first; ++i) {
    ASSERT_EQ(a[i].x, b[i].x) << "t = " << a[i].t_s;
  }
  EXPECT_GE(b[first].out.rtf_front, 1.0);
  const double dt = 1e-3;
  double pulling_front_s = 0.0;
  for (const Sample& x : b) pulling_front_s += x.out.rtf_front >= 1.0 ? dt : 0.0;
  const double airborne_front_s = with.report.plant_events->front.airborne_time_s;
  EXPECT_GT(pulling_front_s, 0.0);
  EXPECT_GT(pulling_front_s, 0.2 * airborne_front_s);
  EXPECT_LT(pulling_front_s, 5.0 * airborne_front_s);
  EXPECT_FALSE(without.report.plant_events.has_value());
}

TEST(PlantPhysics, EndStopForceIsZeroWithinTheStrokeAndProgressiveBeyond) {
  PlantPhysics p;
  p.end_stops = EndStops::kProgressive;
  const double z_M = 0.1;
  EXPECT_EQ(EndStopForce(p, 0.0999, 3.0, z_M), 0.0);
  EXPECT_EQ(EndStopForce(p, -0.1, -3.0, z_M), 0.0);
  const double e = 0.02;
  const double spring = p.end_stop_stiffness_N_per_m * e + p.end_stop_cubic_N_per_m3 * e * e * e;
  EXPECT_NEAR(EndStopForce(p, z_M + e, 0.0, z_M), spring, 1e-9);
  EXPECT_NEAR(EndStopForce(p, -z_M - e, 0.0, z_M), -spring, 1e-9);
  // Damping acts on the deflection rate while engaged, in both directions of travel.
  EXPECT_NEAR(EndStopForce(p, z_M + e, 0.5, z_M), spring + 0.5 * p.end_stop_damping_Ns_per_m, 1e-9);
  EXPECT_NEAR(EndStopForce(p, -z_M - e, -0.5, z_M), -spring - 0.5 * p.end_stop_damping_Ns_per_m,
              1e-9);
  // The documented defaults: 5 kN at 20 mm into the stop, 34 kN at 40 mm.
  EXPECT_NEAR(EndStopForce(p, z_M + 0.02, 0.0, z_M), 5.0e3, 1e-6);
  EXPECT_NEAR(EndStopForce(p, z_M + 0.04, 0.0, z_M), 3.4e4, 1e-6);
}

// The excess e >= 0 at which the stop's spring alone carries `force_N`: k e + k3 e^3 = F.
double StopCompressionAt(const PlantPhysics& p, double force_N) {
  double lo = 0.0;
  double hi = 1.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    const double f =
        p.end_stop_stiffness_N_per_m * mid + p.end_stop_cubic_N_per_m3 * mid * mid * mid;
    (f < force_N ? lo : hi) = mid;
  }
  return hi;
}

TEST(PlantPhysics, EndStopsHoldTheStroke) {
  // The paper's sine road with a 50 mm stroke: the passive car hits its stops every cycle.
  // At the deepest point the deflection rate is zero, so the stop force there is its spring
  // alone; the peak stop force bounds that, so no excess goes beyond the compression at peak.
  Scenario s = BuiltinScenario("paper");
  s.controller.kind = ControllerKind::kPassive;
  s.faults = FaultSchedule{};
  s.simulation.duration_s = 3.0;
  s.truth.stroke_limit_m = 0.05;
  s.physics.end_stops = EndStops::kProgressive;
  const CaseRun r = RunKept(s);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const PlantEvents& e = *r.report.plant_events;
  const double z_M = s.truth.stroke_limit_m;
  double deepest_front = 0.0;
  double deepest_rear = 0.0;
  for (const Sample& x : r.trajectory.samples) {
    const double d_f = x.out.suspension.deflection_front_m;
    const double d_r = x.out.suspension.deflection_rear_m;
    if (std::abs(d_f) <= z_M) {
      ASSERT_EQ(x.stop_front_N, 0.0) << "t = " << x.t_s;
    }
    if (std::abs(d_r) <= z_M) {
      ASSERT_EQ(x.stop_rear_N, 0.0) << "t = " << x.t_s;
    }
    deepest_front = std::max(deepest_front, std::abs(d_f));
    deepest_rear = std::max(deepest_rear, std::abs(d_r));
  }
  EXPECT_GT(deepest_front, z_M);  // driven past the stroke
  EXPECT_GT(deepest_rear, z_M);
  EXPECT_GT(e.front.stop_time_s, 0.0);
  EXPECT_GT(e.rear.stop_time_s, 0.0);
  EXPECT_LE(deepest_front, z_M + StopCompressionAt(s.physics, e.front.peak_stop_force_N));
  EXPECT_LE(deepest_rear, z_M + StopCompressionAt(s.physics, e.rear.peak_stop_force_N));
  // And the stops really hold: without them the same car travels far beyond.
  Scenario free = s;
  free.physics.end_stops = EndStops::kNone;
  free.physics.validity_deflection_factor = 0.0;
  const CaseRun f = RunKept(free);
  double free_deepest = 0.0;
  for (const Sample& x : f.trajectory.samples) {
    free_deepest = std::max(free_deepest, std::abs(x.out.suspension.deflection_rear_m));
  }
  EXPECT_GT(free_deepest, deepest_rear + 0.02);
}

TEST(PlantPhysics, DivergingBackPpfBehindALagStopsAsPhysicallyInvalid) {
  // Back-PPF behind a 30 Hz first-order actuator on the paper case diverges (its force grows
  // past MN within a second of the fault): the run stops, names the quantity, the axle and the
  // time, and keeps the trajectory up to there.
  Scenario s = BuiltinScenario("paper");
  s.controller.kind = ControllerKind::kBacksteppingPpf;
  s.actuators.bandwidth_Hz = 30.0;
  const CaseRun r = RunKept(s);
  EXPECT_EQ(r.status.reason, Termination::kPhysicallyInvalid);
  EXPECT_EQ(TerminationName(r.status.reason), "physically_invalid");
  EXPECT_GT(r.status.t_s, 5.0);
  EXPECT_LT(r.status.t_s, 15.0);
  EXPECT_THAT(r.status.message, HasSubstr("actuator force"));
  EXPECT_THAT(r.status.message, HasSubstr("plant.validity_force_N"));
  EXPECT_THAT(r.status.message, HasSubstr(fmt::format("t = {:.4g} s", r.status.t_s)));
  ASSERT_FALSE(r.trajectory.samples.empty());
  EXPECT_LE(r.trajectory.samples.back().t_s, r.status.t_s);
  EXPECT_GT(r.trajectory.samples.back().t_s, r.status.t_s - 0.01);
  // Every kept sample is within the limit: the offending one is reported, not logged.
  for (const Sample& x : r.trajectory.samples) {
    ASSERT_LE(std::abs(x.wheels.front_N), s.physics.validity_force_N) << "t = " << x.t_s;
  }
}

TEST(PlantPhysics, DeflectionBeyondTwiceTheStrokeWithoutStopsIsPhysicallyInvalid) {
  Scenario s = BuiltinScenario("paper");
  s.controller.kind = ControllerKind::kPassive;
  s.truth.stroke_limit_m = 0.05;  // the sine road moves the passive car's rear by about 0.2 m
  const CaseRun r = RunCase(s);
  EXPECT_EQ(r.status.reason, Termination::kPhysicallyInvalid);
  EXPECT_THAT(r.status.message, HasSubstr("suspension deflection"));
  EXPECT_THAT(r.status.message, HasSubstr("2 z_M = 0.1 m"));
  EXPECT_LT(r.status.t_s, 2.0);
  // With end stops the same car is physical, and runs to the end.
  s.physics.end_stops = EndStops::kProgressive;
  EXPECT_TRUE(RunCase(s).status.ok());
}

TEST(PlantPhysics, ValidationNamesTheKey) {
  PlantPhysics p;
  p.end_stop_stiffness_N_per_m = -1.0;
  try {
    ValidateIn("plant", [&] { Validate(p); });
    FAIL() << "negative stiffness accepted";
  } catch (const ValidationError& e) {
    EXPECT_EQ(e.key(), "plant.end_stop_stiffness_N_per_m");
    EXPECT_THAT(e.what(), HasSubstr("must be finite and >= 0"));
  }
  p = PlantPhysics{};
  p.validity_force_N = std::nan("");
  EXPECT_THROW(Validate(p), ValidationError);
}

}  // namespace
}  // namespace suspsim
