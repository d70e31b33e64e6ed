// Tests of the prescribed performance function (eq. 15) and the error transform (eqs. 17-24,
// errata E3, E10): the analytic derivatives against central finite differences along a smooth
// error trajectory, the inverse against the forward transform, and the clamp.
#include "suspsim/control/prescribed_performance.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace suspsim {
namespace {

using ::testing::HasSubstr;

// Relative comparison with an absolute floor (for values that pass through zero).
void ExpectClose(double actual, double expected, double rel, double floor, const char* what,
                 double t) {
  EXPECT_NEAR(actual, expected, rel * std::max(std::abs(expected), floor))
      << what << " at t = " << t;
}

// An asymmetric envelope, so that offset and sign mistakes between b_l and b_u show up.
PerformanceEnvelope AsymmetricEnvelope() {
  PerformanceEnvelope env;
  env.delta = {0.058, 0.006, 1.2};
  env.beta_lower = 0.7;
  env.beta_upper = 1.3;
  return env;
}

// A smooth error that stays well inside the asymmetric envelope: eta(t) in [-0.6, 0.6].
struct Trajectory {
  PerformanceFunction f;
  double eta(double t) const { return 0.35 * std::sin(3.0 * t) + 0.25 * std::cos(5.0 * t); }
  double eta_dot(double t) const { return 1.05 * std::cos(3.0 * t) - 1.25 * std::sin(5.0 * t); }
  double e(double t) const { return Evaluate(f, t).delta * eta(t); }
  double e_dot(double t) const {
    const PerformanceValue d = Evaluate(f, t);
    return d.delta_dot * eta(t) + d.delta * eta_dot(t);
  }
  TransformedError At(const PerformanceEnvelope& env, double t) const {
    return TransformError(env, t, e(t), e_dot(t));
  }
};

TEST(PerformanceFunctionTest, EndpointsAndMonotoneDecay) {
  const PerformanceFunction f{0.058, 0.006, 1.2};
  EXPECT_DOUBLE_EQ(Evaluate(f, 0.0).delta, 0.058);
  EXPECT_DOUBLE_EQ(Evaluate(f, 0.0).delta_dot, -1.2 * 0.052);
  EXPECT_DOUBLE_EQ(Evaluate(f, 0.0).delta_ddot, 1.44 * 0.052);
  EXPECT_NEAR(Evaluate(f, 60.0).delta, 0.006, 1e-12);
  // delta(1) = 0.052 e^-1.2 + 0.006
  EXPECT_NEAR(Evaluate(f, 1.0).delta, 0.052 * 0.301194211912202 + 0.006, 1e-15);
  double previous = Evaluate(f, 0.0).delta;
  for (double t = 0.1; t < 10.0; t += 0.1) {
    const double now = Evaluate(f, t).delta;
    EXPECT_LT(now, previous);
    EXPECT_GT(now, f.delta_inf);
    previous = now;
  }
}

TEST(PerformanceFunctionTest, DerivativesMatchFiniteDifferences) {
  const PerformanceFunction f{std::numbers::pi / 10.0, std::numbers::pi / 100.0, 1.2};
  const double h = 1e-5;
  for (const double t : {0.0, 0.4, 1.7, 5.0}) {
    const PerformanceValue v = Evaluate(f, t);
    const PerformanceValue plus = Evaluate(f, t + h);
    const PerformanceValue minus = Evaluate(f, t - h);
    ExpectClose(v.delta_dot, (plus.delta - minus.delta) / (2 * h), 1e-8, 1e-6, "delta_dot", t);
    ExpectClose(v.delta_ddot, (plus.delta_dot - minus.delta_dot) / (2 * h), 1e-8, 1e-6,
                "delta_ddot", t);
  }
}

TEST(PerformanceFunctionTest, ValidateNamesFieldValueAndRange) {
  auto message = [](const PerformanceFunction& f) {
    try {
      Validate(f, "heave.delta");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no throw");
  };
  EXPECT_NO_THROW(Validate(PerformanceFunction{}, "heave.delta"));
  EXPECT_THAT(message({0.058, -1.0, 1.2}), HasSubstr("heave.delta.delta_inf = -1"));
  EXPECT_THAT(message({0.058, -1.0, 1.2}), HasSubstr("> 0"));
  EXPECT_THAT(message({0.006, 0.006, 1.2}), HasSubstr("heave.delta.delta_0 = 0.006"));
  EXPECT_THAT(message({0.006, 0.006, 1.2}), HasSubstr("> delta_inf"));
  EXPECT_THAT(message({0.058, 0.006, 0.0}), HasSubstr("rate_per_s = 0"));
  EXPECT_THAT(message({std::nan(""), 0.006, 1.2}), HasSubstr("delta_0 = nan"));
}

TEST(PerformanceEnvelopeTest, ValidateNamesField) {
  auto message = [](const PerformanceEnvelope& env) {
    try {
      Validate(env, "pitch");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no throw");
  };
  PerformanceEnvelope env;
  EXPECT_EQ(message(env), "no throw");
  env.beta_lower = 0.0;
  EXPECT_THAT(message(env), HasSubstr("pitch.beta_lower = 0"));
  env = {};
  env.beta_upper = std::numeric_limits<double>::infinity();
  EXPECT_THAT(message(env), HasSubstr("pitch.beta_upper = inf"));
  env = {};
  env.eta_clamp_fraction = 1.0;
  EXPECT_THAT(message(env), HasSubstr("pitch.eta_clamp_fraction = 1: must be in (0, 1)"));
  env = {};
  env.eta_knee_fraction = 1.0;
  EXPECT_THAT(message(env), HasSubstr("pitch.eta_knee_fraction = 1: must be in [0, 1)"));
  env.eta_knee_fraction = -0.1;
  EXPECT_THAT(message(env), HasSubstr("pitch.eta_knee_fraction = -0.1"));
  env = {};
  env.delta.delta_inf = 0.1;
  EXPECT_THAT(message(env), HasSubstr("pitch.delta_0 = 0.058"));  // the file's key
}

TEST(TransformErrorTest, ZeroErrorGivesZeroTransform) {
  // errata E10: with the offset of eq. (23), z(0) = 0 even for unequal betas
  const PerformanceEnvelope env = AsymmetricEnvelope();
  const TransformedError te = TransformError(env, 0.7, 0.0, 0.0);
  EXPECT_EQ(te.z, 0.0);
  EXPECT_EQ(te.w, 0.0);
  EXPECT_EQ(te.r, 0.0);
  EXPECT_FALSE(te.clamped);
  // zeta(0) = (1/(2 delta)) (1/b_l + 1/b_u)
  const double delta = Evaluate(env.delta, 0.7).delta;
  EXPECT_NEAR(te.zeta, (1.0 / 0.7 + 1.0 / 1.3) / (2.0 * delta), 1e-12);
}

TEST(TransformErrorTest, InverseTransformInvertsOverRangeOfErrorsAndTimes) {
  const PerformanceEnvelope env = AsymmetricEnvelope();
  for (const double t : {0.0, 0.5, 2.0, 10.0}) {
    const double delta = Evaluate(env.delta, t).delta;
    for (int i = 0; i <= 40; ++i) {
      // eta from -0.95 b_l to 0.95 b_u
      const double eta = -0.95 * env.beta_lower + i * 0.95 * (env.beta_lower + env.beta_upper) / 40;
      const double e = eta * delta;
      const TransformedError te = TransformError(env, t, e, 0.0);
      ASSERT_FALSE(te.clamped);
      EXPECT_NEAR(delta * InverseTransform(env, te.z), e, 1e-13 + 1e-12 * std::abs(e))
          << "t = " << t << ", eta = " << eta;
    }
  }
}

TEST(TransformErrorTest, InverseTransformIsPrintedQWithOffset) {
  // eq. (17) inverts eq. (23) only with the offset removed: Q(z + 1/2 ln(b_l/b_u)) (errata E10)
  const PerformanceEnvelope env = AsymmetricEnvelope();
  const double b_l = env.beta_lower;
  const double b_u = env.beta_upper;
  auto printed_q = [&](double z) {
    return (b_u * std::exp(z) - b_l * std::exp(-z)) / (std::exp(z) + std::exp(-z));
  };
  EXPECT_NEAR(printed_q(0.0), (b_u - b_l) / 2.0, 1e-15);  // not 0: (18) contradicts the offset
  for (const double z : {-3.0, -1.0, -0.2, 0.0, 0.4, 2.5}) {
    EXPECT_NEAR(InverseTransform(env, z), printed_q(z + 0.5 * std::log(b_l / b_u)), 1e-14);
  }
  // saturates without overflow
  EXPECT_NEAR(InverseTransform(env, 800.0), b_u, 1e-15);
  EXPECT_NEAR(InverseTransform(env, -800.0), -b_l, 1e-15);
}

TEST(TransformErrorTest, DerivativesMatchFiniteDifferencesAlongTrajectory) {
  const PerformanceEnvelope env = AsymmetricEnvelope();
  const Trajectory traj{env.delta};
  const double h = 1e-5;
  for (const double t : {0.0, 0.3, 1.1, 2.5, 7.0}) {
    const TransformedError te = traj.At(env, t);
    ASSERT_FALSE(te.clamped);
    const TransformedError plus = traj.At(env, t + h);
    const TransformedError minus = traj.At(env, t - h);

    // zeta = dz/de at fixed t
    const double de = 1e-6 * Evaluate(env.delta, t).delta;
    const double dz_de =
        (TransformError(env, t, te.e + de, 0.0).z - TransformError(env, t, te.e - de, 0.0).z) /
        (2 * de);
    ExpectClose(te.zeta, dz_de, 1e-7, 1.0, "zeta", t);

    // z_dot = zeta w (eq. 24 corrected, E3), w = e_dot - e delta_dot/delta
    const double z_dot_fd = (plus.z - minus.z) / (2 * h);
    ExpectClose(te.zeta * te.w, z_dot_fd, 1e-6, 1e-3, "z_dot", t);
    const PerformanceValue d = Evaluate(env.delta, t);
    EXPECT_DOUBLE_EQ(te.w, traj.e_dot(t) - traj.e(t) * d.delta_dot / d.delta);

    // zeta_dot
    ExpectClose(te.zeta_dot, (plus.zeta - minus.zeta) / (2 * h), 1e-6, 1.0, "zeta_dot", t);

    // r = d/dt (e delta_dot/delta)
    auto q = [&](double s) {
      const PerformanceValue ds = Evaluate(env.delta, s);
      return traj.e(s) * ds.delta_dot / ds.delta;
    };
    ExpectClose(te.r, (q(t + h) - q(t - h)) / (2 * h), 1e-6, 1e-3, "r", t);

    // the delta carried along is Evaluate's
    EXPECT_EQ(te.delta.delta, d.delta);
    EXPECT_EQ(te.delta.delta_ddot, d.delta_ddot);
  }
}

TEST(TransformErrorTest, ClampAtAndBeyondTheEnvelopeIsFiniteAndFlagged) {
  const PerformanceEnvelope env;  // beta = 0.98 both sides, clamp at 0.999 beta
  const double t = 1.5;
  const PerformanceValue d = Evaluate(env.delta, t);
  const double eta_high = 0.999 * 0.98;
  const double inf = std::numeric_limits<double>::infinity();
  // z at the clamp: 1/2 ln((1.999 beta)/(0.001 beta)) = 1/2 ln(1999)
  const double z_clamp = 0.5 * std::log(1999.0);

  struct Case {
    double e;
    double e_dot;
    double sign;
  };
  for (const Case c :
       {Case{0.98 * d.delta, 0.3, 1.0}, Case{2.0 * 0.98 * d.delta, -4.0, 1.0}, Case{1e3, 1e3, 1.0},
        Case{inf, 0.0, 1.0}, Case{std::nan(""), 0.0, 1.0}, Case{-0.98 * d.delta, 0.5, -1.0},
        Case{-1e3, 0.0, -1.0}, Case{-inf, -inf, -1.0}}) {
    const TransformedError te = TransformError(env, t, c.e, c.e_dot);
    EXPECT_TRUE(te.clamped) << "e = " << c.e;
    EXPECT_DOUBLE_EQ(te.eta, c.sign * eta_high);
    EXPECT_DOUBLE_EQ(te.e, c.sign * eta_high * d.delta);
    EXPECT_DOUBLE_EQ(te.e_dot, te.e * d.delta_dot / d.delta);  // eta_dot = 0
    EXPECT_EQ(te.w, 0.0);
    EXPECT_NEAR(te.z, c.sign * z_clamp, 1e-12);
    for (const double v : {te.z, te.zeta, te.zeta_dot, te.w, te.r}) {
      EXPECT_TRUE(std::isfinite(v)) << "e = " << c.e;
    }
    // while clamped, zeta_dot is the pure envelope term -(delta_dot/delta) zeta
    EXPECT_NEAR(te.zeta_dot, -d.delta_dot / d.delta * te.zeta, 1e-12 * std::abs(te.zeta_dot));
  }

  // just inside the clamp nothing is changed, and z is continuous into the clamp
  const TransformedError inside = TransformError(env, t, 0.998 * 0.98 * d.delta, 0.3);
  EXPECT_FALSE(inside.clamped);
  EXPECT_DOUBLE_EQ(inside.e_dot, 0.3);
  const TransformedError edge = TransformError(env, t, eta_high * (1 - 1e-12) * d.delta, 0.0);
  EXPECT_NEAR(edge.z, z_clamp, 1e-6);
}

// The smooth saturation (eta_knee_fraction > 0): the identity inside the knee, continuous and
// continuously differentiable through it, monotone, towards the clamp's bound and never beyond,
// finite for any input; and the transform's identities hold along an error that crosses the
// knee and runs far beyond the envelope (z_dot = zeta w with the used e_dot, the chain rule).
TEST(TransformErrorTest, SmoothSaturationIsTheIdentityInsideAndContinuousThroughTheKnee) {
  PerformanceEnvelope env = AsymmetricEnvelope();
  env.eta_knee_fraction = 0.9;
  const double t = 0.8;
  const PerformanceValue d = Evaluate(env.delta, t);
  const double high = env.eta_clamp_fraction * env.beta_upper;
  const double low = -env.eta_clamp_fraction * env.beta_lower;
  const auto eta_of = [&](double eta_raw) {
    return TransformError(env, t, eta_raw * d.delta, 0.0).eta;
  };
  // inside the knee, bit for bit the clamp's transform
  PerformanceEnvelope clamp = env;
  clamp.eta_knee_fraction = 0.0;
  for (const double eta : {-0.6, -0.1, 0.0, 0.4, 0.9 * high * 0.999}) {
    const TransformedError a = TransformError(env, t, eta * d.delta, 0.37);
    const TransformedError b = TransformError(clamp, t, eta * d.delta, 0.37);
    EXPECT_EQ(a.z, b.z);
    EXPECT_EQ(a.e_dot, b.e_dot);
    EXPECT_EQ(a.zeta_dot, b.zeta_dot);
  }
  // through the knees: continuous with slope 1 (second-order finite differences)
  for (const double knee : {0.9 * high, 0.9 * low}) {
    const double h = 1e-6;
    EXPECT_NEAR(eta_of(knee + h) - eta_of(knee - h), 2 * h, 1e-12);
  }
  // monotone (strictly, until tanh rounds to 1), within the bounds, towards them
  double previous = -10.0;
  for (double eta = -5.0; eta <= 5.0; eta += 1e-3) {
    const double s = eta_of(eta);
    if (std::abs(eta) < 1.2) {
      EXPECT_GT(s, previous) << eta;
    } else {
      EXPECT_GE(s, previous) << eta;
    }
    EXPECT_LE(s, high);
    EXPECT_GE(s, low);
    previous = s;
  }
  EXPECT_NEAR(eta_of(50.0), high, 1e-12);
  EXPECT_NEAR(eta_of(-50.0), low, 1e-12);
  // the flag says the raw error left the clamp's bound
  EXPECT_FALSE(TransformError(env, t, 0.95 * high * d.delta, 0.0).clamped);
  EXPECT_TRUE(TransformError(env, t, 1.01 * high * d.delta, 0.0).clamped);
  // finite for anything
  const double inf = std::numeric_limits<double>::infinity();
  for (const double e : {inf, -inf, std::nan(""), 1e300}) {
    const TransformedError te = TransformError(env, t, e, 1.0);
    for (const double v : {te.eta, te.z, te.zeta, te.zeta_dot, te.w, te.r, te.e_dot}) {
      EXPECT_TRUE(std::isfinite(v)) << "e = " << e;
    }
  }
  // along an error that crosses the knee and leaves the envelope: z_dot = zeta w, and w is the
  // raw w scaled by the saturation's slope (eta_dot of the used eta is continuous in time)
  const auto e_of = [&](double s) { return (0.2 + 1.5 * s) * Evaluate(env.delta, s).delta; };
  const auto e_dot_of = [&](double s) { return (e_of(s + 1e-7) - e_of(s - 1e-7)) / 2e-7; };
  const auto at = [&](double s) { return TransformError(env, s, e_of(s), e_dot_of(s)); };
  for (const double s : {0.4, 0.6, 0.65, 0.7, 0.8, 1.2}) {  // eta 0.8 .. 2.0, knee at 1.17
    const double h = 1e-5;
    const TransformedError te = at(s);
    ExpectClose(te.zeta * te.w, (at(s + h).z - at(s - h).z) / (2 * h), 1e-5, 1e-3, "z_dot", s);
    ExpectClose(te.e_dot, (at(s + h).e - at(s - h).e) / (2 * h), 1e-5, 1e-4, "e_dot", s);
  }
}

}  // namespace
}  // namespace suspsim
