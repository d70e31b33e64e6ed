#include "suspsim/road/road.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace suspsim {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr double kTwoPi = 2.0 * 3.141592653589793;

// Central finite difference of a road height, for checking the exact velocities.
template <class Height>
double CentralDifference(const Height& height, double t_s, double dt_s) {
  return (height(t_s + dt_s) - height(t_s - dt_s)) / (2.0 * dt_s);
}

// ---- sine ----------------------------------------------------------------------------------

TEST(SineRoadTest, ValuesAndExactVelocities) {
  const SineRoad sine{.amplitude_m = 0.2, .frequency_Hz = 2.0, .rear_phase_rad = 0.7};
  const RoadProfile road = sine;
  const double omega = kTwoPi * 2.0;
  for (const double t : {0.0, 0.01, 0.123, 0.37, 1.0, 2.71828, 14.9}) {
    const RoadInput in = EvaluateRoad(road, t);
    EXPECT_NEAR(in.z_front_m, 0.2 * std::sin(omega * t), 1e-14) << t;
    EXPECT_NEAR(in.z_rear_m, 0.2 * std::sin(omega * t + 0.7), 1e-14) << t;
    EXPECT_NEAR(in.zdot_front_m_per_s, 0.2 * omega * std::cos(omega * t), 1e-13) << t;
    EXPECT_NEAR(in.zdot_rear_m_per_s, 0.2 * omega * std::cos(omega * t + 0.7), 1e-13) << t;
    // Truncation error dt^2/6 A omega^3 ~ 7e-11 and rounding 1e-16 A / dt ~ 2e-11 m/s.
    const double dt = 1e-6;
    EXPECT_NEAR(in.zdot_front_m_per_s,
                CentralDifference([&](double s) { return EvaluateRoad(road, s).z_front_m; }, t, dt),
                1e-8);
    EXPECT_NEAR(in.zdot_rear_m_per_s,
                CentralDifference([&](double s) { return EvaluateRoad(road, s).z_rear_m; }, t, dt),
                1e-8);
  }
}

TEST(SineRoadTest, DefaultRearIsInAntiphase) {
  const RoadProfile road = SineRoad{};             // A = 0.2 m, 2 Hz, phase pi
  const RoadInput in = EvaluateRoad(road, 0.125);  // quarter period: front at its crest
  EXPECT_NEAR(in.z_front_m, 0.2, 1e-15);
  EXPECT_NEAR(in.z_rear_m, -0.2, 1e-15);
  EXPECT_TRUE(RoadBreakpoints(road, 10.0).empty());
}

TEST(FlatRoadTest, IsZeroEverywhere) {
  const RoadInput in = EvaluateRoad(RoadProfile{FlatRoad{}}, 3.0);
  EXPECT_EQ(in.z_front_m, 0.0);
  EXPECT_EQ(in.z_rear_m, 0.0);
  EXPECT_EQ(in.zdot_front_m_per_s, 0.0);
  EXPECT_EQ(in.zdot_rear_m_per_s, 0.0);
  EXPECT_TRUE(RoadBreakpoints(RoadProfile{FlatRoad{}}, 10.0).empty());
}

// ---- bump ----------------------------------------------------------------------------------

TEST(BumpRoadTest, PeakLengthAndZeroOutside) {
  const BumpRoad bump;  // A = 0.1 m, L = 5 m, V = 12.5 m/s, t0 = 0.5 s, wheelbase 2.7 m
  const RoadProfile road = bump;
  const double duration = bump.length_m / bump.speed_m_per_s;  // 0.4 s
  const RoadInput peak = EvaluateRoad(road, bump.start_s + 0.5 * duration);
  EXPECT_DOUBLE_EQ(peak.z_front_m, 0.1);
  EXPECT_NEAR(peak.zdot_front_m_per_s, 0.0, 1e-14);
  EXPECT_EQ(peak.z_rear_m, 0.0);  // the rear reaches the bump 0.216 s later

  EXPECT_EQ(EvaluateRoad(road, bump.start_s - 1e-9).z_front_m, 0.0);
  EXPECT_EQ(EvaluateRoad(road, bump.start_s - 1e-9).zdot_front_m_per_s, 0.0);
  EXPECT_GT(EvaluateRoad(road, bump.start_s + 1e-4).z_front_m, 0.0);
  EXPECT_GT(EvaluateRoad(road, bump.start_s + duration - 1e-4).z_front_m, 0.0);
  const RoadInput after = EvaluateRoad(road, bump.start_s + duration + 1e-9);
  EXPECT_EQ(after.z_front_m, 0.0);
  EXPECT_EQ(after.zdot_front_m_per_s, 0.0);
  EXPECT_EQ(EvaluateRoad(road, 0.0).z_front_m, 0.0);
  EXPECT_EQ(EvaluateRoad(road, 10.0).z_rear_m, 0.0);
}

