#include "suspsim/control/controllers/hook_damping.h"

#include <array>
#include <cmath>

#include "base/require.h"

namespace suspsim {
namespace {

using detail::RequireNonNegative;

constexpr std::array<std::string_view, 4> kSignalNames{
    "v_body_front_m_per_s", "v_body_rear_m_per_s", "force_front_N", "force_rear_N"};

}  // namespace

void Validate(const SkyhookGains& gains) {
  RequireNonNegative(gains.front_Ns_per_m, "front_Ns_per_m");
  RequireNonNegative(gains.rear_Ns_per_m, "rear_Ns_per_m");
}

void Validate(const GroundhookGains& gains) {
  RequireNonNegative(gains.front_Ns_per_m, "front_Ns_per_m");
  RequireNonNegative(gains.rear_Ns_per_m, "rear_Ns_per_m");
}

void Validate(const HybridHookGains& gains) {
  RequireNonNegative(gains.front_Ns_per_m, "front_Ns_per_m");
  RequireNonNegative(gains.rear_Ns_per_m, "rear_Ns_per_m");
  if (!(gains.alpha >= 0.0 && gains.alpha <= 1.0)) {
    throw ValidationError("alpha", detail::ValueText(gains.alpha), "must be in [0, 1]");
  }
}

HookCoefficients CoefficientsOf(const SkyhookGains& gains) noexcept {
  return {.sky_front_Ns_per_m = gains.front_Ns_per_m, .sky_rear_Ns_per_m = gains.rear_Ns_per_m};
}

HookCoefficients CoefficientsOf(const GroundhookGains& gains) noexcept {
  return {.ground_front_Ns_per_m = gains.front_Ns_per_m,
          .ground_rear_Ns_per_m = gains.rear_Ns_per_m};
}

HookCoefficients CoefficientsOf(const HybridHookGains& gains) noexcept {
  const double ground_share = 1.0 - gains.alpha;
  return {.sky_front_Ns_per_m = gains.alpha * gains.front_Ns_per_m,
          .sky_rear_Ns_per_m = gains.alpha * gains.rear_Ns_per_m,
          .ground_front_Ns_per_m = ground_share * gains.front_Ns_per_m,
          .ground_rear_Ns_per_m = ground_share * gains.rear_Ns_per_m};
}

WheelForces HookForces(const HookCoefficients& k, const HalfCarState& x, double c_m,
                       double d_m) noexcept {
  // the body's vertical velocity over each axle, small-angle arms (psi > 0 lowers the front)
  const double v_front = x[kZsDot] - c_m * x[kPitchDot];
  const double v_rear = x[kZsDot] + d_m * x[kPitchDot];
  return {.front_N = -k.sky_front_Ns_per_m * v_front + k.ground_front_Ns_per_m * x[kZufDot],
          .rear_N = -k.sky_rear_Ns_per_m * v_rear + k.ground_rear_Ns_per_m * x[kZurDot]};
}

HookDamping::HookDamping(const HookCoefficients& coefficients, const HalfCarParams& nominal)
    : k_(coefficients), nominal_(nominal) {
  RequireNonNegative(k_.sky_front_Ns_per_m, "sky_front_Ns_per_m");
  RequireNonNegative(k_.sky_rear_Ns_per_m, "sky_rear_Ns_per_m");
  RequireNonNegative(k_.ground_front_Ns_per_m, "ground_front_Ns_per_m");
  RequireNonNegative(k_.ground_rear_Ns_per_m, "ground_rear_Ns_per_m");
  Validate(nominal_);
}

ControlOutput HookDamping::Compute(const Measurement& y, const State&, State&) const noexcept {
  const double c = nominal_.cg_to_front_axle_m;
  const double d = nominal_.cg_to_rear_axle_m;
  const WheelForces u = HookForces(k_, y.x, c, d);
  ControlOutput out;
  out.command = CombineForces(u, c, d);
  out.signals[0] = y.x[kZsDot] - c * y.x[kPitchDot];
  out.signals[1] = y.x[kZsDot] + d * y.x[kPitchDot];
  out.signals[2] = u.front_N;
  out.signals[3] = u.rear_N;
  return out;
}

std::span<const std::string_view> HookDamping::SignalNames() const noexcept { return kSignalNames; }

}  // namespace suspsim
