#pragma once
/// @file backstepping.h
/// Classical two-step backstepping per channel (the paper gives no law; this definition is ours,
/// docs/model.md section 8, checked in docs/errata.md section C):
/// alpha = -k1 e, s = e_dot - alpha, V = e^2/2 + s^2/2, V_dot = -k1 e^2 - k2 s^2, hence
/// F_v* = SF + m [-(1 + k1 k2) z_s - (k1 + k2) z_s_dot],
/// F_psi* = -M_s + I [-(1 + k1 k2) psi - (k1 + k2) psi_dot], with nominal m, I, SF, M_s.

#include "suspsim/control/controller.h"

namespace suspsim {

struct BacksteppingGains {
  double k1_per_s{40.0};  ///< first-step gain (both channels)
  double k2_per_s{60.0};  ///< second-step gain (both channels)
  bool operator==(const BacksteppingGains&) const = default;
};
/// Throws std::invalid_argument naming the field unless k1, k2 are finite and > 0.
void Validate(const BacksteppingGains& gains);

class Backstepping {
 public:
  using State = std::array<double, 0>;
  using Measurement = suspsim::Measurement;
  /// Validates gains and nominal parameters (throws std::invalid_argument).
  Backstepping(const BacksteppingGains& gains, const HalfCarParams& nominal);
  State InitialState() const noexcept { return {}; }
  /// Signals (CSV names): s1_m_per_s = z_s_dot + k1 z_s, s2_rad_per_s = psi_dot + k1 psi,
  /// v1 = (z_s^2 + s1^2)/2, v2 = (psi^2 + s2^2)/2 (per-channel Lyapunov functions, SI numbers;
  /// the units are mixed, as in every backstepping V). On the nominal plant v_i_dot =
  /// -k1 e_i^2 - k2 s_i^2.
  ControlOutput Compute(const Measurement& y, const State& s, State& s_dot) const noexcept;
  std::span<const std::string_view> SignalNames() const noexcept;
  /// The nominal parameters it was built from; the simulator splits its command by their
  /// axle distances (eq. 42 is the controller's allocation).
  const HalfCarParams& nominal() const noexcept { return nominal_; }
  std::span<const std::string_view> StateNames() const noexcept { return {}; }

 private:
  BacksteppingGains gains_;
  HalfCarParams nominal_;
};

}  // namespace suspsim
