// The project's own check of every erratum of the seed paper (docs/errata.md lists them, with
// the name of the test that demonstrates each). Every test computes the paper's printed form and
// the form the code uses, and asserts the numbers that tell them apart; values quoted in the
// errata notes the project started from (docs/errata.md, opening paragraph) are checked where
// they are claimed, and where the notes are wrong the test asserts the right value (see "Where
// we disagree" in docs/errata.md).
//
// Conventions: nominal parameters are Table 1 (HalfCarParams{}), the paper runs are the
// built-in `paper` scenario (true plant, sine road), x_d = 0 so e1 = z_s, e2 = psi.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <numbers>
#include <random>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "suspsim/actuation/actuator_fault.h"
#include "suspsim/analysis/metrics.h"
#include "suspsim/control/controller_config.h"
#include "suspsim/control/fuzzy_basis.h"
#include "suspsim/control/prescribed_performance.h"
#include "suspsim/io/builtin_scenarios.h"
#include "suspsim/road/road.h"
#include "suspsim/scenario/scenario.h"
#include "suspsim/simulation/simulator.h"
#include "suspsim/vehicle/half_car.h"

namespace suspsim {
namespace {

constexpr double kBeta = 0.98;
const HalfCarParams kNominal{};
const PerformanceEnvelope kHeaveEnvelope{{0.058, 0.006, 1.2}, kBeta, kBeta, 0.999};
const PerformanceEnvelope kPitchEnvelope{{kPi / 10.0, kPi / 100.0, 1.2}, kBeta, kBeta, 0.999};

// Uniform numbers in [-1, 1] from the fully specified mt19937_64 (no distribution object, so
// the sequence is the same with every standard library).
class Uniform {
 public:
  explicit Uniform(std::uint64_t seed) : engine_(seed) {}
  double operator()() { return 2.0 * static_cast<double>(engine_() >> 11) * 0x1.0p-53 - 1.0; }
  double In(double lo, double hi) { return lo + 0.5 * (operator()() + 1.0) * (hi - lo); }

 private:
  std::mt19937_64 engine_;
};

void Record(const std::string& key, double value) {
  ::testing::Test::RecordProperty(key, fmt::format("{:.6g}", value));
}

// ---- the paper's printed plant (text after eq. 2) ---------------------------------------------

struct PrintedSuspensionForces {
  double spring_front{}, damper_front{}, spring_rear{}, damper_rear{};
};

// F_sf = k_sf (z_s - d sin psi - z_uf), F_df = c_df (z_s_dot - d cos psi - z_uf_dot),
// F_sr = k_sr (z_s + c sin psi - z_ur), F_dr = c_dr (z_s_dot + c cos psi - z_ur_dot): verbatim.
PrintedSuspensionForces PrintedForces(const HalfCarParams& p, const HalfCarState& x) {
  const double c = p.cg_to_front_axle_m;
  const double d = p.cg_to_rear_axle_m;
  return {p.spring_front_N_per_m * (x[kZs] - d * std::sin(x[kPitch]) - x[kZuf]),
          p.damper_front_Ns_per_m * (x[kZsDot] - d * std::cos(x[kPitch]) - x[kZufDot]),
          p.spring_rear_N_per_m * (x[kZs] + c * std::sin(x[kPitch]) - x[kZur]),
          p.damper_rear_Ns_per_m * (x[kZsDot] + c * std::cos(x[kPitch]) - x[kZurDot])};
}

// Eq. (3) with the printed forces, zero road and zero actuator force.
HalfCarState PrintedDerivatives(const HalfCarParams& p, const HalfCarState& x) {
  const PrintedSuspensionForces f = PrintedForces(p, x);
  const double front = f.spring_front + f.damper_front;
  const double rear = f.spring_rear + f.damper_rear;
  HalfCarState dx{};
  dx[kZs] = x[kZsDot];
  dx[kZsDot] = (-front - rear) / p.sprung_mass_kg;
  dx[kPitch] = x[kPitchDot];
  dx[kPitchDot] =
      (p.cg_to_front_axle_m * front - p.cg_to_rear_axle_m * rear) / p.pitch_inertia_kg_m2;
  dx[kZuf] = x[kZufDot];
  dx[kZufDot] = (-p.tire_stiffness_front_N_per_m * x[kZuf] -
                 p.tire_damping_front_Ns_per_m * x[kZufDot] + front) /
                p.unsprung_mass_front_kg;
  dx[kZur] = x[kZurDot];
  dx[kZurDot] = (-p.tire_stiffness_rear_N_per_m * x[kZur] -
                 p.tire_damping_rear_Ns_per_m * x[kZurDot] + rear) /
                p.unsprung_mass_rear_kg;
  return dx;
}

using Matrix4 = std::array<std::array<double, 4>, 4>;
constexpr std::array<int, 4> kPositions{kZs, kPitch, kZuf, kZur};
constexpr std::array<int, 4> kVelocities{kZsDot, kPitchDot, kZufDot, kZurDot};

// -M d(acceleration)/d(q) at the origin, q = positions (stiffness) or velocities (damping):
// the linear model is M q_ddot + C q_dot + K q = 0.
Matrix4 LinearMatrix(const std::function<HalfCarState(const HalfCarState&)>& f,
                     const HalfCarParams& p, const std::array<int, 4>& wrt) {
  const std::array<double, 4> mass{p.sprung_mass_kg, p.pitch_inertia_kg_m2,
                                   p.unsprung_mass_front_kg, p.unsprung_mass_rear_kg};
  constexpr double kStep = 1e-6;
  Matrix4 k{};
  for (int j = 0; j < 4; ++j) {
    HalfCarState plus{}, minus{};
    plus[wrt[j]] = kStep;
    minus[wrt[j]] = -kStep;
    const HalfCarState a_plus = f(plus);
    const HalfCarState a_minus = f(minus);
    for (int i = 0; i < 4; ++i) {
      k[i][j] = -mass[i] * (a_plus[kVelocities[i]] - a_minus[kVelocities[i]]) / (2.0 * kStep);
    }
  }
  return k;
}

double MaxAbs(const Matrix4& m) {
  double v = 0.0;
  for (const auto& row : m) {
    for (double a : row) v = std::max(v, std::abs(a));
  }
  return v;
}

double MaxAsymmetry(const Matrix4& m) {
  double v = 0.0;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) v = std::max(v, std::abs(m[i][j] - m[j][i]));
  }
  return v;
}

HalfCarState OurDerivatives(const HalfCarParams& p, const HalfCarState& x,
                            MomentArms arms = MomentArms::kConstant) {
  return CalcDerivatives(p, arms, x, RoadInput{}, WheelForces{});
}

// ---- closed-loop helpers -------------------------------------------------------------------

struct VirtualFault {
  double mu_v{1.0}, phi_v{0.0}, mu_psi{1.0}, phi_psi{0.0};
};

struct LoopEvaluation {
  HalfCarState dx{};
  ControlOutput control;
  VirtualForces applied;
  WheelForces wheels;
};

// Plant derivative of the closed loop: command -> eq. (4) -> eq. (42) -> plant (eq. 2 inside).
template <class C>
LoopEvaluation ClosedLoop(const C& controller, const HalfCarParams& truth, double t,
                          const HalfCarState& x, const typename C::State& cs,
                          const VirtualFault& fault, const RoadInput& road = {}) {
  typename C::State cs_dot{};
  LoopEvaluation ev;
  ev.control = controller.Compute(Measurement{t, x}, cs, cs_dot);
  ev.applied = {fault.mu_v * ev.control.command.heave_N + fault.phi_v,
                fault.mu_psi * ev.control.command.pitch_Nm + fault.phi_psi};
  ev.wheels = SplitForces(ev.applied, truth.cg_to_front_axle_m, truth.cg_to_rear_axle_m);
  ev.dx = CalcDerivatives(truth, MomentArms::kConstant, x, road, ev.wheels);
  return ev;
}

// Sliding variable of eqs. (25)/(34) with E3: h = kappa z + zeta w.
double SlidingVariable(const PerformanceEnvelope& env, double kappa, double t, double e,
                       double e_dot) {
  const TransformedError te = TransformError(env, t, e, e_dot);
  return kappa * te.z + te.zeta * te.w;
}

// A state with both errors at a given fraction of the envelope at time t.
HalfCarState RandomStateInside(Uniform& u, double t, double fraction = 0.8) {
  HalfCarState x{};
  x[kZs] = fraction * kBeta * Evaluate(kHeaveEnvelope.delta, t).delta * u();
  x[kZsDot] = 0.3 * u();
  x[kPitch] = fraction * kBeta * Evaluate(kPitchEnvelope.delta, t).delta * u();
  x[kPitchDot] = 1.0 * u();
  x[kZuf] = 0.05 * u();
  x[kZufDot] = 1.0 * u();
  x[kZur] = 0.05 * u();
  x[kZurDot] = 1.0 * u();
  return x;
}

AdaptiveFuzzyPpf::State RandomTheta(Uniform& u, double scale) {
  AdaptiveFuzzyPpf::State theta{};
  for (double& v : theta) v = scale * u();
  return theta;
}

AdaptiveFuzzyPpfGains PaperAfppfGains() {
  AdaptiveFuzzyPpfGains g;
  g.heave = kHeaveEnvelope;
  g.pitch = kPitchEnvelope;
  return g;
}

// ---- paper runs (computed once, shared by the tests) ---------------------------------------

const Scenario& PaperScenario() {
  static const Scenario s = BuiltinScenario("paper");
  return s;
}

const SimulationResult& PaperRun(ControllerKind kind, bool fault) {
  static std::map<std::pair<int, bool>, SimulationResult> cache;
  const auto key = std::make_pair(static_cast<int>(kind), fault);
  auto it = cache.find(key);
  if (it == cache.end()) {
    Scenario s = PaperScenario();
    s.controller.kind = kind;
    if (!fault) s.faults = FaultSchedule{};
    it = cache.emplace(key, Simulate(s)).first;
  }
  return it->second;
}

template <class F>
double Rms(const Trajectory& trajectory, double t0, double t1, F value) {
  double sum = 0.0;
  int n = 0;
  for (const Sample& s : trajectory.samples) {
    if (s.t_s < t0 || s.t_s > t1) continue;
    const double v = value(s);
    sum += v * v;
    ++n;
  }
  return n > 0 ? std::sqrt(sum / n) : 0.0;
}

template <class F>
double Peak(const Trajectory& trajectory, double t0, double t1, F value) {
  double peak = 0.0;
  for (const Sample& s : trajectory.samples) {
    if (s.t_s < t0 || s.t_s > t1) continue;
    peak = std::max(peak, std::abs(value(s)));
  }
  return peak;
}

// ============================================================================================
// E1: c and d swapped in the printed deflections.
// ============================================================================================

