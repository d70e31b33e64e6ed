#pragma once
/// @file afppf_ftc.h
/// afppf-ftc: an adaptive fuzzy fault-tolerant PPF controller that delivers what the paper
/// promises: an observer of the lumped unknown acceleration, as its title says, and tolerance of
/// the actuator fault inside the prescribed envelope (derivation, stability argument and
/// measurements in docs/ftc-design.md).
///
/// Per channel (heave: e = z_s, J = m, load l = SF; pitch: e = psi, J = I, load l = -M_s; all
/// NOMINAL), on the nominal model J e_ddot = F - l:
///  1. PPF backstepping core (Back-PPF of docs/model.md section 8, on the clamped
///     TransformError), with the Lyapunov function V = z^2/2 + c_s s^2/2,
///     c_s = (zeta_inf/omega_b)^2:
///       alpha = e delta_dot/delta - k1 z/zeta,  s = e_dot - alpha,
///       a_ppf = alpha_dot - zeta z/c_s - k2 s
///  2. disturbance observer (DOB) of the lumped unknown acceleration
///       d = e_ddot - (F_des - l)/J   (mismatch of m, I, k, c, and the fault mu F* + phi - F_des)
///     from the MEASURED velocity v = e_dot:
///       d_hat = p + omega_o v,  p_dot = -omega_o (d_hat + a_cmd)   =>  d_hat_dot = omega_o (d -
///       d_hat)
///  3. adaptive fuzzy term for the remainder, inputs normalised by the envelope,
///       X = [eta/beta, (w/delta)/omega_x],  5 x 5 GridRuleBase,  f_hat = theta^T S(X),
///       theta_dot = gamma_f s S(X) - sigma_f theta
///  4. actuator effectiveness and bias estimate (Lyapunov, projection onto [mu_min, 1]):
///       mu_hat_dot = Proj(gamma_mu s F*/J),  phi_hat_dot = gamma_phi s/J
///  and the command
///       a_cmd = a_ppf - d_hat - f_hat,   F_des = l + J a_cmd,   F* = (F_des - phi_hat)/mu_hat.
/// Each part switches off with its gain at 0 (omega_o = 0: no observer; gamma_f = 0: no fuzzy
/// term; gamma_mu = gamma_phi = 0: mu_hat = 1, phi_hat = 0), which is how the designs A, B, C
/// of docs/ftc-design.md are compared. The defaults are the chosen design (B: core + DOB).
///
/// With actuator_bandwidth_Hz > 0 the law is designed for a lagging, force-limited actuator
/// (ComputeDeployed, docs/ftc-design.md section 7): the observer is driven by the force a model
/// of the actuators (the limit, then the lag, per wheel) says reaches the body instead of the
/// force asked for, so that neither the lag nor saturation winds it up, and the wheel commands
/// lead the lag and the computation delay by command_lead_s through a filtered derivative.
/// ForActuators chooses every gain of that design from the chain's bandwidths.

#include <cstdint>
#include <optional>

#include "suspsim/control/channel_input.h"
#include "suspsim/control/controller.h"
#include "suspsim/control/fuzzy_basis.h"
#include "suspsim/control/prescribed_performance.h"

