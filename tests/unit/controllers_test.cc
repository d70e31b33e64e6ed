// Tests of the controller laws of errata section C: the closed-loop identities each law is
// designed to satisfy, checked on the nominal plant (CalcDerivatives with the controller's own
// nominal parameters, constant arms, zero road) at pseudo-random states, plus wiring, signal
// names, gain validation and the factory.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <optional>
#include <random>
#include <span>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "suspsim/base/blocks.h"
#include "suspsim/control/controller_config.h"
#include "suspsim/control/fuzzy_basis.h"
#include "suspsim/control/prescribed_performance.h"
#include "suspsim/vehicle/half_car.h"

namespace suspsim {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

static_assert(Controller<Passive>);
static_assert(Controller<Backstepping>);
static_assert(Controller<BacksteppingPpf>);
static_assert(Controller<AdaptiveFuzzyPpf>);

const HalfCarParams kNominal{};

// Uniform numbers in [-1, 1] from the fully specified mt19937_64 (no distribution object, so
// the sequence is the same with every standard library).
class Uniform {
 public:
  explicit Uniform(std::uint64_t seed) : engine_(seed) {}
  double operator()() { return 2.0 * static_cast<double>(engine_() >> 11) * 0x1.0p-53 - 1.0; }

 private:
  std::mt19937_64 engine_;
};

// A state with both errors inside 80 % of the envelope at time t.
HalfCarState RandomStateInside(Uniform& u, double t) {
  const PerformanceEnvelope heave = BacksteppingPpfGains{}.heave;
  const PerformanceEnvelope pitch = BacksteppingPpfGains{}.pitch;
  HalfCarState x{};
  x[kZs] = 0.8 * 0.98 * Evaluate(heave.delta, t).delta * u();
  x[kZsDot] = 0.3 * u();
  x[kPitch] = 0.8 * 0.98 * Evaluate(pitch.delta, t).delta * u();
  x[kPitchDot] = 1.0 * u();
  x[kZuf] = 0.05 * u();
  x[kZufDot] = 0.5 * u();
  x[kZur] = 0.05 * u();
  x[kZurDot] = 0.5 * u();
  return x;
}

// The nominal plant's state derivative under a commanded force (no fault, zero road).
HalfCarState PlantDerivative(const HalfCarState& x, const VirtualForces& command) {
  return CalcDerivatives(
      kNominal, MomentArms::kConstant, x, RoadInput{},
      SplitForces(command, kNominal.cg_to_front_axle_m, kNominal.cg_to_rear_axle_m));
}

HalfCarState Advance(const HalfCarState& x, const HalfCarState& x_dot, double h) {
  HalfCarState out;
  for (int i = 0; i < kNumHalfCarStates; ++i) out[i] = x[i] + h * x_dot[i];
  return out;
}

template <class C>
ControlOutput ComputeAt(const C& controller, double t, const HalfCarState& x,
                        const typename C::State& s = {}) {
  typename C::State s_dot{};
  return controller.Compute(Measurement{t, x}, s, s_dot);
}

// The derivative of signal `index` along the closed-loop nominal flow, by central differences.
template <class C>
double SignalRate(const C& controller, double t, const HalfCarState& x, int index,
                  const typename C::State& s = {}) {
  const double h = 1e-6;
  const HalfCarState x_dot = PlantDerivative(x, ComputeAt(controller, t, x, s).command);
  const double plus = ComputeAt(controller, t + h, Advance(x, x_dot, h), s).signals[index];
  const double minus = ComputeAt(controller, t - h, Advance(x, x_dot, -h), s).signals[index];
  return (plus - minus) / (2 * h);
}

std::string ThrowMessage(auto&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no throw";
}

// ---- every controller ----------------------------------------------------------------------

TEST(ControllersTest, ComputeIsNoexcept) {
  const Backstepping bs(BacksteppingGains{}, kNominal);
  Backstepping::State s{}, s_dot{};
  static_assert(noexcept(bs.Compute(Measurement{}, s, s_dot)));
  const AdaptiveFuzzyPpf af(AfppfLaw::kConsistent, AdaptiveFuzzyPpfGains{}, kNominal);
  AdaptiveFuzzyPpf::State a{}, a_dot{};
  static_assert(noexcept(af.Compute(Measurement{}, a, a_dot)));
}

TEST(ControllersTest, ZeroErrorAtRestGivesZeroForceForEveryController) {
  for (const ControllerInfo& info : ControllerCatalogue()) {
    ControllerConfig config;
    config.kind = info.kind;
    if (config.kind == ControllerKind::kPlugin) config.plugin.path = SUSPSIM_SKYHOOK_PLUGIN;
    const AnyController any = MakeController(config, kNominal);
    std::visit(
        [&](const auto& c) {
          for (const double t : {0.0, 0.37, 2.5, 30.0}) {
            auto s = c.InitialState();
            for (double& v : s) EXPECT_EQ(v, 0.0);
            auto s_dot = s;
            for (double& v : s_dot) v = 123.0;
            const ControlOutput out = c.Compute(Measurement{t, HalfCarState{}}, s, s_dot);
            EXPECT_EQ(out.command.heave_N, 0.0) << info.name << " t = " << t;
            EXPECT_EQ(out.command.pitch_Nm, 0.0) << info.name << " t = " << t;
            for (const double v : s_dot) EXPECT_EQ(v, 0.0) << info.name;
            for (std::size_t i = 0; i < c.SignalNames().size(); ++i) {
              EXPECT_TRUE(std::isfinite(out.signals[i])) << info.name << " signal " << i;
            }
            EXPECT_FALSE(out.clamped_heave);
            EXPECT_FALSE(out.clamped_pitch);
          }
        },
        any);
  }
}

TEST(ControllersTest, NominalParametersAreValidated) {
  HalfCarParams bad = kNominal;
  bad.sprung_mass_kg = 0.0;
  EXPECT_THAT(ThrowMessage([&] { Backstepping(BacksteppingGains{}, bad); }),
              HasSubstr("sprung_mass_kg"));
  EXPECT_THAT(ThrowMessage([&] { BacksteppingPpf(BacksteppingPpfGains{}, bad); }),
              HasSubstr("sprung_mass_kg"));
  EXPECT_THAT(
      ThrowMessage([&] { AdaptiveFuzzyPpf(AfppfLaw::kPrinted, AdaptiveFuzzyPpfGains{}, bad); }),
      HasSubstr("sprung_mass_kg"));
}

// ---- backstepping --------------------------------------------------------------------------

TEST(BacksteppingTest, ClosedLoopErrorDynamicsOnNominalModel) {
  Uniform u(1);
  const Backstepping paper(BacksteppingGains{}, kNominal);
  const Backstepping other(BacksteppingGains{.k1_per_s = 3.0, .k2_per_s = 7.0}, kNominal);
  for (int trial = 0; trial < 20; ++trial) {
    const HalfCarState x = RandomStateInside(u, 0.5);
    // F_v* - SF = m e_ddot with e_ddot = -(1 + k1 k2) e - (k1 + k2) e_dot
    const ControlOutput out = ComputeAt(paper, 0.0, x);
    const BodyLoads loads = CalcSuspensionBodyLoads(kNominal, x);
    const double e1_ddot = -2401.0 * x[kZs] - 100.0 * x[kZsDot];
    const double e2_ddot = -2401.0 * x[kPitch] - 100.0 * x[kPitchDot];
    EXPECT_NEAR((out.command.heave_N - loads.heave_N) / 1200.0, e1_ddot, 1e-9);
    EXPECT_NEAR((out.command.pitch_Nm + loads.pitch_Nm) / 600.0, e2_ddot, 1e-9);
    // and the plant really accelerates that way
    const HalfCarState x_dot = PlantDerivative(x, out.command);
    EXPECT_NEAR(x_dot[kZsDot], e1_ddot, 1e-9 * std::max(1.0, std::abs(e1_ddot)));
    EXPECT_NEAR(x_dot[kPitchDot], e2_ddot, 1e-9 * std::max(1.0, std::abs(e2_ddot)));
    // s = e_dot + k1 e, V = (e^2 + s^2)/2
    EXPECT_DOUBLE_EQ(out.signals[0], x[kZsDot] + 40.0 * x[kZs]);
    EXPECT_DOUBLE_EQ(out.signals[1], x[kPitchDot] + 40.0 * x[kPitch]);
    EXPECT_DOUBLE_EQ(out.signals[2], 0.5 * (x[kZs] * x[kZs] + out.signals[0] * out.signals[0]));

    const HalfCarState y_dot = PlantDerivative(x, ComputeAt(other, 0.0, x).command);
    EXPECT_NEAR(y_dot[kZsDot], -22.0 * x[kZs] - 10.0 * x[kZsDot], 1e-9);
    EXPECT_NEAR(y_dot[kPitchDot], -22.0 * x[kPitch] - 10.0 * x[kPitchDot], 1e-9);

    // the Lyapunov identity V_dot = -k1 e^2 - k2 s^2 along the flow
    const double v1_dot = SignalRate(paper, 0.0, x, 2);
    const double s1 = out.signals[0];
    EXPECT_NEAR(v1_dot, -40.0 * x[kZs] * x[kZs] - 60.0 * s1 * s1, 1e-6 * (1.0 + 60.0 * s1 * s1));
  }
}

// Classical RK4 of the nominal plant under a stateless (or frozen-state) controller.
template <class C>
HalfCarState Integrate(const C& controller, HalfCarState x, double t_end, double h,
                       const typename C::State& s = {}) {
  const int steps = static_cast<int>(std::lround(t_end / h));
  auto f = [&](double t, const HalfCarState& state) {
    return PlantDerivative(state, ComputeAt(controller, t, state, s).command);
  };
  double t = 0.0;
  for (int i = 0; i < steps; ++i) {
    const HalfCarState k1 = f(t, x);
    const HalfCarState k2 = f(t + h / 2, Advance(x, k1, h / 2));
    const HalfCarState k3 = f(t + h / 2, Advance(x, k2, h / 2));
    const HalfCarState k4 = f(t + h, Advance(x, k3, h));
    for (int j = 0; j < kNumHalfCarStates; ++j) {
      x[j] += h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
    }
    t += h;
  }
  return x;
}

TEST(BacksteppingTest, ErrorDecaysWithPolesOfErrataC) {
  // e'' + 100 e' + 2401 e = 0: poles -50 -+ sqrt(99) = -59.95, -40.05
  const double p1 = -50.0 + std::sqrt(99.0);
  const double p2 = -50.0 - std::sqrt(99.0);
  EXPECT_NEAR(p1, -40.05, 1e-3);
  EXPECT_NEAR(p2, -59.95, 1e-3);
  auto exact = [&](double e0, double t) {  // e(0) = e0, e_dot(0) = 0
    return e0 * (p2 * std::exp(p1 * t) - p1 * std::exp(p2 * t)) / (p2 - p1);
  };
  const Backstepping bs(BacksteppingGains{}, kNominal);
  HalfCarState x0{};
  x0[kZs] = 0.01;
  x0[kPitch] = 0.02;
  x0[kZuf] = -0.003;  // the wheels move too; the law cancels their forces exactly
  double t = 0.0;
  HalfCarState x = x0;
  for (const double t_next : {0.05, 0.1, 0.2}) {
    x = Integrate(bs, x, t_next - t, 1e-4);
    t = t_next;
    EXPECT_NEAR(x[kZs], exact(0.01, t), 1e-8 * 0.01) << "t = " << t;
    EXPECT_NEAR(x[kPitch], exact(0.02, t), 1e-8 * 0.02) << "t = " << t;
  }
}

// ---- Back-PPF ------------------------------------------------------------------------------

TEST(BacksteppingPpfTest, LyapunovDerivativeIdentityAtRandomStates) {
  Uniform u(2);
  const BacksteppingPpfGains gains;
  const BacksteppingPpf law(gains, kNominal);
  const double h = 1e-6;
  for (int trial = 0; trial < 24; ++trial) {
    const double t = 0.25 * trial;
    const HalfCarState x = RandomStateInside(u, t);
    const ControlOutput out = ComputeAt(law, t, x);
    ASSERT_FALSE(out.clamped_heave || out.clamped_pitch);
    const HalfCarState x_dot = PlantDerivative(x, out.command);

    struct Channel {
      const PerformanceEnvelope& env;
      int e, e_dot, z_signal, s_signal, v_signal;
    };
    for (const Channel ch : {Channel{gains.heave, kZs, kZsDot, 0, 2, 4},
                             Channel{gains.pitch, kPitch, kPitchDot, 1, 3, 5}}) {
      // recompute z, alpha and s from the transform, independently of the controller
      auto alpha = [&](double time, const HalfCarState& state) {
        const TransformedError te = TransformError(ch.env, time, state[ch.e], state[ch.e_dot]);
        return te.e * te.delta.delta_dot / te.delta.delta - 40.0 * te.z / te.zeta;
      };
      const TransformedError te = TransformError(ch.env, t, x[ch.e], x[ch.e_dot]);
      const double z = te.z;
      const double s = x[ch.e_dot] - alpha(t, x);
      EXPECT_NEAR(out.signals[ch.z_signal], z, 1e-14);
      EXPECT_NEAR(out.signals[ch.s_signal], s, 1e-12 * (1.0 + std::abs(s)));
      EXPECT_NEAR(out.signals[ch.v_signal], 0.5 * (z * z + s * s), 1e-12);
      const double expected = -40.0 * z * z - 60.0 * s * s;

      // (a) V_dot from z_dot = zeta w and s_dot = e_ddot - alpha_dot (alpha_dot by FD)
      const double alpha_dot =
          (alpha(t + h, Advance(x, x_dot, h)) - alpha(t - h, Advance(x, x_dot, -h))) / (2 * h);
      const double v_dot = z * te.zeta * te.w + s * (x_dot[ch.e_dot] - alpha_dot);
      EXPECT_NEAR(v_dot, expected, 1e-6 * std::abs(expected)) << "t = " << t;

      // (b) V_dot by FD of the logged V along the same flow
      EXPECT_NEAR(SignalRate(law, t, x, ch.v_signal), expected, 1e-6 * std::abs(expected))
          << "t = " << t;
      // and z_dot = -k1 z + zeta s
      EXPECT_NEAR(SignalRate(law, t, x, ch.z_signal), -40.0 * z + te.zeta * s,
                  1e-6 * (std::abs(40.0 * z) + std::abs(te.zeta * s)));
    }
  }
}

TEST(BacksteppingPpfTest, BothChannelsInLockstepAreTheScalarLawBitForBit) {
  // the control step runs the transform and the law of both channels as the two lanes of SSE2
  // registers; each lane must give exactly the scalar law on TransformError (errata C)
  Uniform u(7);
  const BacksteppingPpfGains gains;
  const BacksteppingPpf law(gains, kNominal);
  const double k1 = gains.k1_per_s;
  const double k2 = gains.k2_per_s;
  int clamped = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const double t = 0.25 * trial;
    HalfCarState x = RandomStateInside(u, t);
    if (trial % 4 == 1) x[kZs] *= 2.0;      // some beyond the heave clamp
    if (trial % 4 == 2) x[kPitch] *= -3.0;  // some beyond the pitch clamp
    const ControlOutput out = ComputeAt(law, t, x);
    clamped += out.clamped_heave || out.clamped_pitch ? 1 : 0;
    const auto e_ddot = [&](const PerformanceEnvelope& env, double e, double e_dot) {
      const TransformedError te = TransformError(env, t, e, e_dot);
      const double z_over_zeta = te.z * te.zeta_inverse;
      const double alpha = te.e * te.rate - k1 * z_over_zeta;
      const double s = te.e_dot - alpha;
      const double alpha_dot = te.r - k1 * (te.w - z_over_zeta * te.zeta_dot * te.zeta_inverse);
      return alpha_dot - te.zeta * te.z - k2 * s;
    };
    const BodyLoads loads = CalcSuspensionBodyLoads(kNominal, x);
    EXPECT_EQ(out.command.heave_N,
              loads.heave_N + kNominal.sprung_mass_kg * e_ddot(gains.heave, x[kZs], x[kZsDot]))
        << "t = " << t;
    EXPECT_EQ(out.command.pitch_Nm,
              -loads.pitch_Nm +
                  kNominal.pitch_inertia_kg_m2 * e_ddot(gains.pitch, x[kPitch], x[kPitchDot]))
        << "t = " << t;
  }
  EXPECT_GE(clamped, 10);  // the clamp branch was exercised
}