TEST(BumpRoadTest, RearIsDelayedByWheelbaseOverSpeed) {
  const BumpRoad bump;
  const RoadProfile road = bump;
  const double delay = bump.wheelbase_m / bump.speed_m_per_s;  // 0.216 s
  for (const double tau : {0.0, 0.05, 0.1, 0.2, 0.3, 0.35, 0.4}) {
    const RoadInput front = EvaluateRoad(road, bump.start_s + tau);
    const RoadInput rear = EvaluateRoad(road, bump.start_s + delay + tau);
    EXPECT_NEAR(rear.z_rear_m, front.z_front_m, 1e-14) << tau;
    EXPECT_NEAR(rear.zdot_rear_m_per_s, front.zdot_front_m_per_s, 1e-12) << tau;
  }
  EXPECT_DOUBLE_EQ(EvaluateRoad(road, bump.start_s + delay + 0.2).z_rear_m, 0.1);
}

TEST(BumpRoadTest, VelocityIsExactAndC1AtTheEdges) {
  const BumpRoad bump;
  const RoadProfile road = bump;
  const double duration = bump.length_m / bump.speed_m_per_s;
  const double omega = kTwoPi / duration;  // rad/s
  const double a = bump.height_m;
  for (const double tau : {0.03, 0.1, 0.17, 0.26, 0.39}) {
    const double t = bump.start_s + tau;
    EXPECT_NEAR(
        EvaluateRoad(road, t).zdot_front_m_per_s,
        CentralDifference([&](double s) { return EvaluateRoad(road, s).z_front_m; }, t, 1e-6),
        1e-8);
  }
  // Near each edge z ~ A omega^2 eps^2 / 4 and |zdot| ~ A omega^2 eps / 2, both -> 0 like the
  // zero outside: height and velocity are continuous (C1), the acceleration jumps.
  for (const double eps : {1e-3, 1e-5, 1e-7}) {
    const RoadInput start = EvaluateRoad(road, bump.start_s + eps);
    const RoadInput end = EvaluateRoad(road, bump.start_s + duration - eps);
    // 1 - cos(omega eps) cancels: ~1e-4 relative rounding at eps = 1e-7.
    EXPECT_NEAR(start.z_front_m / (a * omega * omega * eps * eps / 4.0), 1.0, 1e-3) << eps;
    EXPECT_NEAR(start.zdot_front_m_per_s / (a * omega * omega * eps / 2.0), 1.0, 1e-4) << eps;
    EXPECT_NEAR(end.z_front_m / (a * omega * omega * eps * eps / 4.0), 1.0, 1e-3) << eps;
    EXPECT_NEAR(end.zdot_front_m_per_s / (-a * omega * omega * eps / 2.0), 1.0, 1e-4) << eps;
  }
}

TEST(BumpRoadTest, BreakpointsAreTheEdgesAtBothWheels) {
  const BumpRoad bump;
  const RoadProfile road = bump;
  const double duration = bump.length_m / bump.speed_m_per_s;
  const double rear_start = bump.start_s + bump.wheelbase_m / bump.speed_m_per_s;
  const std::vector<double> expected = {bump.start_s, rear_start, bump.start_s + duration,
                                        rear_start + duration};
  std::vector<double> sorted = expected;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(RoadBreakpoints(road, 15.0), sorted);  // 0.5, 0.716, 0.9, 1.116 exactly
  EXPECT_DOUBLE_EQ(sorted[1], 0.716);
  EXPECT_DOUBLE_EQ(sorted[3], 1.116);
  // Only times strictly inside (0, t_end).
  EXPECT_EQ(RoadBreakpoints(road, 0.8), (std::vector<double>{0.5, rear_start}));
  BumpRoad at_zero = bump;
  at_zero.start_s = 0.0;
  EXPECT_EQ(RoadBreakpoints(RoadProfile{at_zero}, 15.0).front(), 2.7 / 12.5);  // not t0 = 0
  // Coincident edges appear once: rear start == front end when wheelbase == L.
  BumpRoad coincident = bump;
  coincident.wheelbase_m = coincident.length_m;
  EXPECT_EQ(RoadBreakpoints(RoadProfile{coincident}, 15.0).size(), 3u);
}

// ---- spline --------------------------------------------------------------------------------

SampledRoad MakeSampled(double start_m, double spacing_m, const std::vector<double>& heights,
                        double speed_m_per_s = 1.0, double wheelbase_m = 0.0) {
  SampledRoad road;
  road.start_m = start_m;
  road.spacing_m = spacing_m;
  road.speed_m_per_s = speed_m_per_s;
  road.wheelbase_m = wheelbase_m;
  road.height_m = heights;
  PrepareSpline(road);
  return road;
}

TEST(SplineTest, ThreePointsByHand) {
  // y = 0, 1, 0 at h = 1: 4 M1 = 6 (0 - 2 + 0) gives M1 = -3;
  // S(0.5) = 0.5 + (1/6)(0.125 - 0.5)(-3) = 0.6875, S'(0.5) = 1 + (1/6)(0.75 - 1)(-3) = 1.125.
  const SampledRoad road = MakeSampled(0.0, 1.0, {0.0, 1.0, 0.0});
  EXPECT_EQ(road.second_derivative_per_m, (std::vector<double>{0.0, -3.0, 0.0}));
  const ProfileSample mid = EvaluateProfile(road, 0.5);
  EXPECT_DOUBLE_EQ(mid.height_m, 0.6875);
  EXPECT_DOUBLE_EQ(mid.slope_m_per_m, 1.125);
  EXPECT_DOUBLE_EQ(EvaluateProfile(road, 1.5).height_m, 0.6875);
  EXPECT_DOUBLE_EQ(EvaluateProfile(road, 1.5).slope_m_per_m, -1.125);
  EXPECT_DOUBLE_EQ(EvaluateProfile(road, 1.0).height_m, 1.0);
  EXPECT_NEAR(EvaluateProfile(road, 1.0).slope_m_per_m, 0.0, 1e-15);
}

