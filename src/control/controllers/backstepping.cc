#include "suspsim/control/controllers/backstepping.h"
#include "base/require.h"
#include "suspsim/vehicle/detail/half_car_inline.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace suspsim {
namespace {

using detail::RequirePositive;

constexpr std::array<std::string_view, 4> kSignalNames{"s1_m_per_s", "s2_rad_per_s", "v1", "v2"};

}  // namespace

void Validate(const BacksteppingGains& gains) {
  RequirePositive(gains.k1_per_s, "k1_per_s");
  RequirePositive(gains.k2_per_s, "k2_per_s");
}

Backstepping::Backstepping(const BacksteppingGains& gains, const HalfCarParams& nominal)
    : gains_(gains), nominal_(nominal) {
  Validate(gains_);
  Validate(nominal_);
}

ControlOutput Backstepping::Compute(const Measurement& y, const State&, State&) const noexcept {
  const double k1 = gains_.k1_per_s;
  const double k2 = gains_.k2_per_s;
  const BodyLoads loads = detail::SuspensionBodyLoadsOf(nominal_, y.x);

  // per channel: alpha = -k1 e, s = e_dot - alpha, and the error acceleration that gives
  // V_dot = -k1 e^2 - k2 s^2 for V = (e^2 + s^2)/2: e_ddot = -e - k1 e_dot - k2 s
  const double e1 = y.x[kZs];
  const double e1_dot = y.x[kZsDot];
  const double s1 = e1_dot + k1 * e1;
  const double e1_ddot = -e1 - k1 * e1_dot - k2 * s1;

  const double e2 = y.x[kPitch];
  const double e2_dot = y.x[kPitchDot];
  const double s2 = e2_dot + k1 * e2;
  const double e2_ddot = -e2 - k1 * e2_dot - k2 * s2;

  // invert the nominal body equations (21): m x2_dot = F_v - SF, I x4_dot = F_psi + M_s
  ControlOutput out;
  out.command.heave_N = loads.heave_N + nominal_.sprung_mass_kg * e1_ddot;
  out.command.pitch_Nm = -loads.pitch_Nm + nominal_.pitch_inertia_kg_m2 * e2_ddot;
  out.signals[0] = s1;
  out.signals[1] = s2;
  out.signals[2] = 0.5 * (e1 * e1 + s1 * s1);
  out.signals[3] = 0.5 * (e2 * e2 + s2 * s2);
  return out;
}

std::span<const std::string_view> Backstepping::SignalNames() const noexcept {
  return kSignalNames;
}

}  // namespace suspsim
