#pragma once
/// @file prescribed_performance.h
/// The prescribed performance function (eq. 15) and the error transform of eqs. (17)-(20),
/// (23)-(24) with the corrections of errata E3 and E10.

namespace suspsim {

/// delta(t) = (delta_0 - delta_inf) exp(-gamma t) + delta_inf, in the unit of the error.
struct PerformanceFunction {
  double delta_0{0.058};
  double delta_inf{0.006};
  double rate_per_s{1.2};  ///< gamma
  bool operator==(const PerformanceFunction&) const = default;
};

/// delta and its first two time derivatives.
struct PerformanceValue {
  double delta{};
  double delta_dot{};
  double delta_ddot{};
};
PerformanceValue Evaluate(const PerformanceFunction& f, double t_s) noexcept;

/// delta of two channels at one instant, equal to Evaluate of each, with one exponential when
/// both decay at the same rate (the paper's envelopes do): a control step needs both.
struct PerformanceValuePair {
  PerformanceValue first;
  PerformanceValue second;
};
PerformanceValuePair Evaluate(const PerformanceFunction& first, const PerformanceFunction& second,
                              double t_s) noexcept;

/// Throws ValidationError (validation_error.h) unless delta_0 > delta_inf > 0 and gamma > 0
/// (all finite). The key is "<name>.delta_0" etc. (name may be empty).
void Validate(const PerformanceFunction& f, const char* name);

/// The envelope of one channel: -beta_lower delta(t) < e < beta_upper delta(t) (eq. 16).
struct PerformanceEnvelope {
  PerformanceFunction delta;
  double beta_lower{0.98};
  double beta_upper{0.98};
  double eta_clamp_fraction{0.999};  ///< eta is clamped at this fraction of beta (never NaN)
  /// 0: the clamp (errata C), discontinuous in eta_dot where it engages. In (0, 1): a smooth
  /// saturation instead, eta the identity up to this fraction k of the clamp's bound f b and
  /// k f b + (1 - k) f b tanh((eta - k f b)/((1 - k) f b)) beyond it (likewise below), so that the
  /// transformed error and its rate are continuous in the raw error (twice differentiable).
  double eta_knee_fraction{0.0};
  bool operator==(const PerformanceEnvelope&) const = default;
};
/// Throws ValidationError unless the function is valid, both betas are finite and > 0,
/// 0 < eta_clamp_fraction < 1 and 0 <= eta_knee_fraction < 1. The keys are those of a scenario
/// file, under `name` (may be empty): "<name>.delta_0" (the function's keys sit beside the betas),
/// "<name>.beta_lower", ...
void Validate(const PerformanceEnvelope& env, const char* name);

/// Everything the PPF laws need from one channel's error, at one instant.
/// e is the tracking error, w = e_dot - e delta_dot/delta, r = d/dt(e delta_dot/delta).
struct TransformedError {
  double e{};         ///< error used by the law (clamped to the envelope when outside)
  double e_dot{};     ///< its rate (e delta_dot/delta while clamped: eta_dot = 0)
  double eta{};       ///< e / delta
  double z{};         ///< eq. (23): 1/2 ln((eta + b_l)/(b_u - eta)) - 1/2 ln(b_l/b_u)
  double zeta{};      ///< dz/de = (1/(2 delta)) (1/(eta + b_l) + 1/(b_u - eta)), unit 1/[e]
  double zeta_dot{};  ///< d zeta / dt
  double w{};         ///< e_dot - e delta_dot/delta;  z_dot = zeta w (eq. 24 corrected, E3)
  double r{};         ///< d/dt (e delta_dot / delta)
  // by-products the laws would otherwise divide for again (a division costs as much as ten
  // multiplications, and a control step used to spend most of its time in them)
  double zeta_inverse{};  ///< 1/zeta = 2 delta/g(eta), unit [e]
  double rate{};          ///< delta_dot/delta, 1/s
  double eta_dot{};       ///< w/delta, 1/s (0 while clamped)
  PerformanceValue delta;
  bool clamped{false};  ///< the raw error reached the clamp (the envelope was left)
};
/// Clamp: when eta >= f b_u or eta <= -f b_l (f = eta_clamp_fraction), eta is set to that bound,
/// e = eta delta, e_dot = e delta_dot/delta, w = 0 and clamped = true. A NaN or infinite e is
/// treated the same way (NaN goes to the upper bound), so every output is finite for any e and
/// finite e_dot. zeta_dot = -(delta_dot/delta) zeta + g'(eta) eta_dot/(2 delta), with
/// g(eta) = 1/(eta + b_l) + 1/(b_u - eta) and eta_dot = w/delta.
TransformedError TransformError(const PerformanceEnvelope& env, double t_s, double e,
                                double e_dot) noexcept;
/// The same with delta(t) already evaluated (Evaluate(env.delta, t_s) or the pair above).
TransformedError TransformError(const PerformanceEnvelope& env, const PerformanceValue& delta,
                                double e, double e_dot) noexcept;

/// Both channels of a control step (heave, pitch) at once, equal bit for bit to TransformError
/// of each: the two go through the same arithmetic in lockstep, as the two lanes of SSE2
/// registers (one divpd gives both channels' division for the price of one). The single-channel
/// TransformError is this function with the channel in both lanes.
struct TransformedErrorPair {
  TransformedError first;
  TransformedError second;
};
TransformedErrorPair TransformErrors(const PerformanceEnvelope& first,
                                     const PerformanceEnvelope& second,
                                     const PerformanceValuePair& delta, double e_first,
                                     double e_dot_first, double e_second,
                                     double e_dot_second) noexcept;
/// The same at time t_s, with both delta(t) from the pair Evaluate (one exponential when the
/// envelopes decay at the same rate): what a control step of the PPF laws starts with.
TransformedErrorPair TransformErrors(const PerformanceEnvelope& first,
                                     const PerformanceEnvelope& second, double t_s, double e_first,
                                     double e_dot_first, double e_second,
                                     double e_dot_second) noexcept;

/// Q(z) of eq. (17) with the offset of (23), such that e = delta Q(z) inverts TransformError:
/// eta = (b_u b_l (exp(2 z) - 1)) / (b_l exp(2 z) + b_u). Returns eta (multiply by delta(t) for
/// e). Equals the printed Q of eq. (17) evaluated at z + 1/2 ln(b_l/b_u) (errata E10). Never
/// overflows: tends to b_u as z -> +inf and to -b_l as z -> -inf.
double InverseTransform(const PerformanceEnvelope& env, double z) noexcept;

}  // namespace suspsim