TEST(SplineTest, LineIsExactEverywhere) {
  std::vector<double> y;
  for (int k = 0; k <= 20; ++k) y.push_back(0.3 - 0.02 * (5.0 + 0.5 * k));
  const SampledRoad road = MakeSampled(5.0, 0.5, y);
  for (const double m : road.second_derivative_per_m) EXPECT_NEAR(m, 0.0, 1e-13);
  for (double x = 5.0; x <= 15.0; x += 0.173) {
    const ProfileSample p = EvaluateProfile(road, x);
    EXPECT_NEAR(p.height_m, 0.3 - 0.02 * x, 1e-15) << x;
    EXPECT_NEAR(p.slope_m_per_m, -0.02, 1e-13) << x;
  }
}

TEST(SplineTest, CubicIsReproducedAwayFromTheNaturalEnds) {
  // The natural end condition S'' = 0 is wrong for x^3 (S'' = 6x), but the error in the
  // moments decays by 2 - sqrt(3) = 0.27 per knot, so 30 knots in it is below 1e-15.
  const double h = 0.1;
  std::vector<double> y;
  for (int k = 0; k <= 100; ++k) y.push_back(std::pow(k * h, 3) / 100.0);
  const SampledRoad road = MakeSampled(0.0, h, y);
  EXPECT_EQ(road.second_derivative_per_m.front(), 0.0);
  EXPECT_EQ(road.second_derivative_per_m.back(), 0.0);
  for (double x = 3.0; x <= 7.0; x += 0.0371) {
    const ProfileSample p = EvaluateProfile(road, x);
    EXPECT_NEAR(p.height_m, x * x * x / 100.0, 1e-13) << x;
    EXPECT_NEAR(p.slope_m_per_m, 3.0 * x * x / 100.0, 1e-12) << x;
  }
  for (int k = 30; k <= 70; ++k) {
    EXPECT_NEAR(road.second_derivative_per_m[k], 6.0 * k * h / 100.0, 1e-11) << k;
  }
  // It still interpolates the samples at the ends.
  EXPECT_DOUBLE_EQ(EvaluateProfile(road, 10.0).height_m, 10.0);
  EXPECT_NEAR(EvaluateProfile(road, 0.1).height_m, 1e-5, 1e-17);
}

TEST(SplineTest, MomentsSatisfyTheContinuityEquationsAndSlopeIsContinuous) {
  const double h = 0.05;
  std::vector<double> y;
  std::mt19937_64 gen(42);
  for (int k = 0; k < 200; ++k) y.push_back(static_cast<double>(gen() >> 11) * 0x1.0p-53 * 0.01);
  const SampledRoad road = MakeSampled(-1.0, h, y);
  const std::vector<double>& m = road.second_derivative_per_m;
  for (std::size_t i = 1; i + 1 < y.size(); ++i) {
    const double residual =
        m[i - 1] + 4.0 * m[i] + m[i + 1] - 6.0 * (y[i + 1] - 2.0 * y[i] + y[i - 1]) / (h * h);
    EXPECT_NEAR(residual, 0.0, 1e-10) << i;  // terms are ~ 6 * 0.01 / 0.0025 = 24
    const double x = -1.0 + static_cast<double>(i) * h;
    const double eps = 1e-10;
    const ProfileSample left = EvaluateProfile(road, x - eps);
    const ProfileSample right = EvaluateProfile(road, x + eps);
    EXPECT_NEAR(left.height_m, y[i], 1e-9) << i;
    // Slope continuity: |S''| < ~100 /m here, so the two sides differ by < 2 eps |S''| = 2e-8.
    EXPECT_NEAR(left.slope_m_per_m, right.slope_m_per_m, 1e-7) << i;
  }
}