// The linear stiffness matrix of the printed plant is not symmetric (no potential energy
// exists); ours, from CalcDerivatives, is symmetric to 1e-9 (both arm models).
TEST(ErrataE1, PrintedStiffnessIsNotSymmetric) {
  const HalfCarParams& p = kNominal;
  const Matrix4 printed =
      LinearMatrix([&](const HalfCarState& x) { return PrintedDerivatives(p, x); }, p, kPositions);
  const double k = p.spring_front_N_per_m;  // = k_sr in Table 1
  const double c = p.cg_to_front_axle_m;
  const double d = p.cg_to_rear_axle_m;
  // m z_s'' = -k(z_s - d psi - z_uf) - k(z_s + c psi - z_ur): K(z_s, psi) = k (c - d) = -4500,
  // I psi'' = c k(...) - d k(...):                      K(psi, z_s) = k (d - c) = +4500.
  EXPECT_NEAR(printed[0][1], k * (c - d), 1e-3);
  EXPECT_NEAR(printed[1][0], k * (d - c), 1e-3);
  EXPECT_NEAR(printed[0][1], -4500.0, 1e-3);
  EXPECT_NEAR(printed[1][0], 4500.0, 1e-3);
  // the wheel couplings do not match either: K(psi, z_uf) = c k = 18000, K(z_uf, psi) = d k
  EXPECT_NEAR(printed[1][2], c * k, 1e-3);
  EXPECT_NEAR(printed[2][1], d * k, 1e-3);
  EXPECT_GT(MaxAsymmetry(printed), 0.02 * MaxAbs(printed));
  Record("printed_K_zs_psi", printed[0][1]);
  Record("printed_K_psi_zs", printed[1][0]);

  // ours, for the paper's parameters and for a set with unequal springs and masses
  HalfCarParams unequal = kNominal;
  unequal.spring_front_N_per_m = 12000.0;
  unequal.spring_rear_N_per_m = 21000.0;
  unequal.unsprung_mass_front_kg = 80.0;
  for (const HalfCarParams& q : {kNominal, unequal}) {
    for (const MomentArms arms : {MomentArms::kConstant, MomentArms::kExactCos}) {
      const Matrix4 ours = LinearMatrix(
          [&](const HalfCarState& x) { return OurDerivatives(q, x, arms); }, q, kPositions);
      EXPECT_LE(MaxAsymmetry(ours), 1e-9 * MaxAbs(ours));
      // K(z_s, psi) = K(psi, z_s) = d k_sr - c k_sf (= +4500 for Table 1)
      const double coupling = q.cg_to_rear_axle_m * q.spring_rear_N_per_m -
                              q.cg_to_front_axle_m * q.spring_front_N_per_m;
      EXPECT_NEAR(ours[0][1], coupling, 1e-4 * std::abs(coupling));
      EXPECT_NEAR(ours[1][2], q.cg_to_front_axle_m * q.spring_front_N_per_m, 1e-3);
      EXPECT_NEAR(ours[2][1], q.cg_to_front_axle_m * q.spring_front_N_per_m, 1e-3);
      EXPECT_NEAR(ours[1][1],
                  q.cg_to_front_axle_m * q.cg_to_front_axle_m * q.spring_front_N_per_m +
                      q.cg_to_rear_axle_m * q.cg_to_rear_axle_m * q.spring_rear_N_per_m,
                  1e-3);
    }
  }
}

// E1 geometry: psi > 0 lowers the front. A pure pitch compresses the front suspension by
// c sin psi and extends the rear by d sin psi; the printed form moves the front by d, the rear
// by c (the arms of eq. (1) and (2) are c at the front, d at the rear).
TEST(ErrataE1, PitchDeflectsFrontByCAndRearByD) {
  HalfCarState x{};
  x[kPitch] = 0.1;
  const SuspensionForces ours = CalcSuspensionForces(kNominal, x);
  EXPECT_NEAR(ours.deflection_front_m, -1.2 * std::sin(0.1), 1e-15);
  EXPECT_NEAR(ours.deflection_rear_m, 1.5 * std::sin(0.1), 1e-15);
  const PrintedSuspensionForces printed = PrintedForces(kNominal, x);
  EXPECT_NEAR(printed.spring_front / kNominal.spring_front_N_per_m, -1.5 * std::sin(0.1), 1e-15);
  EXPECT_NEAR(printed.spring_rear / kNominal.spring_rear_N_per_m, 1.2 * std::sin(0.1), 1e-15);
  // The moment of the suspension on the body is restoring with our geometry:
  // I psi'' = -(c^2 k_sf + d^2 k_sr) sin psi (for small psi).
  const HalfCarState dx = OurDerivatives(kNominal, x);
  EXPECT_NEAR(dx[kPitchDot] * kNominal.pitch_inertia_kg_m2,
              -(1.44 + 2.25) * 15000.0 * std::sin(0.1), 1e-9);
}

// ============================================================================================
// E2: the psi_dot factor is missing in the printed damper rates; moment arms.
// ============================================================================================

// At rest, the printed dampers push with c_df d = 2250 N and c_dr c = 1800 N: the printed plant
// is not at equilibrium at rest (psi'' = -9 rad/s^2). Ours gives exactly 0.
TEST(ErrataE2, PrintedDamperRateGivesForceAtRest) {
  const HalfCarState rest{};
  const PrintedSuspensionForces printed = PrintedForces(kNominal, rest);
  EXPECT_DOUBLE_EQ(printed.damper_front, -1500.0 * 1.5);  // -2250 N
  EXPECT_DOUBLE_EQ(printed.damper_rear, 1500.0 * 1.2);    // +1800 N
  const HalfCarState printed_dx = PrintedDerivatives(kNominal, rest);
  EXPECT_NEAR(printed_dx[kZsDot], 450.0 / 1200.0, 1e-12);  // +0.375 m/s^2
  EXPECT_NEAR(printed_dx[kPitchDot], (1.2 * -2250.0 - 1.5 * 1800.0) / 600.0, 1e-12);  // -9
  EXPECT_NEAR(printed_dx[kPitchDot], -9.0, 1e-12);

  const SuspensionForces ours = CalcSuspensionForces(kNominal, rest);
  EXPECT_EQ(ours.front_N, 0.0);
  EXPECT_EQ(ours.rear_N, 0.0);
  for (const MomentArms arms : {MomentArms::kConstant, MomentArms::kExactCos}) {
    const HalfCarState dx = OurDerivatives(kNominal, rest, arms);
    for (int i = 0; i < kNumHalfCarStates; ++i) EXPECT_EQ(dx[i], 0.0) << i;
  }
}

// Our damper rates are the exact time derivatives of our deflections; the damping matrix is
// symmetric (Rayleigh dissipation function exists), the printed one is not.
TEST(ErrataE2, DamperRateIsTimeDerivativeOfDeflection) {
  Uniform u(2);
  HalfCarParams springless = kNominal;  // isolate the damper: front_N = c_df * rate
  springless.spring_front_N_per_m = 0.0;
  springless.spring_rear_N_per_m = 0.0;
  for (int trial = 0; trial < 50; ++trial) {
    HalfCarState x{};
    for (double& v : x) v = u();
    x[kPitch] *= 0.5;
    const SuspensionForces f = CalcSuspensionForces(springless, x);
    const double rate_front = f.front_N / kNominal.damper_front_Ns_per_m;
    const double rate_rear = f.rear_N / kNominal.damper_rear_Ns_per_m;
    // deflections at x +- eps x_dot (positions moved along their rates)
    constexpr double kEps = 1e-6;
    HalfCarState plus = x, minus = x;
    for (int i : {kZs, kPitch, kZuf, kZur}) {
      plus[i] += kEps * x[i + 1];
      minus[i] -= kEps * x[i + 1];
    }
    const SuspensionForces fp = CalcSuspensionForces(kNominal, plus);
    const SuspensionForces fm = CalcSuspensionForces(kNominal, minus);
    EXPECT_NEAR(rate_front, (fp.deflection_front_m - fm.deflection_front_m) / (2 * kEps), 1e-8);
    EXPECT_NEAR(rate_rear, (fp.deflection_rear_m - fm.deflection_rear_m) / (2 * kEps), 1e-8);
    // the printed rate has no psi_dot at all and a bias of -d cos(psi) (front)
    const PrintedSuspensionForces pr = PrintedForces(springless, x);
    const double printed_rate = pr.damper_front / kNominal.damper_front_Ns_per_m;
    EXPECT_NEAR(printed_rate - (x[kZsDot] - x[kZufDot]), -1.5 * std::cos(x[kPitch]), 1e-12);
  }
  const Matrix4 ours = LinearMatrix(
      [&](const HalfCarState& x) { return OurDerivatives(kNominal, x); }, kNominal, kVelocities);
  EXPECT_LE(MaxAsymmetry(ours), 1e-9 * MaxAbs(ours));
  const Matrix4 printed =
      LinearMatrix([&](const HalfCarState& x) { return PrintedDerivatives(kNominal, x); }, kNominal,
                   kVelocities);
  EXPECT_NEAR(printed[0][1], 0.0, 1e-6);  // no psi_dot in the printed damper rates
  EXPECT_GT(std::abs(printed[1][0]), 100.0);
}

// With the dampers removed, the exact-cos plant conserves energy exactly (dE/dt = 0 at every
// state); the constant-arm plant of eq. (1) has dE/dt = psi_dot (1 - cos psi) (c F_f - d F_r),
// second order in psi: energy-consistent only to first order.
TEST(ErrataE2, ExactArmsConserveEnergyConstantArmsToFirstOrder) {
  HalfCarParams p = kNominal;
  p.damper_front_Ns_per_m = p.damper_rear_Ns_per_m = 0.0;
  p.tire_damping_front_Ns_per_m = p.tire_damping_rear_Ns_per_m = 0.0;
  Uniform u(3);
  // dE/dt along the flow, term by term (kinetic: m v v_dot; potential: k delta delta_dot with
  // delta_dot = d/dt of the E1 deflection), and the sum of the magnitudes as the scale
  auto power = [&](const HalfCarState& x, MomentArms arms) {
    const HalfCarState f = OurDerivatives(p, x, arms);
    const SuspensionForces s = CalcSuspensionForces(p, x);
    const double c = p.cg_to_front_axle_m, d = p.cg_to_rear_axle_m;
    const double rate_f = x[kZsDot] - c * std::cos(x[kPitch]) * x[kPitchDot] - x[kZufDot];
    const double rate_r = x[kZsDot] + d * std::cos(x[kPitch]) * x[kPitchDot] - x[kZurDot];
    const std::array<double, 8> terms{p.sprung_mass_kg * x[kZsDot] * f[kZsDot],
                                      p.pitch_inertia_kg_m2 * x[kPitchDot] * f[kPitchDot],
                                      p.unsprung_mass_front_kg * x[kZufDot] * f[kZufDot],
                                      p.unsprung_mass_rear_kg * x[kZurDot] * f[kZurDot],
                                      p.spring_front_N_per_m * s.deflection_front_m * rate_f,
                                      p.spring_rear_N_per_m * s.deflection_rear_m * rate_r,
                                      p.tire_stiffness_front_N_per_m * x[kZuf] * x[kZufDot],
                                      p.tire_stiffness_rear_N_per_m * x[kZur] * x[kZurDot]};
    double sum = 0.0, scale = 0.0;
    for (double t : terms) {
      sum += t;
      scale += std::abs(t);
    }
    return std::array<double, 2>{sum, scale};
  };
  // the potential used above is MechanicalEnergy's: check it by a finite difference
  {
    HalfCarState x{};
    for (double& v : x) v = 0.1 * u();
    const HalfCarState f = OurDerivatives(p, x, MomentArms::kExactCos);
    constexpr double kEps = 1e-5;
    HalfCarState plus = x, minus = x;
    for (int i = 0; i < kNumHalfCarStates; ++i) {
      plus[i] += kEps * f[i];
      minus[i] -= kEps * f[i];
    }
    const auto pw = power(x, MomentArms::kExactCos);
    EXPECT_NEAR((MechanicalEnergy(p, plus) - MechanicalEnergy(p, minus)) / (2 * kEps), pw[0],
                1e-6 * pw[1]);
  }
  for (int trial = 0; trial < 20; ++trial) {
    HalfCarState x{};
    for (double& v : x) v = 0.1 * u();
    x[kPitch] = 0.3 * u();
    x[kPitchDot] = u();
    const SuspensionForces s = CalcSuspensionForces(p, x);
    const double predicted = x[kPitchDot] * (1.0 - std::cos(x[kPitch])) *
                             (p.cg_to_front_axle_m * s.front_N - p.cg_to_rear_axle_m * s.rear_N);
    const auto p_const = power(x, MomentArms::kConstant);
    const auto p_exact = power(x, MomentArms::kExactCos);
    EXPECT_NEAR(p_const[0], predicted, 1e-12 * p_const[1]) << trial;
    EXPECT_NEAR(p_exact[0], 0.0, 1e-12 * p_exact[1]) << trial;
    if (std::abs(x[kPitch]) > 0.2) {
      EXPECT_GT(std::abs(p_const[0]), 1e-3 * p_const[1]) << trial;
    }
  }
}

