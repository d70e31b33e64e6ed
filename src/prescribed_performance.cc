#include "suspsim/prescribed_performance.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace suspsim {
namespace {

std::string Field(const char* prefix, const char* field) {
  return (prefix != nullptr && prefix[0] != '\0') ? fmt::format("{}.{}", prefix, field)
                                                  : std::string(field);
}

}  // namespace

namespace {

/// eq. (15) given exp_decay = exp(-gamma t).
PerformanceValue FromDecay(const PerformanceFunction& f, double exp_decay) noexcept {
  const double decaying = (f.delta_0 - f.delta_inf) * exp_decay;
  return {.delta = decaying + f.delta_inf,
          .delta_dot = -f.rate_per_s * decaying,
          .delta_ddot = f.rate_per_s * f.rate_per_s * decaying};
}

}  // namespace

PerformanceValue Evaluate(const PerformanceFunction& f, double t_s) noexcept {
  // eq. (15): delta = (delta_0 - delta_inf) exp(-gamma t) + delta_inf and its derivatives
  return FromDecay(f, std::exp(-f.rate_per_s * t_s));
}

PerformanceValuePair Evaluate(const PerformanceFunction& first, const PerformanceFunction& second,
                              double t_s) noexcept {
  const double decay_first = std::exp(-first.rate_per_s * t_s);
  const double decay_second =
      second.rate_per_s == first.rate_per_s ? decay_first : std::exp(-second.rate_per_s * t_s);
  return {FromDecay(first, decay_first), FromDecay(second, decay_second)};
}

void Validate(const PerformanceFunction& f, const char* name) {
  if (!std::isfinite(f.delta_inf) || f.delta_inf <= 0.0) {
    throw std::invalid_argument(
        fmt::format("{} = {}: must be finite and > 0", Field(name, "delta_inf"), f.delta_inf));
  }
  if (!std::isfinite(f.delta_0) || f.delta_0 <= f.delta_inf) {
    throw std::invalid_argument(fmt::format("{} = {}: must be finite and > delta_inf = {}",
                                            Field(name, "delta_0"), f.delta_0, f.delta_inf));
  }
  if (!std::isfinite(f.rate_per_s) || f.rate_per_s <= 0.0) {
    throw std::invalid_argument(
        fmt::format("{} = {}: must be finite and > 0", Field(name, "rate_per_s"), f.rate_per_s));
  }
}

void Validate(const PerformanceEnvelope& env, const char* name) {
  Validate(env.delta, Field(name, "delta").c_str());
  if (!std::isfinite(env.beta_lower) || env.beta_lower <= 0.0) {
    throw std::invalid_argument(
        fmt::format("{} = {}: must be finite and > 0", Field(name, "beta_lower"), env.beta_lower));
  }
  if (!std::isfinite(env.beta_upper) || env.beta_upper <= 0.0) {
    throw std::invalid_argument(
        fmt::format("{} = {}: must be finite and > 0", Field(name, "beta_upper"), env.beta_upper));
  }
  if (!(env.eta_clamp_fraction > 0.0 && env.eta_clamp_fraction < 1.0)) {
    throw std::invalid_argument(fmt::format(
        "{} = {}: must be in (0, 1)", Field(name, "eta_clamp_fraction"), env.eta_clamp_fraction));
  }
}

TransformedError TransformError(const PerformanceEnvelope& env, double t_s, double e,
                                double e_dot) noexcept {
  return TransformError(env, Evaluate(env.delta, t_s), e, e_dot);
}

TransformedError TransformError(const PerformanceEnvelope& env, const PerformanceValue& delta_value,
                                double e, double e_dot) noexcept {
  // the channel in both lanes: the same instructions, hence the same bits, as a control step
  return TransformErrors(env, env, {delta_value, delta_value}, e, e_dot, e, e_dot).first;
}

TransformedErrorPair TransformErrors(const PerformanceEnvelope& first,
                                     const PerformanceEnvelope& second, double t_s, double e_first,
                                     double e_dot_first, double e_second,
                                     double e_dot_second) noexcept {
  return TransformErrors(first, second, Evaluate(first.delta, second.delta, t_s), e_first,
                         e_dot_first, e_second, e_dot_second);
}

namespace {

/// Two doubles in one SSE2 register (GCC/Clang vector extension): + - * / act lane by lane,
/// with exactly the IEEE result of the scalar operation in each. Lane 0 is the first channel.
/// Vectors are only built from scalars ({a, b}) and read (v[i]), never written lane by lane:
/// a lane store followed by a full load stalls store forwarding.
using Lanes = double __attribute__((vector_size(16)));

/// One channel's clamp of eta = e/delta to (-f b_l, f b_u): at or beyond it, eta is set to the
/// bound and e = eta delta. The comparisons are written so that a NaN error also lands on the
/// clamp: whatever the input, the transform stays finite.
struct ClampedError {
  double eta;
  double e;
  bool clamped;
};
ClampedError Clamp(const PerformanceEnvelope& env, double eta, double e, double delta) noexcept {
  const double eta_high = env.eta_clamp_fraction * env.beta_upper;
  const double eta_low = -env.eta_clamp_fraction * env.beta_lower;
  if (!(eta < eta_high)) return {eta_high, eta_high * delta, true};
  if (!(eta > eta_low)) return {eta_low, eta_low * delta, true};
  return {eta, e, false};
}

}  // namespace

