#include "suspsim/control/controllers/afppf_ftc.h"
#include "base/require.h"
#include "suspsim/vehicle/detail/half_car_inline.h"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>

namespace suspsim {
namespace {

using detail::RequireNonNegative;
using detail::RequirePositive;

constexpr std::array<std::string_view, 10> kSignalNames{"z1",
                                                        "z2",
                                                        "s1_m_per_s",
                                                        "s2_rad_per_s",
                                                        "d_hat1_m_per_s2",
                                                        "d_hat2_rad_per_s2",
                                                        "mu_hat1",
                                                        "mu_hat2",
                                                        "fuzzy1_m_per_s2",
                                                        "fuzzy2_rad_per_s2"};

constexpr std::array<std::string_view, std::tuple_size_v<AfppfFtc::State>> kStateNames{
    "p1",
    "mu_dev1",
    "phi_hat1",
    "theta1_01",
    "theta1_02",
    "theta1_03",
    "theta1_04",
    "theta1_05",
    "theta1_06",
    "theta1_07",
    "theta1_08",
    "theta1_09",
    "theta1_10",
    "theta1_11",
    "theta1_12",
    "theta1_13",
    "theta1_14",
    "theta1_15",
    "theta1_16",
    "theta1_17",
    "theta1_18",
    "theta1_19",
    "theta1_20",
    "theta1_21",
    "theta1_22",
    "theta1_23",
    "theta1_24",
    "theta1_25",
    "p2",
    "mu_dev2",
    "phi_hat2",
    "theta2_01",
    "theta2_02",
    "theta2_03",
    "theta2_04",
    "theta2_05",
    "theta2_06",
    "theta2_07",
    "theta2_08",
    "theta2_09",
    "theta2_10",
    "theta2_11",
    "theta2_12",
    "theta2_13",
    "theta2_14",
    "theta2_15",
    "theta2_16",
    "theta2_17",
    "theta2_18",
    "theta2_19",
    "theta2_20",
    "theta2_21",
    "theta2_22",
    "theta2_23",
    "theta2_24",
    "theta2_25",
    "F_model_f_N",
    "F_model_r_N",
    "F_lead_f_N",
    "F_lead_r_N",
    "z_filtered_m",
    "psi_filtered_rad",
    "lambda1_heave_m",
    "lambda2_heave_m_per_s",
    "lambda1_pitch_rad",
    "lambda2_pitch_rad_per_s"};

using detail::FtcChannelConstants;

struct ChannelLaw {
  double command{};  ///< F* (N or N m)
  double s{};
  double d_hat{};
  double mu_hat{};
  double fuzzy{};
};

// the grid of each channel: these centres on both inputs, exp(-(x - c)^2 / 0.25)
constexpr std::size_t kAxisSets = 5;
constexpr std::array<double, kAxisSets> kCentres{-1.0, -0.5, 0.0, 0.5, 1.0};
constexpr double kWidthSq = 0.25;
static_assert(kAxisSets * kAxisSets == AfppfFtc::kRules);

/// theta^T S(X) of one channel into `fuzzy`, and theta_dot = gamma_f s S - sigma_f theta.
void FtcFuzzyTerm(const std::optional<FiveRuleDiagonal>& axis, const FuzzyRuleBase& rules,
                  const FtcChannelConstants& g, double s, const TransformedError& te,
                  const double* theta, double* theta_dot, double& fuzzy) noexcept {
  const std::array<double, 2> x_fuzzy{te.eta * g.inv_beta, te.eta_dot * g.inv_rate_scale};
  const double rate_s = g.fuzzy_rate * s;  // gamma_f s, as the left-to-right product had it
  // NaN, infinite or huge inputs take the direct grid, whose uniform vector does not factorise
  const bool tame = std::abs(x_fuzzy[0]) <= 1e100 && std::abs(x_fuzzy[1]) <= 1e100;
  if (axis && tame) {
    // the normalised grid basis factorises: exp(-(a - c_i)^2/w - (b - c_j)^2/w) over the sum of
    // all products is S_i(a) S_j(b), rule index 5 i + j (the last input varies fastest)
    std::array<double, kAxisSets> first{};
    std::array<double, kAxisSets> second{};
    EvaluateBasisPair(*axis, &x_fuzzy[0], &x_fuzzy[1], first.data(), second.data());
    for (std::size_t i = 0; i < kAxisSets; ++i) {
      // theta^T S = sum_i S_i(a) (sum_j theta_5i+j S_j(b)): five short independent sums
      // instead of one dependent chain of 25 additions
      double row = 0.0;
      for (std::size_t j = 0; j < kAxisSets; ++j) {
        row += theta[kAxisSets * i + j] * second[j];
        // the basis entry S_5i+j = S_i(a) S_j(b) is used right here, never stored
        theta_dot[kAxisSets * i + j] =
            rate_s * (first[i] * second[j]) - g.fuzzy_leakage * theta[kAxisSets * i + j];
      }
      fuzzy += first[i] * row;
    }
    return;
  }
  std::array<double, AfppfFtc::kRules> basis{};
  EvaluateBasis(rules, x_fuzzy.data(), basis.data());
  for (std::size_t j = 0; j < basis.size(); ++j) {
    fuzzy += theta[j] * basis[j];
    theta_dot[j] = rate_s * basis[j] - g.fuzzy_leakage * theta[j];
  }
}

/// The PPF backstepping core of one channel (Back-PPF, errata C; 1/zeta and delta_dot/delta
/// come with te): s = e_dot - alpha and the acceleration a_ppf it asks for.
struct PpfCoreOutput {
  double s;
  double a_ppf;
};
PpfCoreOutput PpfCore(const TransformedError& te, const FtcChannelConstants& g) noexcept {
  const double z_over_zeta = te.z * te.zeta_inverse;
  const double alpha = te.e * te.rate - g.k1 * z_over_zeta;
  const double s = te.e_dot - alpha;
  const double alpha_dot = te.r - g.k1 * (te.w - z_over_zeta * te.zeta_dot * te.zeta_inverse);
  // V = z^2/2 + c_s s^2/2 with c_s = (zeta_inf/omega_b)^2: the cross term is zeta z/c_s
  return {.s = s, .a_ppf = alpha_dot - g.barrier_weight * te.zeta * te.z - g.k2 * s};
}

/// One channel. `load` is SF (heave) or -M_s (pitch), `v` the measured (unclamped) error
/// rate. x points at the channel's kChannelStates values.
ChannelLaw FtcChannel(const TransformedError& te, const FuzzyRuleBase& rules,
                      const std::optional<FiveRuleDiagonal>& axis, const FtcChannelConstants& g,
                      double v, double load, const double* x, double* x_dot) noexcept {
  // 1. PPF backstepping core
  const auto [s, a_ppf] = PpfCore(te, g);

  // 3. fuzzy term on inputs normalised by the envelope: eta/beta and eta_dot/omega_x
  const double* theta = x + AfppfFtc::kTheta;
  double* theta_dot = x_dot + AfppfFtc::kTheta;
  double fuzzy = 0.0;
  // With gamma_f = 0 (the chosen design) theta_dot = -sigma_f theta keeps theta at 0 from the
  // zero start, and then theta^T S = 0 for every S: the basis is not needed. The full path
  // gives the same up to the sign of a zero (and a NaN theta_dot, 0 s S, if s is not finite).
  // One pass writes that theta_dot and ORs the weights' bits without their sign, 0 exactly when
  // every weight is +-0 (a NaN is not): integer ORs, which vectorise, unlike 25 compares.
  std::uint64_t magnitude_bits = 0;
  for (int j = 0; j < AfppfFtc::kRules; ++j) {
    theta_dot[j] = -g.fuzzy_leakage * theta[j];
    magnitude_bits |= std::bit_cast<std::uint64_t>(theta[j]) << 1;
  }
  if (g.fuzzy_rate != 0.0 || magnitude_bits != 0) {
    FtcFuzzyTerm(axis, rules, g, s, te, theta, theta_dot, fuzzy);  // overwrites theta_dot
  }

  // 2. disturbance observer: d_hat = p + L v, p_dot = -L (d_hat + a_cmd), so that
  //    d_hat_dot = L (d - d_hat) with d = v_dot - a_cmd the lumped unknown acceleration
  const bool observer = g.omega_o > 0.0;
  const double d_hat = observer ? x[AfppfFtc::kP] + g.omega_o * v : 0.0;

  // command: a_cmd = a_ppf - d_hat - f_hat, F_des = l + J a_cmd, F* = (F_des - phi_hat)/mu_hat
  const double a_cmd = a_ppf - d_hat - fuzzy;
  const double f_des = load + g.inertia * a_cmd;
  // the state holds mu_hat - 1 (0 at rest, so that every controller starts from a zero state)
  const double mu_hat = std::clamp(1.0 + x[AfppfFtc::kMuDev], g.mu_min, 1.0);
  const double phi_hat = x[AfppfFtc::kPhiHat];
  const double command = (f_des - phi_hat) / mu_hat;
  x_dot[AfppfFtc::kP] = observer ? -g.omega_o * (d_hat + a_cmd) : 0.0;

  // 4. effectiveness (projection onto [mu_min, 1]) and bias
  double mu_rate = g.mu_rate * s * command * g.inv_inertia;
  const double mu_state = 1.0 + x[AfppfFtc::kMuDev];
  if ((mu_state <= g.mu_min && mu_rate < 0.0) || (mu_state >= 1.0 && mu_rate > 0.0)) {
    mu_rate = 0.0;
  }
  x_dot[AfppfFtc::kMuDev] = mu_rate;
  x_dot[AfppfFtc::kPhiHat] = g.bias_rate * s * g.inv_inertia;

  return {.command = command, .s = s, .d_hat = d_hat, .mu_hat = mu_hat, .fuzzy = fuzzy};
}

struct DeployedChannel {
  double force{};  ///< F_des (N or N m)
  double s{};
  double d_hat{};
};

/// One channel of the deployed design: the PPF core of FtcChannel and its observer, driven by
/// the force the actuator model delivers (`delivered`), not by the one asked for: the observer
/// then sees, as the unknown, only what the model does not know (the true car, the fault), and
/// an actuator at its limit or behind its lag does not wind it up. p is the observer's state.
DeployedChannel DeployedChannelLaw(const TransformedError& te, const FtcChannelConstants& g,
                                   double v, double load, double delivered, double p,
                                   double& p_dot) noexcept {
  const auto [s, a_ppf] = PpfCore(te, g);
  const bool observer = g.omega_o > 0.0;
  const double d_hat = observer ? p + g.omega_o * v : 0.0;
  // d_hat = p + w_o v, p_dot = -w_o (d_hat + a_model): d_hat_dot = w_o (v_dot - a_model - d_hat)
  const double a_model = (delivered - load) * g.inv_inertia;
  p_dot = observer ? -g.omega_o * (d_hat + a_model) : 0.0;
  return {.force = load + g.inertia * (a_ppf - d_hat), .s = s, .d_hat = d_hat};
}

/// 1/c_s = (omega_b/zeta_inf)^2, zeta_inf = 1/(beta delta_inf) the slope of z at e = 0 for
/// t -> inf (beta: the mean of the two bounds)
double BarrierWeight(const PerformanceEnvelope& env, double omega_b) {
  const double zeta_inf = 1.0 / (0.5 * (env.beta_lower + env.beta_upper) * env.delta.delta_inf);
  return (omega_b / zeta_inf) * (omega_b / zeta_inf);
}

FtcChannelConstants MakeChannel(const PerformanceEnvelope& env, double omega_b, double fuzzy_rate,
                                double mu_rate, double bias_rate, double inertia,
                                const AfppfFtcGains& gains) {
  return {.k1 = gains.k1_per_s,
          .k2 = gains.k2_per_s,
          .barrier_weight = BarrierWeight(env, omega_b),
          .omega_o = gains.observer_bandwidth_per_s,
          .fuzzy_rate = fuzzy_rate,
          .fuzzy_leakage = gains.fuzzy_leakage_per_s,
          .mu_rate = mu_rate,
          .bias_rate = bias_rate,
          .mu_min = gains.mu_min,
          .inv_beta = 1.0 / (0.5 * (env.beta_lower + env.beta_upper)),
          .inv_rate_scale = 1.0 / gains.fuzzy_rate_scale_per_s,
          .inertia = inertia,
          .inv_inertia = 1.0 / inertia};
}

std::optional<FiveRuleDiagonal> MakeFiveRule(const FuzzyRuleBase& axis) {
  const std::optional<DiagonalRuleBase> diagonal = MakeDiagonalRuleBase(axis);
  return diagonal ? MakeFiveRuleDiagonal(*diagonal) : std::nullopt;
}

FuzzyRuleBase FtcRuleBase() {
  return GridRuleBase(2, kCentres.data(), static_cast<int>(kCentres.size()), kWidthSq);
}

}  // namespace

void Validate(const AfppfFtcGains& gains) {
  RequirePositive(gains.k1_per_s, "k1_per_s");
  RequirePositive(gains.k2_per_s, "k2_per_s");
  RequirePositive(gains.barrier_rate_heave_per_s, "barrier_rate_heave_per_s");
  RequirePositive(gains.barrier_rate_pitch_per_s, "barrier_rate_pitch_per_s");
  RequireNonNegative(gains.observer_bandwidth_per_s, "observer_bandwidth_per_s");
  if (gains.observer_bandwidth_per_s > 500.0) {
    throw ValidationError("observer_bandwidth_per_s",
                          detail::ValueText(gains.observer_bandwidth_per_s),
                          "must be <= 500 (the observer pole is at -omega_o)");
  }
  RequireNonNegative(gains.fuzzy_rate_heave_per_s2, "fuzzy_rate_heave_per_s2");
  RequireNonNegative(gains.fuzzy_rate_pitch_per_s2, "fuzzy_rate_pitch_per_s2");
  RequireNonNegative(gains.fuzzy_leakage_per_s, "fuzzy_leakage_per_s");
  RequirePositive(gains.fuzzy_rate_scale_per_s, "fuzzy_rate_scale_per_s");
  RequireNonNegative(gains.mu_rate_heave, "mu_rate_heave");
  RequireNonNegative(gains.mu_rate_pitch, "mu_rate_pitch");
  RequireNonNegative(gains.bias_rate_heave, "bias_rate_heave");
  RequireNonNegative(gains.bias_rate_pitch, "bias_rate_pitch");
  if (!(gains.mu_min > 0.0 && gains.mu_min <= 1.0)) {
    throw ValidationError("mu_min", detail::ValueText(gains.mu_min), "must be in (0, 1]");
  }
  RequireNonNegative(gains.actuator_bandwidth_Hz, "actuator_bandwidth_Hz");
  RequireNonNegative(gains.actuator_max_force_N, "actuator_max_force_N");
  RequireNonNegative(gains.command_lead_s, "command_lead_s");
  RequireNonNegative(gains.position_filter_per_s, "position_filter_per_s");
  RequireNonNegative(gains.auxiliary_gain, "auxiliary_gain");
  if (gains.command_lead_s > 0.1) {
    throw ValidationError("command_lead_s", detail::ValueText(gains.command_lead_s),
                          "must be <= 0.1 s (a lead of the order of the actuator's lag)");
  }
  RequirePositive(gains.lead_filter_per_s, "lead_filter_per_s");
  Validate(gains.heave, "heave");
  Validate(gains.pitch, "pitch");
}

AfppfFtcGains ForActuators(AfppfFtcGains gains, const FtcChain& chain) {
  RequirePositive(chain.actuator_bandwidth_Hz, "actuator_bandwidth_Hz");
  const double w_a = 2.0 * std::numbers::pi * chain.actuator_bandwidth_Hz;
  gains.actuator_bandwidth_Hz = chain.actuator_bandwidth_Hz;
  gains.actuator_max_force_N = chain.actuator_max_force_N;
  gains.observer_bandwidth_per_s = w_a / 4.0;
  gains.k2_per_s = w_a / 6.0;
  gains.k1_per_s = w_a / 9.0;
  gains.barrier_rate_heave_per_s = w_a / 18.0;
  gains.barrier_rate_pitch_per_s = w_a / 18.0;
  gains.command_lead_s =
      1.0 / w_a + (chain.computation_delay_periods + 0.5) * chain.control_period_s;
  gains.lead_filter_per_s = 300.0;
  gains.position_filter_per_s = 0.5;
  // the smooth saturation of eta, so that an error driven to the envelope by an actuator at its
  // limit does not meet the clamp's discontinuity
  gains.heave.eta_knee_fraction = 0.9;
  gains.pitch.eta_knee_fraction = 0.9;
  return gains;
}

AfppfFtc::AfppfFtc(const AfppfFtcGains& gains, const HalfCarParams& nominal)
    : gains_(gains),
      nominal_(nominal),
      rules_(FtcRuleBase()),
      axis_(MakeFiveRule(
          GridRuleBase(1, kCentres.data(), static_cast<int>(kCentres.size()), kWidthSq))) {
  Validate(gains_);
  Validate(nominal_);
  heave_ =
      MakeChannel(gains_.heave, gains_.barrier_rate_heave_per_s, gains_.fuzzy_rate_heave_per_s2,
                  gains_.mu_rate_heave, gains_.bias_rate_heave, nominal_.sprung_mass_kg, gains_);
  pitch_ = MakeChannel(gains_.pitch, gains_.barrier_rate_pitch_per_s,
                       gains_.fuzzy_rate_pitch_per_s2, gains_.mu_rate_pitch, gains_.bias_rate_pitch,
                       nominal_.pitch_inertia_kg_m2, gains_);
}

AfppfFtc::State AfppfFtc::InitialState() const noexcept { return {}; }

ControlOutput AfppfFtc::Compute(const Measurement& y, const State& s, State& s_dot) const noexcept {
  if (gains_.actuator_bandwidth_Hz > 0.0) return ComputeDeployed(y, s, s_dot);
  // the actuator model and the lead filter belong to the deployed design: at rest here
  std::fill(s_dot.begin() + kActuatorModel, s_dot.end(), 0.0);
  // both envelopes at once (one exponential when they decay at the same rate), both
  // transforms in lockstep
  const TransformedErrorPair te = TransformErrors(gains_.heave, gains_.pitch, y.t_s, y.x[kZs],
                                                  y.x[kZsDot], y.x[kPitch], y.x[kPitchDot]);
  const TransformedError& heave = te.first;
  const TransformedError& pitch = te.second;
  const BodyLoads loads = detail::SuspensionBodyLoadsOf(nominal_, y.x);

  const ChannelLaw law1 =
      FtcChannel(heave, rules_, axis_, heave_, y.x[kZsDot], loads.heave_N, s.data(), s_dot.data());
  const ChannelLaw law2 = FtcChannel(pitch, rules_, axis_, pitch_, y.x[kPitchDot], -loads.pitch_Nm,
                                     s.data() + kChannelStates, s_dot.data() + kChannelStates);

  ControlOutput out;
  out.command.heave_N = law1.command;
  out.command.pitch_Nm = law2.command;
  out.signals = {heave.z,    pitch.z,     law1.s,      law2.s,     law1.d_hat,
                 law2.d_hat, law1.mu_hat, law2.mu_hat, law1.fuzzy, law2.fuzzy};
  out.clamped_heave = heave.clamped;
  out.clamped_pitch = pitch.clamped;
  return out;
}

ControlOutput AfppfFtc::ComputeDeployed(const Measurement& y, const State& s,
                                        State& s_dot) const noexcept {
  const bool filtered = gains_.position_filter_per_s > 0.0;
  const double heave_position = filtered ? s[kPosition] : y.x[kZs];
  const double pitch_position = filtered ? s[kPosition + 1] : y.x[kPitch];
  const TransformedErrorPair te =
      TransformErrors(gains_.heave, gains_.pitch, y.t_s, heave_position - s[kAuxiliary],
                      y.x[kZsDot] - s[kAuxiliary + 1], pitch_position - s[kAuxiliary + 2],
                      y.x[kPitchDot] - s[kAuxiliary + 3]);
  const BodyLoads loads = detail::SuspensionBodyLoadsOf(nominal_, y.x);
  const double c = nominal_.cg_to_front_axle_m;
  const double d = nominal_.cg_to_rear_axle_m;
  // what the actuator model says reaches the body now
  const WheelForces modelled{s[kActuatorModel], s[kActuatorModel + 1]};
  const VirtualForces delivered = CombineForces(modelled, c, d);

  s_dot = {};  // the fuzzy weights, mu_hat and phi_hat are not part of this design
  const DeployedChannel heave = DeployedChannelLaw(te.first, heave_, y.x[kZsDot], loads.heave_N,
                                                   delivered.heave_N, s[kP], s_dot[kP]);
  const DeployedChannel pitch =
      DeployedChannelLaw(te.second, pitch_, y.x[kPitchDot], -loads.pitch_Nm, delivered.pitch_Nm,
                         s[kChannelStates + kP], s_dot[kChannelStates + kP]);

  // the wheel forces wanted, led by the lag and the delay through a filtered derivative
  // (F_lead_dot = w_l (F_want - F_lead) is the derivative of F_want low-passed at w_l)
  const WheelForces want = SplitForces({heave.force, pitch.force}, c, d);
  const double w_l = gains_.lead_filter_per_s;
  const double rate_f = w_l * (want.front_N - s[kLeadFilter]);
  const double rate_r = w_l * (want.rear_N - s[kLeadFilter + 1]);
  s_dot[kLeadFilter] = rate_f;
  s_dot[kLeadFilter + 1] = rate_r;
  // the complementary filter of the positions: x_c' = v + w_c (x - x_c)
  if (filtered) {
    s_dot[kPosition] = y.x[kZsDot] + gains_.position_filter_per_s * (y.x[kZs] - s[kPosition]);
    s_dot[kPosition + 1] =
        y.x[kPitchDot] + gains_.position_filter_per_s * (y.x[kPitch] - s[kPosition + 1]);
  }
  const WheelForces command{want.front_N + gains_.command_lead_s * rate_f,
                            want.rear_N + gains_.command_lead_s * rate_r};

  // the actuator model: the limit, then the first-order lag, per wheel
  const double limit = gains_.actuator_max_force_N;
  const auto saturate = [limit](double f) {
    return limit > 0.0 ? std::clamp(f, -limit, limit) : f;
  };
  const double w_a = 2.0 * std::numbers::pi * gains_.actuator_bandwidth_Hz;
  s_dot[kActuatorModel] = w_a * (saturate(command.front_N) - modelled.front_N);
  s_dot[kActuatorModel + 1] = w_a * (saturate(command.rear_N) - modelled.rear_N);
  // the auxiliary system: lambda1' = -k1 lambda1 + lambda2, lambda2' = -k2 lambda2 + Delta/J,
  // Delta the part of the wanted force the limit takes away
  const VirtualForces lost = CombineForces(
      {saturate(want.front_N) - want.front_N, saturate(want.rear_N) - want.rear_N}, c, d);
  s_dot[kAuxiliary] = -heave_.k1 * s[kAuxiliary] + s[kAuxiliary + 1];
  const double g_aux = gains_.auxiliary_gain;
  s_dot[kAuxiliary + 1] =
      -heave_.k2 * s[kAuxiliary + 1] + g_aux * lost.heave_N * heave_.inv_inertia;
  s_dot[kAuxiliary + 2] = -pitch_.k1 * s[kAuxiliary + 2] + s[kAuxiliary + 3];
  s_dot[kAuxiliary + 3] =
      -pitch_.k2 * s[kAuxiliary + 3] + g_aux * lost.pitch_Nm * pitch_.inv_inertia;

  ControlOutput out;
  out.command = CombineForces(command, c, d);
  out.signals = {te.first.z,  te.second.z, heave.s, pitch.s, heave.d_hat,
                 pitch.d_hat, 1.0,         1.0,     0.0,     0.0};
  out.clamped_heave = te.first.clamped;
  out.clamped_pitch = te.second.clamped;
  return out;
}

AfppfFtcChannel::AfppfFtcChannel(const AfppfFtcGains& gains)
    : rules_(FtcRuleBase()),
      axis_(MakeFiveRule(
          GridRuleBase(1, kCentres.data(), static_cast<int>(kCentres.size()), kWidthSq))),
      heave_envelope_(gains.heave),
      pitch_envelope_(gains.pitch) {
  Validate(gains);
  if (gains.actuator_bandwidth_Hz > 0.0) {
    throw ValidationError("actuator_bandwidth_Hz", detail::ValueText(gains.actuator_bandwidth_Hz),
                          "must be 0 here: the deployed design models the half car's two "
                          "actuators and serves the half car only");
  }
  // the inertia 1 stands in until a call sets the channel's own
  heave_ = MakeChannel(gains.heave, gains.barrier_rate_heave_per_s, gains.fuzzy_rate_heave_per_s2,
                       gains.mu_rate_heave, gains.bias_rate_heave, 1.0, gains);
  pitch_ = MakeChannel(gains.pitch, gains.barrier_rate_pitch_per_s, gains.fuzzy_rate_pitch_per_s2,
                       gains.mu_rate_pitch, gains.bias_rate_pitch, 1.0, gains);
}

double AfppfFtcChannel::operator()(const ChannelInput& in, const double* x,
                                   double* x_dot) const noexcept {
  const bool heave = in.channel == 0;
  FtcChannelConstants g = heave ? heave_ : pitch_;
  g.inertia = in.inertia;
  g.inv_inertia = in.inverse_inertia;
  const TransformedError te =
      TransformError(heave ? heave_envelope_ : pitch_envelope_, in.t_s, in.e, in.e_dot);
  return FtcChannel(te, rules_, axis_, g, in.e_dot, in.load, x, x_dot).command;
}

std::span<const std::string_view> AfppfFtc::SignalNames() const noexcept { return kSignalNames; }

std::span<const std::string_view> AfppfFtc::StateNames() const noexcept { return kStateNames; }

}  // namespace suspsim