// ============================================================================================
// E3: eq. (24)/(33) divide by delta^2 where delta belongs.
// ============================================================================================

TEST(ErrataE3, PrintedZDotDisagreesWithFiniteDifference) {
  for (const PerformanceEnvelope& env : {kHeaveEnvelope, kPitchEnvelope}) {
    // e(t) = 0.5 beta delta(t) sin(3 t + 0.4): inside the envelope at all times
    auto error = [&](double t) {
      const PerformanceValue dv = Evaluate(env.delta, t);
      const double s = std::sin(3.0 * t + 0.4);
      const double c = std::cos(3.0 * t + 0.4);
      return std::array<double, 2>{0.5 * kBeta * dv.delta * s,
                                   0.5 * kBeta * (dv.delta_dot * s + 3.0 * dv.delta * c)};
    };
    double worst_printed = 0.0;
    for (double t = 0.05; t < 4.0; t += 0.25) {
      constexpr double kH = 1e-6;
      const auto ep = error(t + kH);
      const auto em = error(t - kH);
      const double z_dot_fd = (TransformError(env, t + kH, ep[0], ep[1]).z -
                               TransformError(env, t - kH, em[0], em[1]).z) /
                              (2 * kH);
      const auto e = error(t);
      const TransformedError te = TransformError(env, t, e[0], e[1]);
      // ours: z_dot = zeta (x2 - x1 delta_dot/delta) = zeta w
      EXPECT_NEAR(te.zeta * te.w, z_dot_fd, 1e-6 * (1.0 + std::abs(z_dot_fd))) << t;
      // printed (24): zeta (x2 - x1 delta_dot/delta^2)
      const double printed =
          te.zeta * (e[1] - e[0] * te.delta.delta_dot / (te.delta.delta * te.delta.delta));
      worst_printed =
          std::max(worst_printed, std::abs(printed - z_dot_fd) / (1.0 + std::abs(z_dot_fd)));
    }
    EXPECT_GT(worst_printed, 0.5);  // the printed form is off by O(1) (relative)
    Record("worst_relative_error_printed_eq24", worst_printed);
  }
}

// ============================================================================================
// E4: eqs. (27)/(36) lack zeta on the third term.
// ============================================================================================

// h1_dot of the printed-law closed loop (nominal plant, with a fault) by finite differences
// along the flow, against (26) evaluated with the corrected (27) (zeta1 on the third term) and
// with (27) as printed. The same for pitch with (35)-(36).
TEST(ErrataE4, CorrectedEq27ReproducesHdotOfPrintedLaw) {
  const AdaptiveFuzzyPpfGains g = PaperAfppfGains();
  const AdaptiveFuzzyPpf law(AfppfLaw::kPrinted, g, kNominal);
  const VirtualFault fault{0.6, 300.0, 0.7, -120.0};
  Uniform u(4);
  double worst_corrected = 0.0;
  double worst_printed = 0.0;
  for (int trial = 0; trial < 40; ++trial) {
    const double t = u.In(0.05, 1.5);  // delta_dot matters: r is large
    const HalfCarState x = RandomStateInside(u, t, 0.6);
    const AdaptiveFuzzyPpf::State theta = RandomTheta(u, 50.0);
    const LoopEvaluation ev = ClosedLoop(law, kNominal, t, x, theta, fault);

    constexpr double kEps = 1e-6;
    HalfCarState plus = x, minus = x;
    for (int i = 0; i < kNumHalfCarStates; ++i) {
      plus[i] += kEps * ev.dx[i];
      minus[i] -= kEps * ev.dx[i];
    }
    const BodyLoads loads = CalcSuspensionBodyLoads(kNominal, x);
    struct Channel {
      const PerformanceEnvelope& env;
      double kappa;
      int e, e_dot;
      double inertia, mu, phi, command, load;  // load: SF (heave) or -M_s (pitch)
    };
    const Channel channels[] = {
        {g.heave, g.kappa1_per_s, kZs, kZsDot, kNominal.sprung_mass_kg, fault.mu_v, fault.phi_v,
         ev.control.command.heave_N, loads.heave_N},
        {g.pitch, g.kappa2_per_s, kPitch, kPitchDot, kNominal.pitch_inertia_kg_m2, fault.mu_psi,
         fault.phi_psi, ev.control.command.pitch_Nm, -loads.pitch_Nm}};
    for (const Channel& ch : channels) {
      const double h_dot_fd =
          (SlidingVariable(ch.env, ch.kappa, t + kEps, plus[ch.e], plus[ch.e_dot]) -
           SlidingVariable(ch.env, ch.kappa, t - kEps, minus[ch.e], minus[ch.e_dot])) /
          (2 * kEps);
      const TransformedError te = TransformError(ch.env, t, x[ch.e], x[ch.e_dot]);
      ASSERT_FALSE(te.clamped);
      const double m = ch.inertia;
      // (27): F_v(X) = (m/mu)(kappa zeta + zeta_dot) w + zeta phi/mu - (m/mu)[zeta] r
      //                + (1 - zeta/mu) SF
      auto unknown = [&](double third_term_factor) {
        return m / ch.mu * (ch.kappa * te.zeta + te.zeta_dot) * te.w + te.zeta * ch.phi / ch.mu -
               m / ch.mu * third_term_factor * te.r + (1.0 - te.zeta / ch.mu) * ch.load;
      };
      // (26): h_dot = (mu/m) [zeta F* - SF + F_v(X)]  (pitch: + c(..) - d(..) = -M_s... = load)
      auto h_dot = [&](double third_term_factor) {
        return ch.mu / m * (te.zeta * ch.command - ch.load + unknown(third_term_factor));
      };
      const double scale = 1.0 + std::abs(h_dot_fd);
      worst_corrected = std::max(worst_corrected, std::abs(h_dot(te.zeta) - h_dot_fd) / scale);
      worst_printed = std::max(worst_printed, std::abs(h_dot(1.0) - h_dot_fd) / scale);
    }
  }
  Record("worst_relative_error_corrected_eq27", worst_corrected);
  Record("worst_relative_error_printed_eq27", worst_printed);
  EXPECT_LT(worst_corrected, 1e-6);
  EXPECT_GT(worst_printed, 0.1);
}

// ============================================================================================
// E5: the printed law (26), (29), (30), (39) is dimensionally inconsistent.
// ============================================================================================

// zeta = beta/(delta (beta^2 - eta^2)) >= 1/(beta delta), equality at eta = 0: the printed law
// applies at most beta delta of SF (0.05684 m at t = 0 to 0.00588 m at t -> inf; pitch 0.3079
// to 0.03079 rad).
TEST(ErrataE5, InverseZetaIsAtMostBetaDelta) {
  for (const PerformanceEnvelope& env : {kHeaveEnvelope, kPitchEnvelope}) {
    for (double t : {0.0, 0.5, 2.0, 5.0, 40.0}) {
      const double bound = kBeta * Evaluate(env.delta, t).delta;
      for (int i = -999; i <= 999; ++i) {
        const double eta = kBeta * 0.999 * i / 999.0;
        const double delta = Evaluate(env.delta, t).delta;
        const TransformedError te = TransformError(env, t, eta * delta, 0.0);
        ASSERT_LE(1.0 / te.zeta, bound * (1.0 + 1e-12)) << "t " << t << " eta " << eta;
      }
      EXPECT_NEAR(1.0 / TransformError(env, t, 0.0, 0.0).zeta, bound, 1e-15);
    }
  }
  EXPECT_NEAR(kBeta * 0.058, 0.05684, 1e-12);         // notes: 0.057 m
  EXPECT_NEAR(kBeta * 0.006, 0.00588, 1e-12);         // notes: 0.0059 m
  EXPECT_NEAR(kBeta * kPi / 10.0, 0.307876, 1e-6);    // notes: 0.31 rad
  EXPECT_NEAR(kBeta * kPi / 100.0, 0.0307876, 1e-7);  // notes: 0.031 rad
}

// The printed law's feedback, linearised about e = 0 at t -> inf (theta = 0): heave
// dF*/dz_s = (k_sf + k_sr) beta delta_inf - k1 kappa1 = 176.4 - 200 = -23.6 N/m and
// dF*/dz_s_dot = (c_df + c_dr) beta delta_inf - k1 = 17.64 - 40 = -22.36 N s/m; pitch
// dF*/dpsi = (c^2 k_sf + d^2 k_sr) beta delta_inf - k2 kappa2 = 1704.1 - 180 = +1524.1 N m/rad
// (destabilising) and dF*/dpsi_dot = 170.4 - 60 = +110.4 N m s/rad. The notes' 200 N/m and
// 40 N s/m (180, 60 for pitch) are the k h/zeta part alone; the SF/zeta part has the opposite
// sign and, in pitch, dominates. Both are a few percent of the passive 30 000 N/m,
// 3 000 N s/m, 55 350 N m/rad and 5 535 N m s/rad.
TEST(ErrataE5, PrintedLawLinearFeedbackIsTiny) {
  const AdaptiveFuzzyPpfGains g = PaperAfppfGains();
  const AdaptiveFuzzyPpf law(AfppfLaw::kPrinted, g, kNominal);
  const double t = 40.0;
  auto command = [&](int index, double value) {
    HalfCarState x{};
    x[index] = value;
    AdaptiveFuzzyPpf::State s{}, s_dot{};
    return law.Compute(Measurement{t, x}, s, s_dot).command;
  };
  auto slope = [&](int index, double step, bool pitch) {
    const VirtualForces p = command(index, step);
    const VirtualForces m = command(index, -step);
    return pitch ? (p.pitch_Nm - m.pitch_Nm) / (2 * step) : (p.heave_N - m.heave_N) / (2 * step);
  };
  const double bd1 = kBeta * 0.006;
  const double bd2 = kBeta * kPi / 100.0;
  const double c = 1.2, d = 1.5;
  EXPECT_NEAR(slope(kZs, 1e-7, false), 30000.0 * bd1 - 40.0 * 5.0, 1e-3);
  EXPECT_NEAR(slope(kZs, 1e-7, false), -23.6, 1e-3);
  EXPECT_NEAR(slope(kZsDot, 1e-7, false), 3000.0 * bd1 - 40.0, 1e-3);
  EXPECT_NEAR(slope(kPitch, 1e-7, true), (c * c + d * d) * 15000.0 * bd2 - 60.0 * 3.0, 1e-2);
  EXPECT_NEAR(slope(kPitch, 1e-7, true), 1524.1, 0.1);
  EXPECT_NEAR(slope(kPitchDot, 1e-7, true), (c * c + d * d) * 1500.0 * bd2 - 60.0, 1e-3);
  Record("printed_heave_stiffness_N_per_m", slope(kZs, 1e-7, false));
  Record("printed_pitch_stiffness_Nm_per_rad", slope(kPitch, 1e-7, true));
}

