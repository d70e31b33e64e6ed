// The linear-quadratic controller in the simulator: on an ISO 8608 road (white road velocity
// within its band) the simulated RMS responses equal the Lyapunov prediction of lqr_design.h,
// and the controller applies the design's gain to the road-relative state.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "suspsim/control/controller_config.h"
#include "suspsim/io/run_case.h"
#include "suspsim/io/scenario_io.h"

namespace suspsim {
namespace {

TEST(LqrController, AppliesTheDesignGainToTheRoadRelativeState) {
  const HalfCarParams nominal;
  const Lqr law(LqrWeights{}, nominal);
  const LqrDesign design = DesignLqr(nominal);
  EXPECT_EQ(law.gain(), design.k);
  HalfCarState x{};
  for (int i = 0; i < kNumHalfCarStates; ++i) x[i] = 0.01 * (i + 1) * (i % 2 == 0 ? 1.0 : -1.0);
  const RoadInput road{0.003, -0.002, 0.1, -0.2};
  const Measurement y{0.0, x, road};
  Lqr::State s{};
  const ControlOutput out = law.Compute(y, s, s);
  const Eigen::Matrix<double, 8, 1> z = Lqr::DesignState(x, road, 1.2, 1.5);
  EXPECT_DOUBLE_EQ(z[kLqrTireFront], x[kZuf] - 0.003);
  EXPECT_DOUBLE_EQ(z[kLqrDeflectionRear], x[kZs] + 1.5 * x[kPitch] - x[kZur]);
  const Eigen::Vector2d u = -(design.k * z);
  const WheelForces back = SplitForces(out.command, 1.2, 1.5);
  EXPECT_NEAR(back.front_N, u[0], 1e-9 * std::abs(u[0]));
  EXPECT_NEAR(back.rear_N, u[1], 1e-9 * std::abs(u[1]));
}

struct Rms {
  double heave_acc, pitch_acc, deflection_front, deflection_rear, tire_front, tire_rear,
      force_front, force_rear;
};

/// 120 s on ISO 8608 class C at 20 m/s with the nominal car as the true one, constant arms,
/// RMS over 10-120 s.
Rms Simulate(ControllerKind kind, const Scenario& base) {
  Scenario s = base;
  s.controller.kind = kind;
  CaseOptions keep;
  keep.keep_trajectory = true;
  const CaseRun run = RunCase(s, keep);
  EXPECT_TRUE(run.status.ok()) << run.status.message;
  double sums[8] = {};
  std::size_t n = 0;
  for (const Sample& smp : run.trajectory.samples) {
    if (smp.t_s < 10.0) continue;
    const double v[8] = {smp.zs_ddot_m_per_s2,
                         smp.pitch_ddot_rad_per_s2,
                         smp.x[kZs] - 1.2 * smp.x[kPitch] - smp.x[kZuf],
                         smp.x[kZs] + 1.5 * smp.x[kPitch] - smp.x[kZur],
                         smp.x[kZuf] - smp.road.z_front_m,
                         smp.x[kZur] - smp.road.z_rear_m,
                         smp.wheels.front_N,
                         smp.wheels.rear_N};
    for (int i = 0; i < 8; ++i) sums[i] += v[i] * v[i];
    ++n;
  }
  EXPECT_GT(n, 10000u);
  double r[8];
  for (int i = 0; i < 8; ++i) r[i] = std::sqrt(sums[i] / static_cast<double>(n));
  return {r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7]};
}

TEST(LqrController, RmsOnAnIsoRoadEqualsTheLyapunovPrediction) {
  Scenario s = LoadScenarioFile(std::filesystem::path(SUSPSIM_SOURCE_DIR) / "scenarios" /
                                "iso8608_c_72kmh.toml");
  s.truth = s.nominal;
  s.arms = MomentArms::kConstant;
  s.faults = {};
  s.simulation.duration_s = 120.0;
  s.simulation.log_period_s = 0.005;
  s.metric_windows.clear();
  // The prediction is for white road velocity at every frequency; the road's band is widened
  // below its 0.011 cycle/m default (0.22 Hz at 20 m/s), which would cut the slow, heavily
  // damped body modes of the LQ loop (0.4-0.5 Hz) and so 10 % of the deflection.
  auto& road = std::get<Iso8608Spec>(s.road);
  road.length_m = 20.0 * 120.0 + 10.0;
  road.n_min_cycle_per_m = 0.002;
  road.num_components = 4000;
  const double w = IsoRoadVelocityIntensity(256e-6, 20.0);  // class C: G_d(n0) = 256e-6 m^3
  const LqrDesign design = DesignLqr(s.nominal, s.controller.lqr);
  const double delay_s = 2.7 / 20.0;

  const Rms lqr = Simulate(ControllerKind::kLqr, s);
  const LqrPrediction p = PredictRmsOptimal(design, w, delay_s);
  std::printf(
      "LQR simulated / predicted: heave acc %.4f / %.4f, pitch acc %.4f / %.4f, "
      "deflection %.5f / %.5f, tire %.5f / %.5f, force %.1f / %.1f\n",
      lqr.heave_acc, p.heave_accel_m_per_s2, lqr.pitch_acc, p.pitch_accel_rad_per_s2,
      lqr.deflection_front, p.deflection_front_m, lqr.tire_front, p.tire_deflection_front_m,
      lqr.force_front, p.force_front_N);
  constexpr double kTol = 0.02;  // 2 %: the road's band (0.22-57 Hz) and a finite run
  EXPECT_NEAR(lqr.heave_acc / p.heave_accel_m_per_s2, 1.0, kTol);
  EXPECT_NEAR(lqr.pitch_acc / p.pitch_accel_rad_per_s2, 1.0, kTol);
  EXPECT_NEAR(lqr.deflection_front / p.deflection_front_m, 1.0, kTol);
  EXPECT_NEAR(lqr.deflection_rear / p.deflection_rear_m, 1.0, kTol);
  EXPECT_NEAR(lqr.tire_front / p.tire_deflection_front_m, 1.0, kTol);
  EXPECT_NEAR(lqr.tire_rear / p.tire_deflection_rear_m, 1.0, kTol);
  EXPECT_NEAR(lqr.force_front / p.force_front_N, 1.0, kTol);
  EXPECT_NEAR(lqr.force_rear / p.force_rear_N, 1.0, kTol);

  // the passive car, the same way (the prediction with K = 0)
  const Rms passive = Simulate(ControllerKind::kPassive, s);
  const LqrPrediction q = PredictRmsPassive(design, w, delay_s);
  std::printf("passive simulated / predicted: heave acc %.4f / %.4f, tire %.5f / %.5f\n",
              passive.heave_acc, q.heave_accel_m_per_s2, passive.tire_front,
              q.tire_deflection_front_m);
  EXPECT_NEAR(passive.heave_acc / q.heave_accel_m_per_s2, 1.0, kTol);
  EXPECT_NEAR(passive.tire_front / q.tire_deflection_front_m, 1.0, kTol);
  EXPECT_NEAR(passive.deflection_rear / q.deflection_rear_m, 1.0, kTol);
}

}  // namespace
}  // namespace suspsim