TransformedErrorPair TransformErrors(const PerformanceEnvelope& first,
                                     const PerformanceEnvelope& second,
                                     const PerformanceValuePair& delta_value, double e_first,
                                     double e_dot_first, double e_second,
                                     double e_dot_second) noexcept {
  const Lanes delta = {delta_value.first.delta, delta_value.second.delta};
  const Lanes delta_dot = {delta_value.first.delta_dot, delta_value.second.delta_dot};
  const Lanes delta_ddot = {delta_value.first.delta_ddot, delta_value.second.delta_ddot};
  const Lanes b_l = {first.beta_lower, second.beta_lower};
  const Lanes b_u = {first.beta_upper, second.beta_upper};

  // the only divisions of the transform, each one divpd for both channels: 1/delta (the time
  // ratios delta_dot/delta and delta_ddot/delta become products), 1/(eta + b_l), 1/(b_u - eta),
  // the constant (b_l + b_u)/b_l (off the critical path) and 1/zeta for the laws
  const Lanes inv_delta = 1.0 / delta;
  const Lanes rate = delta_dot * inv_delta;  // delta_dot / delta, 1/s
  const Lanes eta_raw = Lanes{e_first, e_second} * inv_delta;

  // at or beyond the clamp the error is moved onto it and eta_dot = 0: e_dot = e delta_dot/delta
  const ClampedError c0 = Clamp(first, eta_raw[0], e_first, delta[0]);
  const ClampedError c1 = Clamp(second, eta_raw[1], e_second, delta[1]);
  const Lanes eta = {c0.eta, c1.eta};
  const Lanes e = {c0.e, c1.e};
  const Lanes e_rate = e * rate;
  const Lanes e_dot = {c0.clamped ? e_rate[0] : e_dot_first, c1.clamped ? e_rate[1] : e_dot_second};

  const Lanes inv_low = 1.0 / (eta + b_l);
  const Lanes inv_high = 1.0 / (b_u - eta);

  // eq. (23): z = 1/2 ln[(1 + eta/b_l) / (1 - eta/b_u)], as ONE log1p of the ratio minus 1,
  // eta (b_l + b_u) / (b_l (b_u - eta)): z(0) = 0 exactly, full relative accuracy for small
  // eta, and half the logarithms of the two-log1p form (1/2 [log1p(eta/b_l) - log1p(-eta/b_u)])
  const Lanes log1p_arg = eta * ((b_l + b_u) / b_l) * inv_high;

  // zeta = dz/de = g(eta)/(2 delta), g = 1/(eta + b_l) + 1/(b_u - eta)
  const Lanes g = inv_low + inv_high;
  const Lanes g_prime = inv_high * inv_high - inv_low * inv_low;
  const Lanes half_inv_delta = 0.5 * inv_delta;
  const Lanes zeta = g * half_inv_delta;
  const Lanes zeta_inverse = (2.0 * delta) / g;

  // w = e_dot - e delta_dot/delta (z_dot = zeta w, E3), exactly 0 on the clamp (e_dot is that
  // very product there), eta_dot = w/delta, r = d/dt(e delta_dot/delta) =
  // e_dot delta_dot/delta + e (delta_ddot/delta - (delta_dot/delta)^2)
  const Lanes w = e_dot - e_rate;
  const Lanes eta_dot = w * inv_delta;
  const Lanes r = e_dot * rate + e * (delta_ddot * inv_delta - rate * rate);
  const Lanes zeta_dot = -rate * zeta + g_prime * eta_dot * half_inv_delta;

  // every field named: a value-initialised pair would first be zeroed (a rep stos of 240 bytes)
  const auto lane = [&](int i, const ClampedError& c, const PerformanceValue& d) {
    return TransformedError{.e = e[i],
                            .e_dot = e_dot[i],
                            .eta = eta[i],
                            .z = 0.5 * std::log1p(log1p_arg[i]),
                            .zeta = zeta[i],
                            .zeta_dot = zeta_dot[i],
                            .w = w[i],
                            .r = r[i],
                            .zeta_inverse = zeta_inverse[i],
                            .rate = rate[i],
                            .eta_dot = eta_dot[i],
                            .delta = d,
                            .clamped = c.clamped};
  };
  return {lane(0, c0, delta_value.first), lane(1, c1, delta_value.second)};
}

double InverseTransform(const PerformanceEnvelope& env, double z) noexcept {
  // eta = b_u b_l (exp(2z) - 1) / (b_l exp(2z) + b_u); for z > 0 the same with exp(-2z), so that
  // no exponential overflows: eta -> b_u for z -> +inf and -> -b_l for z -> -inf.
  const double b_l = env.beta_lower;
  const double b_u = env.beta_upper;
  if (z <= 0.0) {
    return b_u * b_l * std::expm1(2.0 * z) / (b_l * std::exp(2.0 * z) + b_u);
  }
  return -b_u * b_l * std::expm1(-2.0 * z) / (b_l + b_u * std::exp(-2.0 * z));
}

}  // namespace suspsim
