#pragma once
/// @file error_transform_lanes.h
/// Private: the error transform of both channels (heave, pitch) in lockstep, every field a pair
/// of lanes (lane 0 the first channel), inline. TransformErrors (prescribed_performance.h) is
/// this unpacked into two TransformedError; the PPF controllers call it directly and compute
/// their two channel laws on the lanes too, so that nothing is stored and reloaded between the
/// transform and the law and the compiler drops the fields a law does not use. Lane by lane,
/// the arithmetic is the scalar arithmetic of TransformError: the same bits.

#include <cmath>
#include <utility>

#include "control/simd_lanes.h"
#include "suspsim/control/prescribed_performance.h"

namespace suspsim::detail {

/// The fields of TransformedError (see there), both channels.
struct TransformedLanes {
  Lanes e, e_dot, eta, z, zeta, zeta_dot, w, r, zeta_inverse, rate, eta_dot;
  bool clamped_first, clamped_second;
};

/// delta, delta_dot and delta_ddot of both channels (eq. 15), lane by lane.
struct PerformanceLanes {
  Lanes delta, delta_dot, delta_ddot;
};

inline PerformanceLanes ToLanes(const PerformanceValuePair& v) noexcept {
  return {.delta = Lanes{v.first.delta, v.second.delta},
          .delta_dot = Lanes{v.first.delta_dot, v.second.delta_dot},
          .delta_ddot = Lanes{v.first.delta_ddot, v.second.delta_ddot}};
}

/// Both envelopes at t_s, equal bit for bit to Evaluate of the pair: one exponential when
/// they decay at the same rate (the paper's do).
inline PerformanceLanes EvaluateLanes(const PerformanceFunction& first,
                                      const PerformanceFunction& second, double t_s) noexcept {
  const double decay_first = std::exp(-first.rate_per_s * t_s);
  const double decay_second =
      second.rate_per_s == first.rate_per_s ? decay_first : std::exp(-second.rate_per_s * t_s);
  const Lanes rate = {first.rate_per_s, second.rate_per_s};
  const Lanes decaying = Lanes{first.delta_0 - first.delta_inf, second.delta_0 - second.delta_inf} *
                         Lanes{decay_first, decay_second};
  return {.delta = decaying + Lanes{first.delta_inf, second.delta_inf},
          .delta_dot = -rate * decaying,
          .delta_ddot = rate * rate * decaying};
}

/// One channel's clamp of eta = e/delta to (-f b_l, f b_u): at or beyond it, eta is set to the
/// bound and e = eta delta. The comparisons are written so that a NaN error also lands on the
/// clamp: whatever the input, the transform stays finite.
/// With a knee (eta_knee_fraction k > 0) the smooth saturation instead: the identity inside
/// k times the bounds, beyond it k H + (1 - k) H tanh((eta - k H)/((1 - k) H)) towards the bound
/// H (C2 at the knee: the tanh has slope 1 and no curvature at 0), with its slope d eta_s/d eta;
/// a NaN error goes to the upper bound with slope 0, as with the clamp. `clamped` says that the
/// raw eta reached the clamp's bound (the envelope was left) in both forms.
struct ClampedError {
  double eta;
  double e;
  bool clamped;
  double slope{0.0};  ///< d eta_s / d eta of the smooth saturation (unused by the clamp)
};
inline ClampedError ClampToEnvelope(const PerformanceEnvelope& env, double eta, double e,
                                    double delta) noexcept {
  const double eta_high = env.eta_clamp_fraction * env.beta_upper;
  const double eta_low = -env.eta_clamp_fraction * env.beta_lower;
  if (env.eta_knee_fraction > 0.0) {
    const double k = env.eta_knee_fraction;
    if (eta != eta) return {eta_high, eta_high * delta, true, 0.0};
    const auto beyond = [&](double excess, double bound) {  // excess > 0 beyond k bound
      const double span = (1.0 - k) * bound;
      const double t = std::tanh(excess / span);
      return std::pair{k * bound + span * t, 1.0 - t * t};
    };
    if (eta > k * eta_high) {
      const auto [s, slope] = beyond(eta - k * eta_high, eta_high);
      return {s, s * delta, !(eta < eta_high), slope};
    }
    if (eta < k * eta_low) {
      const auto [s, slope] = beyond(k * eta_low - eta, -eta_low);
      return {-s, -s * delta, !(eta > eta_low), slope};
    }
    return {eta, e, false, 1.0};
  }
  if (!(eta < eta_high)) return {eta_high, eta_high * delta, true};
  if (!(eta > eta_low)) return {eta_low, eta_low * delta, true};
  return {eta, e, false};
}

/// The rate of the error the law uses: with the clamp, e delta_dot/delta on it (eta_dot = 0)
/// and the raw rate inside; with the smooth saturation, the chain rule: d/dt(eta_s delta) =
/// slope (e_dot - e delta_dot/delta) + e_s delta_dot/delta, the raw error's w scaled by the slope.
inline double UsedErrorRate(const PerformanceEnvelope& env, const ClampedError& c, double e_raw,
                            double e_dot_raw, double rate, double used_rate) noexcept {
  if (env.eta_knee_fraction > 0.0 && c.slope > 0.0) {
    if (c.slope == 1.0) return e_dot_raw;  // inside the knee: the raw error itself
    return c.slope * (e_dot_raw - e_raw * rate) + used_rate;
  }
  return c.clamped || env.eta_knee_fraction > 0.0 ? used_rate : e_dot_raw;
}

inline TransformedLanes TransformLanes(const PerformanceEnvelope& first,
                                       const PerformanceEnvelope& second,
                                       const PerformanceLanes& delta_value, double e_first,
                                       double e_dot_first, double e_second,
                                       double e_dot_second) noexcept {
  const Lanes delta = delta_value.delta;
  const Lanes delta_dot = delta_value.delta_dot;
  const Lanes delta_ddot = delta_value.delta_ddot;
  const Lanes b_l = {first.beta_lower, second.beta_lower};
  const Lanes b_u = {first.beta_upper, second.beta_upper};

  // the only divisions of the transform, each one divpd for both channels: 1/delta (the time
  // ratios delta_dot/delta and delta_ddot/delta become products), 1/(eta + b_l), 1/(b_u - eta),
  // the constant (b_l + b_u)/b_l (off the critical path) and 1/zeta for the laws
  const Lanes inv_delta = 1.0 / delta;
  const Lanes rate = delta_dot * inv_delta;  // delta_dot / delta, 1/s
  const Lanes eta_raw = Lanes{e_first, e_second} * inv_delta;

  // at or beyond the clamp the error is moved onto it and eta_dot = 0: e_dot = e delta_dot/delta
  const ClampedError c0 = ClampToEnvelope(first, eta_raw[0], e_first, delta[0]);
  const ClampedError c1 = ClampToEnvelope(second, eta_raw[1], e_second, delta[1]);
  const Lanes eta = {c0.eta, c1.eta};
  const Lanes e = {c0.e, c1.e};
  const Lanes e_rate = e * rate;
  const Lanes e_dot = {UsedErrorRate(first, c0, e_first, e_dot_first, rate[0], e_rate[0]),
                       UsedErrorRate(second, c1, e_second, e_dot_second, rate[1], e_rate[1])};

  const Lanes inv_low = 1.0 / (eta + b_l);
  const Lanes inv_high = 1.0 / (b_u - eta);

  // eq. (23): z = 1/2 ln[(1 + eta/b_l) / (1 - eta/b_u)], as ONE log1p of the ratio minus 1,
  // eta (b_l + b_u) / (b_l (b_u - eta)): z(0) = 0 exactly, full relative accuracy for small
  // eta, and half the logarithms of the two-log1p form (1/2 [log1p(eta/b_l) - log1p(-eta/b_u)])
  const Lanes log1p_arg = eta * ((b_l + b_u) / b_l) * inv_high;
  const Lanes z = {0.5 * std::log1p(log1p_arg[0]), 0.5 * std::log1p(log1p_arg[1])};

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

  return {.e = e,
          .e_dot = e_dot,
          .eta = eta,
          .z = z,
          .zeta = zeta,
          .zeta_dot = zeta_dot,
          .w = w,
          .r = r,
          .zeta_inverse = zeta_inverse,
          .rate = rate,
          .eta_dot = eta_dot,
          .clamped_first = c0.clamped,
          .clamped_second = c1.clamped};
}

}  // namespace suspsim::detail
