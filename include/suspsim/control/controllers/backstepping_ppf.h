#pragma once
/// @file backstepping_ppf.h
/// Back-PPF (the paper gives no law; our definition, docs/model.md section 8): backstepping on
/// the transformed error z of eq. (23).
/// alpha = e delta_dot/delta - k1 z/zeta, s = e_dot - alpha,
/// e_ddot = alpha_dot - zeta z - k2 s, so that V = z^2/2 + s^2/2 has V_dot = -k1 z^2 - k2 s^2.
/// F_v* = SF + m e1_ddot, F_psi* = -M_s + I e2_ddot, with nominal parameters.

#include "suspsim/control/controller.h"
#include "suspsim/control/prescribed_performance.h"

namespace suspsim {

struct BacksteppingPpfGains {
  double k1_per_s{40.0};
  double k2_per_s{60.0};
  PerformanceEnvelope heave{{0.058, 0.006, 1.2}, 0.98, 0.98, 0.999};  ///< metres
  PerformanceEnvelope pitch{
      {0.1 * 3.141592653589793, 0.01 * 3.141592653589793, 1.2}, 0.98, 0.98, 0.999};  ///< radians
  bool operator==(const BacksteppingPpfGains&) const = default;
};
/// Throws std::invalid_argument naming the field unless k1, k2 are finite and > 0 and both
/// envelopes are valid (field names prefixed "heave." / "pitch.").
void Validate(const BacksteppingPpfGains& gains);

class BacksteppingPpf {
 public:
  using State = std::array<double, 0>;
  using Measurement = suspsim::Measurement;
  BacksteppingPpf(const BacksteppingPpfGains& gains, const HalfCarParams& nominal);
  State InitialState() const noexcept { return {}; }
  /// Signals (CSV names), per channel 1 = heave, 2 = pitch:
  ///   z1, z2            transformed errors of eq. (23), dimensionless
  ///   s1_m_per_s, s2_rad_per_s   s = e_dot - alpha
  ///   v1, v2            V_i = (z_i^2 + s_i^2)/2 (SI numbers, mixed units); on the nominal plant
  ///                     v_i_dot = -k1 z_i^2 - k2 s_i^2 exactly
  ///   eta1, eta2        e/delta (clamped), dimensionless; the envelope is -beta_l < eta < beta_u
  ///   zeta1_per_m, zeta2_per_rad   zeta = dz/de
  /// Both channels use the clamped TransformedError; while clamped, e_dot is replaced by
  /// e delta_dot/delta (eta_dot = 0), so the law no longer sees the measured error rate.
  ControlOutput Compute(const Measurement& y, const State& s, State& s_dot) const noexcept;
  std::span<const std::string_view> SignalNames() const noexcept;
  /// The nominal parameters it was built from; the simulator splits its command by their
  /// axle distances (eq. 42 is the controller's allocation).
  const HalfCarParams& nominal() const noexcept { return nominal_; }
  std::span<const std::string_view> StateNames() const noexcept { return {}; }

 private:
  BacksteppingPpfGains gains_;
  HalfCarParams nominal_;
};

}  // namespace suspsim
