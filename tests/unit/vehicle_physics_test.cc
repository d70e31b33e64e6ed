// Real-car physics (plant_physics.h) on the quarter and the full car: tires that leave the road
// and progressive end stops, checked against the half car's through the scenarios and on their
// own.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <string>
#include <vector>

#include "suspsim/io/builtin_scenarios.h"
#include "suspsim/io/run_case.h"
#include "suspsim/scenario/scenario.h"
#include "suspsim/vehicle/half_car.h"
#include "suspsim/vehicle/quarter_car.h"

namespace suspsim {
namespace {

// The paper's case with unilateral tires and end stops at a stroke of 0.15 m (half the paper's),
// so that on its road the wheels leave the ground and the suspension meets its stops.
Scenario PaperWithPhysics(ControllerKind kind) {
  Scenario s = BuiltinScenario("paper");
  s.controller.kind = kind;
  s.physics.tire = TireContact::kUnilateral;
  s.physics.end_stops = EndStops::kProgressive;
  s.nominal.stroke_limit_m = s.truth.stroke_limit_m = 0.15;
  s.simulation.duration_s = 6.0;
  s.metric_windows = {TimeWindow{"all", 0.0, 6.0}};
  return s;
}

double PeakAbs(const std::vector<double>& v) {
  double peak = 0.0;
  for (double x : v) peak = std::max(peak, std::abs(x));
  return peak;
}

double RelativeError(const std::vector<double>& a, const std::vector<double>& b) {
  EXPECT_EQ(a.size(), b.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    worst = std::max(worst, std::abs(a[i] - b[i]));
  }
  const double scale = PeakAbs(b);
  return scale > 0.0 ? worst / scale : worst;
}

class FullCarPhysicsIsTheHalfCars : public ::testing::TestWithParam<ControllerKind> {};

// The half car's and the symmetric full car's runs (the full car's trajectory, and the half
// car's heave, front wheel, front stop force and airborne flag), at a relative tolerance.
struct PairRun {
  CaseRun half, full;
  std::vector<double> zs, pitch, zuf, zur, stop_f, airborne_f;
};
PairRun RunPair(ControllerKind kind, double rtol) {
  Scenario half = PaperWithPhysics(kind);
  half.simulation.relative_tolerance = rtol;
  Scenario full = half;
  full.model = VehicleModelKind::kFull;
  full.full.nominal = SymmetricFullCar(half.nominal, 400.0, 1.5, 1.5);
  full.full.truth = SymmetricFullCar(half.truth, 400.0, 1.5, 1.5);
  CaseOptions keep;
  keep.keep_trajectory = true;
  PairRun r{RunCase(half, keep), RunCase(full, keep), {}, {}, {}, {}, {}, {}};
  for (const Sample& s : r.half.trajectory.samples) {
    r.zs.push_back(s.x[kZs]);
    r.pitch.push_back(s.x[kPitch]);
    r.zuf.push_back(s.x[kZuf]);
    r.zur.push_back(s.x[kZur]);
    r.stop_f.push_back(s.stop_front_N);
    r.airborne_f.push_back(s.airborne_front ? 1.0 : 0.0);
  }
  return r;
}

TEST_P(FullCarPhysicsIsTheHalfCars, WheelsLeaveTheRoadAndMeetTheStopsAlike) {
  // The same equations, but the contact and the stops are kinks in the right-hand side: at a
  // kink a last-bit difference between the two models' sums (two axles, four corners) can move
  // a step, and from there the two step sequences differ. Across a kink the error estimate of
  // Dormand-Prince does not see the lost smoothness, so the runs agree to 4e-8 (passive) and
  // 5e-9 (backstepping) at rtol 1e-9, and no closer at a tighter tolerance. The bound 1e-6 is
  // far below what a wrong force gives: the stops at the axle's full stiffness per corner (twice
  // the half car's) moved the body by 0.7 of its peak.
  const PairRun r = RunPair(GetParam(), 1e-9);
  ASSERT_EQ(r.full.status.reason, r.half.status.reason)
      << r.full.status.message << " / " << r.half.status.message;
  const ColumnTrajectory& t = r.full.model_trajectory;
  ASSERT_EQ(t.num_rows(), r.half.trajectory.samples.size());
  // the case exercises both: the front wheel leaves the road, the front stop engages
  EXPECT_GT(PeakAbs(r.stop_f), 100.0);
  EXPECT_EQ(PeakAbs(r.airborne_f), 1.0);
  EXPECT_LT(RelativeError(t.Column("z_s_m"), r.zs), 1e-6);
  EXPECT_LT(RelativeError(t.Column("z_u_fl_m"), r.zuf), 1e-6);
  EXPECT_LT(RelativeError(t.Column("z_u_fr_m"), r.zuf), 1e-6);
  EXPECT_LT(RelativeError(t.Column("theta_rad"), r.pitch), 1e-6);
  EXPECT_LT(RelativeError(t.Column("z_u_rl_m"), r.zur), 1e-6);
  // each corner's stop takes half the axle's force, and is off the road when the axle is
  std::vector<double> stop_fl = t.Column("stop_fl_N");
  for (double& x : stop_fl) x *= 2.0;
  EXPECT_LT(RelativeError(stop_fl, r.stop_f), 1e-5);
  const std::vector<double> airborne_fr = t.Column("airborne_fr");
  const auto flips = static_cast<std::size_t>(
      std::inner_product(airborne_fr.begin(), airborne_fr.end(), r.airborne_f.begin(), 0.0,
                         std::plus<>(), [](double a, double b) { return a != b ? 1.0 : 0.0; }));
  EXPECT_LE(flips, 2U);  // at most a sample at an edge of a flight
  EXPECT_NEAR(r.full.report.model_windows.front().At("liftoff_time_fl_s"),
              r.half.report.windows.front().liftoff_time_front_s, 2e-3);
}

INSTANTIATE_TEST_SUITE_P(Controllers, FullCarPhysicsIsTheHalfCars,
                         ::testing::Values(ControllerKind::kPassive, ControllerKind::kBackstepping,
                                           ControllerKind::kSkyhook),
                         [](const ::testing::TestParamInfo<ControllerKind>& p) {
                           return std::string(ControllerName(p.param));
                         });

CaseRun RunKept(const Scenario& s) {
  CaseOptions keep;
  keep.keep_trajectory = true;
  return RunCase(s, keep);
}

Scenario QuarterOnThePapersRoad() {
  Scenario s = BuiltinScenario("paper");
  s.model = VehicleModelKind::kQuarter;
  s.faults = FaultSchedule{};
  s.controller.kind = ControllerKind::kPassive;
  s.simulation.duration_s = 4.0;
  s.metric_windows = {TimeWindow{"all", 0.0, 4.0}};
  return s;
}

TEST(QuarterCarPhysics, AUnilateralTireNeverPullsTheWheelDown) {
  // near its wheel-hop frequency (a 0.05 m sine road at 8 Hz) the passive quarter car's linear
  // tire pulls the wheel down with more than its static load (RTF > 1); a unilateral one lets
  // it leave the road, with the tire force exactly the static load (RTF 1) while it flies
  Scenario s = QuarterOnThePapersRoad();
  s.road = SineRoad{.amplitude_m = 0.05, .frequency_Hz = 8.0, .rear_phase_rad = 3.141592653589793};
  const CaseRun linear = RunKept(s);
  s.physics.tire = TireContact::kUnilateral;
  const CaseRun contact = RunKept(s);
  ASSERT_TRUE(linear.status.ok()) << linear.status.message;
  ASSERT_TRUE(contact.status.ok()) << contact.status.message;
  const std::vector<double> linear_rtf = linear.model_trajectory.Column("rtf");
  EXPECT_GT(*std::max_element(linear_rtf.begin(), linear_rtf.end()), 1.05);
  const std::vector<double> rtf = contact.model_trajectory.Column("rtf");
  const std::vector<double> airborne = contact.model_trajectory.Column("airborne");
  int flying = 0;
  for (std::size_t i = 0; i < rtf.size(); ++i) {
    EXPECT_LE(rtf[i], 1.0) << i;
    if (airborne[i] == 1.0) {
      ++flying;
      EXPECT_EQ(rtf[i], 1.0) << i;
    }
  }
  EXPECT_GT(flying, 100);
  EXPECT_NEAR(contact.report.model_windows.front().At("liftoff_time_s"), 1e-3 * flying, 1e-9);
}

TEST(QuarterCarPhysics, AUnilateralTireAloneAddsNoStop) {
  // beyond the stroke, with the tire pressed onto the road, a unilateral tire without end stops
  // is the linear car: no stop force appears that was not asked for
  const QuarterCarParams p;
  const QuarterCar linear(p);
  PlantPhysics physics;
  physics.tire = TireContact::kUnilateral;
  const QuarterCar contact(p, physics);
  const QuarterCar::State x{0.5, 0.3, 0.01, -0.2};  // deflection 0.49 m > z_M = 0.3 m
  const QuarterCarRoad road{0.05, 0.0};             // the tire compressed
  EXPECT_EQ(contact.Derivatives(x, road, 100.0), linear.Derivatives(x, road, 100.0));
  physics.end_stops = EndStops::kProgressive;
  const QuarterCar stopped(p, physics);
  EXPECT_LT(stopped.Derivatives(x, road, 100.0)[QuarterCar::kBodyRate],
            linear.Derivatives(x, road, 100.0)[QuarterCar::kBodyRate]);
}

TEST(QuarterCarPhysics, EndStopsHoldTheStroke) {
  // with a 0.15 m stroke the paper's road drives the deflection beyond it; the progressive
  // stops push back (their force is 0 within the stroke) and keep the peak deflection below the
  // one without them
  Scenario s = QuarterOnThePapersRoad();
  s.quarter.nominal.stroke_limit_m = s.quarter.truth.stroke_limit_m = 0.15;
  s.physics.validity_deflection_factor = 0.0;  // let the free stroke run
  const CaseRun free = RunKept(s);
  s.physics.end_stops = EndStops::kProgressive;
  const CaseRun stopped = RunKept(s);
  ASSERT_TRUE(free.status.ok()) << free.status.message;
  ASSERT_TRUE(stopped.status.ok()) << stopped.status.message;
  const double free_peak = PeakAbs(free.model_trajectory.Column("defl_m"));
  const double stopped_peak = PeakAbs(stopped.model_trajectory.Column("defl_m"));
  EXPECT_GT(free_peak, 0.15);
  EXPECT_LT(stopped_peak, free_peak);
  const std::vector<double> defl = stopped.model_trajectory.Column("defl_m");
  const std::vector<double> stop = stopped.model_trajectory.Column("stop_N");
  EXPECT_GT(PeakAbs(stop), 100.0);
  for (std::size_t i = 0; i < defl.size(); ++i) {
    if (std::abs(defl[i]) <= 0.15) {
      EXPECT_EQ(stop[i], 0.0) << i;
    }
  }
  // the linear car's file has no stop or lift-off column
  const std::vector<std::string>& names = free.model_trajectory.columns;
  EXPECT_EQ(std::find(names.begin(), names.end(), "stop_N"), names.end());
}

}  // namespace
}  // namespace suspsim