TEST(SplineTest, OutOfRangeHoldsEndsAndRearIsDelayed) {
  // Samples on [10, 14] m; V = 2 m/s, wheelbase 1 m.
  const SampledRoad sampled = MakeSampled(10.0, 1.0, {0.1, 0.3, -0.2, 0.05, 0.4}, 2.0, 1.0);
  const RoadProfile road = sampled;
  const RoadInput before = EvaluateRoad(road, 4.9);  // front at 9.8 m, rear at 8.8 m
  EXPECT_EQ(before.z_front_m, 0.1);
  EXPECT_EQ(before.zdot_front_m_per_s, 0.0);
  EXPECT_EQ(before.z_rear_m, 0.1);
  const RoadInput after = EvaluateRoad(road, 7.6);  // front at 15.2, rear at 14.2
  EXPECT_EQ(after.z_front_m, 0.4);
  EXPECT_EQ(after.zdot_front_m_per_s, 0.0);
  EXPECT_EQ(after.z_rear_m, 0.4);
  EXPECT_EQ(after.zdot_rear_m_per_s, 0.0);
  // At the ends the slope is right-continuous: the spline's at the start, zero at the end.
  EXPECT_EQ(EvaluateProfile(sampled, 10.0).height_m, 0.1);
  EXPECT_EQ(EvaluateProfile(sampled, 10.0).slope_m_per_m,
            EvaluateProfile(sampled, std::nextafter(10.0, 11.0)).slope_m_per_m);
  EXPECT_NE(EvaluateProfile(sampled, 10.0).slope_m_per_m, 0.0);
  EXPECT_EQ(EvaluateProfile(sampled, 14.0).height_m, 0.4);
  EXPECT_EQ(EvaluateProfile(sampled, 14.0).slope_m_per_m, 0.0);
  EXPECT_NEAR(EvaluateProfile(sampled, 14.0 - 1e-12).height_m, 0.4, 1e-11);
  const RoadInput knot = EvaluateRoad(road, 6.0);  // front at 12 m (sample 2), rear at 11 m
  EXPECT_DOUBLE_EQ(knot.z_front_m, -0.2);
  EXPECT_DOUBLE_EQ(knot.z_rear_m, 0.3);
  for (const double t : {5.3, 5.77, 6.41, 6.9}) {
    const RoadInput later = EvaluateRoad(road, t + 0.5);  // delay = wheelbase / V = 0.5 s
    const RoadInput now = EvaluateRoad(road, t);
    EXPECT_NEAR(later.z_rear_m, now.z_front_m, 1e-14) << t;
    EXPECT_NEAR(later.zdot_rear_m_per_s, now.zdot_front_m_per_s, 1e-13) << t;
    EXPECT_NEAR(now.zdot_front_m_per_s, 2.0 * EvaluateProfile(sampled, 2.0 * t).slope_m_per_m,
                1e-15);
  }
  // Entry and exit of each wheel: 10/2, (10+1)/2, 14/2, (14+1)/2.
  EXPECT_EQ(RoadBreakpoints(road, 100.0), (std::vector<double>{5.0, 5.5, 7.0, 7.5}));
  EXPECT_EQ(RoadBreakpoints(road, 7.0), (std::vector<double>{5.0, 5.5}));
}

TEST(SplineTest, WithoutMomentsIsPiecewiseLinearAndDegenerateRoadsAreSafe) {
  SampledRoad sampled;
  sampled.start_m = 0.0;
  sampled.spacing_m = 1.0;
  sampled.height_m = {0.0, 1.0, 0.0};
  EXPECT_DOUBLE_EQ(EvaluateProfile(sampled, 0.25).height_m, 0.25);
  EXPECT_DOUBLE_EQ(EvaluateProfile(sampled, 1.5).slope_m_per_m, -1.0);
  EXPECT_THAT([&] { Validate(RoadProfile{sampled}); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("PrepareSpline")));
  sampled.height_m = {0.2};
  EXPECT_EQ(EvaluateProfile(sampled, 5.0).height_m, 0.2);
  sampled.height_m.clear();
  EXPECT_EQ(EvaluateProfile(sampled, 5.0).height_m, 0.0);
  EXPECT_EQ(EvaluateRoad(RoadProfile{sampled}, 1.0).z_front_m, 0.0);
}

TEST(SplineTest, VelocityMatchesFiniteDifferencesOnAnIsoRoad) {
  Iso8608Spec spec;
  spec.length_m = 60.0;
  const RoadProfile road = MakeIso8608Road(spec);
  for (const double t : {0.1, 0.77, 1.3, 2.05, 2.6}) {
    const RoadInput in = EvaluateRoad(road, t);
    // V = 20 m/s, dt = 1e-6 s: truncation dt^2/6 V^3 |h'''| and rounding 1e-16 |z| / dt are
    // both below 1e-8 m/s; |zdot| is ~ 0.3 m/s.
    EXPECT_NEAR(
        in.zdot_front_m_per_s,
        CentralDifference([&](double s) { return EvaluateRoad(road, s).z_front_m; }, t, 1e-6), 1e-7)
        << t;
    EXPECT_NEAR(
        in.zdot_rear_m_per_s,
        CentralDifference([&](double s) { return EvaluateRoad(road, s).z_rear_m; }, t, 1e-6), 1e-7)
        << t;
  }
}

TEST(SplineTest, PrepareSplineRejectsBadInput) {
  SampledRoad road;
  road.height_m = {1.0};
  EXPECT_THAT([&] { PrepareSpline(road); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("at least 2")));
  road.height_m = {1.0, 2.0};
  road.spacing_m = 0.0;
  EXPECT_THAT([&] { PrepareSpline(road); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("spacing_m = 0")));
  road.spacing_m = -0.1;
  EXPECT_THROW(PrepareSpline(road), std::invalid_argument);
  road.spacing_m = 0.1;
  road.height_m = {1.0, std::nan(""), 2.0};
  EXPECT_THAT([&] { PrepareSpline(road); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("height_m[1]")));
}