TEST(BacksteppingPpfTest, LinearisedStiffnessIsK1K2PlusZetaSquared) {
  // errata C: about e = 0, e'' + (k1 + k2) e' + (k1 k2 + zeta^2) e = 0, zeta = 1/(beta delta)
  const BacksteppingPpf law(BacksteppingPpfGains{}, kNominal);
  const double t = 60.0;  // delta = delta_inf
  const double zeta1 = 1.0 / (0.98 * 0.006);
  const double zeta2 = 1.0 / (0.98 * std::numbers::pi / 100.0);
  EXPECT_NEAR(zeta1 * zeta1, 28900.0, 50.0);
  EXPECT_NEAR(zeta2 * zeta2, 1055.0, 0.5);  // the notes round it to 1 056
  HalfCarState x{};
  x[kZs] = 1e-7;
  x[kPitch] = 1e-7;
  HalfCarState x_dot = PlantDerivative(x, ComputeAt(law, t, x).command);
  const double stiffness1 = 2400.0 + zeta1 * zeta1;  // about 31 300 s^-2
  const double stiffness2 = 2400.0 + zeta2 * zeta2;  // about 3 455 s^-2
  EXPECT_NEAR(x_dot[kZsDot], -stiffness1 * 1e-7, 1e-6 * stiffness1 * 1e-7);
  EXPECT_NEAR(x_dot[kPitchDot], -stiffness2 * 1e-7, 1e-6 * stiffness2 * 1e-7);
  x = {};
  x[kZsDot] = 1e-7;
  x[kPitchDot] = 1e-7;
  x_dot = PlantDerivative(x, ComputeAt(law, t, x).command);
  EXPECT_NEAR(x_dot[kZsDot], -100.0 * 1e-7, 1e-6 * 100.0 * 1e-7);
  EXPECT_NEAR(x_dot[kPitchDot], -100.0 * 1e-7, 1e-6 * 100.0 * 1e-7);
}