// k1 h1/zeta1 = k1 kappa1 z1/zeta1 + k1 w1, and z/zeta = beta delta (1 - u^2) atanh(u) with
// u = eta/beta: the "spring" part peaks at u = 0.648 (0.448 of its linear value there) and
// vanishes at the envelope (0.0076 beta delta at the clamp u = 0.999): no barrier effect.
TEST(ErrataE5, PrintedLawHasNoBarrier) {
  const double t = 40.0;
  const double bd = kBeta * Evaluate(kHeaveEnvelope.delta, t).delta;
  double best = 0.0, best_u = 0.0;
  for (int i = 0; i <= 9990; ++i) {
    const double uu = 0.999 * i / 9990.0;
    const TransformedError te = TransformError(kHeaveEnvelope, t, uu * bd, 0.0);
    const double spring = te.z / te.zeta / bd;  // in units of beta delta
    if (spring > best) {
      best = spring;
      best_u = uu;
    }
  }
  EXPECT_NEAR(best_u, 0.648, 0.002);
  EXPECT_NEAR(best, 0.448, 0.001);
  const TransformedError at_clamp = TransformError(kHeaveEnvelope, t, 0.999 * bd, 0.0);
  EXPECT_NEAR(at_clamp.z / at_clamp.zeta / bd, 0.0076, 0.0001);
  EXPECT_LT(at_clamp.z / at_clamp.zeta, 0.01 * 0.999 * bd);  // < 1 % of the error itself
}

// On the paper run (no fault) the printed law commands RMS |F_v*| = 0.23 % of RMS |SF| and
// RMS |F_psi*| = 0.26 % of RMS |M_s| (2-15 s): below even the beta delta bound of 0.59 % / 3.1 %,
// because the error sits on the clamp (where 1/zeta is ~500 times smaller) 42 % (heave) and
// 88 % (pitch) of the time. The response is that of the passive suspension to 0.3 %.
TEST(ErrataE5, PrintedLawOnPaperRunBehavesLikePassive) {
  const Trajectory& printed = PaperRun(ControllerKind::kAfppfPrinted, false).trajectory;
  const Trajectory& passive = PaperRun(ControllerKind::kPassive, false).trajectory;
  ASSERT_TRUE(PaperRun(ControllerKind::kAfppfPrinted, false).status.ok());
  const double c = PaperScenario().truth.cg_to_front_axle_m;
  const double d = PaperScenario().truth.cg_to_rear_axle_m;
  const double fv = Rms(printed, 2.0, 15.0, [](const Sample& s) { return s.commanded.heave_N; });
  const double sf = Rms(printed, 2.0, 15.0, [](const Sample& s) {
    return s.out.suspension.front_N + s.out.suspension.rear_N;
  });
  const double fpsi = Rms(printed, 2.0, 15.0, [](const Sample& s) { return s.commanded.pitch_Nm; });
  const double ms = Rms(printed, 2.0, 15.0, [&](const Sample& s) {
    return c * s.out.suspension.front_N - d * s.out.suspension.rear_N;
  });
  Record("rms_Fv_over_rms_SF", fv / sf);
  Record("rms_Fpsi_over_rms_Ms", fpsi / ms);
  EXPECT_LT(fv / sf, kBeta * 0.006);  // 0.0023 measured
  EXPECT_GT(fv / sf, 0.001);
  EXPECT_LT(fpsi / ms, 0.1 * kBeta * kPi / 100.0);  // 0.0026 measured, 12x below the bound
  EXPECT_GT(fpsi / ms, 0.001);

  int n = 0, clamped_heave = 0, clamped_pitch = 0;
  for (const Sample& s : printed.samples) {
    if (s.t_s < 2.0) continue;
    ++n;
    clamped_heave += s.clamped_heave ? 1 : 0;
    clamped_pitch += s.clamped_pitch ? 1 : 0;
  }
  Record("clamped_fraction_heave", static_cast<double>(clamped_heave) / n);
  Record("clamped_fraction_pitch", static_cast<double>(clamped_pitch) / n);
  EXPECT_GT(static_cast<double>(clamped_heave) / n, 0.3);
  EXPECT_GT(static_cast<double>(clamped_pitch) / n, 0.8);

  const double zs_printed = Rms(printed, 2.0, 15.0, [](const Sample& s) { return s.x[kZs]; });
  const double zs_passive = Rms(passive, 2.0, 15.0, [](const Sample& s) { return s.x[kZs]; });
  const double psi_printed = Rms(printed, 2.0, 15.0, [](const Sample& s) { return s.x[kPitch]; });
  const double psi_passive = Rms(passive, 2.0, 15.0, [](const Sample& s) { return s.x[kPitch]; });
  EXPECT_NEAR(zs_printed / zs_passive, 1.0, 0.01);
  EXPECT_NEAR(psi_printed / psi_passive, 1.0, 0.01);
  const auto exits =
      FindEnvelopeExits(printed, PaperScenario().heave_envelope, PaperScenario().pitch_envelope);
  EXPECT_GT(exits.size(), 50U);  // 107 exits; passive has 109
}

// E5 says zeta1 SF/mu_v, the part of (27) the fuzzy system must learn, is "of order 1e5". On
// the paper runs (no fault, 2-15 s, nominal SF as the controller computes it) it is RMS 1.6e4
// (peak 2.3e4) under the consistent law, and RMS 8.5e7 (peak 1.5e8) under the printed law,
// whose error sits on the clamp where zeta1 is ~500/(beta delta).
TEST(ErrataE5, UnknownFunctionMagnitudeOnPaperRuns) {
  auto stats = [](const Trajectory& tr) {
    double sum = 0.0, peak = 0.0;
    int n = 0;
    for (const Sample& x : tr.samples) {
      if (x.t_s < 2.0) continue;
      const TransformedError te = TransformError(kHeaveEnvelope, x.t_s, x.x[kZs], x.x[kZsDot]);
      const double v = te.zeta * CalcSuspensionBodyLoads(kNominal, x.x).heave_N;
      sum += v * v;
      peak = std::max(peak, std::abs(v));
      ++n;
    }
    return std::array<double, 2>{std::sqrt(sum / n), peak};
  };
  const auto consistent = stats(PaperRun(ControllerKind::kAfppf, false).trajectory);
  const auto printed = stats(PaperRun(ControllerKind::kAfppfPrinted, false).trajectory);
  Record("zeta_SF_rms_consistent", consistent[0]);
  Record("zeta_SF_rms_printed", printed[0]);
  EXPECT_GT(consistent[0], 1e4);
  EXPECT_LT(consistent[1], 1e5);
  EXPECT_GT(printed[0], 1e7);
  EXPECT_GT(printed[1], 1e8);
}

// The paper's own closed loop, (29) + (30) with a perfect approximator (theta^T S replaced by
// the exact F_v(X) of the corrected (27)), on the nominal plant: h1_dot = -(k1/m_s) h1 exactly,
// a decay at 0.0333 1/s (pitch: k2/I = 0.1 1/s), nothing like the claimed fast transient.
// (A12)'s rate 2 mu_v (k1 - 1/2)/m_s is 0.0658 1/s for V ~ h^2.
TEST(ErrataE5, PaperClosedLoopWithPerfectApproximatorDecaysAtK1OverMs) {
  const AdaptiveFuzzyPpfGains g = PaperAfppfGains();
  const HalfCarParams& p = kNominal;
  auto oracle_command = [&](const PerformanceEnvelope& env, double kappa, double k, double m,
                            double load, double t, double e, double e_dot) {
    const TransformedError te = TransformError(env, t, e, e_dot);
    const double h = kappa * te.z + te.zeta * te.w;
    const double unknown = m * (kappa * te.zeta + te.zeta_dot) * te.w - m * te.zeta * te.r +
                           (1.0 - te.zeta) * load;  // corrected (27), mu = 1, phi = 0
    return std::array<double, 2>{(load - unknown - k * h) / te.zeta, h};
  };
  auto rhs = [&](double t, const HalfCarState& x) {
    const BodyLoads loads = CalcSuspensionBodyLoads(p, x);
    const double fv = oracle_command(g.heave, g.kappa1_per_s, g.k1, p.sprung_mass_kg, loads.heave_N,
                                     t, x[kZs], x[kZsDot])[0];
    const double fpsi = oracle_command(g.pitch, g.kappa2_per_s, g.k2, p.pitch_inertia_kg_m2,
                                       -loads.pitch_Nm, t, x[kPitch], x[kPitchDot])[0];
    return CalcDerivatives(p, MomentArms::kConstant, x, {}, SplitForces({fv, fpsi}, 1.2, 1.5));
  };
  auto h_of = [&](double t, const HalfCarState& x) {
    return std::array<double, 2>{
        oracle_command(g.heave, g.kappa1_per_s, g.k1, p.sprung_mass_kg, 0.0, t, x[kZs],
                       x[kZsDot])[1],
        oracle_command(g.pitch, g.kappa2_per_s, g.k2, p.pitch_inertia_kg_m2, 0.0, t, x[kPitch],
                       x[kPitchDot])[1]};
  };
  HalfCarState x{};
  x[kZs] = 0.01;
  x[kPitch] = 0.03;
  const auto h0 = h_of(0.0, x);
  constexpr double kDt = 2e-4;
  constexpr int kSteps = 10000;  // 2 s, classical RK4
  double t = 0.0;
  for (int i = 0; i < kSteps; ++i) {
    const HalfCarState k1 = rhs(t, x);
    HalfCarState y{};
    for (int j = 0; j < kNumHalfCarStates; ++j) y[j] = x[j] + 0.5 * kDt * k1[j];
    const HalfCarState k2 = rhs(t + 0.5 * kDt, y);
    for (int j = 0; j < kNumHalfCarStates; ++j) y[j] = x[j] + 0.5 * kDt * k2[j];
    const HalfCarState k3 = rhs(t + 0.5 * kDt, y);
    for (int j = 0; j < kNumHalfCarStates; ++j) y[j] = x[j] + kDt * k3[j];
    const HalfCarState k4 = rhs(t + kDt, y);
    for (int j = 0; j < kNumHalfCarStates; ++j) {
      x[j] += kDt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
    }
    t = (i + 1) * kDt;
  }
  const auto h1 = h_of(t, x);
  const double rate_heave = -std::log(h1[0] / h0[0]) / t;
  const double rate_pitch = -std::log(h1[1] / h0[1]) / t;
  Record("h1_decay_rate_per_s", rate_heave);
  Record("h2_decay_rate_per_s", rate_pitch);
  EXPECT_NEAR(rate_heave, 40.0 / 1200.0, 1e-6);            // 0.0333 1/s
  EXPECT_NEAR(rate_pitch, 60.0 / 600.0, 1e-6);             // 0.1 1/s
  EXPECT_NEAR(2.0 * (40.0 - 0.5) / 1200.0, 0.0658, 1e-4);  // (A12), notes: 0.066
  EXPECT_GT(h1[0] / h0[0], 0.93);  // after 2 s, 93 % of the initial sliding variable is left
}

// ============================================================================================
// E6: eq. (12) mixes the axles.
// ============================================================================================

// Passive paper run, no fault, 2-15 s: the printed RSD (z_s + d sin psi - z_uf)/z_M peaks at
// 1.28 while the true per-axle RSDs peak at 0.93 (front) and 1.07 (rear); it differs from each
// by up to 1.6 and 1.45 (in units of z_M).
TEST(ErrataE6, PrintedRsdMixesAxles) {
  const Trajectory& tr = PaperRun(ControllerKind::kPassive, false).trajectory;
  const HalfCarParams& p = PaperScenario().truth;
  auto printed = [&](const Sample& s) {
    return (s.x[kZs] + p.cg_to_rear_axle_m * std::sin(s.x[kPitch]) - s.x[kZuf]) / p.stroke_limit_m;
  };
  const double peak_printed = Peak(tr, 2.0, 15.0, printed);
  const double peak_front = Peak(tr, 2.0, 15.0, [](const Sample& s) { return s.out.rsd_front; });
  const double peak_rear = Peak(tr, 2.0, 15.0, [](const Sample& s) { return s.out.rsd_rear; });
  const double diff_front =
      Peak(tr, 2.0, 15.0, [&](const Sample& s) { return printed(s) - s.out.rsd_front; });
  const double diff_rear =
      Peak(tr, 2.0, 15.0, [&](const Sample& s) { return printed(s) - s.out.rsd_rear; });
  Record("peak_rsd_printed", peak_printed);
  Record("peak_rsd_front", peak_front);
  Record("peak_rsd_rear", peak_rear);
  EXPECT_NEAR(peak_printed, 1.28, 0.02);
  EXPECT_NEAR(peak_front, 0.93, 0.02);
  EXPECT_NEAR(peak_rear, 1.07, 0.02);
  EXPECT_GT(diff_front, 1.0);
  EXPECT_GT(diff_rear, 1.0);
  // our per-axle values are the E1 deflections over z_M
  const Sample& s = tr.samples[5000];
  EXPECT_NEAR(s.out.rsd_front,
              (s.x[kZs] - p.cg_to_front_axle_m * std::sin(s.x[kPitch]) - s.x[kZuf]) / 0.3, 1e-12);
  EXPECT_NEAR(s.out.rsd_rear,
              (s.x[kZs] + p.cg_to_rear_axle_m * std::sin(s.x[kPitch]) - s.x[kZur]) / 0.3, 1e-12);
}