namespace suspsim {

struct AfppfFtcGains {
  double k1_per_s{40.0};  ///< PPF backstepping first-step gain (both channels), as Back-PPF
  double k2_per_s{60.0};  ///< second-step gain (both channels), as Back-PPF
  /// Barrier stiffness omega_b, rad/s: the Lyapunov weight c_s = (zeta_inf/omega_b)^2 of s, so
  /// that the linearised error stiffness is k1 k2 + omega_b^2 (zeta/zeta_inf)^2 (Back-PPF is
  /// omega_b = zeta_inf = 1/(beta delta_inf): 170 1/s heave, 32.5 1/s pitch, in SI units).
  double barrier_rate_heave_per_s{50.0};
  double barrier_rate_pitch_per_s{30.0};
  /// Disturbance-observer bandwidth omega_o, rad/s (observer pole at -omega_o); 0 = off.
  double observer_bandwidth_per_s{300.0};
  /// Fuzzy adaptation rate gamma_f, 1/s^2 per channel (theta in [e]/s^2, s in [e]/s); 0 = off.
  double fuzzy_rate_heave_per_s2{0.0};
  double fuzzy_rate_pitch_per_s2{0.0};
  double fuzzy_leakage_per_s{1.0};  ///< sigma_f, leakage rate of the sigma-modification, 1/s
  double fuzzy_rate_scale_per_s{12.566370614359172};  ///< omega_x normalising eta_dot, 1/s
  /// Effectiveness / bias adaptation rates: mu_hat_dot = gamma_mu s (F*/J), gamma_mu in
  /// s^3/[e]^2; phi_hat_dot = gamma_phi s/J, gamma_phi in N kg s/[e] (N m kg m^2 s/rad for
  /// pitch). [e] = m (heave) or rad (pitch). 0 = off (mu_hat = 1, phi_hat = 0).
  double mu_rate_heave{0.0};
  double mu_rate_pitch{0.0};
  double bias_rate_heave{0.0};
  double bias_rate_pitch{0.0};
  double mu_min{0.1};  ///< lower projection bound of mu_hat (upper bound 1)
  /// The actuators the law is designed for (docs/ftc-design.md, section 7). 0 = the ideal
  /// actuator of the paper: the law of sections 1-4 above, unchanged.
  double actuator_bandwidth_Hz{0.0};  ///< first-order lag corner of the actuators, Hz
  double actuator_max_force_N{0.0};   ///< force limit per actuator, N (0: unlimited)
  double command_lead_s{0.0};         ///< lag and delay the command leads by, s
  double lead_filter_per_s{300.0};    ///< bandwidth of the lead's derivative filter, rad/s
  /// > 0: the heave and pitch errors are taken from a complementary filter of the measured
  /// position and velocity with this corner, rad/s (x_c' = v + w_c (x - x_c): the position
  /// below w_c, the integrated velocity above it), instead of the measured position itself,
  /// which output feedback knows only at low frequency; 0: the measured position.
  double position_filter_per_s{0.0};
  /// Weight of the auxiliary system of saturation (section 7): 0 = off; 1 = the part of the
  /// wanted wheel forces beyond actuator_max_force_N drives lambda1' = -k1 lambda1 + lambda2,
  /// lambda2' = -k2 lambda2 + g Delta/J, and the law regulates e - lambda1 instead of e.
  double auxiliary_gain{0.0};
  PerformanceEnvelope heave{{0.058, 0.006, 1.2}, 0.98, 0.98, 0.999};  ///< metres
  PerformanceEnvelope pitch{
      {0.1 * 3.141592653589793, 0.01 * 3.141592653589793, 1.2}, 0.98, 0.98, 0.999};  ///< radians
  bool operator==(const AfppfFtcGains&) const = default;
};
/// Throws std::invalid_argument naming the field unless k1, k2 are finite and > 0, the rates,
/// the leakage and omega_o are finite and >= 0, omega_x > 0, 0 < mu_min <= 1, omega_o <= 500
/// (the poles stay physically sensible) and both envelopes are valid.
void Validate(const AfppfFtcGains& gains);

/// The actuators and the digital loop a deployed afppf-ftc is designed for.
struct FtcChain {
  double actuator_bandwidth_Hz{30.0};          ///< first-order lag corner f_a, Hz (> 0)
  double actuator_max_force_N{0.0};            ///< per actuator, N (0: unlimited)
  double control_period_s{0.0};                ///< T (0: continuous)
  std::uint32_t computation_delay_periods{0};  ///< the command of instant k acts from k + n
};
/// `gains` with the design for `chain` (docs/ftc-design.md, section 7), w_a = 2 pi f_a:
/// observer w_o = w_a/4, k2 = w_a/6, k1 = w_a/9, barrier w_b = w_a/18 on both channels, the
/// lead 1/w_a + (n + 1/2) T (the lag, the delay and the hold's half period), its derivative
/// filter at 300 rad/s, the positions from the complementary filter at 0.5 rad/s (below it the
/// measured position, above it the integrated velocity), and the smooth saturation of eta from
/// 0.9 of the clamp's bound (eta_knee_fraction). The envelopes' other values and the fuzzy and
/// adaptation gains are kept; the auxiliary system stays off.
AfppfFtcGains ForActuators(AfppfFtcGains gains, const FtcChain& chain);

namespace detail {
/// One channel's gains of AfppfFtc and the constants derived from them, once at construction,
/// so that a control step divides only by what changes (1/c_s, 1/beta, 1/omega_x and 1/J are
/// fixed).
struct FtcChannelConstants {
  double k1{}, k2{};
  double barrier_weight{};  ///< 1/c_s = (omega_b/zeta_inf)^2
  double omega_o{}, fuzzy_rate{}, fuzzy_leakage{}, mu_rate{}, bias_rate{}, mu_min{};
  double inv_beta{};        ///< 2/(b_l + b_u): the first fuzzy input is eta/beta
  double inv_rate_scale{};  ///< 1/omega_x: the second is eta_dot/omega_x
  double inertia{};         ///< nominal m or I
  double inv_inertia{};
};
}  // namespace detail

class AfppfFtc {
 public:
  static constexpr int kRules = 25;  ///< 5 x 5 grid per channel
  /// Per channel (heave first, then pitch) kChannelStates values:
  ///   p (observer, d_hat = p + omega_o v), mu_hat - 1, phi_hat, theta_1..theta_25.
  static constexpr int kChannelStates = 3 + kRules;
  enum ChannelIndex : int { kP = 0, kMuDev = 1, kPhiHat = 2, kTheta = 3 };
  /// After both channels: the actuator model (front, rear delivered force, N) and the lead's
  /// filtered wheel commands (front, rear, N), used only with an actuator bandwidth.
  static constexpr int kActuatorModel = 2 * kChannelStates;
  static constexpr int kLeadFilter = kActuatorModel + 2;
  static constexpr int kPosition = kLeadFilter + 2;  ///< filtered heave (m), pitch (rad)
  /// The auxiliary system of saturation: lambda1, lambda2 of heave (m, m/s), then of pitch.
  static constexpr int kAuxiliary = kPosition + 2;
  using State = std::array<double, std::size_t{2} * kChannelStates + 10>;
  using Measurement = suspsim::Measurement;

