// Tests of the half-car plant of eqs. (1)-(3) with the E1/E2 geometry: modal frequencies of the
// linearised plant, free response, energy balance of both moment-arm models, equilibrium, a
// hand-computed derivative, the force split of eq. (42), parameter validation, static loads.
#include "suspsim/vehicle/half_car.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iostream>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "suspsim/control/controller_config.h"
#include "suspsim/road/road.h"
#include "suspsim/simulation/simulator.h"

namespace suspsim {
namespace {

using ::testing::HasSubstr;

constexpr double kTwoPi = 2.0 * std::numbers::pi;

HalfCarParams Undamped(HalfCarParams p = {}) {
  p.damper_front_Ns_per_m = 0.0;
  p.damper_rear_Ns_per_m = 0.0;
  p.tire_damping_front_Ns_per_m = 0.0;
  p.tire_damping_rear_Ns_per_m = 0.0;
  return p;
}

/// The plant on a flat road without faults (free responses).
Plant FlatPlant(const HalfCarParams& p, MomentArms arms) {
  Plant plant;
  plant.truth = p;
  plant.arms = arms;
  plant.road = FlatRoad{};
  return plant;
}

/// Modal analysis done here, independently of the plant code: M = diag(m_s, I, m_uf, m_ur),
/// K = k_sf a_f a_f^T + k_sr a_r a_r^T + diag(0, 0, k_tf, k_tr) over q = [z_s, psi, z_uf, z_ur]
/// with the E1 deflections a_f . q = z_s - c psi - z_uf and a_r . q = z_s + d psi - z_ur.
struct Modes {
  Eigen::Vector4d omega_rad_per_s;  // ascending
  Eigen::Matrix4d shapes;           // columns: M-normalised mode shapes
};
Modes ModalAnalysis(const HalfCarParams& p) {
  const double c = p.cg_to_front_axle_m;
  const double d = p.cg_to_rear_axle_m;
  const Eigen::Vector4d a_f(1.0, -c, -1.0, 0.0);
  const Eigen::Vector4d a_r(1.0, d, 0.0, -1.0);
  Eigen::Matrix4d m = Eigen::Vector4d(p.sprung_mass_kg, p.pitch_inertia_kg_m2,
                                      p.unsprung_mass_front_kg, p.unsprung_mass_rear_kg)
                          .asDiagonal();
  Eigen::Matrix4d k = p.spring_front_N_per_m * a_f * a_f.transpose() +
                      p.spring_rear_N_per_m * a_r * a_r.transpose();
  k(2, 2) += p.tire_stiffness_front_N_per_m;
  k(3, 3) += p.tire_stiffness_rear_N_per_m;
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix4d> solver(k, m);
  EXPECT_EQ(solver.info(), Eigen::Success);
  Modes modes;
  modes.omega_rad_per_s = solver.eigenvalues().cwiseSqrt();  // Eigen sorts them ascending
  modes.shapes = solver.eigenvectors();
  return modes;
}

/// Central-difference Jacobian of CalcDerivatives at x0 (zero road, zero force).
Eigen::Matrix<double, 8, 8> NumericalJacobian(const HalfCarParams& p, MomentArms arms,
                                              const HalfCarState& x0, double h) {
  Eigen::Matrix<double, 8, 8> jac;
  for (int j = 0; j < kNumHalfCarStates; ++j) {
    HalfCarState xp = x0;
    HalfCarState xm = x0;
    xp[j] += h;
    xm[j] -= h;
    const HalfCarState fp = CalcDerivatives(p, arms, xp, {}, {});
    const HalfCarState fm = CalcDerivatives(p, arms, xm, {}, {});
    for (int i = 0; i < kNumHalfCarStates; ++i) jac(i, j) = (fp[i] - fm[i]) / (2.0 * h);
  }
  return jac;
}

/// Sorted positive imaginary parts of the Jacobian's eigenvalues, checking they are +/- i w.
std::vector<double> JacobianFrequencies(const Eigen::Matrix<double, 8, 8>& jac) {
  Eigen::EigenSolver<Eigen::Matrix<double, 8, 8>> solver(jac, /*computeEigenvectors=*/false);
  EXPECT_EQ(solver.info(), Eigen::Success);
  std::vector<double> omegas;
  for (int i = 0; i < 8; ++i) {
    const std::complex<double> lambda = solver.eigenvalues()(i);
    EXPECT_LT(std::abs(lambda.real()), 1e-6 * std::abs(lambda.imag()))
        << "undamped eigenvalue " << lambda << " is not purely imaginary";
    if (lambda.imag() > 0.0) omegas.push_back(lambda.imag());
  }
  std::sort(omegas.begin(), omegas.end());
  return omegas;
}

/// Index of the bounce mode: the body mode (one of the two lowest) whose sprung-mass kinetic
/// energy is mostly heave, m_s v_zs^2 > I v_psi^2.
int BounceModeIndex(const Modes& modes, const HalfCarParams& p) {
  for (int i = 0; i < 2; ++i) {
    const double heave = p.sprung_mass_kg * std::pow(modes.shapes(0, i), 2);
    const double pitch = p.pitch_inertia_kg_m2 * std::pow(modes.shapes(1, i), 2);
    if (heave > pitch) return i;
  }
  ADD_FAILURE() << "no heave-dominated body mode";
  return 0;
}

// Nominal paper parameters (Table 1), undamped (measured by this test; the body modes are
// coupled because k_sf c != k_sr d):
//   body mode 1 (bounce-dominated)   0.7550 Hz
//   body mode 2 (pitch-dominated)    1.4689 Hz
//   wheel hop front                  6.4739 Hz
//   wheel hop rear                   7.3883 Hz
// (checks: sqrt((k_s k_t/(k_s + k_t)) summed / m_s) = 0.763 Hz for heave alone;
// sqrt((k_s + k_t)/m_u) = 6.46 Hz front and 7.38 Hz rear for the wheels alone).
TEST(HalfCarTest, NaturalFrequenciesMatchModalAnalysis) {
  for (const MomentArms arms : {MomentArms::kConstant, MomentArms::kExactCos}) {
    const HalfCarParams p = Undamped();
    const Modes modes = ModalAnalysis(p);
    const std::vector<double> omegas =
        JacobianFrequencies(NumericalJacobian(p, arms, HalfCarState{}, 1e-6));
    ASSERT_EQ(omegas.size(), 4U);
    const char* names[] = {"mode1_Hz", "mode2_Hz", "mode3_Hz", "mode4_Hz"};
    for (int i = 0; i < 4; ++i) {
      EXPECT_NEAR(omegas[i], modes.omega_rad_per_s(i), 1e-6 * modes.omega_rad_per_s(i))
          << "mode " << i;
      if (arms == MomentArms::kConstant) {
        const std::string hz = fmt::format("{:.4f}", modes.omega_rad_per_s(i) / kTwoPi);
        RecordProperty(names[i], hz);
        std::cout << "[          ] natural frequency " << i + 1 << ": " << hz << " Hz\n";
      }
    }
    // Plausibility of the independent analysis itself: two body modes near 1 Hz, two wheel
    // hops near sqrt((k_s + k_t)/m_u) / 2 pi.
    EXPECT_NEAR(modes.omega_rad_per_s(0) / kTwoPi, 0.7550, 5e-4);
    EXPECT_NEAR(modes.omega_rad_per_s(1) / kTwoPi, 1.4689, 5e-4);
    EXPECT_NEAR(modes.omega_rad_per_s(2) / kTwoPi, 6.4739, 5e-4);
    EXPECT_NEAR(modes.omega_rad_per_s(3) / kTwoPi, 7.3883, 5e-4);
    EXPECT_NEAR(modes.omega_rad_per_s(2), std::sqrt(165000.0 / 100.0), 2.0);
    EXPECT_NEAR(modes.omega_rad_per_s(3), std::sqrt(215000.0 / 100.0), 2.0);
  }
}

TEST(HalfCarTest, FreeBounceResponseOscillatesAtBounceFrequency) {
  const HalfCarParams p = Undamped();
  const Modes modes = ModalAnalysis(p);
  const int bounce = BounceModeIndex(modes, p);
  EXPECT_EQ(bounce, 0);  // the heave-dominated body mode is the lower one
  const double omega = modes.omega_rad_per_s(bounce);
  // Initial displacement in the bounce mode shape with 1 mm heave, at rest.
  const Eigen::Vector4d shape = modes.shapes.col(bounce) * (1e-3 / modes.shapes(0, bounce));
  HalfCarState x0{};
  x0[kZs] = shape(0);
  x0[kPitch] = shape(1);
  x0[kZuf] = shape(2);
  x0[kZur] = shape(3);

  SimulationConfig config;
  config.duration_s = 6.0;
  config.relative_tolerance = 1e-11;
  config.absolute_tolerance = 1e-15;
  const SimulationResult r =
      Simulate(FlatPlant(p, MomentArms::kConstant), AnyController{Passive{}}, config, x0);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  // Zero crossings of z_s by linear interpolation between samples.
  std::vector<double> crossings;
  const auto& s = r.trajectory.samples;
  for (std::size_t i = 1; i < s.size(); ++i) {
    const double a = s[i - 1].x[kZs];
    const double b = s[i].x[kZs];
    if ((a < 0.0) != (b < 0.0)) {
      crossings.push_back(s[i - 1].t_s + (s[i].t_s - s[i - 1].t_s) * a / (a - b));
    }
  }
  ASSERT_GE(crossings.size(), 8U);
  // Every second crossing is one period; average over all full periods available.
  const std::size_t periods = (crossings.size() - 1) / 2;
  const double period = (crossings[2 * periods] - crossings[0]) / static_cast<double>(periods);
  EXPECT_NEAR(period, kTwoPi / omega, 1e-3 * kTwoPi / omega)
      << "measured " << 1.0 / period << " Hz, bounce mode " << omega / kTwoPi << " Hz";
  std::cout << "[          ] free bounce: " << periods << " periods, measured " << 1.0 / period
            << " Hz, modal " << omega / kTwoPi << " Hz, relative error "
            << period * omega / kTwoPi - 1.0 << "\n";
  // A pure mode: z_s(t) = z_s(0) cos(w t); the other mode would beat against it.
  for (std::size_t i = 0; i < s.size(); i += 97) {
    EXPECT_NEAR(s[i].x[kZs], 1e-3 * std::cos(omega * s[i].t_s), 2e-6) << "t = " << s[i].t_s;
  }
}

/// max_t |E(t) - E(0)| / E(0) of the undamped plant released from x0.
double EnergyDrift(MomentArms arms, const HalfCarState& x0, double duration_s) {
  const HalfCarParams p = Undamped();
  SimulationConfig config;
  config.duration_s = duration_s;
  config.relative_tolerance = 1e-11;
  config.absolute_tolerance = 1e-14;
  config.log_period_s = 1e-2;
  const SimulationResult r = Simulate(FlatPlant(p, arms), AnyController{Passive{}}, config, x0);
  EXPECT_TRUE(r.status.ok()) << r.status.message;
  const double e0 = MechanicalEnergy(p, x0);
  double drift = 0.0;
  for (const Sample& s : r.trajectory.samples) {
    drift = std::max(drift, std::abs(MechanicalEnergy(p, s.x) - e0) / e0);
  }
  return drift;
}

// Errata E2: with sin(psi) in the deflections, the exact (virtual-work) moment arms are
// c cos(psi), d cos(psi), and then the undamped plant is conservative. Eq. (1)'s constant arms
// are consistent only to first order in psi: their energy error is of relative order psi^2.
// Measured here (psi(0) = 0.2 rad, z_s_dot(0) = 0.5 m/s, 5 s, Dormand-Prince rtol 1e-11):
//   exact cos arms: max relative drift about 2e-11 (integrator tolerance)
//   constant arms:  max relative drift about 7e-3, about 3e8 times more; halving the initial
//   state divides it by about 4 (second order in amplitude, first-order consistency).
TEST(HalfCarTest, ExactArmsConserveEnergyConstantArmsDoNot) {
  HalfCarState x0{};
  x0[kPitch] = 0.2;
  x0[kZsDot] = 0.5;
  const double drift_exact = EnergyDrift(MomentArms::kExactCos, x0, 5.0);
  const double drift_constant = EnergyDrift(MomentArms::kConstant, x0, 5.0);
  RecordProperty("energy_drift_exact_cos", fmt::format("{:.3e}", drift_exact));
  RecordProperty("energy_drift_constant", fmt::format("{:.3e}", drift_constant));
  std::cout << "[          ] relative energy drift over 5 s: exact cos arms " << drift_exact
            << ", constant arms " << drift_constant << "\n";
  EXPECT_LT(drift_exact, 1e-8);
  EXPECT_GT(drift_constant, 1e-3);
  EXPECT_GT(drift_constant / drift_exact, 1e5);

  // First-order consistency: the constant-arm error scales with the square of the amplitude.
  HalfCarState half = x0;
  for (double& v : half) v *= 0.5;
  const double drift_constant_half = EnergyDrift(MomentArms::kConstant, half, 5.0);
  std::cout << "[          ] constant arms, half amplitude: drift " << drift_constant_half
            << ", ratio " << drift_constant / drift_constant_half << "\n";
  EXPECT_NEAR(drift_constant / drift_constant_half, 4.0, 0.6);
  EXPECT_LT(EnergyDrift(MomentArms::kExactCos, half, 5.0), 1e-8);
}

TEST(HalfCarTest, ZeroRoadAndZeroForceIsAnEquilibrium) {
  for (const MomentArms arms : {MomentArms::kConstant, MomentArms::kExactCos}) {
    const HalfCarState dx = CalcDerivatives(HalfCarParams{}, arms, HalfCarState{}, {}, {});
    for (int i = 0; i < kNumHalfCarStates; ++i) EXPECT_EQ(dx[i], 0.0) << "derivative " << i;
  }
  SimulationConfig config;
  config.duration_s = 2.0;
  const SimulationResult r = Simulate(FlatPlant(HalfCarParams{}, MomentArms::kConstant),
                                      AnyController{Passive{}}, config, HalfCarState{});
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  ASSERT_EQ(r.trajectory.samples.size(), 2001U);
  for (const Sample& s : r.trajectory.samples) {
    for (int i = 0; i < kNumHalfCarStates; ++i) ASSERT_EQ(s.x[i], 0.0) << "t = " << s.t_s;
    ASSERT_EQ(s.zs_ddot_m_per_s2, 0.0);
    ASSERT_EQ(s.pitch_ddot_rad_per_s2, 0.0);
  }
}

// Eq. (3) with the E1/E2 geometry at one state, evaluated by hand (nominal Table 1 values):
//   psi = 0.1: sin = 0.0998334166468, cos = 0.995004165278
//   front deflection z_s - c sin psi - z_uf = 0.02 - 0.119800099976 - 0.01 = -0.109800099976
//   rear deflection  z_s + d sin psi - z_ur = 0.02 + 0.149750124970 + 0.015 = 0.184750124970
//   front rate z_s' - c cos psi psi' - z_uf' = -0.3 - 0.597002499167 - 0.2 = -1.097002499167
//   rear rate  z_s' + d cos psi psi' - z_ur' = -0.3 + 0.746253123959 + 0.4 = 0.846253123959
//   F_f = 15000 (-0.1098...) + 1500 (-1.0970...) = -3292.50524839
//   F_r = 15000 (0.18475...) + 1500 (0.84625...) = 4040.63156049
//   tire front 150000 (0.01 - 0.005) + 1100 (0.2 - 0.1) = 860; rear 200000 (-0.005) + 1200 (-0.2)
//   = -1240; F_v = 400 - 250 = 150; F_psi = 1.5 (-250) - 1.2 (400) = -855
//   z_s''  = (150 + 3292.505 - 4040.632) / 1200            = -0.498438593415
//   psi''  = (-855 + 1.2 F_f - 1.5 F_r) / 600              = -18.1115893980  (constant arms)
//          = cos(0.1) (...) / 600                          = -18.0211068908  (exact arms)
//   z_uf'' = (-400 - 860 + F_f) / 100                      = -45.5250524839
//   z_ur'' = (250 + 1240 + F_r) / 100                      = 55.3063156049
TEST(HalfCarTest, HandComputedDerivative) {
  const HalfCarState x{0.02, -0.3, 0.1, 0.5, 0.01, 0.2, -0.015, -0.4};
  const RoadInput road{
      .z_front_m = 0.005, .z_rear_m = -0.01, .zdot_front_m_per_s = 0.1, .zdot_rear_m_per_s = -0.2};
  const WheelForces applied{.front_N = 400.0, .rear_N = -250.0};
  const HalfCarParams p;

  const SuspensionForces f = CalcSuspensionForces(p, x);
  EXPECT_NEAR(f.deflection_front_m, -0.10980009997619378, 1e-15);
  EXPECT_NEAR(f.deflection_rear_m, 0.18475012497024224, 1e-15);
  EXPECT_NEAR(f.front_N, -3292.50524839313, 1e-9);
  EXPECT_NEAR(f.rear_N, 4040.6315604914125, 1e-9);
  const BodyLoads loads = CalcSuspensionBodyLoads(p, x);
  EXPECT_NEAR(loads.heave_N, -3292.50524839313 + 4040.6315604914125, 1e-9);
  EXPECT_NEAR(loads.pitch_Nm, 1.2 * -3292.50524839313 - 1.5 * 4040.6315604914125, 1e-9);

  const HalfCarState dc = CalcDerivatives(p, MomentArms::kConstant, x, road, applied);
  const HalfCarState de = CalcDerivatives(p, MomentArms::kExactCos, x, road, applied);
  for (const HalfCarState* dx : {&dc, &de}) {
    EXPECT_EQ((*dx)[kZs], -0.3);
    EXPECT_EQ((*dx)[kPitch], 0.5);
    EXPECT_EQ((*dx)[kZuf], 0.2);
    EXPECT_EQ((*dx)[kZur], -0.4);
    EXPECT_NEAR((*dx)[kZsDot], -0.4984385934152355, 1e-12);
    EXPECT_NEAR((*dx)[kZufDot], -45.525052483931304, 1e-11);
    EXPECT_NEAR((*dx)[kZurDot], 55.306315604914126, 1e-11);
  }
  EXPECT_NEAR(dc[kPitchDot], -18.11158939801479, 1e-11);
  EXPECT_NEAR(de[kPitchDot], -18.021106890830048, 1e-11);

  // Outputs: RSD per axle against z_M = 0.3 m, tire forces, per-wheel RTF (E6, E7).
  const HalfCarOutputs out = CalcOutputs(p, x, road);
  EXPECT_NEAR(out.rsd_front, -0.10980009997619378 / 0.3, 1e-14);
  EXPECT_NEAR(out.rsd_rear, 0.18475012497024224 / 0.3, 1e-14);
  EXPECT_NEAR(out.tire_front_N, 860.0, 1e-9);
  EXPECT_NEAR(out.tire_rear_N, -1240.0, 1e-9);
  EXPECT_NEAR(out.rtf_sum, (860.0 - 1240.0) / (1400.0 * 9.81), 1e-14);
  EXPECT_NEAR(out.rtf_front, 860.0 / ((1200.0 * 1.5 / 2.7 + 100.0) * 9.81), 1e-14);
  EXPECT_NEAR(out.rtf_rear, -1240.0 / ((1200.0 * 1.2 / 2.7 + 100.0) * 9.81), 1e-14);
}

TEST(HalfCarTest, SplitForcesInvertsCombineForces) {
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> force(-5e4, 5e4);
  std::uniform_real_distribution<double> arm(0.2, 3.0);
  for (int trial = 0; trial < 1000; ++trial) {
    const double c = arm(rng);
    const double d = arm(rng);
    const VirtualForces v{force(rng), force(rng)};
    const double scale = std::abs(v.heave_N) + std::abs(v.pitch_Nm);
    const WheelForces w = SplitForces(v, c, d);
    const VirtualForces back = CombineForces(w, c, d);
    ASSERT_NEAR(back.heave_N, v.heave_N, 1e-12 * scale) << "trial " << trial;
    ASSERT_NEAR(back.pitch_Nm, v.pitch_Nm, 1e-12 * scale) << "trial " << trial;
    // And the other way round.
    const WheelForces w2{force(rng), force(rng)};
    const WheelForces w2_back = SplitForces(CombineForces(w2, c, d), c, d);
    const double scale2 = std::abs(w2.front_N) + std::abs(w2.rear_N);
    ASSERT_NEAR(w2_back.front_N, w2.front_N, 1e-12 * scale2) << "trial " << trial;
    ASSERT_NEAR(w2_back.rear_N, w2.rear_N, 1e-12 * scale2) << "trial " << trial;
  }
  // A pure heave force is shared in proportion to the other arm (no net moment) ...
  const WheelForces heave = SplitForces({2700.0, 0.0}, 1.2, 1.5);
  EXPECT_DOUBLE_EQ(heave.front_N, 1500.0);
  EXPECT_DOUBLE_EQ(heave.rear_N, 1200.0);
  // ... and a pure moment is a couple: F_psi = d F_ur - c F_uf with F_uf = -F_ur.
  const WheelForces couple = SplitForces({0.0, 270.0}, 1.2, 1.5);
  EXPECT_DOUBLE_EQ(couple.front_N, -100.0);
  EXPECT_DOUBLE_EQ(couple.rear_N, 100.0);
}

struct BadField {
  double HalfCarParams::*field;
  const char* name;
  double value;
  const char* value_text;
  const char* range_text;
};

TEST(HalfCarTest, ValidateNamesFieldValueAndRange) {
  EXPECT_NO_THROW(Validate(HalfCarParams{}));
  EXPECT_NO_THROW(Validate(Undamped()));  // zero damping is allowed
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const BadField cases[] = {
      {&HalfCarParams::sprung_mass_kg, "sprung_mass_kg", -1.0, "-1", "> 0"},
      {&HalfCarParams::sprung_mass_kg, "sprung_mass_kg", 0.0, "= 0", "> 0"},
      {&HalfCarParams::pitch_inertia_kg_m2, "pitch_inertia_kg_m2", inf, "inf", "> 0"},
      {&HalfCarParams::unsprung_mass_front_kg, "unsprung_mass_front_kg", -5.0, "-5", "> 0"},
      {&HalfCarParams::unsprung_mass_rear_kg, "unsprung_mass_rear_kg", 0.0, "= 0", "> 0"},
      {&HalfCarParams::spring_front_N_per_m, "spring_front_N_per_m", -15000.0, "-15000", "> 0"},
      {&HalfCarParams::spring_rear_N_per_m, "spring_rear_N_per_m", nan, "nan", "> 0"},
      {&HalfCarParams::damper_front_Ns_per_m, "damper_front_Ns_per_m", -1.5, "-1.5", ">= 0"},
      {&HalfCarParams::damper_rear_Ns_per_m, "damper_rear_Ns_per_m", nan, "nan", ">= 0"},
      {&HalfCarParams::tire_stiffness_front_N_per_m, "tire_stiffness_front_N_per_m", nan, "nan",
       "> 0"},
      {&HalfCarParams::tire_stiffness_rear_N_per_m, "tire_stiffness_rear_N_per_m", -2.0, "-2",
       "> 0"},
      {&HalfCarParams::tire_damping_front_Ns_per_m, "tire_damping_front_Ns_per_m", -1100.0, "-1100",
       ">= 0"},
      {&HalfCarParams::tire_damping_rear_Ns_per_m, "tire_damping_rear_Ns_per_m", inf, "inf",
       ">= 0"},
      {&HalfCarParams::cg_to_front_axle_m, "cg_to_front_axle_m", 0.0, "= 0", "> 0"},
      {&HalfCarParams::cg_to_rear_axle_m, "cg_to_rear_axle_m", -1.5, "-1.5", "> 0"},
      {&HalfCarParams::stroke_limit_m, "stroke_limit_m", 0.0, "= 0", "> 0"},
      {&HalfCarParams::gravity_m_per_s2, "gravity_m_per_s2", -9.81, "-9.81", "> 0"},
  };
  for (const BadField& bad : cases) {
    HalfCarParams p;
    p.*bad.field = bad.value;
    try {
      Validate(p);
      ADD_FAILURE() << bad.name << " = " << bad.value << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_THAT(e.what(), HasSubstr(bad.name));
      EXPECT_THAT(e.what(), HasSubstr(bad.value_text)) << bad.name;
      EXPECT_THAT(e.what(), HasSubstr(bad.range_text)) << bad.name;
      EXPECT_THAT(e.what(), HasSubstr("finite")) << bad.name;
    }
  }
}

TEST(HalfCarTest, StaticWheelLoadsSumToTotalWeight) {
  HalfCarParams truth;
  truth.sprung_mass_kg = 1350.0;
  truth.unsprung_mass_rear_kg = 110.0;
  for (const HalfCarParams& p : {HalfCarParams{}, truth}) {
    const WheelForces w = StaticWheelLoads(p);
    const double total =
        (p.sprung_mass_kg + p.unsprung_mass_front_kg + p.unsprung_mass_rear_kg) * 9.81;
    EXPECT_NEAR(w.front_N + w.rear_N, total, 1e-12 * total);
    // Moment balance of the sprung part about the centre of gravity.
    const double sprung_front = w.front_N - p.unsprung_mass_front_kg * 9.81;
    const double sprung_rear = w.rear_N - p.unsprung_mass_rear_kg * 9.81;
    EXPECT_NEAR(sprung_front * p.cg_to_front_axle_m, sprung_rear * p.cg_to_rear_axle_m,
                1e-12 * total);
  }
  // Nominal: the front axle (closer to the CG) carries more: 1200*1.5/2.7 + 100 = 766.67 kg.
  EXPECT_NEAR(StaticWheelLoads(HalfCarParams{}).front_N, (1200.0 * 1.5 / 2.7 + 100.0) * 9.81, 1e-9);
}

}  // namespace
}  // namespace suspsim
