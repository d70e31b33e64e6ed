#pragma once
/// @file hook_damping.h
/// Skyhook, groundhook and hybrid damping, the baselines of the active-suspension literature,
/// realised by the active actuators (not a semi-active damper: the force may have any sign).
/// Per axle, with the body's vertical velocity over the axle v_b and the wheel's velocity v_w:
///
///   F = -c_sky v_b + c_ground v_w        (positive pushes the body up, the wheel down)
///
/// Skyhook (Karnopp, Crosby and Harwood 1974) is a damper from the body to an inertial "sky":
/// c_ground = 0. Groundhook (Valasek et al. 1997) is a damper from the wheel to the ground: the
/// force on the wheel is -c_ground v_w, so c_sky = 0. Hybrid (Ahmadian, Song and Reichert
/// 2004) blends both with a share alpha: c_sky = alpha G, c_ground = (1 - alpha) G. v_b uses the
/// nominal axle distances and small-angle arms (front v_z - c psi_dot, rear v_z + d psi_dot: psi
/// > 0 lowers the front). The axle forces are returned as the virtual channels of eq. (2), which
/// the simulator's allocation (eq. 42, same nominal distances) splits back into the two forces.

#include "suspsim/control/controller.h"

namespace suspsim {

/// Skyhook damping coefficients (N s/m). The default, 4000, is about 0.7 of the critical
/// damping of each axle's body mode on the nominal car (2 sqrt(k_s m_axle) = 6325 front,
/// 5657 rear, with the static axle shares of the sprung mass).
struct SkyhookGains {
  double front_Ns_per_m{4000.0};
  double rear_Ns_per_m{4000.0};
  bool operator==(const SkyhookGains&) const = default;
};

/// Groundhook damping coefficients (N s/m). The default, 2500, adds about 0.3 of the critical
/// damping of the wheel-hop modes (2 sqrt((k_s + k_t) m_u) = 8124 front, 9274 rear) to the
/// passive dampers' 0.17.
struct GroundhookGains {
  double front_Ns_per_m{2500.0};
  double rear_Ns_per_m{2500.0};
  bool operator==(const GroundhookGains&) const = default;
};

/// Hybrid damping: the gain G per axle (N s/m) and the skyhook share alpha in [0, 1]
/// (alpha = 1 is skyhook, 0 is groundhook; 0.5, the default, weighs body and wheel equally).
struct HybridHookGains {
  double front_Ns_per_m{4000.0};
  double rear_Ns_per_m{4000.0};
  double alpha{0.5};
  bool operator==(const HybridHookGains&) const = default;
};

/// Throw ValidationError naming the field unless every coefficient is finite and >= 0 (and
/// alpha in [0, 1]).
void Validate(const SkyhookGains& gains);
void Validate(const GroundhookGains& gains);
void Validate(const HybridHookGains& gains);

/// The four coefficients of the law above (N s/m).
struct HookCoefficients {
  double sky_front_Ns_per_m{};
  double sky_rear_Ns_per_m{};
  double ground_front_Ns_per_m{};
  double ground_rear_Ns_per_m{};
  bool operator==(const HookCoefficients&) const = default;
};
HookCoefficients CoefficientsOf(const SkyhookGains& gains) noexcept;
HookCoefficients CoefficientsOf(const GroundhookGains& gains) noexcept;
HookCoefficients CoefficientsOf(const HybridHookGains& gains) noexcept;

/// The per-axle forces of the hook law (N), from the measured state and the nominal c, d.
WheelForces HookForces(const HookCoefficients& k, const HalfCarState& x, double c_m,
                       double d_m) noexcept;

class HookDamping {
 public:
  using State = std::array<double, 0>;
  using Measurement = suspsim::Measurement;
  /// Validates the coefficients (>= 0) and the nominal parameters (throws).
  HookDamping(const HookCoefficients& coefficients, const HalfCarParams& nominal);
  State InitialState() const noexcept { return {}; }
  /// Signals: v_body_front_m_per_s, v_body_rear_m_per_s, force_front_N, force_rear_N.
  ControlOutput Compute(const Measurement& y, const State& s, State& s_dot) const noexcept;
  std::span<const std::string_view> SignalNames() const noexcept;
  std::span<const std::string_view> StateNames() const noexcept { return {}; }
  const HalfCarParams& nominal() const noexcept { return nominal_; }
  const HookCoefficients& coefficients() const noexcept { return k_; }

 private:
  HookCoefficients k_;
  HalfCarParams nominal_;
};

}  // namespace suspsim