// ---- validation of the analytic roads -----------------------------------------------------

TEST(RoadValidateTest, NamesTheField) {
  EXPECT_NO_THROW(Validate(RoadProfile{BumpRoad{}}));
  EXPECT_NO_THROW(Validate(RoadProfile{SineRoad{}}));
  EXPECT_NO_THROW(Validate(RoadProfile{FlatRoad{}}));
  BumpRoad bump;
  bump.speed_m_per_s = 0.0;
  EXPECT_THAT([&] { Validate(RoadProfile{bump}); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("BumpRoad.speed_m_per_s = 0")));
  SineRoad sine;
  sine.frequency_Hz = -1.0;
  EXPECT_THAT([&] { Validate(RoadProfile{sine}); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("SineRoad.frequency_Hz = -1")));
}

// ---- ISO 8608 ------------------------------------------------------------------------------

TEST(Iso8608Test, ClassCentres) {
  const double expected[] = {16e-6, 64e-6, 256e-6, 1024e-6, 4096e-6, 16384e-6, 65536e-6, 262144e-6};
  const char classes[] = "ABCDEFGH";
  for (int k = 0; k < 8; ++k) {
    EXPECT_EQ(Iso8608ClassCentre_m3(classes[k]), expected[k]) << classes[k];
    EXPECT_EQ(Iso8608ClassCentre_m3(static_cast<char>(classes[k] - 'A' + 'a')), expected[k]);
    EXPECT_DOUBLE_EQ(Iso8608ClassCentre_m3(classes[k]), 16e-6 * std::pow(4.0, k));
  }
  for (const char bad : {'I', 'i', '@', 'Z', '0', ' ', '\0'}) {
    EXPECT_THAT([&] { Iso8608ClassCentre_m3(bad); },
                ThrowsMessage<std::invalid_argument>(HasSubstr("A, B, C, D, E, F, G, H")))
        << static_cast<int>(bad);
  }
}

TEST(Iso8608Test, ValidateNamesFieldValueAndRange) {
  EXPECT_NO_THROW(Validate(Iso8608Spec{}));
  auto expect_error = [](Iso8608Spec spec, const std::string& text) {
    EXPECT_THAT([&] { MakeIso8608Road(spec); },
                ThrowsMessage<std::invalid_argument>(HasSubstr(text)));
  };
  Iso8608Spec spec;
  spec.road_class = 'X';
  expect_error(spec, "'X'");
  spec = {};
  spec.speed_m_per_s = -1.0;
  expect_error(spec, "Iso8608Spec.speed_m_per_s = -1 is invalid; allowed: finite and > 0");
  spec = {};
  spec.length_m = std::nan("");
  expect_error(spec, "Iso8608Spec.length_m = nan");
  spec = {};
  spec.n_max_cycle_per_m = 0.01;
  expect_error(spec, "Iso8608Spec.n_max_cycle_per_m = 0.01 is invalid; allowed: greater than");
  spec = {};
  spec.spacing_m = 0.5;  // Nyquist 1 cycle/m < 2.83
  expect_error(spec, "Nyquist");
  spec = {};
  spec.num_components = 0;
  expect_error(spec, "num_components = 0");
  spec = {};
  spec.wheelbase_m = 500.0;
  expect_error(spec, "Iso8608Spec.wheelbase_m = 500");
  // the cost cap: 1e6 components x 40000 samples = 4e10 terms > 1e10; 1e6 x 8000 passes
  spec = {};
  spec.num_components = 1'000'000;
  spec.length_m = 2000.0;
  expect_error(spec, "4e+10 component-samples; allowed: at most 1e+10");
  spec.length_m = 400.0;
  EXPECT_NO_THROW(Validate(spec));
}

// Direct evaluation of the documented sum, for comparison with the synthesised samples.
double DirectIsoSum(const Iso8608Spec& spec, double s_m) {
  std::mt19937_64 gen(spec.seed);
  const double dn = (spec.n_max_cycle_per_m - spec.n_min_cycle_per_m) / spec.num_components;
  const double gd0 = Iso8608ClassCentre_m3(spec.road_class);
  double sum = 0.0;
  for (int i = 0; i < spec.num_components; ++i) {
    const double phase = static_cast<double>(gen() >> 11) * 0x1.0p-53 * kTwoPi;
    const double n = spec.n_min_cycle_per_m + (i + 0.5) * dn;
    const double gd = gd0 * std::pow(n / 0.1, -2.0);
    sum += std::sqrt(2.0 * gd * dn) * std::cos(kTwoPi * n * s_m + phase);
  }
  return sum;
}