// ---- adaptive fuzzy PPF --------------------------------------------------------------------

AdaptiveFuzzyPpf::State RandomTheta(Uniform& u, double scale) {
  AdaptiveFuzzyPpf::State s{};
  for (double& v : s) v = scale * u();
  return s;
}

std::array<double, 5> PaperBasis(double a, double b) {
  const FuzzyRuleBase rules = PaperRuleBase(2);
  const double x[2] = {a, b};
  FuzzyVector s{};
  EvaluateBasis(rules, x, s.data());
  return {s[0], s[1], s[2], s[3], s[4]};
}

// The zero-order hold integrates the weights with Hold::Derivative instead of the whole law:
// it must be the law's own theta_dot, to the bit, at any state, time and weights (outside the
// envelope too, where eta is clamped), for both laws.
TEST(AdaptiveFuzzyPpfTest, HoldDerivativeIsTheLawsOwnBitForBit) {
  static_assert(HoldableController<AdaptiveFuzzyPpf>);
  static_assert(!HoldableController<Backstepping>);
  Uniform u(20261217);
  int checked = 0;
  for (const AfppfLaw law : {AfppfLaw::kConsistent, AfppfLaw::kPrinted}) {
    const AdaptiveFuzzyPpf c(law, AdaptiveFuzzyPpfGains{}, kNominal);
    for (int i = 0; i < 200; ++i) {
      const double t = 7.5 + 7.5 * u();
      HalfCarState x = RandomStateInside(u, t);
      if (i % 4 == 0) x[kZs] *= 3.0;  // beyond the envelope
      AdaptiveFuzzyPpf::State s;
      for (double& w : s) w = 50.0 * u();
      AdaptiveFuzzyPpf::State law_dot{};
      static_cast<void>(c.Compute(Measurement{t, x}, s, law_dot));
      // the hold is kept at the instant with other weights than those it is later applied to
      AdaptiveFuzzyPpf::State other = s;
      for (double& w : other) w = -w;
      AdaptiveFuzzyPpf::State unused{};
      AdaptiveFuzzyPpf::Hold hold;
      const ControlOutput with_hold = c.Compute(Measurement{t, x}, other, unused, hold);
      AdaptiveFuzzyPpf::State hold_dot{};
      hold.Derivative(s, hold_dot);
      for (std::size_t j = 0; j < s.size(); ++j) {
        EXPECT_EQ(hold_dot[j], law_dot[j]) << "sample " << i << ", weight " << j;
      }
      // and the four-argument Compute is the law itself
      AdaptiveFuzzyPpf::State other_dot{};
      EXPECT_EQ(with_hold.command.heave_N,
                c.Compute(Measurement{t, x}, other, other_dot).command.heave_N);
      EXPECT_EQ(unused, other_dot);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 400);
}

TEST(AdaptiveFuzzyPpfTest, ConsistentLawGivesHdotEqualMinusKhOnNominalModel) {
  Uniform u(3);
  const AdaptiveFuzzyPpf law(AfppfLaw::kConsistent, AdaptiveFuzzyPpfGains{}, kNominal);
  for (int trial = 0; trial < 16; ++trial) {
    const double t = 0.3 * trial;
    const HalfCarState x = RandomStateInside(u, t);
    // theta = 0: h_dot = -k h
    const ControlOutput out = ComputeAt(law, t, x);
    ASSERT_FALSE(out.clamped_heave || out.clamped_pitch);
    const double h1 = out.signals[2];
    const double h2 = out.signals[3];
    EXPECT_NEAR(SignalRate(law, t, x, 2), -40.0 * h1, 1e-6 * std::abs(40.0 * h1) + 1e-9);
    EXPECT_NEAR(SignalRate(law, t, x, 3), -60.0 * h2, 1e-6 * std::abs(60.0 * h2) + 1e-9);

    // theta != 0 (held constant): h_dot = -k h - theta^T S
    const AdaptiveFuzzyPpf::State theta = RandomTheta(u, 50.0);
    const ControlOutput with = ComputeAt(law, t, x, theta);
    const auto s_v = PaperBasis(x[kZs], x[kZsDot]);
    const auto s_p = PaperBasis(x[kPitch], x[kPitchDot]);
    double fuzzy_v = 0.0, fuzzy_p = 0.0;
    for (int j = 0; j < 5; ++j) {
      fuzzy_v += theta[j] * s_v[j];
      fuzzy_p += theta[5 + j] * s_p[j];
    }
    EXPECT_NEAR(with.signals[8], fuzzy_v, 1e-12);
    EXPECT_NEAR(with.signals[9], fuzzy_p, 1e-12);
    const double expected1 = -40.0 * h1 - fuzzy_v;
    const double expected2 = -60.0 * h2 - fuzzy_p;
    EXPECT_NEAR(SignalRate(law, t, x, 2, theta), expected1, 1e-6 * std::abs(expected1) + 1e-9);
    EXPECT_NEAR(SignalRate(law, t, x, 3, theta), expected2, 1e-6 * std::abs(expected2) + 1e-9);
  }
}

TEST(AdaptiveFuzzyPpfTest, SlidingVariableAndZDynamicsOfConsistentLaw) {
  // with theta = 0 on the nominal plant: h(t) = h(0) exp(-k t) along a whole trajectory
  const AdaptiveFuzzyPpf law(AfppfLaw::kConsistent, AdaptiveFuzzyPpfGains{}, kNominal);
  HalfCarState x{};
  x[kZs] = 0.01;
  x[kPitch] = 0.05;
  x[kPitchDot] = -0.2;
  const ControlOutput start = ComputeAt(law, 0.0, x);
  const HalfCarState x_end = Integrate(law, x, 0.1, 1e-4);
  const ControlOutput end = ComputeAt(law, 0.1, x_end);
  EXPECT_FALSE(end.clamped_heave || end.clamped_pitch);
  EXPECT_NEAR(end.signals[2], start.signals[2] * std::exp(-4.0), 1e-6 * std::abs(start.signals[2]));
  EXPECT_NEAR(end.signals[3], start.signals[3] * std::exp(-6.0), 1e-6 * std::abs(start.signals[3]));
}

TEST(AdaptiveFuzzyPpfTest, AdaptationLawMatchesEquations31And40) {
  Uniform u(4);
  for (const AfppfLaw kind : {AfppfLaw::kPrinted, AfppfLaw::kConsistent}) {
    const AdaptiveFuzzyPpf law(kind, AdaptiveFuzzyPpfGains{}, kNominal);
    for (int trial = 0; trial < 8; ++trial) {
      const double t = 0.4 * trial;
      const HalfCarState x = RandomStateInside(u, t);
      const AdaptiveFuzzyPpf::State theta = RandomTheta(u, 3.0);
      AdaptiveFuzzyPpf::State theta_dot{};
      const ControlOutput out = law.Compute(Measurement{t, x}, theta, theta_dot);
      const double h1 = out.signals[2];
      const double h2 = out.signals[3];
      const auto s_v = PaperBasis(x[kZs], x[kZsDot]);
      const auto s_p = PaperBasis(x[kPitch], x[kPitchDot]);
      double norm_v = 0.0, norm_p = 0.0;
      for (int j = 0; j < 5; ++j) {
        // zeta_v = 0.1, rho_v = 10; zeta_psi = 0.2, rho_psi = 5 (Table 2)
        EXPECT_NEAR(theta_dot[j], 0.1 * (h1 * s_v[j] - 10.0 * theta[j]),
                    1e-12 * (1 + std::abs(h1)));
        EXPECT_NEAR(theta_dot[5 + j], 0.2 * (h2 * s_p[j] - 5.0 * theta[5 + j]),
                    1e-12 * (1 + std::abs(h2)));
        norm_v += theta[j] * theta[j];
        norm_p += theta[5 + j] * theta[5 + j];
      }
      EXPECT_NEAR(out.signals[6], std::sqrt(norm_v), 1e-14);
      EXPECT_NEAR(out.signals[7], std::sqrt(norm_p), 1e-14);
      // h = kappa z + zeta w (eqs. 25, 34 with E3)
      const TransformedError te1 =
          TransformError(AdaptiveFuzzyPpfGains{}.heave, t, x[kZs], x[kZsDot]);
      const TransformedError te2 =
          TransformError(AdaptiveFuzzyPpfGains{}.pitch, t, x[kPitch], x[kPitchDot]);
      EXPECT_NEAR(h1, 5.0 * te1.z + te1.zeta * te1.w, 1e-12 * (1 + std::abs(h1)));
      EXPECT_NEAR(h2, 3.0 * te2.z + te2.zeta * te2.w, 1e-12 * (1 + std::abs(h2)));
    }
  }
}

TEST(AdaptiveFuzzyPpfTest, BothChannelsInLockstepAreTheScalarLawBitForBit) {
  // the control step runs both channels (transform, law, adaptation) as the two lanes of SSE2
  // registers; each lane must give exactly the scalar law of each channel, printed and
  // consistent, inside and beyond the clamp. The basis is the closed form the controller uses
  // (its pair equals two single evaluations bit for bit, formulas_speed_test.cc).
  const std::optional<FiveRuleDiagonal> five =
      MakeFiveRuleDiagonal(*MakeDiagonalRuleBase(PaperRuleBase(2)));
  ASSERT_TRUE(five.has_value());
  const AdaptiveFuzzyPpfGains gains;
  struct Channel {
    const PerformanceEnvelope& env;
    int e, e_dot;
    double k, kappa, adapt_rate, sigma, inertia;
    int offset;  // of the channel's weights in the state
  };
  const std::array<Channel, 2> channels{
      Channel{gains.heave, kZs, kZsDot, gains.k1, gains.kappa1_per_s, gains.zeta_v, gains.rho_v,
              kNominal.sprung_mass_kg, 0},
      Channel{gains.pitch, kPitch, kPitchDot, gains.k2, gains.kappa2_per_s, gains.zeta_psi,
              gains.rho_psi, kNominal.pitch_inertia_kg_m2, AdaptiveFuzzyPpf::kRules}};
  for (const AfppfLaw kind : {AfppfLaw::kPrinted, AfppfLaw::kConsistent}) {
    Uniform u(11);
    const AdaptiveFuzzyPpf law(kind, gains, kNominal);
    int clamped = 0;
    for (int trial = 0; trial < 40; ++trial) {
      const double t = 0.3 * trial;
      HalfCarState x = RandomStateInside(u, t);
      if (trial % 4 == 1) x[kZs] *= 3.0;
      if (trial % 4 == 2) x[kPitch] *= -3.0;
      const AdaptiveFuzzyPpf::State theta = RandomTheta(u, 100.0);
      AdaptiveFuzzyPpf::State theta_dot{};
      const ControlOutput out = law.Compute(Measurement{t, x}, theta, theta_dot);
      clamped += out.clamped_heave || out.clamped_pitch ? 1 : 0;
      const BodyLoads loads = CalcSuspensionBodyLoads(kNominal, x);
      const std::array<double, 2> load{loads.heave_N, -loads.pitch_Nm};
      const std::array<double, 2> command{out.command.heave_N, out.command.pitch_Nm};
      for (int c = 0; c < 2; ++c) {
        const Channel& ch = channels[static_cast<std::size_t>(c)];
        const TransformedError te = TransformError(ch.env, t, x[ch.e], x[ch.e_dot]);
        const std::array<double, 2> xf{x[ch.e], x[ch.e_dot]};
        std::array<double, 5> basis{};
        EvaluateBasis(*five, xf.data(), basis.data());
        double fuzzy = 0.0;
        for (int j = 0; j < 5; ++j) fuzzy += theta[ch.offset + j] * basis[j];
        const double h = ch.kappa * te.z + te.zeta * te.w;
        const double expected = kind == AfppfLaw::kPrinted
                                    ? (load[c] - fuzzy - ch.k * h) * te.zeta_inverse
                                    : load[c] + ch.inertia * te.zeta_inverse *
                                                    (-(ch.kappa * te.zeta + te.zeta_dot) * te.w +
                                                     te.zeta * te.r - ch.k * h - fuzzy);
        EXPECT_EQ(command[c], expected) << "t = " << t << ", channel " << c + 1;
        EXPECT_EQ(out.signals[2 + c], h);
        EXPECT_EQ(out.signals[8 + c], fuzzy);
        for (int j = 0; j < 5; ++j) {
          EXPECT_EQ(theta_dot[ch.offset + j],
                    ch.adapt_rate * (h * basis[j] - ch.sigma * theta[ch.offset + j]));
        }
      }
    }
    EXPECT_GE(clamped, 10);  // the clamp branch was exercised
  }
}

TEST(AdaptiveFuzzyPpfTest, PrintedLawIsEquations30And39) {
  Uniform u(5);
  const AdaptiveFuzzyPpfGains gains;
  const AdaptiveFuzzyPpf law(AfppfLaw::kPrinted, gains, kNominal);
  for (int trial = 0; trial < 8; ++trial) {
    const double t = 0.5 * trial;
    const HalfCarState x = RandomStateInside(u, t);
    const AdaptiveFuzzyPpf::State theta = RandomTheta(u, 100.0);
    const ControlOutput out = ComputeAt(law, t, x, theta);
    const BodyLoads loads = CalcSuspensionBodyLoads(kNominal, x);
    const TransformedError te1 = TransformError(gains.heave, t, x[kZs], x[kZsDot]);
    const TransformedError te2 = TransformError(gains.pitch, t, x[kPitch], x[kPitchDot]);
    const double f1 = (loads.heave_N - out.signals[8] - 40.0 * out.signals[2]) / te1.zeta;
    const double f2 = (-loads.pitch_Nm - out.signals[9] - 60.0 * out.signals[3]) / te2.zeta;
    EXPECT_NEAR(out.command.heave_N, f1, 1e-9 * (1 + std::abs(f1)));
    EXPECT_NEAR(out.command.pitch_Nm, f2, 1e-9 * (1 + std::abs(f2)));
  }
}

TEST(AdaptiveFuzzyPpfTest, Equation27NeedsTheZetaFactorOfErratumE4) {
  // With mu = 1, phi = 0 and the nominal plant, eq. (26) reads
  // h1_dot = (1/m)[zeta1 F_v* - SF + F_v(X)]. F_v(X) of eq. (27) reproduces the measured h1_dot
  // only when its third term carries zeta1 (E4); as printed it does not.
  Uniform u(6);
  const AdaptiveFuzzyPpfGains gains;
  const AdaptiveFuzzyPpf law(AfppfLaw::kPrinted, gains, kNominal);
  const double m = 1200.0;
  for (int trial = 0; trial < 8; ++trial) {
    const double t = 0.5 * trial;
    const HalfCarState x = RandomStateInside(u, t);
    const ControlOutput out = ComputeAt(law, t, x);
    const TransformedError te = TransformError(gains.heave, t, x[kZs], x[kZsDot]);
    const double sf = CalcSuspensionBodyLoads(kNominal, x).heave_N;
    const double lead = m * (5.0 * te.zeta + te.zeta_dot) * te.w;
    const double r1 = te.r;  // x2 delta_dot/delta + x1 delta_ddot/delta - x1 delta_dot^2/delta^2
    const double f_corrected = lead - m * te.zeta * r1 + (1.0 - te.zeta) * sf;
    const double f_printed = lead - m * r1 + (1.0 - te.zeta) * sf;
    const double h_dot = SignalRate(law, t, x, 2);
    const double model = (te.zeta * out.command.heave_N - sf + f_corrected) / m;
    const double printed = (te.zeta * out.command.heave_N - sf + f_printed) / m;
    EXPECT_NEAR(model, h_dot, 1e-6 * std::abs(h_dot) + 1e-9) << "t = " << t;
    if (std::abs(r1) > 1e-3) {
      EXPECT_GT(std::abs(printed - h_dot), 1e-3 * std::abs(h_dot)) << "t = " << t;
    }
  }
}

// ---- clamp ---------------------------------------------------------------------------------

TEST(ControllersTest, PpfLawsClampOutsideTheEnvelopeAndStayFinite) {
  ControllerConfig config;
  for (const ControllerKind kind :
       {ControllerKind::kBacksteppingPpf, ControllerKind::kAfppfPrinted, ControllerKind::kAfppf}) {
    config.kind = kind;
    if (config.kind == ControllerKind::kPlugin) config.plugin.path = SUSPSIM_SKYHOOK_PLUGIN;
    const AnyController any = MakeController(config, kNominal);
    std::visit(
        [&](const auto& c) {
          using State = typename std::decay_t<decltype(c)>::State;
          HalfCarState x{};
          x[kZs] = 0.1;  // > beta delta_0 = 0.057 m: outside at every t
          x[kZsDot] = 2.0;
          x[kPitch] = 0.02;
          State s{}, s_dot{};
          ControlOutput out = c.Compute(Measurement{1.0, x}, s, s_dot);
          EXPECT_TRUE(out.clamped_heave) << ControllerName(kind);
          EXPECT_FALSE(out.clamped_pitch) << ControllerName(kind);
          x[kPitch] = -1.0;  // beyond -beta delta_0 = -0.31 rad
          out = c.Compute(Measurement{1.0, x}, s, s_dot);
          EXPECT_TRUE(out.clamped_pitch) << ControllerName(kind);
          EXPECT_TRUE(std::isfinite(out.command.heave_N));
          EXPECT_TRUE(std::isfinite(out.command.pitch_Nm));
          for (std::size_t i = 0; i < c.SignalNames().size(); ++i) {
            EXPECT_TRUE(std::isfinite(out.signals[i]));
          }
          for (const double v : s_dot) EXPECT_TRUE(std::isfinite(v));
        },
        any);
  }
  // the non-PPF laws never report a clamp
  HalfCarState x{};
  x[kZs] = 0.5;
  const ControlOutput out = ComputeAt(Backstepping(BacksteppingGains{}, kNominal), 0.0, x);
  EXPECT_FALSE(out.clamped_heave);
}

// ---- gains, names, factory -----------------------------------------------------------------

TEST(ControllersTest, BadGainsThrowNamingTheField) {
  EXPECT_EQ(ThrowMessage([] { Backstepping({.k1_per_s = -1.0}, kNominal); }),
            "k1_per_s = -1: must be finite and > 0");
  EXPECT_THAT(ThrowMessage([] { Backstepping({.k2_per_s = std::nan("")}, kNominal); }),
              HasSubstr("k2_per_s = nan"));

  BacksteppingPpfGains ppf;
  ppf.k1_per_s = 0.0;
  EXPECT_THAT(ThrowMessage([&] { BacksteppingPpf(ppf, kNominal); }), HasSubstr("k1_per_s = 0"));
  ppf = {};
  ppf.heave.beta_lower = 0.0;
  EXPECT_THAT(ThrowMessage([&] { BacksteppingPpf(ppf, kNominal); }),
              HasSubstr("heave.beta_lower = 0"));
  ppf = {};
  ppf.pitch.delta.delta_inf = 1.0;
  EXPECT_THAT(ThrowMessage([&] { BacksteppingPpf(ppf, kNominal); }), HasSubstr("pitch.delta_0"));

  AdaptiveFuzzyPpfGains af;
  af.k1 = -1.0;
  EXPECT_THAT(ThrowMessage([&] { AdaptiveFuzzyPpf(AfppfLaw::kConsistent, af, kNominal); }),
              HasSubstr("k1 = -1"));
  af = {};
  af.kappa2_per_s = 0.0;
  EXPECT_THAT(ThrowMessage([&] { AdaptiveFuzzyPpf(AfppfLaw::kConsistent, af, kNominal); }),
              HasSubstr("kappa2_per_s = 0"));
  af = {};
  af.rho_psi = -1.0;
  EXPECT_THAT(ThrowMessage([&] { AdaptiveFuzzyPpf(AfppfLaw::kPrinted, af, kNominal); }),
              HasSubstr("rho_psi = -1: must be finite and >= 0"));
  af = {};
  af.pitch.eta_clamp_fraction = 0.0;
  EXPECT_THAT(ThrowMessage([&] { AdaptiveFuzzyPpf(AfppfLaw::kPrinted, af, kNominal); }),
              HasSubstr("pitch.eta_clamp_fraction"));
  // zero adaptation (an ablation: the FLS switched off) is allowed
  af = {};
  af.zeta_v = 0.0;
  af.zeta_psi = 0.0;
  EXPECT_NO_THROW(AdaptiveFuzzyPpf(AfppfLaw::kConsistent, af, kNominal));

  // the factory passes the errors on
  ControllerConfig config;
  config.kind = ControllerKind::kBackstepping;
  config.backstepping.k1_per_s = -2.0;
  EXPECT_THAT(ThrowMessage([&] { MakeController(config, kNominal); }), HasSubstr("k1_per_s = -2"));
}

TEST(ControllersTest, CatalogueNamesAndParsing) {
  std::vector<std::string> names;
  for (const ControllerInfo& info : ControllerCatalogue()) {
    names.emplace_back(info.name);
    EXPECT_FALSE(info.description.empty());
    EXPECT_EQ(info.description.find('\n'), std::string_view::npos);
    EXPECT_EQ(ParseControllerKind(info.name), info.kind);
    EXPECT_EQ(ControllerName(info.kind), info.name);
  }
  EXPECT_THAT(names, ElementsAre("passive", "backstepping", "back-ppf", "afppf-printed", "afppf",
                                 "afppf-ftc", "skyhook", "groundhook", "hybrid", "lqr", "plugin"));
  const std::string message = ThrowMessage([] { ParseControllerKind("h-infinity"); });
  EXPECT_THAT(message, HasSubstr("'h-infinity'"));
  EXPECT_THAT(message, HasSubstr("passive, backstepping, back-ppf, afppf-printed, afppf, "
                                 "afppf-ftc, skyhook, groundhook, hybrid, lqr, plugin"));

  ControllerConfig config;
  config.kind = ControllerKind::kAfppfPrinted;
  EXPECT_TRUE(std::holds_alternative<AdaptiveFuzzyPpf>(MakeController(config, kNominal)));
  config.kind = ControllerKind::kBacksteppingPpf;
  EXPECT_TRUE(std::holds_alternative<BacksteppingPpf>(MakeController(config, kNominal)));
  config.kind = ControllerKind::kPassive;
  EXPECT_TRUE(std::holds_alternative<Passive>(MakeController(config, kNominal)));
}

TEST(ControllersTest, SignalAndStateNamesAreSnakeCaseAndUnique) {
  auto check = [](std::span<const std::string_view> names, std::size_t expected_size) {
    EXPECT_EQ(names.size(), expected_size);
    EXPECT_LE(names.size(), static_cast<std::size_t>(kMaxControllerSignals));
    for (std::size_t i = 0; i < names.size(); ++i) {
      EXPECT_FALSE(names[i].empty());
      for (const char ch : names[i]) {
        EXPECT_TRUE((ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '_') << names[i];
      }
      for (std::size_t j = 0; j < i; ++j) EXPECT_NE(names[i], names[j]);
    }
  };
  const Backstepping bs(BacksteppingGains{}, kNominal);
  const BacksteppingPpf ppf(BacksteppingPpfGains{}, kNominal);
  const AdaptiveFuzzyPpf af(AfppfLaw::kConsistent, AdaptiveFuzzyPpfGains{}, kNominal);
  check(bs.SignalNames(), 4);
  check(ppf.SignalNames(), 10);
  check(af.SignalNames(), 10);
  check(af.StateNames(), 10);
  EXPECT_EQ(Passive{}.SignalNames().size(), 0u);
  EXPECT_EQ(bs.SignalNames()[0], "s1_m_per_s");
  EXPECT_EQ(ppf.SignalNames()[4], "v1");
  EXPECT_EQ(af.SignalNames()[2], "h1_per_s");
  EXPECT_EQ(af.StateNames()[5], "theta_psi_1");
}

}  // namespace
}  // namespace suspsim
