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
  TransformedError out;
  out.delta = delta_value;
  const double delta = out.delta.delta;
  const double rate = out.delta.delta_dot / delta;  // delta_dot / delta, 1/s
  const double b_l = env.beta_lower;
  const double b_u = env.beta_upper;

  // clamp eta = e/delta to (-f b_l, f b_u); at or beyond the clamp the error is moved onto it
  // and eta_dot = 0 (e_dot = e delta_dot/delta). The comparisons are written so that a NaN
  // error also lands on the clamp: whatever the input, the transform stays finite.
  double eta = e / delta;
  const double eta_high = env.eta_clamp_fraction * b_u;
  const double eta_low = -env.eta_clamp_fraction * b_l;
  if (!(eta < eta_high)) {
    eta = eta_high;
    out.clamped = true;
  } else if (!(eta > eta_low)) {
    eta = eta_low;
    out.clamped = true;
  }
  if (out.clamped) {
    e = eta * delta;
    e_dot = e * rate;
  }
  out.e = e;
  out.e_dot = e_dot;
  out.eta = eta;

  const double inv_low = 1.0 / (eta + b_l);
  const double inv_high = 1.0 / (b_u - eta);

  // eq. (23): z = 1/2 ln[(1 + eta/b_l) / (1 - eta/b_u)], as ONE log1p of the ratio minus 1,
  // eta (b_l + b_u) / (b_l (b_u - eta)): z(0) = 0 exactly, full relative accuracy for small
  // eta, and half the logarithms of the two-log1p form (1/2 [log1p(eta/b_l) - log1p(-eta/b_u)])
  out.z = 0.5 * std::log1p(eta * ((b_l + b_u) / b_l) * inv_high);

  // zeta = dz/de = g(eta)/(2 delta), g = 1/(eta + b_l) + 1/(b_u - eta)
  const double g = inv_low + inv_high;
  const double g_prime = inv_high * inv_high - inv_low * inv_low;
  out.zeta = g / (2.0 * delta);

  // w = e_dot - e delta_dot/delta (z_dot = zeta w, E3), eta_dot = w/delta,
  // r = d/dt(e delta_dot/delta) = e_dot delta_dot/delta + e (delta_ddot/delta -
  // (delta_dot/delta)^2)
  out.w = out.clamped ? 0.0 : e_dot - e * rate;
  const double eta_dot = out.w / delta;
  out.r = e_dot * rate + e * (out.delta.delta_ddot / delta - rate * rate);
  out.zeta_dot = -rate * out.zeta + g_prime * eta_dot / (2.0 * delta);
  return out;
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