TEST(Iso8608Test, SamplesAreTheDocumentedSumOfCosines) {
  Iso8608Spec spec;  // class C, 400 m at 0.05 m, 2000 components, seed 1
  spec.seed = 12345;
  const SampledRoad road = MakeIso8608Road(spec);
  ASSERT_EQ(road.height_m.size(), 8001u);
  EXPECT_EQ(road.start_m, -spec.wheelbase_m);
  EXPECT_EQ(road.spacing_m, spec.spacing_m);
  EXPECT_EQ(road.speed_m_per_s, spec.speed_m_per_s);
  EXPECT_EQ(road.wheelbase_m, spec.wheelbase_m);
  EXPECT_EQ(road.second_derivative_per_m.size(), road.height_m.size());
  // The phasor recurrence, re-anchored every 256 samples, matches the direct sum to rounding.
  for (const std::size_t k : {0u, 1u, 255u, 256u, 3333u, 8000u}) {
    EXPECT_NEAR(road.height_m[k], DirectIsoSum(spec, static_cast<double>(k) * 0.05), 1e-13) << k;
  }
  // At t = 0 the rear wheel is on the first sample; the front on the sample at the wheelbase.
  const RoadInput at_zero = EvaluateRoad(RoadProfile{road}, 0.0);
  EXPECT_EQ(at_zero.z_rear_m, road.height_m[0]);
  EXPECT_NEAR(at_zero.z_front_m, DirectIsoSum(spec, spec.wheelbase_m), 1e-12);
}

TEST(Iso8608Test, SameSeedSameProfileDifferentSeedDifferentProfile) {
  Iso8608Spec spec;
  spec.length_m = 100.0;
  spec.seed = 7;
  const SampledRoad a = MakeIso8608Road(spec);
  const SampledRoad b = MakeIso8608Road(spec);
  EXPECT_EQ(a.height_m, b.height_m);  // bitwise
  EXPECT_TRUE(a == b);
  spec.seed = 8;
  const SampledRoad c = MakeIso8608Road(spec);
  double max_difference = 0.0;
  for (std::size_t k = 0; k < a.height_m.size(); ++k) {
    max_difference = std::max(max_difference, std::abs(a.height_m[k] - c.height_m[k]));
  }
  EXPECT_GT(max_difference, 5e-3);  // profiles of rms 15 mm, independent phases
  spec.seed = 7;
  spec.road_class = 'c';
  EXPECT_EQ(MakeIso8608Road(spec).height_m, a.height_m);
  spec.road_class = 'D';  // 4 times the PSD: twice the amplitude, same phases
  const SampledRoad d = MakeIso8608Road(spec);
  for (const std::size_t k : {0u, 100u, 1999u}) {
    EXPECT_NEAR(d.height_m[k], 2.0 * a.height_m[k], 1e-14) << k;
  }
}

// Class C at 20 m/s, the default band (0.011..2.83 cycle/m, 2000 components, dn = 1.41e-3),
// synthesised once for the two spectral tests: one period 1/dn = 709.5 m of the line spectrum
// (all n_i - n_j are multiples of dn) plus one Welch segment.
constexpr double kSpectrumSpeed = 20.0;
constexpr double kSpectrumSegment_m = 100.0;
constexpr double kClassC = 256e-6;

struct SpectrumRoad {
  SampledRoad road;
  double dn = 0.0;
  double period_m = 0.0;
};

const SpectrumRoad& GetSpectrumRoad() {
  static const SpectrumRoad cached = [] {
    Iso8608Spec spec;
    spec.road_class = 'C';
    spec.speed_m_per_s = kSpectrumSpeed;
    spec.seed = 2024;
    SpectrumRoad out;
    out.dn = (spec.n_max_cycle_per_m - spec.n_min_cycle_per_m) / spec.num_components;
    out.period_m = 1.0 / out.dn;
    spec.length_m = out.period_m + kSpectrumSegment_m + spec.wheelbase_m + 1.0;
    out.road = MakeIso8608Road(spec);
    return out;
  }();
  return cached;
}

