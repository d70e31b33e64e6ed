// The LQ trade-off curves of the nominal half car (control/lq_frontier.h): the curve is monotone,
// each point is optimal for its own rho, and no linear state feedback lies below it: the
// passive car, the hook laws, the default LQ design and random stabilising gains.
#include "suspsim/control/lq_frontier.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "suspsim/control/controllers/hook_damping.h"
#include "suspsim/control/lqr_design.h"

namespace suspsim {
namespace {

// ISO 8608 class C at 20 m/s (72 km/h).
double Intensity() { return IsoRoadVelocityIntensity(256e-6, 20.0); }

constexpr FrontierAxis kAxes[] = {FrontierAxis::kDeflection, FrontierAxis::kTireLoad};
const char* Name(FrontierAxis axis) {
  return axis == FrontierAxis::kDeflection ? "deflection (mm)" : "tire load (N)";
}
double Shown(FrontierAxis axis, double value) {
  return axis == FrontierAxis::kDeflection ? 1e3 * value : value;
}

// The traced curves are shared by the tests (40 Riccati solutions each).
const std::vector<FrontierPoint>& Frontier(FrontierAxis axis) {
  static const std::vector<FrontierPoint> deflection =
      TraceLqFrontier(HalfCarParams{}, FrontierAxis::kDeflection, Intensity(), 40);
  static const std::vector<FrontierPoint> tire =
      TraceLqFrontier(HalfCarParams{}, FrontierAxis::kTireLoad, Intensity(), 40);
  return axis == FrontierAxis::kDeflection ? deflection : tire;
}

TEST(LqFrontier, HookGainIsTheLawInTheLqCoordinates) {
  const HalfCarParams p;
  const HookCoefficients k{3000.0, 3500.0, 900.0, 1050.0};
  const LqrGain gain = HookGain(k, p);
  Eigen::Matrix<double, kLqrNumStates, 1> x = Eigen::Matrix<double, kLqrNumStates, 1>::Zero();
  x(kLqrHeaveRate) = 1.0;
  x(kLqrPitchRate) = 0.1;
  x(kLqrWheelFrontRate) = 0.3;
  x(kLqrWheelRearRate) = -0.2;
  x(kLqrDeflectionFront) = 0.05;  // positions do not enter a hook law
  const Eigen::Vector2d u = -gain * x;
  EXPECT_NEAR(u(0), -3000.0 * (1.0 - 1.2 * 0.1) + 900.0 * 0.3, 1e-9);
  EXPECT_NEAR(u(1), -3500.0 * (1.0 + 1.5 * 0.1) + 1050.0 * -0.2, 1e-9);
}

double Cost(const FrontierPoint& f) {
  return f.rms_heave_accel_m_per_s2 * f.rms_heave_accel_m_per_s2 + f.rho * f.rms_axis * f.rms_axis +
         f.regularisation_m2_per_s4;
}

TEST(LqFrontier, TheCurveIsMonotoneAndEachPointIsItsRhosOptimum) {
  const HalfCarParams p;
  const LinearHalfCar m = LinearHalfCarModel(p);
  for (const FrontierAxis axis : kAxes) {
    const std::vector<FrontierPoint>& curve = Frontier(axis);
    ASSERT_EQ(curve.size(), 40u);
    std::printf("frontier, RMS heave acceleration against %s\n", Name(axis));
    for (std::size_t i = 0; i < curve.size(); ++i) {
      const FrontierPoint& f = curve[i];
      std::printf("  rho %10.3e  a %.5f m/s^2  axis %9.4f  regularisation %.1f %% of J\n", f.rho,
                  f.rms_heave_accel_m_per_s2, Shown(axis, f.rms_axis),
                  100.0 * f.regularisation_m2_per_s4 / Cost(f));
      if (i > 0) {
        // a stiffer weight buys a smaller axis value with more acceleration
        EXPECT_LT(f.rms_axis, curve[i - 1].rms_axis) << "rho " << f.rho;
        EXPECT_GT(f.rms_heave_accel_m_per_s2, curve[i - 1].rms_heave_accel_m_per_s2)
            << "rho " << f.rho;
      }
      // The LQ optimum's cost is W trace(E' X E) (the Riccati solution's): the independent-input
      // covariance and the design agree.
      const LqrDesign d = DesignLqr(p, FrontierWeights(p, axis, f.rho));
      const double riccati_cost = Intensity() * (m.e.transpose() * d.x * m.e).trace();
      EXPECT_NEAR(Cost(f) / riccati_cost, 1.0, 1e-6) << "rho " << f.rho;
      // the point is on its own supporting line: its slack at its own rho is 0, elsewhere >= 0
      const PlacedPoint own = PlaceGain(p, f.k, axis, Intensity());
      EXPECT_NEAR(WorstFrontierSlack(curve, own), 0.0, 1e-9) << "rho " << f.rho;
      EXPECT_NEAR(AccelerationAboveFrontier(curve, own), 1.0, 1e-12) << "rho " << f.rho;
    }
  }
}

TEST(LqFrontier, OutsideTheTracedRangeTheRatioIsNaN) {
  const std::vector<FrontierPoint>& curve = Frontier(FrontierAxis::kDeflection);
  EXPECT_TRUE(std::isnan(AccelerationAboveFrontier(curve, {1.0, 10.0 * curve.front().rms_axis})));
  EXPECT_TRUE(std::isnan(AccelerationAboveFrontier(curve, {1.0, 0.1 * curve.back().rms_axis})));
  EXPECT_TRUE(std::isnan(WorstFrontierSlack({}, {1.0, 1.0})));
}

struct Named {
  std::string name;
  LqrGain k;
};

std::vector<Named> Baselines() {
  const HalfCarParams p;
  return {{"passive", LqrGain::Zero()},
          {"skyhook", HookGain(CoefficientsOf(SkyhookGains{}), p)},
          {"groundhook", HookGain(CoefficientsOf(GroundhookGains{}), p)},
          {"hybrid", HookGain(CoefficientsOf(HybridHookGains{}), p)},
          {"lqr", DesignLqr(p).k}};
}

TEST(LqFrontier, NoBaselineLiesBelowTheCurve) {
  const HalfCarParams p;
  for (const FrontierAxis axis : kAxes) {
    std::printf("against %s on the independent-input road:\n", Name(axis));
    for (const Named& c : Baselines()) {
      const PlacedPoint pt = PlaceGain(p, c.k, axis, Intensity());
      const double ratio = AccelerationAboveFrontier(Frontier(axis), pt);
      const double slack = WorstFrontierSlack(Frontier(axis), pt);
      std::printf(
          "  %-10s a %.4f m/s^2  axis %8.3f  ratio to the frontier %.3f  worst slack %.3e\n",
          c.name.c_str(), pt.rms_heave_accel_m_per_s2, Shown(axis, pt.rms_axis), ratio, slack);
      EXPECT_GE(slack, -1e-9) << c.name;
      EXPECT_GE(ratio, 1.0 - 1e-9) << c.name;  // all lie within the traced range
    }
  }
}

TEST(LqFrontier, NoRandomStabilisingGainLiesBelowTheCurve) {
  const HalfCarParams p;
  const LqrGain k0 = DesignLqr(p).k;
  std::mt19937_64 rng(20240611);
  std::normal_distribution<double> g(0.0, 1.0);
  int stable = 0;
  double worst[2] = {1e300, 1e300};
  for (int trial = 0; trial < 200; ++trial) {
    // every entry scaled by 1 + 0.5 N(0, 1) and shifted by 10 % of the row's largest entry
    LqrGain k = k0;
    for (int i = 0; i < kLqrNumInputs; ++i) {
      const double scale = k0.row(i).cwiseAbs().maxCoeff();
      for (int j = 0; j < kLqrNumStates; ++j) {
        k(i, j) = k0(i, j) * (1.0 + 0.5 * g(rng)) + 0.1 * scale * g(rng);
      }
    }
    std::vector<PlacedPoint> pts;
    try {
      for (const FrontierAxis axis : kAxes) pts.push_back(PlaceGain(p, k, axis, Intensity()));
    } catch (const std::invalid_argument&) {
      continue;  // not stabilising: no stationary response
    }
    ++stable;
    for (int a = 0; a < 2; ++a) {
      const double slack = WorstFrontierSlack(Frontier(kAxes[a]), pts[static_cast<std::size_t>(a)]);
      EXPECT_GE(slack, -1e-9) << "trial " << trial;
      worst[a] = std::min(worst[a], slack);
    }
  }
  std::printf("%d of 200 random gains stabilise; least slack deflection %.3e, tire load %.3e\n",
              stable, worst[0], worst[1]);
  EXPECT_GT(stable, 50);
}

}  // namespace
}  // namespace suspsim