// ============================================================================================
// E7: eq. (13) sums the two axles.
// ============================================================================================

// Passive paper run, no fault, 2-15 s: the dynamic tire forces of the two axles have a
// correlation of -0.994 (anti-phase road), so the printed RTF peaks at 0.114 while the rear
// wheel's RTF reaches 1.31 (lift-off) and the front's 0.91.
TEST(ErrataE7, SummedRtfHidesWheelLiftOff) {
  const SimulationResult& run = PaperRun(ControllerKind::kPassive, false);
  ASSERT_TRUE(run.status.ok());
  const Trajectory& tr = run.trajectory;
  const double sum = Peak(tr, 2.0, 15.0, [](const Sample& s) { return s.out.rtf_sum; });
  const double front = Peak(tr, 2.0, 15.0, [](const Sample& s) { return s.out.rtf_front; });
  const double rear = Peak(tr, 2.0, 15.0, [](const Sample& s) { return s.out.rtf_rear; });
  double cross = 0.0, ff = 0.0, rr = 0.0;
  for (const Sample& s : tr.samples) {
    if (s.t_s < 2.0) continue;
    cross += s.out.tire_front_N * s.out.tire_rear_N;
    ff += s.out.tire_front_N * s.out.tire_front_N;
    rr += s.out.tire_rear_N * s.out.tire_rear_N;
  }
  const double correlation = cross / std::sqrt(ff * rr);
  Record("peak_rtf_sum", sum);
  Record("peak_rtf_front", front);
  Record("peak_rtf_rear", rear);
  Record("tire_force_correlation", correlation);
  EXPECT_LT(sum, 0.2);
  EXPECT_GT(rear, 1.0);
  EXPECT_NEAR(rear, 1.31, 0.02);
  EXPECT_NEAR(front, 0.91, 0.02);
  EXPECT_LT(correlation, -0.99);
  const WindowMetrics m = ComputeWindowMetrics(tr, {"2-15s", 2.0, 15.0});
  EXPECT_NEAR(m.liftoff_time_rear_s, 2.91,
              0.05);  // of 13 s: the wheel leaves the ground every period
  EXPECT_EQ(m.liftoff_time_front_s, 0.0);
  // per-wheel normalisation with the true static loads: 8338.5 N front, 6867 N rear
  const WheelForces w = StaticWheelLoads(PaperScenario().truth);
  EXPECT_NEAR(w.front_N, (1350.0 * 1.5 / 2.7 + 100.0) * 9.81, 1e-9);
  EXPECT_NEAR(w.rear_N, (1350.0 * 1.2 / 2.7 + 100.0) * 9.81, 1e-9);
}

// ============================================================================================
// E8: the fuzzy system.
// ============================================================================================

// With unscaled inputs |x| small, S(X) is the constant (0.0545, 0.2442, 0.4026, 0.2442,
// 0.0545), ||S||^2 = 0.2873.
TEST(ErrataE8, BasisIsPracticallyConstantForUnscaledInputs) {
  const FuzzyRuleBase rules = PaperRuleBase(2);
  const std::array<double, 2> zero{0.0, 0.0};
  std::array<double, 5> s0{};
  EvaluateBasis(rules, zero.data(), s0.data());
  const double sum = 2.0 * std::exp(-2.0) + 2.0 * std::exp(-0.5) + 1.0;
  EXPECT_NEAR(s0[0], std::exp(-2.0) / sum, 1e-15);
  EXPECT_NEAR(s0[0], 0.0545, 1e-4);
  EXPECT_NEAR(s0[1], 0.2442, 1e-4);
  EXPECT_NEAR(s0[2], 0.4026, 1e-4);
  EXPECT_NEAR(s0[3], 0.2442, 1e-4);
  EXPECT_NEAR(s0[4], 0.0545, 1e-4);
  double norm_sq = 0.0;
  for (double v : s0) norm_sq += v * v;
  EXPECT_NEAR(norm_sq, 0.2873, 1e-4);
  // over |x_i| <= 0.01 (the heave error of every active law) S moves by less than 0.003
  double worst = 0.0;
  for (double a = -0.01; a <= 0.01; a += 0.001) {
    for (double b = -0.01; b <= 0.01; b += 0.001) {
      const std::array<double, 2> x{a, b};
      std::array<double, 5> s{};
      EvaluateBasis(rules, x.data(), s.data());
      for (int k = 0; k < 5; ++k) worst = std::max(worst, std::abs(s[k] - s0[k]));
    }
  }
  EXPECT_LT(worst, 0.003);
}

// Eq. (11) as printed, exp(-(x - 3 + l)^2/4), puts rule l = 1 ("NL") at +2: the printed basis
// is the code's basis reversed.
TEST(ErrataE8, PrintedCentresAreMirrored) {
  const FuzzyRuleBase rules = PaperRuleBase(2);
  Uniform u(8);
  for (int trial = 0; trial < 20; ++trial) {
    const std::array<double, 2> x{2.0 * u(), 2.0 * u()};
    std::array<double, 5> ours{};
    EvaluateBasis(rules, x.data(), ours.data());
    std::array<double, 5> printed{};
    double sum = 0.0;
    for (int l = 1; l <= 5; ++l) {
      const double a = x[0] - 3.0 + l;
      const double b = x[1] - 3.0 + l;
      printed[l - 1] = std::exp(-a * a / 4.0) * std::exp(-b * b / 4.0);
      sum += printed[l - 1];
    }
    for (int k = 0; k < 5; ++k) EXPECT_NEAR(printed[k] / sum, ours[4 - k], 1e-14);
  }
  EXPECT_EQ(rules.centre[0][0], -2.0);  // ours: rule 1 = NL at -2
}

// Sigma-modification (31)/(40): theta_ss = h S/rho, so theta^T S -> ||S||^2 h/rho =
// 0.02873 h (heave, rho_v = 10) and 0.05747 h (pitch, rho_psi = 5), low-passed at
// zeta rho = 1 rad/s; for any h(t), |theta^T S| <= 0.2873 max|h|/rho.
TEST(ErrataE8, SigmaModificationSteadyStateBound) {
  const FuzzyRuleBase rules = PaperRuleBase(2);
  const std::array<double, 2> x{0.0, 0.0};
  std::array<double, 5> s{};
  EvaluateBasis(rules, x.data(), s.data());
  double norm_sq = 0.0;
  for (double v : s) norm_sq += v * v;
  struct Case {
    double zeta, rho, steady;
  };
  for (const Case c : {Case{0.1, 10.0, 0.02873}, Case{0.2, 5.0, 0.05747}}) {
    // constant h = 1: integrate theta' = zeta (h S - rho theta) for 20 time constants
    std::array<double, 5> theta{};
    constexpr double kDt = 1e-3;
    double peak_sine = 0.0;
    std::array<double, 5> theta_sine{};
    for (int i = 0; i < 20000; ++i) {
      const double t = i * kDt;
      const double h_sine = std::sin(4.0 * kPi * t);  // the road frequency, 2 Hz
      double fuzzy_sine = 0.0;
      for (int k = 0; k < 5; ++k) {
        theta[k] += kDt * c.zeta * (1.0 * s[k] - c.rho * theta[k]);
        theta_sine[k] += kDt * c.zeta * (h_sine * s[k] - c.rho * theta_sine[k]);
        fuzzy_sine += theta_sine[k] * s[k];
      }
      if (t > 10.0) peak_sine = std::max(peak_sine, std::abs(fuzzy_sine));
    }
    double fuzzy = 0.0;
    for (int k = 0; k < 5; ++k) fuzzy += theta[k] * s[k];
    EXPECT_NEAR(fuzzy, norm_sq / c.rho, 1e-6);
    EXPECT_NEAR(fuzzy, c.steady, 1e-5);
    EXPECT_LE(peak_sine, norm_sq / c.rho);
    // first-order low pass at zeta rho = 1 rad/s, evaluated at 4 pi rad/s
    EXPECT_NEAR(peak_sine, norm_sq / c.rho / std::sqrt(1.0 + 16.0 * kPi * kPi), 2e-4);
  }
}

// On the paper run with the consistent law (no fault, 2-15 s), RMS(theta_v^T S)/RMS(k1 h1)
// = 5.7e-5 and RMS(theta_psi^T S)/RMS(k2 h2) = 7.6e-5: the low-pass prediction
// ||S||^2/(rho k)/sqrt(1 + (4 pi/(zeta rho))^2) exactly. The adaptation is inert.
TEST(ErrataE8, FuzzyTermIsTinyOnPaperRun) {
  const SimulationResult& run = PaperRun(ControllerKind::kAfppf, false);
  ASSERT_TRUE(run.status.ok());
  const Trajectory& tr = run.trajectory;
  ASSERT_EQ(tr.signal_names[2], "h1_per_s");
  ASSERT_EQ(tr.signal_names[8], "fuzzy_v");
  const double fuzzy_v = Rms(tr, 2.0, 15.0, [](const Sample& s) { return s.signals[8]; });
  const double kh_v = Rms(tr, 2.0, 15.0, [](const Sample& s) { return 40.0 * s.signals[2]; });
  const double fuzzy_p = Rms(tr, 2.0, 15.0, [](const Sample& s) { return s.signals[9]; });
  const double kh_p = Rms(tr, 2.0, 15.0, [](const Sample& s) { return 60.0 * s.signals[3]; });
  Record("fuzzy_over_kh_heave", fuzzy_v / kh_v);
  Record("fuzzy_over_kh_pitch", fuzzy_p / kh_p);
  const double low_pass = 1.0 / std::sqrt(1.0 + 16.0 * kPi * kPi);
  EXPECT_NEAR(fuzzy_v / kh_v, 0.2873 / 10.0 / 40.0 * low_pass, 0.1 * 5.7e-5);
  EXPECT_NEAR(fuzzy_p / kh_p, 0.2873 / 5.0 / 60.0 * low_pass, 0.1 * 7.6e-5);
  EXPECT_LT(fuzzy_v / kh_v, 1e-4);
  EXPECT_LT(fuzzy_p / kh_p, 1e-4);
  // the inputs are tiny: S(X) is the constant vector
  EXPECT_LT(Peak(tr, 2.0, 15.0, [](const Sample& s) { return s.x[kZs]; }), 1e-3);
}

