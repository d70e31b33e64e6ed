// Tests of the speed work on the right-hand side: the fdlibm sin/cos kernels of the private
// include/suspsim/vehicle/detail/fast_sincos.h against libm, and the pitch geometry and sine road
// that use them against the libm formulas they replaced.
#include "suspsim/vehicle/detail/fast_sincos.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "suspsim/road/road.h"
#include "suspsim/vehicle/half_car.h"

namespace suspsim {
namespace {

constexpr double kPi = std::numbers::pi;

/// |a - b| in units of the spacing of doubles at b (1 ulp of b).
double UlpDistance(double a, double b) {
  const double ulp =
      std::nextafter(std::abs(b), std::numeric_limits<double>::infinity()) - std::abs(b);
  return std::abs(a - b) / ulp;
}

TEST(FastSinCosTest, KernelWithinOneUlpOfLibmOnTheQuarterPeriod) {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> angle(-kPi / 4.0, kPi / 4.0);
  double worst_sin = 0.0;
  double worst_cos = 0.0;
  for (int i = 0; i < 200000; ++i) {
    // uniform angles, and small ones spread over many binades (pitch angles are small)
    const double x = i % 2 == 0 ? angle(rng) : angle(rng) * std::ldexp(1.0, -(i % 60));
    const detail::SinCosValue v = detail::SinCosKernel(x);
    if (x != 0.0) worst_sin = std::max(worst_sin, UlpDistance(v.sin, std::sin(x)));
    worst_cos = std::max(worst_cos, UlpDistance(v.cos, std::cos(x)));
  }
  EXPECT_LE(worst_sin, 1.0);
  EXPECT_LE(worst_cos, 1.0);
  for (const double x : {0.0, -0.0, 1e-300, -1e-300, kPi / 4.0, -kPi / 4.0}) {
    const detail::SinCosValue v = detail::SinCos(x);
    EXPECT_LE(std::abs(v.sin - std::sin(x)), std::abs(std::sin(x)) * 2.3e-16) << x;
    EXPECT_LE(std::abs(v.cos - std::cos(x)), 2.3e-16) << x;
  }
  EXPECT_EQ(detail::SinCos(0.0).sin, 0.0);
  EXPECT_EQ(detail::SinCos(0.0).cos, 1.0);
}

TEST(FastSinCosTest, LargeAnglesAreLibmAndNaNStaysNaN) {
  for (const double x : {0.8, -1.0, 3.0, 100.0, -1e6}) {
    EXPECT_EQ(detail::SinCos(x).sin, std::sin(x)) << x;
    EXPECT_EQ(detail::SinCos(x).cos, std::cos(x)) << x;
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(detail::SinCos(nan).sin));
  EXPECT_TRUE(std::isnan(detail::SinCos(nan).cos));
  EXPECT_TRUE(std::isnan(detail::SinCosCycles(nan).sin));
  EXPECT_TRUE(std::isnan(detail::SinCosCycles(nan).cos));
}

TEST(FastSinCosTest, CyclesMatchLibmOfTwoPiU) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> cycles(-0.5, 0.5);
  double worst = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const double u = cycles(rng);
    const detail::SinCosValue v = detail::SinCosCycles(u);
    worst = std::max({worst, std::abs(v.sin - std::sin(2.0 * kPi * u)),
                      std::abs(v.cos - std::cos(2.0 * kPi * u))});
  }
  // both round the angle 2 pi u once (to 4.4e-16 at pi): values agree to that
  EXPECT_LE(worst, 5e-16);
  // the quadrant edges
  for (const double u : {0.0, 0.125, 0.25, 0.375, 0.5, -0.125, -0.25, -0.375, -0.5}) {
    const detail::SinCosValue v = detail::SinCosCycles(u);
    EXPECT_NEAR(v.sin, std::sin(2.0 * kPi * u), 3e-16) << u;
    EXPECT_NEAR(v.cos, std::cos(2.0 * kPi * u), 3e-16) << u;
  }
  EXPECT_EQ(detail::SinCosCycles(0.25).sin, 1.0);
  EXPECT_EQ(detail::SinCosCycles(0.5).cos, -1.0);
  EXPECT_EQ(detail::RoundToInteger(2.5), 2.0);  // ties to even, like the quadrant needs
  EXPECT_EQ(detail::RoundToInteger(-3.7), -4.0);
  EXPECT_EQ(detail::RoundToInteger(1e300), 1e300);
}