// The ISO 8608 displacement PSD, estimated from the front-wheel velocity zdot(t) that the
// simulator sees: G_z(f) = G_zdot(f) / (2 pi f)^2 must equal Gd(f / V) / V (spec: x = V t).
// The estimate is pre-whitened (for waviness 2 the velocity PSD is flat, 4 pi^2 n0^2 V Gd(n0),
// so window leakage from the steep low band cannot bias it) and Welch-averaged: K = 28 Hann
// segments of 100 m whose starts are spread uniformly over one period 1/dn of the line
// spectrum. With that choice the cross terms between any two lines closer than K dn = 0.04
// cycle/m cancel exactly, whatever the phases, and the average is the line powers Gd(n_i) dn
// smoothed by the Hann kernel (~14 lines wide). What is left (far-line leakage, negative-
// frequency images, spline derivative error near n_max) is ~1 %: over seeds 1..200 the worst
// of the 30 ratios was 1.2 %. A plain Welch average not aligned to the period scatters by
// 10-30 % per frequency (few lines per resolution cell), so it could not tell a 20 % error.
// The band edges are not tested: the 100 m segments resolve 2/T = 0.02 cycle/m, so the
// estimate is valid from n_min + 0.014 = 0.025 cycle/m up; 2.5 cycle/m keeps clear of n_max.
TEST(Iso8608SpectrumTest, DisplacementPsdMatchesGdAcrossTheBand) {
  const SpectrumRoad& spectrum = GetSpectrumRoad();
  const RoadProfile road = spectrum.road;
  const double period_m = spectrum.period_m;
  const double dt = 1.0 / 200.0;  // 0.1 m; Nyquist 100 Hz = 5 cycle/m > n_max
  const std::size_t seg_samples =
      static_cast<std::size_t>(kSpectrumSegment_m / kSpectrumSpeed / dt);  // 1000
  const int num_segments = 28;
  const std::size_t num_samples =
      static_cast<std::size_t>((period_m + kSpectrumSegment_m) / kSpectrumSpeed / dt) + 1;
  std::vector<double> zdot(num_samples);
  for (std::size_t k = 0; k < num_samples; ++k) {
    zdot[k] = EvaluateRoad(road, static_cast<double>(k) * dt).zdot_front_m_per_s;
  }
  std::vector<double> window(seg_samples);
  double window_power = 0.0;
  for (std::size_t k = 0; k < seg_samples; ++k) {
    const double s =
        std::sin(kTwoPi / 2.0 * (static_cast<double>(k) + 0.5) / static_cast<double>(seg_samples));
    window[k] = s * s;
    window_power += window[k] * window[k];
  }

  const int num_frequencies = 30;
  const double n_lo = 0.025;
  const double n_hi = 2.5;
  double worst = 0.0;
  for (int j = 0; j < num_frequencies; ++j) {
    const double n = n_lo * std::pow(n_hi / n_lo, j / (num_frequencies - 1.0));  // cycle/m
    const double f = n * kSpectrumSpeed;                                         // Hz
    const std::complex<double> rotation = std::polar(1.0, -kTwoPi * f * dt);
    double sum = 0.0;
    for (int m = 0; m < num_segments; ++m) {
      const auto first =
          static_cast<std::size_t>(std::lround(m * period_m / num_segments / kSpectrumSpeed / dt));
      std::complex<double> x = 0.0;
      std::complex<double> phasor = 1.0;
      for (std::size_t k = 0; k < seg_samples; ++k) {
        x += window[k] * zdot[first + k] * phasor;
        phasor *= rotation;
      }
      sum += 2.0 * std::norm(x) * dt / window_power;  // one-sided PSD, (m/s)^2/Hz
    }
    const double g_zdot = sum / num_segments;
    const double g_z = g_zdot / ((kTwoPi * f) * (kTwoPi * f));  // m^2/Hz
    const double expected = kClassC * std::pow(n / 0.1, -2.0) / kSpectrumSpeed;
    EXPECT_NEAR(g_z / expected, 1.0, 0.05) << "n = " << n << " cycle/m, f = " << f << " Hz";
    worst = std::max(worst, std::abs(g_z / expected - 1.0));
  }
  ::testing::Test::RecordProperty("worst_relative_psd_error", std::to_string(worst));
}

// The height variance over one period 1/dn of the profile equals the band integral of Gd,
// Gd(n0) n0^2 (1/n_min - 1/n_max) = 2.318e-4 m^2 (rms 15.2 mm). Over exactly one period the
// difference-frequency cross terms vanish; the sum-frequency terms (>= 2 n_min) do not, and
// leave a random error of rms 0.9 % (seeds 1..500: worst 4.75 %); the midpoint sum differs
// from the integral by -(dn / n_min)^2 / 12 = -0.14 %. Tolerance 6 %.
TEST(Iso8608SpectrumTest, HeightVarianceIsTheBandIntegral) {
  const SpectrumRoad& spectrum = GetSpectrumRoad();
  const SampledRoad& road = spectrum.road;
  const double period_m = spectrum.period_m;
  const std::size_t count = static_cast<std::size_t>(std::ceil(period_m / road.spacing_m));
  ASSERT_LE(count, road.height_m.size());
  double mean = 0.0;
  double mean_square = 0.0;
  for (std::size_t k = 0; k < count; ++k) {
    mean += road.height_m[k];
    mean_square += road.height_m[k] * road.height_m[k];
  }
  mean /= static_cast<double>(count);
  mean_square /= static_cast<double>(count);
  const double variance = mean_square - mean * mean;
  const double expected = kClassC * 0.1 * 0.1 * (1.0 / 0.011 - 1.0 / 2.83);
  EXPECT_NEAR(expected, 2.318e-4, 1e-7);
  EXPECT_NEAR(variance / expected, 1.0, 0.06);
}

// ---- measured road -------------------------------------------------------------------------

std::filesystem::path WriteTempFile(const std::string& name, const std::string& content) {
  const std::filesystem::path path = std::filesystem::path(::testing::TempDir()) / name;
  std::ofstream out(path, std::ios::binary);
  out << content;
  return path;
}

void ExpectLoadError(const std::filesystem::path& path, const std::string& where,
                     const std::string& what) {
  EXPECT_THAT([&] { LoadMeasuredRoad(path, 20.0, 2.7); },
              ThrowsMessage<std::runtime_error>(
                  ::testing::AllOf(HasSubstr(path.string() + where), HasSubstr(what))))
      << path;
}