// The notes' "S(X) is practically the constant vector" holds for every input of the consistent
// law, and for the heave channel of the printed law, but not for the printed law's pitch
// channel: there the pitch rate x4 reaches 2.25 rad/s (the passive-like response), S_psi moves
// by up to 0.24 and ||S_psi||^2 ranges over 0.287..0.325. The bound of E8 then reads
// |theta^T S| <= 0.325 |h|/rho; the adaptation stays inert.
TEST(ErrataE8, BasisVariesInPrintedLawPitchChannel) {
  const FuzzyRuleBase rules = PaperRuleBase(2);
  std::array<double, 5> s0{};
  const std::array<double, 2> zero{0.0, 0.0};
  EvaluateBasis(rules, zero.data(), s0.data());
  struct Stats {
    double peak_rate{0.0}, dev_v{0.0}, dev_p{0.0}, norm_max{0.0};
  };
  auto stats = [&](const Trajectory& tr) {
    Stats st;
    for (const Sample& x : tr.samples) {
      if (x.t_s < 2.0) continue;
      st.peak_rate = std::max(st.peak_rate, std::abs(x.x[kPitchDot]));
      const std::array<double, 2> xv{x.x[kZs], x.x[kZsDot]};
      const std::array<double, 2> xp{x.x[kPitch], x.x[kPitchDot]};
      std::array<double, 5> sv{}, sp{};
      EvaluateBasis(rules, xv.data(), sv.data());
      EvaluateBasis(rules, xp.data(), sp.data());
      double norm = 0.0;
      for (int k = 0; k < 5; ++k) {
        st.dev_v = std::max(st.dev_v, std::abs(sv[k] - s0[k]));
        st.dev_p = std::max(st.dev_p, std::abs(sp[k] - s0[k]));
        norm += sp[k] * sp[k];
      }
      st.norm_max = std::max(st.norm_max, norm);
    }
    return st;
  };
  const Stats printed = stats(PaperRun(ControllerKind::kAfppfPrinted, false).trajectory);
  const Stats consistent = stats(PaperRun(ControllerKind::kAfppf, false).trajectory);
  Record("printed_peak_pitch_rate", printed.peak_rate);
  Record("printed_max_dev_S_psi", printed.dev_p);
  Record("printed_max_norm_sq_S_psi", printed.norm_max);
  EXPECT_GT(printed.peak_rate, 2.0);
  EXPECT_GT(printed.dev_p, 0.2);
  EXPECT_NEAR(printed.norm_max, 0.325, 0.005);
  EXPECT_LT(printed.dev_v, 0.02);
  EXPECT_LT(consistent.dev_v, 1e-3);
  EXPECT_LT(consistent.dev_p, 0.01);
}

// ============================================================================================
// E9: eq. (41), Theta1/Theta2, (42), (45).
// ============================================================================================

// The front/rear unsprung accelerations of the code's closed loop (printed law, faults,
// random parameters, states and road) decomposed as in (41): x6_dot = [C X + D Y]_2 + Theta1.
// D Y must use the road vector (z_rf, z_rf_dot), not (z_uf_dot, z_uf_dot); Theta1 and Theta2
// match the coefficients derived by substituting (4), (30), (39), (42) into (3) to 1e-9, and
// not the printed ones.
TEST(ErrataE9, Theta1AndTheta2CorrectedCoefficientsMatchThePlant) {
  Uniform u(9);
  double worst_corrected = 0.0;
  double worst_printed = 0.0;
  double worst_road = 0.0;
  double smallest_printed_y = 1e300;
  for (int trial = 0; trial < 30; ++trial) {
    HalfCarParams p = kNominal;
    p.sprung_mass_kg = u.In(900.0, 1600.0);
    p.pitch_inertia_kg_m2 = u.In(400.0, 900.0);
    p.unsprung_mass_front_kg = u.In(60.0, 140.0);
    p.unsprung_mass_rear_kg = u.In(60.0, 140.0);
    p.spring_front_N_per_m = u.In(1e4, 3e4);
    p.spring_rear_N_per_m = u.In(1e4, 3e4);
    p.damper_front_Ns_per_m = u.In(800.0, 2500.0);
    p.damper_rear_Ns_per_m = u.In(800.0, 2500.0);
    p.tire_stiffness_front_N_per_m = u.In(1e5, 3e5);
    p.tire_stiffness_rear_N_per_m = u.In(1e5, 3e5);
    p.tire_damping_front_Ns_per_m = u.In(500.0, 2000.0);
    p.tire_damping_rear_Ns_per_m = u.In(500.0, 2000.0);
    p.cg_to_front_axle_m = u.In(0.9, 1.6);
    p.cg_to_rear_axle_m = u.In(0.9, 1.6);
    const AdaptiveFuzzyPpfGains g = PaperAfppfGains();
    const AdaptiveFuzzyPpf law(AfppfLaw::kPrinted, g, p);
    const double t = u.In(0.0, 3.0);
    const HalfCarState x = RandomStateInside(u, t, 0.7);
    const AdaptiveFuzzyPpf::State theta = RandomTheta(u, 100.0);
    const VirtualFault fault{u.In(0.3, 1.0), 500.0 * u(), u.In(0.3, 1.0), 300.0 * u()};
    const RoadInput road{0.1 * u(), 0.1 * u(), u(), u()};
    const LoopEvaluation ev = ClosedLoop(law, p, t, x, theta, fault, road);

    const double c = p.cg_to_front_axle_m;
    const double d = p.cg_to_rear_axle_m;
    const SuspensionForces susp = CalcSuspensionForces(p, x);
    const double ff = susp.front_N;  // F_sf + F_df
    const double fr = susp.rear_N;   // F_sr + F_dr
    const double xi1 = TransformError(g.heave, t, x[kZs], x[kZsDot]).zeta;
    const double xi2 = TransformError(g.pitch, t, x[kPitch], x[kPitchDot]).zeta;
    const double a_v = ev.control.signals[8] + g.k1 * ev.control.signals[2];  // theta^T S + k h
    const double a_p = ev.control.signals[9] + g.k2 * ev.control.signals[3];
    const double mu_v = fault.mu_v, mu_p = fault.mu_psi, phi_v = fault.phi_v, phi_p = fault.phi_psi;
    const double muf = p.unsprung_mass_front_kg, mur = p.unsprung_mass_rear_kg;

    // (41): C X + D Y with the road vector Y = (z_rf, z_rf_dot, z_rr, z_rr_dot)
    const double cx_f =
        (-p.tire_stiffness_front_N_per_m * x[kZuf] - p.tire_damping_front_Ns_per_m * x[kZufDot]) /
        muf;
    const double dy_f = (p.tire_stiffness_front_N_per_m * road.z_front_m +
                         p.tire_damping_front_Ns_per_m * road.zdot_front_m_per_s) /
                        muf;
    const double dy_f_printed =
        (p.tire_stiffness_front_N_per_m * x[kZufDot] + p.tire_damping_front_Ns_per_m * x[kZufDot]) /
        muf;
    const double cx_r =
        (-p.tire_stiffness_rear_N_per_m * x[kZur] - p.tire_damping_rear_Ns_per_m * x[kZurDot]) /
        mur;
    const double dy_r = (p.tire_stiffness_rear_N_per_m * road.z_rear_m +
                         p.tire_damping_rear_Ns_per_m * road.zdot_rear_m_per_s) /
                        mur;
    const double theta1_code = ev.dx[kZufDot] - cx_f - dy_f;
    const double theta2_code = ev.dx[kZurDot] - cx_r - dy_r;

    // corrected (docs/errata.md, E9)
    const double theta1 =
        (d * mu_v / xi1 * a_v - mu_p / xi2 * a_p + phi_p - d * phi_v +
         ff * ((c + d) - d * mu_v / xi1 - c * mu_p / xi2) + fr * d * (mu_p / xi2 - mu_v / xi1)) /
        (muf * (c + d));
    const double theta2 =
        (c * mu_v / xi1 * a_v + mu_p / xi2 * a_p - phi_p - c * phi_v +
         ff * c * (mu_p / xi2 - mu_v / xi1) + fr * ((c + d) - c * mu_v / xi1 - d * mu_p / xi2)) /
        (mur * (c + d));
    // as printed
    const double theta1_printed =
        (d * mu_v * a_v - mu_p * a_p + phi_p - d * phi_v) / (muf * (c + d)) +
        ff / (muf * (c + d)) * (1.0 + mu_p * d / xi2 - d * mu_v / xi1) +
        d * fr / (muf * (c + d)) * (mu_p / xi2 - d * mu_v / xi1);
    const double theta2_printed =
        (mu_p * a_p + c * mu_v * a_v - phi_p - c * phi_v) / (mur * (c + d)) +
        ff / (mur * (c + d)) * (c * mu_p / xi2 - c * mu_v / xi1) +
        fr / (mur * (c + d)) * (1.0 - c * mu_v / xi1 - d * mu_p / xi2);

    const double s1 = 1.0 + std::abs(theta1_code);
    const double s2 = 1.0 + std::abs(theta2_code);
    worst_corrected = std::max({worst_corrected, std::abs(theta1 - theta1_code) / s1,
                                std::abs(theta2 - theta2_code) / s2});
    worst_printed = std::max({worst_printed, std::abs(theta1_printed - theta1_code) / s1,
                              std::abs(theta2_printed - theta2_code) / s2});
    // x6_dot - C X - Theta1 is D Y with the road vector, not with (z_uf_dot, z_uf_dot, ..)
    worst_road = std::max(worst_road,
                          std::abs(ev.dx[kZufDot] - cx_f - theta1 - dy_f) / (1.0 + std::abs(dy_f)));
    smallest_printed_y =
        std::min(smallest_printed_y,
                 std::abs(ev.dx[kZufDot] - cx_f - theta1 - dy_f_printed) / (1.0 + std::abs(dy_f)));
  }
  Record("worst_relative_error_corrected_theta", worst_corrected);
  Record("worst_relative_error_printed_theta", worst_printed);
  EXPECT_LT(worst_corrected, 1e-9);
  EXPECT_GT(worst_printed, 0.1);
  EXPECT_LT(worst_road, 1e-9);
  EXPECT_GT(smallest_printed_y, 1e-3);
}

// Eq. (42) is right: it is the inverse of eq. (2) for any c, d.
TEST(ErrataE9, SplitEq42InvertsEq2) {
  Uniform u(42);
  for (int trial = 0; trial < 100; ++trial) {
    const double c = u.In(0.5, 2.0), d = u.In(0.5, 2.0);
    const VirtualForces f{1e4 * u(), 1e4 * u()};
    const WheelForces w = SplitForces(f, c, d);
    EXPECT_NEAR(w.rear_N, (c * f.heave_N + f.pitch_Nm) / (c + d), 1e-9);   // printed F_ur
    EXPECT_NEAR(w.front_N, (d * f.heave_N - f.pitch_Nm) / (c + d), 1e-9);  // printed F_uf
    const VirtualForces back = CombineForces(w, c, d);
    EXPECT_NEAR(back.heave_N, f.heave_N, 1e-9);
    EXPECT_NEAR(back.pitch_Nm, f.pitch_Nm, 1e-9);
  }
}