TEST(FastSinCosTest, PitchGeometryEqualsTheLibmFormula) {
  const HalfCarParams p;
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 20000; ++i) {
    // pitch angles up to 0.5 rad (far beyond any run) and past pi/4 (the libm branch)
    const double psi = (i % 10 == 0 ? 1.5 : 0.5) * u(rng);
    const HalfCarState x{0.05 * u(rng), 0.5 * u(rng), psi,           2.0 * u(rng),
                         0.02 * u(rng), 1.0 * u(rng), 0.02 * u(rng), 1.0 * u(rng)};
    const SuspensionForces f = CalcSuspensionForces(p, x);
    const double s = std::sin(psi);
    const double c = std::cos(psi);
    const double a = p.cg_to_front_axle_m;
    const double b = p.cg_to_rear_axle_m;
    const double def_f = x[kZs] - a * s - x[kZuf];
    const double def_r = x[kZs] + b * s - x[kZur];
    const double front = p.spring_front_N_per_m * def_f +
                         p.damper_front_Ns_per_m * (x[kZsDot] - a * c * x[kPitchDot] - x[kZufDot]);
    const double rear = p.spring_rear_N_per_m * def_r +
                        p.damper_rear_Ns_per_m * (x[kZsDot] + b * c * x[kPitchDot] - x[kZurDot]);
    // one ulp of sin or cos, times the arm and the largest term of the sum
    const double scale = 1e-15 * (1.0 + std::abs(x[kZs]) + std::abs(x[kPitchDot]) + 1.0);
    EXPECT_NEAR(f.deflection_front_m, def_f, scale) << psi;
    EXPECT_NEAR(f.deflection_rear_m, def_r, scale) << psi;
    EXPECT_NEAR(f.front_N, front, 1e4 * scale) << psi;
    EXPECT_NEAR(f.rear_N, rear, 1e4 * scale) << psi;
  }
}

TEST(FastSinCosTest, SineRoadEqualsTheLibmFormula) {
  const SineRoad road{0.2, 2.0, kPi};
  const RoadProfile profile = road;
  for (int i = 0; i <= 200000; ++i) {
    const double t = 1e-4 * i + 1.234e-7 * (i % 7);
    const RoadInput r = EvaluateRoad(profile, t);
    const double cycles = road.frequency_Hz * t;
    const double theta = 2.0 * kPi * (cycles - std::round(cycles));
    const double a = road.amplitude_m;
    const double a_omega = a * 2.0 * kPi * road.frequency_Hz;
    const double sp = std::sin(road.rear_phase_rad);
    const double cp = std::cos(road.rear_phase_rad);
    ASSERT_NEAR(r.z_front_m, a * std::sin(theta), a * 5e-16) << t;
    ASSERT_NEAR(r.zdot_front_m_per_s, a_omega * std::cos(theta), a_omega * 5e-16) << t;
    ASSERT_NEAR(r.z_rear_m, a * (std::sin(theta) * cp + std::cos(theta) * sp), a * 1e-15) << t;
    ASSERT_NEAR(r.zdot_rear_m_per_s, a_omega * (std::cos(theta) * cp - std::sin(theta) * sp),
                a_omega * 1e-15)
        << t;
  }
  // another phase on the same thread: the remembered phase is replaced, not reused
  const RoadProfile quarter = SineRoad{0.1, 1.0, kPi / 2.0};
  const RoadInput r = EvaluateRoad(quarter, 0.0);
  EXPECT_NEAR(r.z_rear_m, 0.1, 1e-16);
  EXPECT_NEAR(EvaluateRoad(profile, 0.0).z_rear_m, 0.2 * std::sin(kPi), 1e-16);
}

}  // namespace
}  // namespace suspsim