  AfppfFtc(const AfppfFtcGains& gains, const HalfCarParams& nominal);
  /// All zero: observer at rest for x0 = 0 (p = 0: d_hat(0) = omega_o v(0)), mu_hat = 1,
  /// phi_hat = 0, theta = 0.
  State InitialState() const noexcept;
  /// Signals (CSV names), per channel 1 = heave, 2 = pitch:
  ///   z1, z2                     transformed errors (eq. 23)
  ///   s1_m_per_s, s2_rad_per_s   backstepping variable s = e_dot - alpha
  ///   d_hat1_m_per_s2, d_hat2_rad_per_s2   DOB estimate of the lumped unknown acceleration
  ///   mu_hat1, mu_hat2           effectiveness estimate
  ///   fuzzy1_m_per_s2, fuzzy2_rad_per_s2   theta^T S(X)
  ControlOutput Compute(const Measurement& y, const State& s, State& s_dot) const noexcept;
  /// The law for a lagging, limited actuator (actuator_bandwidth_Hz > 0).
  ControlOutput ComputeDeployed(const Measurement& y, const State& s, State& s_dot) const noexcept;
  std::span<const std::string_view> SignalNames() const noexcept;
  /// The nominal parameters it was built from; the simulator splits its command by their
  /// axle distances (eq. 42 is the controller's allocation).
  const HalfCarParams& nominal() const noexcept { return nominal_; }
  std::span<const std::string_view> StateNames() const noexcept;

 private:
  AfppfFtcGains gains_;
  HalfCarParams nominal_;
  FuzzyRuleBase rules_;
  /// The grid is the product of one 5-set axis per input: S = S_axis(x1) (x) S_axis(x2), both
  /// factors as one pair in closed form (2 exponentials per channel instead of 25).
  std::optional<FiveRuleDiagonal> axis_;

  detail::FtcChannelConstants heave_;
  detail::FtcChannelConstants pitch_;
};

/// One body channel of AfppfFtc's law for the ideal actuator (Compute, sections 1-4 above), for
/// the laws that act channel by channel on every vehicle model (vehicle_laws.h). Channel 0
/// (heave) takes the heave gains (barrier rate, fuzzy, effectiveness and bias rates, `heave`
/// envelope); every other channel (pitch, and the full car's roll) the pitch gains. The state
/// is AfppfFtc's per channel: kStates = kChannelStates values (p, mu_hat - 1, phi_hat, theta).
/// On the half car's two channels it is AfppfFtc::Compute's arithmetic channel by channel.
/// The deployed design (actuator_bandwidth_Hz > 0) models the half car's two actuators and is
/// refused here.
class AfppfFtcChannel {
 public:
  static constexpr std::size_t kStates = AfppfFtc::kChannelStates;
  /// Throws ValidationError for invalid gains or actuator_bandwidth_Hz > 0.
  explicit AfppfFtcChannel(const AfppfFtcGains& gains);
  /// The channel's force (N or N m); x_dot gets the rates of its kStates values.
  double operator()(const ChannelInput& in, const double* x, double* x_dot) const noexcept;

 private:
  FuzzyRuleBase rules_;
  std::optional<FiveRuleDiagonal> axis_;
  detail::FtcChannelConstants heave_;  ///< the inertia is the channel's, set at each call
  detail::FtcChannelConstants pitch_;
  PerformanceEnvelope heave_envelope_;
  PerformanceEnvelope pitch_envelope_;
};

}  // namespace suspsim