// (45): d/dt X^T P X along X_dot = C X is X^T (C^T P + P C) X, not X^T (C^T P + C P) X.
TEST(ErrataE9, LyapunovDerivativeNeedsPC) {
  const HalfCarParams& p = kNominal;
  Matrix4 cm{};
  cm[0][1] = 1.0;
  cm[1][0] = -p.tire_stiffness_front_N_per_m / p.unsprung_mass_front_kg;
  cm[1][1] = -p.tire_damping_front_Ns_per_m / p.unsprung_mass_front_kg;
  cm[2][3] = 1.0;
  cm[3][2] = -p.tire_stiffness_rear_N_per_m / p.unsprung_mass_rear_kg;
  cm[3][3] = -p.tire_damping_rear_Ns_per_m / p.unsprung_mass_rear_kg;
  Uniform u(45);
  Matrix4 a{};  // P = A^T A + I: symmetric positive definite
  for (auto& row : a) {
    for (double& v : row) v = u();
  }
  Matrix4 pm{};
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      for (int k = 0; k < 4; ++k) pm[i][j] += a[k][i] * a[k][j];
    }
    pm[i][i] += 1.0;
  }
  auto mul = [](const Matrix4& l, const Matrix4& r) {
    Matrix4 out{};
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) {
        for (int k = 0; k < 4; ++k) out[i][j] += l[i][k] * r[k][j];
      }
    }
    return out;
  };
  Matrix4 ct{};
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) ct[i][j] = cm[j][i];
  }
  const Matrix4 ctp = mul(ct, pm), pc = mul(pm, cm), cp = mul(cm, pm);
  auto quad = [](const Matrix4& m, const std::array<double, 4>& v) {
    double q = 0.0;
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) q += v[i] * m[i][j] * v[j];
    }
    return q;
  };
  double worst_printed = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    const std::array<double, 4> x{u(), u(), u(), u()};
    std::array<double, 4> x_dot{};
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) x_dot[i] += cm[i][j] * x[j];
    }
    double v_dot = 0.0;  // 2 X^T P X_dot
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) v_dot += 2.0 * x[i] * pm[i][j] * x_dot[j];
    }
    Matrix4 correct{}, printed{};
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) {
        correct[i][j] = ctp[i][j] + pc[i][j];
        printed[i][j] = ctp[i][j] + cp[i][j];
      }
    }
    EXPECT_NEAR(quad(correct, x), v_dot, 1e-9 * (1.0 + std::abs(v_dot)));
    worst_printed =
        std::max(worst_printed, std::abs(quad(printed, x) - v_dot) / (1.0 + std::abs(v_dot)));
  }
  EXPECT_GT(worst_printed, 0.01);
}

// ============================================================================================
// E10: the transform (17)-(20), (23).
// ============================================================================================

TEST(ErrataE10, QOfZeroIsNotZeroForUnequalBetasAndEq23OffsetIsRight) {
  PerformanceEnvelope env = kHeaveEnvelope;
  env.beta_lower = 0.5;
  env.beta_upper = 0.9;
  const double bl = env.beta_lower, bu = env.beta_upper;
  auto q17 = [&](double z) {
    return (bu * std::exp(z) - bl * std::exp(-z)) / (std::exp(z) + std::exp(-z));
  };
  EXPECT_NEAR(q17(0.0), (bu - bl) / 2.0, 1e-15);  // 0.2, not 0
  // (23): z(0) = 0
  EXPECT_EQ(TransformError(env, 1.0, 0.0, 0.0).z, 0.0);
  // (20) with its offset sign: z(eta = 0) = ln(b_l/b_u) = -0.588
  auto z20 = [&](double eta) {
    return 0.5 * std::log((eta + bl) / (bu - eta)) - 0.5 * std::log(bu / bl);
  };
  EXPECT_NEAR(z20(0.0), std::log(bl / bu), 1e-15);
  EXPECT_LT(z20(0.0), -0.5);
  // (17) inverts the transform WITHOUT offset; with (23)'s offset only the shifted Q
  // (InverseTransform) is the inverse
  const double delta = Evaluate(env.delta, 1.0).delta;
  for (double eta : {-0.45, -0.2, 0.0, 0.3, 0.85}) {
    const double z_raw = 0.5 * std::log((eta + bl) / (bu - eta));
    EXPECT_NEAR(q17(z_raw), eta, 1e-12);
    const double z23 = TransformError(env, 1.0, eta * delta, 0.0).z;
    EXPECT_NEAR(InverseTransform(env, z23), eta, 1e-12);
    EXPECT_GT(std::abs(q17(z23) - eta), 0.01) << eta;  // (17) is not the inverse of (23)
  }
  // with equal betas (the paper's 0.98) all forms coincide: Q(0) = 0, no offset
  EXPECT_EQ(TransformError(kHeaveEnvelope, 1.0, 0.0, 0.0).z, 0.0);
}

// ============================================================================================
// E12: lock-in-place (mu = 0) is excluded by the paper's 1/mu, but works in our fault model.
// ============================================================================================

TEST(ErrataE12, LockInPlaceAppliesPhiAndRuns) {
  Scenario s = PaperScenario();
  s.controller.kind = ControllerKind::kAfppf;
  s.simulation.duration_s = 7.0;
  s.faults.heave = {FaultWindow{5.0, 10.0, 0.0, 400.0}};
  s.faults.pitch = {FaultWindow{5.0, 10.0, 0.0, -150.0}};
  const SimulationResult r = Simulate(s);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  int inside = 0;
  for (const Sample& x : r.trajectory.samples) {
    if (x.t_s >= 5.0 && x.t_s < 7.0) {
      ++inside;
      ASSERT_EQ(x.applied.heave_N, 400.0) << x.t_s;  // F_v = phi_v: stuck
      ASSERT_EQ(x.applied.pitch_Nm, -150.0) << x.t_s;
      // the fault acts on the virtual channels; the split (42) comes after it
      const WheelForces w = SplitForces({400.0, -150.0}, 1.2, 1.5);
      ASSERT_NEAR(x.wheels.front_N, w.front_N, 1e-9);
      ASSERT_NEAR(x.wheels.rear_N, w.rear_N, 1e-9);
      ASSERT_TRUE(std::isfinite(x.commanded.heave_N));
    } else if (x.t_s < 5.0) {
      ASSERT_NEAR(x.applied.heave_N, x.commanded.heave_N,
                  1e-9 * (1.0 + std::abs(x.commanded.heave_N)));
    }
  }
  EXPECT_EQ(inside, 2000);
  // the paper's mu-dependent fault model: the same run with mu = 0.6 applies 0.6 F* + phi
  EXPECT_EQ(ApplyFault({FaultWindow{5.0, 10.0, 0.6, 300.0}}, 6.0, 1000.0), 900.0);
  EXPECT_EQ(ApplyFault({FaultWindow{5.0, 10.0, 0.0, 300.0}}, 6.0, 1000.0), 300.0);
}

// ============================================================================================
// E13: (A12) must read V_dot <= -zeta V + theta.
// ============================================================================================

// Consistent law on the nominal plant (flat road, no fault, theta adapting from 0):
// V = h1^2/2 + |theta_v|^2/(2 zeta_v) + h2^2/2 + |theta_psi|^2/(2 zeta_psi) has
// V_dot = -k1 h1^2 - rho_v |theta_v|^2 - k2 h2^2 - rho_psi |theta_psi|^2 <= -2 V
// (min(k, zeta rho) = 1): it decreases; with (A12)'s + sign it could grow.
TEST(ErrataE13, ConsistentLawLyapunovFunctionDecreases) {
  Scenario s = PaperScenario();
  s.truth = s.nominal;
  s.road = FlatRoad{};
  s.faults = FaultSchedule{};
  s.controller.kind = ControllerKind::kAfppf;
  s.simulation.duration_s = 1.0;
  s.initial_state[kZs] = 0.02;
  s.initial_state[kZsDot] = 0.1;
  s.initial_state[kPitch] = 0.05;
  s.initial_state[kZuf] = 0.01;
  const SimulationResult r = Simulate(s);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const AdaptiveFuzzyPpfGains& g = s.controller.afppf;
  auto lyapunov = [&](const Sample& x) {
    const double h1 = x.signals[2], h2 = x.signals[3];
    const double t1 = x.signals[6], t2 = x.signals[7];
    return 0.5 * h1 * h1 + t1 * t1 / (2.0 * g.zeta_v) + 0.5 * h2 * h2 +
           t2 * t2 / (2.0 * g.zeta_psi);
  };
  const double v0 = lyapunov(r.trajectory.samples.front());
  ASSERT_GT(v0, 1.0);
  double previous = v0;
  for (const Sample& x : r.trajectory.samples) {
    ASSERT_FALSE(x.clamped_heave || x.clamped_pitch);
    const double v = lyapunov(x);
    ASSERT_LE(v, previous * (1.0 + 1e-9) + 1e-18) << x.t_s;
    ASSERT_LE(v, v0 * std::exp(-2.0 * x.t_s) * (1.0 + 1e-6) + 1e-18) << x.t_s;
    previous = v;
  }
}

// ============================================================================================
// Section D: the scenario's road.
// ============================================================================================

// z_rf = 0.2 sin(4 pi t), z_rr = 0.2 sin(4 pi t + pi): the road velocity jumps from 0 to
// 0.8 pi = 2.513 m/s (front) and -2.513 m/s (rear) at t = 0.
TEST(ErrataD, RoadVelocityJumpsAtStart) {
  const RoadInput r = EvaluateRoad(SineRoad{0.2, 2.0, kPi}, 0.0);
  EXPECT_NEAR(r.zdot_front_m_per_s, 0.8 * kPi, 1e-12);
  EXPECT_NEAR(r.zdot_front_m_per_s, 2.513, 1e-3);
  EXPECT_NEAR(r.zdot_rear_m_per_s, -0.8 * kPi, 1e-12);
  EXPECT_NEAR(r.z_front_m, 0.0, 1e-15);
  EXPECT_NEAR(r.z_rear_m, 0.0, 1e-15);
  const RoadInput later = EvaluateRoad(SineRoad{0.2, 2.0, kPi}, 0.1);
  EXPECT_NEAR(later.z_front_m, -later.z_rear_m, 1e-15);  // anti-phase
}

// Section D's clamp (eta held at 0.999 beta with eta_dot = 0, i.e. w = 0) keeps the transform
// defined, but it makes the consistent law discontinuous where the error re-enters: just inside
// the clamp, -(m/zeta)(kappa zeta + zeta_dot) w with zeta_dot/zeta ~ eta_dot/(beta - eta)
// commands -29 kN of error force (t = 0.75 s, e_dot = 0), on the clamp -12.7 N. Back-PPF is
// continuous there (its -zeta z barrier: -8.58e7 N on both sides), the printed law is ~1 N on
// both sides.
TEST(ErrataD, EtaClampMakesConsistentLawDiscontinuous) {
  const AdaptiveFuzzyPpf consistent(AfppfLaw::kConsistent, PaperAfppfGains(), kNominal);
  BacksteppingPpfGains gb;
  gb.heave = kHeaveEnvelope;
  gb.pitch = kPitchEnvelope;
  const BacksteppingPpf back_ppf(gb, kNominal);
  const double t = 0.75;
  const double bd = kBeta * Evaluate(kHeaveEnvelope.delta, t).delta;
  auto error_force = [&](const auto& law, double fraction) {
    HalfCarState x{};
    x[kZs] = fraction * bd;
    using S = typename std::decay_t<decltype(law)>::State;
    S cs{}, cs_dot{};
    const ControlOutput out = law.Compute(Measurement{t, x}, cs, cs_dot);
    return out.command.heave_N - CalcSuspensionBodyLoads(kNominal, x).heave_N;
  };
  const double inside = error_force(consistent, 0.999 * (1.0 - 1e-7));
  const double clamped = error_force(consistent, 0.999 * (1.0 + 1e-7));
  Record("consistent_error_force_inside_N", inside);
  Record("consistent_error_force_clamped_N", clamped);
  EXPECT_LT(inside, -2.5e4);
  EXPECT_GT(clamped, -20.0);
  EXPECT_LT(clamped, 0.0);
  const double bp_inside = error_force(back_ppf, 0.999 * (1.0 - 1e-7));
  const double bp_clamped = error_force(back_ppf, 0.999 * (1.0 + 1e-7));
  EXPECT_LT(bp_inside, -8e7);
  EXPECT_NEAR(bp_clamped / bp_inside, 1.0, 1e-3);
}

