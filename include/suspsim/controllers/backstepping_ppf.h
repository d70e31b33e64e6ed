#pragma once
/// @file backstepping_ppf.h
/// Back-PPF (errata notes, section C): backstepping on the transformed error z of eq. (23).
/// alpha = e delta_dot/delta - k1 z/zeta, s = e_dot - alpha,
/// e_ddot = alpha_dot - zeta z - k2 s, so that V = z^2/2 + s^2/2 has V_dot = -k1 z^2 - k2 s^2.
/// F_v* = SF + m e1_ddot, F_psi* = -M_s + I e2_ddot, with nominal parameters.

#include "suspsim/controller.h"
#include "suspsim/prescribed_performance.h"

namespace suspsim {

struct BacksteppingPpfGains {
  double k1_per_s{40.0};
  double k2_per_s{60.0};
  PerformanceEnvelope heave{{0.058, 0.006, 1.2}, 0.98, 0.98, 0.999};             ///< metres
  PerformanceEnvelope pitch{{0.1 * 3.141592653589793, 0.01 * 3.141592653589793, 1.2},
                            0.98, 0.98, 0.999};                                  ///< radians
  bool operator==(const BacksteppingPpfGains&) const = default;
};
void Validate(const BacksteppingPpfGains& gains);

class BacksteppingPpf {
 public:
  using State = std::array<double, 0>;
  BacksteppingPpf(const BacksteppingPpfGains& gains, const HalfCarParams& nominal);
  State InitialState() const noexcept { return {}; }
  /// Signals: z1, z2 (transformed errors), s1 (m/s), s2 (rad/s), V (Lyapunov function).
  ControlOutput Compute(const Measurement& y, const State& s, State& s_dot) const noexcept;
  std::span<const std::string_view> SignalNames() const noexcept;
  std::span<const std::string_view> StateNames() const noexcept { return {}; }

 private:
  BacksteppingPpfGains gains_;
  HalfCarParams nominal_;
};

}  // namespace suspsim
