#include "suspsim/control/prescribed_performance.h"
#include "base/require.h"
#include "control/error_transform_lanes.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace suspsim {
namespace {

using detail::ValueText;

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
  const detail::PerformanceLanes v = detail::EvaluateLanes(first, second, t_s);
  return {{v.delta[0], v.delta_dot[0], v.delta_ddot[0]},
          {v.delta[1], v.delta_dot[1], v.delta_ddot[1]}};
}

void Validate(const PerformanceFunction& f, const char* name) {
  if (!std::isfinite(f.delta_inf) || f.delta_inf <= 0.0) {
    throw ValidationError(Field(name, "delta_inf"), ValueText(f.delta_inf),
                          "must be finite and > 0");
  }
  if (!std::isfinite(f.delta_0) || f.delta_0 <= f.delta_inf) {
    throw ValidationError(Field(name, "delta_0"), ValueText(f.delta_0),
                          fmt::format("must be finite and > delta_inf = {}", f.delta_inf));
  }
  if (!std::isfinite(f.rate_per_s) || f.rate_per_s <= 0.0) {
    throw ValidationError(Field(name, "rate_per_s"), ValueText(f.rate_per_s),
                          "must be finite and > 0");
  }
}

void Validate(const PerformanceEnvelope& env, const char* name) {
  // The performance function's keys sit beside the betas in a scenario file (field_list.h),
  // so they are named without a "delta." of their own.
  Validate(env.delta, name);
  if (!std::isfinite(env.beta_lower) || env.beta_lower <= 0.0) {
    throw ValidationError(Field(name, "beta_lower"), ValueText(env.beta_lower),
                          "must be finite and > 0");
  }
  if (!std::isfinite(env.beta_upper) || env.beta_upper <= 0.0) {
    throw ValidationError(Field(name, "beta_upper"), ValueText(env.beta_upper),
                          "must be finite and > 0");
  }
  if (!(env.eta_clamp_fraction > 0.0 && env.eta_clamp_fraction < 1.0)) {
    throw ValidationError(Field(name, "eta_clamp_fraction"), ValueText(env.eta_clamp_fraction),
                          "must be in (0, 1)");
  }
  if (!(env.eta_knee_fraction >= 0.0 && env.eta_knee_fraction < 1.0)) {
    throw ValidationError(Field(name, "eta_knee_fraction"), ValueText(env.eta_knee_fraction),
                          "must be in [0, 1) (0: the clamp)");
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

TransformedErrorPair TransformErrors(const PerformanceEnvelope& first,
                                     const PerformanceEnvelope& second,
                                     const PerformanceValuePair& delta_value, double e_first,
                                     double e_dot_first, double e_second,
                                     double e_dot_second) noexcept {
  const detail::TransformedLanes t = detail::TransformLanes(
      first, second, detail::ToLanes(delta_value), e_first, e_dot_first, e_second, e_dot_second);
  // every field named: a value-initialised pair would first be zeroed (a rep stos of 240 bytes)
  const auto lane = [&](int i, bool clamped, const PerformanceValue& d) {
    return TransformedError{.e = t.e[i],
                            .e_dot = t.e_dot[i],
                            .eta = t.eta[i],
                            .z = t.z[i],
                            .zeta = t.zeta[i],
                            .zeta_dot = t.zeta_dot[i],
                            .w = t.w[i],
                            .r = t.r[i],
                            .zeta_inverse = t.zeta_inverse[i],
                            .rate = t.rate[i],
                            .eta_dot = t.eta_dot[i],
                            .delta = d,
                            .clamped = clamped};
  };
  return {lane(0, t.clamped_first, delta_value.first),
          lane(1, t.clamped_second, delta_value.second)};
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