// The notes' "no barrier effect" (E5) applies to the consistent law as well: its restoring
// term m k kappa z/zeta has the same z/zeta -> 0 shape, so at the clamp it commands an error
// acceleration of only -k kappa 0.0076 beta delta (-0.0089 m/s^2 at t -> inf). Started outside
// the envelope (z_s(0) = 0.08 m, beta delta(0) = 0.057 m) on the nominal plant with a flat road,
// the consistent law never brings the error back in 3 s (z_s(3) = 0.032 m, 4.4 times the
// envelope), while Back-PPF is inside after 0.03 s.
TEST(ErrataC, ConsistentLawHasNoRestoringForceAtTheClamp) {
  const AdaptiveFuzzyPpf law(AfppfLaw::kConsistent, PaperAfppfGains(), kNominal);
  const double bd = kBeta * 0.006;
  HalfCarState x{};
  x[kZs] = 1.2 * bd;
  AdaptiveFuzzyPpf::State cs{}, cs_dot{};
  const double e_ddot = (law.Compute(Measurement{40.0, x}, cs, cs_dot).command.heave_N -
                         CalcSuspensionBodyLoads(kNominal, x).heave_N) /
                        kNominal.sprung_mass_kg;
  EXPECT_NEAR(e_ddot, -200.0 * 0.0076 * bd, 0.0002);

  for (const ControllerKind kind : {ControllerKind::kAfppf, ControllerKind::kBacksteppingPpf}) {
    Scenario s = PaperScenario();
    s.truth = s.nominal;
    s.road = FlatRoad{};
    s.faults = FaultSchedule{};
    s.controller.kind = kind;
    s.simulation.duration_s = 3.0;
    s.initial_state[kZs] = 0.08;
    // The start far outside the funnel asks for tens of MN at t = 0 and throws the wheels 0.6 m:
    // the point of the test, so the plant's validity limits are off.
    s.physics.validity_force_N = 0.0;
    s.physics.validity_deflection_factor = 0.0;
    const SimulationResult r = Simulate(s);
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    const auto exits = FindEnvelopeExits(r.trajectory, s.heave_envelope, s.pitch_envelope);
    ASSERT_FALSE(exits.empty());
    const double bound_end = kBeta * Evaluate(s.heave_envelope.delta, 3.0).delta;
    if (kind == ControllerKind::kAfppf) {
      EXPECT_EQ(exits.size(), 1U);
      EXPECT_NEAR(exits.back().end_s, 3.0, 1e-9);  // never back inside
      EXPECT_GT(std::abs(r.trajectory.samples.back().x[kZs]), 4.0 * bound_end);
    } else {
      EXPECT_LT(exits.back().end_s, 0.05);
      EXPECT_LT(std::abs(r.trajectory.samples.back().x[kZs]), 1e-6);
    }
  }
}

// ============================================================================================
// Section C: the comparison laws and the consistent law.
// ============================================================================================

// Commanded error acceleration e_ddot = (F* - SF)/m (pitch (F* + M_s)/I) of a controller at
// time t, as a function of (e, e_dot) on the nominal plant, and its Jacobian.
template <class C>
double ErrorAcceleration(const C& controller, double t, bool pitch, double e, double e_dot) {
  HalfCarState x{};
  x[pitch ? kPitch : kZs] = e;
  x[pitch ? kPitchDot : kZsDot] = e_dot;
  typename C::State cs{}, cs_dot{};
  const ControlOutput out = controller.Compute(Measurement{t, x}, cs, cs_dot);
  const BodyLoads loads = CalcSuspensionBodyLoads(kNominal, x);
  return pitch ? (out.command.pitch_Nm + loads.pitch_Nm) / kNominal.pitch_inertia_kg_m2
               : (out.command.heave_N - loads.heave_N) / kNominal.sprung_mass_kg;
}

template <class C>
std::array<double, 2> Linearise(const C& controller, double t, bool pitch, double step) {
  const double de = (ErrorAcceleration(controller, t, pitch, step, 0.0) -
                     ErrorAcceleration(controller, t, pitch, -step, 0.0)) /
                    (2 * step);
  const double dv = (ErrorAcceleration(controller, t, pitch, 0.0, step) -
                     ErrorAcceleration(controller, t, pitch, 0.0, -step)) /
                    (2 * step);
  return {de, dv};  // e'' = de e + dv e'
}

// roots of s^2 - dv s - de = 0 (real case)
std::array<double, 2> Poles(const std::array<double, 2>& j) {
  const double b = -j[1], c = -j[0];
  const double disc = std::sqrt(b * b - 4.0 * c);
  return {(-b + disc) / 2.0, (-b - disc) / 2.0};
}

TEST(ErrataC, BacksteppingStaticStiffnessIs2401) {
  const Backstepping law(BacksteppingGains{}, kNominal);
  for (bool pitch : {false, true}) {
    const auto j = Linearise(law, 3.0, pitch, 1e-6);
    EXPECT_NEAR(j[0], -2401.0, 1e-5);
    EXPECT_NEAR(j[1], -100.0, 1e-6);
    const auto poles = Poles(j);
    EXPECT_NEAR(poles[0], -40.05, 0.005);
    EXPECT_NEAR(poles[1], -59.95, 0.005);
  }
}

// Linearised about e = 0 at t -> inf, Back-PPF gives e'' + (k1 + k2) e' + (k1 k2 + zeta^2) e = 0
// with zeta^2 = 1/(beta delta_inf)^2 = 28 923 s^-2 (heave) and 1 055.0 s^-2 (pitch; the notes
// say 1 056). The static stiffness is k1 k2 + zeta^2 = 2400 + zeta^2, not 2401 + zeta^2 as the
// notes' comparison has it.
TEST(ErrataC, BackPpfLinearisedStiffnessIsK1K2PlusZetaSquared) {
  BacksteppingPpfGains g;
  g.heave = kHeaveEnvelope;
  g.pitch = kPitchEnvelope;
  const BacksteppingPpf law(g, kNominal);
  const double zeta_sq_heave = 1.0 / std::pow(kBeta * 0.006, 2);
  const double zeta_sq_pitch = 1.0 / std::pow(kBeta * kPi / 100.0, 2);
  EXPECT_NEAR(zeta_sq_heave, 28923.1, 0.1);  // notes: 28 900
  EXPECT_NEAR(zeta_sq_pitch, 1055.0, 0.05);  // notes: 1 056
  const auto jh = Linearise(law, 40.0, false, 1e-7);
  const auto jp = Linearise(law, 40.0, true, 1e-7);
  Record("backppf_heave_stiffness", -jh[0]);
  Record("backppf_pitch_stiffness", -jp[0]);
  EXPECT_NEAR(jh[0], -(2400.0 + zeta_sq_heave), 0.05);  // distinguishes 2400 from 2401
  EXPECT_NEAR(jp[0], -(2400.0 + zeta_sq_pitch), 0.05);
  EXPECT_NEAR(jh[1], -100.0, 1e-4);
  EXPECT_NEAR(jp[1], -100.0, 1e-4);
}

// The consistent law's nominal error dynamics at t -> inf (theta = 0):
// e'' + (kappa + k) e' + kappa k e = 0, poles (-5, -40) heave and (-3, -60) pitch; static
// stiffness kappa k = 200 and 180 s^-2, against 2401 (backstepping) and 31 323 / 3 455
// (Back-PPF).
TEST(ErrataC, ConsistentAfppfNominalPoles) {
  const AdaptiveFuzzyPpf law(AfppfLaw::kConsistent, PaperAfppfGains(), kNominal);
  const auto jh = Linearise(law, 40.0, false, 1e-7);
  const auto jp = Linearise(law, 40.0, true, 1e-7);
  EXPECT_NEAR(jh[0], -200.0, 1e-4);
  EXPECT_NEAR(jh[1], -45.0, 1e-5);
  EXPECT_NEAR(jp[0], -180.0, 1e-4);
  EXPECT_NEAR(jp[1], -63.0, 1e-5);
  const auto ph = Poles(jh);
  const auto pp = Poles(jp);
  EXPECT_NEAR(ph[0], -5.0, 1e-5);
  EXPECT_NEAR(ph[1], -40.0, 1e-5);
  EXPECT_NEAR(pp[0], -3.0, 1e-5);
  EXPECT_NEAR(pp[1], -60.0, 1e-5);
}

// Section C: on the TRUE plant with a fault, the consistent law gives
// h_dot = g [-k h - theta_hat^T S + f], g = mu m/m_true, with
// f = A (m_true/(mu m) - 1) + zeta (mu L_nom - L_true + phi)/(mu m), A = (kappa zeta +
// zeta_dot) w - zeta r, L = SF (heave) or -M_s (pitch).
TEST(ErrataC, ConsistentLawHdotOnTruePlantWithFault) {
  const Scenario& sc = PaperScenario();
  const AdaptiveFuzzyPpfGains g = PaperAfppfGains();
  const AdaptiveFuzzyPpf law(AfppfLaw::kConsistent, g, sc.nominal);
  const VirtualFault fault{0.6, 300.0, 0.6, 100.0};
  Uniform u(13);
  double worst = 0.0;
  for (int trial = 0; trial < 40; ++trial) {
    const double t = u.In(0.0, 8.0);
    const HalfCarState x = RandomStateInside(u, t, 0.7);
    const AdaptiveFuzzyPpf::State theta = RandomTheta(u, 5.0);
    const LoopEvaluation ev = ClosedLoop(law, sc.truth, t, x, theta, fault);
    constexpr double kEps = 1e-6;
    HalfCarState plus = x, minus = x;
    for (int i = 0; i < kNumHalfCarStates; ++i) {
      plus[i] += kEps * ev.dx[i];
      minus[i] -= kEps * ev.dx[i];
    }
    const BodyLoads nominal_loads = CalcSuspensionBodyLoads(sc.nominal, x);
    const BodyLoads true_loads = CalcSuspensionBodyLoads(sc.truth, x);
    struct Channel {
      const PerformanceEnvelope& env;
      double kappa, k;
      int e, e_dot;
      double m, m_true, mu, phi, l_nom, l_true, fuzzy, h;
    };
    const Channel channels[] = {
        {g.heave, g.kappa1_per_s, g.k1, kZs, kZsDot, sc.nominal.sprung_mass_kg,
         sc.truth.sprung_mass_kg, fault.mu_v, fault.phi_v, nominal_loads.heave_N,
         true_loads.heave_N, ev.control.signals[8], ev.control.signals[2]},
        {g.pitch, g.kappa2_per_s, g.k2, kPitch, kPitchDot, sc.nominal.pitch_inertia_kg_m2,
         sc.truth.pitch_inertia_kg_m2, fault.mu_psi, fault.phi_psi, -nominal_loads.pitch_Nm,
         -true_loads.pitch_Nm, ev.control.signals[9], ev.control.signals[3]}};
    for (const Channel& ch : channels) {
      const double h_dot_fd =
          (SlidingVariable(ch.env, ch.kappa, t + kEps, plus[ch.e], plus[ch.e_dot]) -
           SlidingVariable(ch.env, ch.kappa, t - kEps, minus[ch.e], minus[ch.e_dot])) /
          (2 * kEps);
      const TransformedError te = TransformError(ch.env, t, x[ch.e], x[ch.e_dot]);
      const double a = (ch.kappa * te.zeta + te.zeta_dot) * te.w - te.zeta * te.r;
      const double gain = ch.mu * ch.m / ch.m_true;
      const double f = a * (ch.m_true / (ch.mu * ch.m) - 1.0) +
                       te.zeta * (ch.mu * ch.l_nom - ch.l_true + ch.phi) / (ch.mu * ch.m);
      const double predicted = gain * (-ch.k * ch.h - ch.fuzzy + f);
      worst = std::max(worst, std::abs(predicted - h_dot_fd) / (1.0 + std::abs(h_dot_fd)));
    }
  }
  EXPECT_LT(worst, 1e-6);
}

}  // namespace
}  // namespace suspsim
