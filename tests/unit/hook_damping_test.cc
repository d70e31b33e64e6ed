// Skyhook, groundhook and hybrid damping: the law's numbers, and what each is known for on a
// random road (skyhook: a calmer body; groundhook: a steadier tire load), against the passive car.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <vector>

#include <Eigen/Eigenvalues>

#include "suspsim/base/validation_error.h"
#include "suspsim/control/controller_config.h"
#include "suspsim/control/lq_frontier.h"
#include "suspsim/control/lqr_design.h"
#include "suspsim/io/run_case.h"
#include "suspsim/io/scenario_io.h"

namespace suspsim {
namespace {

TEST(HookDamping, TheLawPerAxle) {
  const HalfCarParams nominal;  // c = 1.2 m, d = 1.5 m
  HalfCarState x{};
  x[kZsDot] = 1.0;
  x[kPitchDot] = 0.1;
  x[kZufDot] = 0.3;
  x[kZurDot] = -0.2;
  const HookCoefficients k = CoefficientsOf(HybridHookGains{3000.0, 3500.0, 0.7});
  EXPECT_DOUBLE_EQ(k.sky_front_Ns_per_m, 2100.0);
  EXPECT_DOUBLE_EQ(k.ground_rear_Ns_per_m, 1050.0);
  const WheelForces u = HookForces(k, x, 1.2, 1.5);
  // v_body_front = 1 - 1.2 * 0.1 = 0.88, v_body_rear = 1 + 1.5 * 0.1 = 1.15
  EXPECT_NEAR(u.front_N, -2100.0 * 0.88 + 900.0 * 0.3, 1e-9);
  EXPECT_NEAR(u.rear_N, -2450.0 * 1.15 + 1050.0 * -0.2, 1e-9);
  // the controller's virtual channels split back into exactly these forces (eq. 42)
  const HookDamping law(k, nominal);
  Measurement y{0.0, x, {}};
  HookDamping::State s{};
  const ControlOutput out = law.Compute(y, s, s);
  const WheelForces back = SplitForces(out.command, 1.2, 1.5);
  EXPECT_NEAR(back.front_N, u.front_N, 1e-9);
  EXPECT_NEAR(back.rear_N, u.rear_N, 1e-9);
  EXPECT_DOUBLE_EQ(out.signals[0], 0.88);
  EXPECT_DOUBLE_EQ(out.signals[3], u.rear_N);
}

TEST(HookDamping, SkyhookAndGroundhookAreItsCorners) {
  const HookCoefficients sky = CoefficientsOf(SkyhookGains{4000.0, 3000.0});
  EXPECT_EQ(sky, CoefficientsOf(HybridHookGains{4000.0, 3000.0, 1.0}));
  const HookCoefficients ground = CoefficientsOf(GroundhookGains{2500.0, 2000.0});
  EXPECT_EQ(ground, CoefficientsOf(HybridHookGains{2500.0, 2000.0, 0.0}));
}

TEST(HookDamping, RejectsNegativeGainsAndAlphaOutsideTheUnitInterval) {
  EXPECT_THROW(Validate(SkyhookGains{-1.0, 0.0}), ValidationError);
  EXPECT_THROW(Validate(GroundhookGains{0.0, NAN}), ValidationError);
  EXPECT_THROW(Validate(HybridHookGains{1.0, 1.0, 1.5}), ValidationError);
  ControllerConfig c;
  c.hybrid.alpha = -0.1;
  try {
    Validate(c);
    FAIL() << "no error";
  } catch (const ValidationError& e) {
    EXPECT_STREQ(e.what(), "hybrid.alpha = -0.1: must be in [0, 1]");
  }
}

struct RoadRun {
  double rms_heave_acc_m_per_s2;
  double rms_tire_front_N;  ///< dynamic tire force, front
  double rms_tire_rear_N;
};

RoadRun OnIsoRoad(ControllerKind kind) {
  Scenario s = LoadScenarioFile(std::filesystem::path(SUSPSIM_SOURCE_DIR) / "scenarios" /
                                "iso8608_c_72kmh.toml");
  s.controller.kind = kind;
  s.faults = {};
  CaseOptions keep;
  keep.keep_trajectory = true;
  const CaseRun run = RunCase(s, keep);
  EXPECT_TRUE(run.status.ok()) << run.status.message;
  double a2 = 0.0, f2 = 0.0, r2 = 0.0;
  std::size_t n = 0;
  for (const Sample& smp : run.trajectory.samples) {
    if (smp.t_s < 1.0) continue;  // past the start transient
    a2 += smp.zs_ddot_m_per_s2 * smp.zs_ddot_m_per_s2;
    f2 += smp.out.tire_front_N * smp.out.tire_front_N;
    r2 += smp.out.tire_rear_N * smp.out.tire_rear_N;
    ++n;
  }
  EXPECT_GT(n, 1000u);
  const double dn = static_cast<double>(n);
  return {std::sqrt(a2 / dn), std::sqrt(f2 / dn), std::sqrt(r2 / dn)};
}

TEST(HookDamping, SkyhookCalmsTheBodyOnAnIsoRoadAndGroundhookDoesNot) {
  const RoadRun passive = OnIsoRoad(ControllerKind::kPassive);
  const RoadRun sky = OnIsoRoad(ControllerKind::kSkyhook);
  const RoadRun ground = OnIsoRoad(ControllerKind::kGroundhook);
  const RoadRun hybrid = OnIsoRoad(ControllerKind::kHybrid);
  std::printf("RMS heave acc (m/s^2) passive %.4f sky %.4f ground %.4f hybrid %.4f\n",
              passive.rms_heave_acc_m_per_s2, sky.rms_heave_acc_m_per_s2,
              ground.rms_heave_acc_m_per_s2, hybrid.rms_heave_acc_m_per_s2);
  std::printf(
      "RMS dynamic tire force front / rear (N) passive %.1f / %.1f sky %.1f / %.1f "
      "ground %.1f / %.1f hybrid %.1f / %.1f\n",
      passive.rms_tire_front_N, passive.rms_tire_rear_N, sky.rms_tire_front_N, sky.rms_tire_rear_N,
      ground.rms_tire_front_N, ground.rms_tire_rear_N, hybrid.rms_tire_front_N,
      hybrid.rms_tire_rear_N);
  // Skyhook's classic result (Karnopp et al. 1974): less body acceleration than passive
  // (measured 0.28 against 0.50 m/s^2).
  EXPECT_LT(sky.rms_heave_acc_m_per_s2, 0.7 * passive.rms_heave_acc_m_per_s2);
  // Groundhook pushes the body with the wheel's velocity: a rougher body than passive.
  EXPECT_GT(ground.rms_heave_acc_m_per_s2, passive.rms_heave_acc_m_per_s2);
  // The hybrid lies between the two.
  EXPECT_LT(hybrid.rms_heave_acc_m_per_s2, ground.rms_heave_acc_m_per_s2);
  EXPECT_GT(hybrid.rms_heave_acc_m_per_s2, sky.rms_heave_acc_m_per_s2);
}

/// The least damping ratio of the linear car's body modes (its four slowest eigenvalues) and of
/// its wheel modes (the four fastest), with the hook law u = -K_h x in the coordinates of
/// lqr_design.h; a real eigenvalue (an overdamped mode) counts as 1.
struct ModeDamping {
  double body;
  double wheel;
};

ModeDamping DampingWith(const HookCoefficients& k) {
  const HalfCarParams p;
  const LinearHalfCar m = LinearHalfCarModel(p);
  const LqrStateMatrix a = m.a - m.b * HookGain(k, p);
  Eigen::EigenSolver<LqrStateMatrix> eig(a);
  std::vector<std::complex<double>> lambda;
  for (int i = 0; i < kLqrNumStates; ++i) lambda.push_back(eig.eigenvalues()[i]);
  std::sort(lambda.begin(), lambda.end(),
            [](auto a1, auto a2) { return std::abs(a1) < std::abs(a2); });
  ModeDamping d{1.0, 1.0};
  for (std::size_t i = 0; i < lambda.size(); ++i) {
    EXPECT_LT(lambda[i].real(), 0.0);
    const double zeta = -lambda[i].real() / std::abs(lambda[i]);
    double& group = i < 4 ? d.body : d.wheel;
    group = std::min(group, zeta);
  }
  // the passive groups are apart: body modes below 3 Hz, wheel modes above 5 Hz (a strong
  // skyhook turns a body mode into two real eigenvalues, one of them fast)
  if (k == HookCoefficients{}) {
    EXPECT_LT(std::abs(lambda[3]), 2.0 * M_PI * 3.0);
    EXPECT_GT(std::abs(lambda[4]), 2.0 * M_PI * 5.0);
  }
  return d;
}

TEST(HookDamping, SkyhookDampsTheBodyModesAndGroundhookTheWheelModes) {
  const ModeDamping passive = DampingWith({});
  const ModeDamping sky = DampingWith(CoefficientsOf(SkyhookGains{}));
  const ModeDamping ground = DampingWith(CoefficientsOf(GroundhookGains{}));
  std::printf(
      "least damping ratio body / wheel: passive %.3f / %.3f, skyhook %.3f / %.3f, "
      "groundhook %.3f / %.3f\n",
      passive.body, passive.wheel, sky.body, sky.wheel, ground.body, ground.wheel);
  // the default skyhook adds about 0.7 of critical damping to the body modes (passive 0.22)
  EXPECT_GT(sky.body, passive.body + 0.5);
  EXPECT_NEAR(sky.wheel, passive.wheel, 0.1);
  // the default groundhook about 0.3 to the wheel modes
  EXPECT_GT(ground.wheel, passive.wheel + 0.2);
}

}  // namespace
}  // namespace suspsim
