#include "suspsim/control/controllers/backstepping_ppf.h"
#include "base/require.h"
#include "control/error_transform_lanes.h"
#include "suspsim/vehicle/detail/half_car_inline.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace suspsim {
namespace {

using detail::RequirePositive;

constexpr std::array<std::string_view, 10> kSignalNames{
    "z1", "z2",   "s1_m_per_s", "s2_rad_per_s", "v1",
    "v2", "eta1", "eta2",       "zeta1_per_m",  "zeta2_per_rad"};

using detail::Lanes;

/// Back-PPF of both channels (lane 0 heave, lane 1 pitch): the error acceleration and the
/// logged signals. On the lanes the arithmetic is each channel's scalar law, bit for bit.
struct ChannelLaws {
  Lanes e_ddot;  ///< commanded error acceleration, [e]/s^2
  Lanes s;       ///< s = e_dot - alpha, [e]/s
  Lanes v;       ///< (z^2 + s^2)/2
};

ChannelLaws BackPpfChannels(const detail::TransformedLanes& te, double k1, double k2) noexcept {
  // alpha = e delta_dot/delta - k1 z/zeta gives z_dot = zeta w = -k1 z + zeta s
  // (1/zeta and delta_dot/delta come with the transform: no division here)
  const Lanes z_over_zeta = te.z * te.zeta_inverse;
  const Lanes alpha = te.e * te.rate - k1 * z_over_zeta;
  const Lanes s = te.e_dot - alpha;
  // alpha_dot = r - k1 d/dt(z/zeta) = r - k1 (w - z zeta_dot/zeta^2)
  const Lanes alpha_dot = te.r - k1 * (te.w - z_over_zeta * te.zeta_dot * te.zeta_inverse);
  // V = (z^2 + s^2)/2: V_dot = -k1 z^2 + s (zeta z + e_ddot - alpha_dot) = -k1 z^2 - k2 s^2
  return {.e_ddot = alpha_dot - te.zeta * te.z - k2 * s, .s = s, .v = 0.5 * (te.z * te.z + s * s)};
}

}  // namespace

void Validate(const BacksteppingPpfGains& gains) {
  RequirePositive(gains.k1_per_s, "k1_per_s");
  RequirePositive(gains.k2_per_s, "k2_per_s");
  Validate(gains.heave, "heave");
  Validate(gains.pitch, "pitch");
}

BacksteppingPpf::BacksteppingPpf(const BacksteppingPpfGains& gains, const HalfCarParams& nominal)
    : gains_(gains), nominal_(nominal) {
  Validate(gains_);
  Validate(nominal_);
}

ControlOutput BacksteppingPpf::Compute(const Measurement& y, const State&, State&) const noexcept {
  // both envelopes at once (one exponential when they decay at the same rate), both
  // transforms and both laws in lockstep
  const detail::TransformedLanes te =
      detail::TransformLanes(gains_.heave, gains_.pitch,
                             detail::EvaluateLanes(gains_.heave.delta, gains_.pitch.delta, y.t_s),
                             y.x[kZs], y.x[kZsDot], y.x[kPitch], y.x[kPitchDot]);
  const ChannelLaws law = BackPpfChannels(te, gains_.k1_per_s, gains_.k2_per_s);
  const BodyLoads loads = detail::SuspensionBodyLoadsOf(nominal_, y.x);

  ControlOutput out;
  out.command.heave_N = loads.heave_N + nominal_.sprung_mass_kg * law.e_ddot[0];
  out.command.pitch_Nm = -loads.pitch_Nm + nominal_.pitch_inertia_kg_m2 * law.e_ddot[1];
  out.signals = {te.z[0],  te.z[1],   law.s[0],  law.s[1],   law.v[0],
                 law.v[1], te.eta[0], te.eta[1], te.zeta[0], te.zeta[1]};
  out.clamped_heave = te.clamped_first;
  out.clamped_pitch = te.clamped_second;
  return out;
}

std::span<const std::string_view> BacksteppingPpf::SignalNames() const noexcept {
  return kSignalNames;
}

}  // namespace suspsim