TEST(MeasuredRoadTest, UniformRowsAreSplinedOnTheirOwnGrid) {
  const auto path =
      WriteTempFile("road_test_uniform.csv",
                    "# synthetic\r\ndistance_m,height_m\r\n100, 0.0\r\n 100.5 ,0.1\r\n"
                    "\r\n# a comment in the middle\r\n101.0,0.3\r\n101.5,+0.2\r\n");
  const SampledRoad road = LoadMeasuredRoad(path, 15.0, 2.5, 0.05);
  EXPECT_EQ(road.start_m, 100.0);
  EXPECT_EQ(road.spacing_m, 0.5);
  EXPECT_EQ(road.speed_m_per_s, 15.0);
  EXPECT_EQ(road.wheelbase_m, 2.5);
  EXPECT_EQ(road.height_m, (std::vector<double>{0.0, 0.1, 0.3, 0.2}));
  EXPECT_EQ(road.second_derivative_per_m.size(), 4u);
  EXPECT_DOUBLE_EQ(EvaluateProfile(road, 101.0).height_m, 0.3);
  // Between the knots the spline differs from the chord (it has curvature).
  EXPECT_GT(std::abs(EvaluateProfile(road, 100.75).height_m - 0.2), 1e-3);
}

TEST(MeasuredRoadTest, NonUniformRowsAreResampledLinearly) {
  // No header; the 0.2 m tail beyond the last grid point (3.0 m) is dropped.
  const auto path = WriteTempFile("road_test_nonuniform.csv", "0,0\n1,1\n3,5\n3.2,5.2\n");
  const SampledRoad road = LoadMeasuredRoad(path, 20.0, 2.7, 0.5);
  EXPECT_EQ(road.start_m, 0.0);
  EXPECT_EQ(road.spacing_m, 0.5);
  ASSERT_EQ(road.height_m.size(), 7u);
  const double expected[] = {0.0, 0.5, 1.0, 2.0, 3.0, 4.0, 5.0};
  for (std::size_t k = 0; k < 7; ++k) EXPECT_DOUBLE_EQ(road.height_m[k], expected[k]) << k;
}

TEST(MeasuredRoadTest, ErrorsNameTheFileAndLine) {
  const auto missing = std::filesystem::path(::testing::TempDir()) / "road_test_missing.csv";
  std::filesystem::remove(missing);
  EXPECT_THAT([&] { LoadMeasuredRoad(missing, 20.0, 2.7); },
              ThrowsMessage<std::runtime_error>(HasSubstr(missing.string() + ": cannot open")));

  ExpectLoadError(
      WriteTempFile("road_test_bad_height.csv", "distance_m,height_m\n0,0\n1,abc\n2,0\n"),
      ":3:", "height 'abc' is not a number");
  ExpectLoadError(WriteTempFile("road_test_bad_distance.csv", "# c\n0,0\n1x,0.1\n"),
                  ":3:", "distance '1x' is not a number");
  ExpectLoadError(WriteTempFile("road_test_decreasing.csv", "0,0\n1,0\n2,0\n1.5,0\n"),
                  ":4:", "strictly increasing");
  ExpectLoadError(WriteTempFile("road_test_repeated.csv", "0,0\n1,0\n1,0\n"),
                  ":3:", "strictly increasing");
  ExpectLoadError(WriteTempFile("road_test_single.csv", "distance_m,height_m\n0,0.01\n"),
                  ":2:", "at least 2 rows");
  ExpectLoadError(WriteTempFile("road_test_empty.csv", ""), ":1:", "no data rows");
  ExpectLoadError(WriteTempFile("road_test_three_fields.csv", "0,0\n1,0,5\n"),
                  ":2:", "2 comma-separated fields");
  ExpectLoadError(WriteTempFile("road_test_one_field.csv", "0,0\n1\n"),
                  ":2:", "2 comma-separated fields");
  ExpectLoadError(WriteTempFile("road_test_nan.csv", "0,0\n1,nan\n"), ":2:", "not finite");
  ExpectLoadError(WriteTempFile("road_test_short.csv", "0,0\n0.01,0\n0.03,0\n"),
                  ":3:", "less than spacing_m");
  EXPECT_THAT([&] { LoadMeasuredRoad(WriteTempFile("road_test_ok.csv", "0,0\n1,0\n"), -1.0, 2.7); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("speed_m_per_s = -1")));
}

#ifdef SUSPSIM_SOURCE_DIR
TEST(MeasuredRoadTest, ShippedExampleLoads) {
  const SampledRoad road = LoadMeasuredRoad(
      std::filesystem::path(SUSPSIM_SOURCE_DIR) / "scenarios/roads/example_measured_road.csv", 20.0,
      2.7);
  EXPECT_EQ(road.start_m, 0.0);
  EXPECT_EQ(road.spacing_m, 0.25);
  EXPECT_EQ(road.height_m.size(), 801u);  // 0..200 m
  double peak = 0.0;
  for (const double h : road.height_m) peak = std::max(peak, std::abs(h));
  EXPECT_LT(peak, 0.05);
  EXPECT_LT(EvaluateProfile(road, 131.0).height_m, -0.035);  // the pothole
}
#endif

}  // namespace
}  // namespace suspsim
