#include "suspsim/control/controllers/adaptive_fuzzy_ppf.h"
#include "base/require.h"
#include "control/error_transform_lanes.h"
#include "suspsim/vehicle/detail/half_car_inline.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace suspsim {
namespace {

using detail::RequireNonNegative;
using detail::RequirePositive;

constexpr std::array<std::string_view, 10> kSignalNames{
    "z1",   "z2",           "h1_per_s",       "h2_per_s", "eta1",
    "eta2", "theta_v_norm", "theta_psi_norm", "fuzzy_v",  "fuzzy_psi"};

constexpr std::array<std::string_view, std::size_t{2} * AdaptiveFuzzyPpf::kRules> kStateNames{
    "theta_v_1",   "theta_v_2",   "theta_v_3",   "theta_v_4",   "theta_v_5",
    "theta_psi_1", "theta_psi_2", "theta_psi_3", "theta_psi_4", "theta_psi_5"};

using Basis = std::array<double, AdaptiveFuzzyPpf::kRules>;

using detail::Lanes;

/// The proposed law of both channels (lane 0 heave, lane 1 pitch).
struct ChannelLaws {
  Lanes command;  ///< F_v* (N), F_psi* (N m)
  Lanes h;        ///< sliding variable, 1/s
  Lanes theta_norm;
  Lanes fuzzy;  ///< theta_hat^T S(X)
};

/// Per channel gains and terms, as lanes: `load` is the suspension term each channel cancels,
/// SF (heave) and -M_s (pitch); `inertia` the nominal m and I.
struct ChannelTerms {
  Lanes load, inertia, k, kappa, adapt_rate, sigma;
};

/// eqs. (31)/(40) of both channels: theta_dot = zeta (h S - rho theta).
[[gnu::always_inline]] inline void AdaptationRates(Lanes adapt_rate, Lanes sigma, Lanes h,
                                                   const Basis& basis_v, const Basis& basis_psi,
                                                   const double* theta,
                                                   double* theta_dot) noexcept {
  constexpr int n = AdaptiveFuzzyPpf::kRules;
  for (int j = 0; j < n; ++j) {
    const Lanes rate =
        adapt_rate * (h * Lanes{basis_v[j], basis_psi[j]} - sigma * Lanes{theta[j], theta[n + j]});
    theta_dot[j] = rate[0];
    theta_dot[n + j] = rate[1];
  }
}

/// Both channels on the lanes, each lane the scalar law bit for bit. basis_v/basis_psi are
/// S(X_v) and S(X_psi); theta and theta_dot point at the 2 x 5 adaptive weights (heave first).
ChannelLaws AfppfChannels(AfppfLaw law, const detail::TransformedLanes& te, const Basis& basis_v,
                          const Basis& basis_psi, const double* theta, double* theta_dot,
                          const ChannelTerms& c) noexcept {
  constexpr int n = AdaptiveFuzzyPpf::kRules;
  Lanes fuzzy = {0.0, 0.0};
  Lanes norm_sq = {0.0, 0.0};
  for (int j = 0; j < n; ++j) {
    const Lanes th = {theta[j], theta[n + j]};
    fuzzy += th * Lanes{basis_v[j], basis_psi[j]};
    norm_sq += th * th;
  }

  // eqs. (25)/(34) with E3: h = kappa z + z_dot, z_dot = zeta w
  const Lanes h = c.kappa * te.z + te.zeta * te.w;

  Lanes command;
  if (law == AfppfLaw::kPrinted) {
    // eqs. (30)/(39) as printed
    command = (c.load - fuzzy - c.k * h) * te.zeta_inverse;
  } else {
    // the consistent law (docs/model.md section 8):
    // h_dot = (kappa zeta + zeta_dot) w - zeta r + zeta e_ddot = -k h - theta^T S
    // on the nominal model
    const Lanes bracket =
        -(c.kappa * te.zeta + te.zeta_dot) * te.w + te.zeta * te.r - c.k * h - fuzzy;
    command = c.load + c.inertia * te.zeta_inverse * bracket;
  }

  AdaptationRates(c.adapt_rate, c.sigma, h, basis_v, basis_psi, theta, theta_dot);
  return {.command = command,
          .h = h,
          .theta_norm = Lanes{std::sqrt(norm_sq[0]), std::sqrt(norm_sq[1])},
          .fuzzy = fuzzy};
}

void ValidateLaw(AfppfLaw law) {
  if (law != AfppfLaw::kPrinted && law != AfppfLaw::kConsistent) {
    throw ValidationError("law", fmt::format("{}", static_cast<int>(law)),
                          "must be kPrinted or kConsistent");
  }
}

}  // namespace

void Validate(const AdaptiveFuzzyPpfGains& gains) {
  RequirePositive(gains.k1, "k1");
  RequirePositive(gains.k2, "k2");
  RequirePositive(gains.kappa1_per_s, "kappa1_per_s");
  RequirePositive(gains.kappa2_per_s, "kappa2_per_s");
  RequireNonNegative(gains.zeta_v, "zeta_v");
  RequireNonNegative(gains.rho_v, "rho_v");
  RequireNonNegative(gains.zeta_psi, "zeta_psi");
  RequireNonNegative(gains.rho_psi, "rho_psi");
  Validate(gains.heave, "heave");
  Validate(gains.pitch, "pitch");
}

AdaptiveFuzzyPpf::AdaptiveFuzzyPpf(AfppfLaw law, const AdaptiveFuzzyPpfGains& gains,
                                   const HalfCarParams& nominal)
    : law_(law),
      gains_(gains),
      nominal_(nominal),
      rules_(PaperRuleBase(2)),
      diagonal_(MakeDiagonalRuleBase(rules_)),
      five_(diagonal_ ? MakeFiveRuleDiagonal(*diagonal_) : std::nullopt) {
  ValidateLaw(law_);
  Validate(gains_);
  Validate(nominal_);
}

ControlOutput AdaptiveFuzzyPpf::Compute(const Measurement& y, const State& s,
                                        State& s_dot) const noexcept {
  return Evaluate(y, s, s_dot, nullptr);
}

ControlOutput AdaptiveFuzzyPpf::Compute(const Measurement& y, const State& s, State& s_dot,
                                        Hold& hold) const noexcept {
  return Evaluate(y, s, s_dot, &hold);
}

void AdaptiveFuzzyPpf::Hold::Derivative(const State& s, State& s_dot) const noexcept {
  AdaptationRates(Lanes{zeta_v, zeta_psi}, Lanes{rho_v, rho_psi}, Lanes{h_v_per_s, h_psi_per_s},
                  basis_v, basis_psi, s.data(), s_dot.data());
}

ControlOutput AdaptiveFuzzyPpf::Evaluate(const Measurement& y, const State& s, State& s_dot,
                                         Hold* hold) const noexcept {
  // both envelopes at once (one exponential when they decay at the same rate), both
  // transforms and both laws in lockstep
  const detail::TransformedLanes te =
      detail::TransformLanes(gains_.heave, gains_.pitch,
                             detail::EvaluateLanes(gains_.heave.delta, gains_.pitch.delta, y.t_s),
                             y.x[kZs], y.x[kZsDot], y.x[kPitch], y.x[kPitchDot]);
  const BodyLoads loads = detail::SuspensionBodyLoadsOf(nominal_, y.x);

  // fuzzy inputs X_v = [x1, x2], X_psi = [x3, x4] (unscaled, as in the paper)
  const std::array<double, 2> x_v{y.x[kZs], y.x[kZsDot]};
  const std::array<double, 2> x_psi{y.x[kPitch], y.x[kPitchDot]};
  Basis basis_v;
  Basis basis_psi;
  if (five_) {
    // the usual case: both bases in closed form, their divisions shared
    EvaluateBasisPair(*five_, x_v.data(), x_psi.data(), basis_v.data(), basis_psi.data());
  } else if (diagonal_) {
    EvaluateBasis(*diagonal_, x_v.data(), basis_v.data());
    EvaluateBasis(*diagonal_, x_psi.data(), basis_psi.data());
  } else {
    EvaluateBasis(rules_, x_v.data(), basis_v.data());
    EvaluateBasis(rules_, x_psi.data(), basis_psi.data());
  }
  const ChannelTerms terms{.load = {loads.heave_N, -loads.pitch_Nm},
                           .inertia = {nominal_.sprung_mass_kg, nominal_.pitch_inertia_kg_m2},
                           .k = {gains_.k1, gains_.k2},
                           .kappa = {gains_.kappa1_per_s, gains_.kappa2_per_s},
                           .adapt_rate = {gains_.zeta_v, gains_.zeta_psi},
                           .sigma = {gains_.rho_v, gains_.rho_psi}};
  const ChannelLaws law =
      AfppfChannels(law_, te, basis_v, basis_psi, s.data(), s_dot.data(), terms);

  if (hold != nullptr) {
    *hold = Hold{.basis_v = basis_v,
                 .basis_psi = basis_psi,
                 .h_v_per_s = law.h[0],
                 .h_psi_per_s = law.h[1],
                 .zeta_v = gains_.zeta_v,
                 .zeta_psi = gains_.zeta_psi,
                 .rho_v = gains_.rho_v,
                 .rho_psi = gains_.rho_psi};
  }
  ControlOutput out;
  out.command.heave_N = law.command[0];
  out.command.pitch_Nm = law.command[1];
  out.signals = {te.z[0],   te.z[1],           law.h[0],          law.h[1],     te.eta[0],
                 te.eta[1], law.theta_norm[0], law.theta_norm[1], law.fuzzy[0], law.fuzzy[1]};
  out.clamped_heave = te.clamped_first;
  out.clamped_pitch = te.clamped_second;
  return out;
}

AdaptiveFuzzyPpfChannel::AdaptiveFuzzyPpfChannel(AfppfLaw law, const AdaptiveFuzzyPpfGains& gains)
    : law_(law), gains_(gains), rules_(PaperRuleBase(2)) {
  ValidateLaw(law_);
  Validate(gains_);
  const std::optional<DiagonalRuleBase> diagonal = MakeDiagonalRuleBase(rules_);
  if (diagonal) five_ = MakeFiveRuleDiagonal(*diagonal);
}

double AdaptiveFuzzyPpfChannel::operator()(const ChannelInput& in, const double* theta,
                                           double* theta_dot) const noexcept {
  const bool heave = in.channel == 0;
  const PerformanceEnvelope& envelope = heave ? gains_.heave : gains_.pitch;
  const double k = heave ? gains_.k1 : gains_.k2;
  const double kappa = heave ? gains_.kappa1_per_s : gains_.kappa2_per_s;
  const double adapt_rate = heave ? gains_.zeta_v : gains_.zeta_psi;
  const double sigma = heave ? gains_.rho_v : gains_.rho_psi;

  const TransformedError te = TransformError(envelope, in.t_s, in.e, in.e_dot);
  const std::array<double, 2> x{in.e, in.e_dot};
  Basis basis;
  if (five_) {
    EvaluateBasis(*five_, x.data(), basis.data());
  } else {
    EvaluateBasis(rules_, x.data(), basis.data());
  }
  double fuzzy = 0.0;
  for (std::size_t j = 0; j < kStates; ++j) fuzzy += theta[j] * basis[j];
  // eqs. (25)/(34) with E3: h = kappa z + z_dot, z_dot = zeta w
  const double h = kappa * te.z + te.zeta * te.w;
  for (std::size_t j = 0; j < kStates; ++j) {
    theta_dot[j] = adapt_rate * (h * basis[j] - sigma * theta[j]);
  }
  if (law_ == AfppfLaw::kPrinted) return (in.load - fuzzy - k * h) * te.zeta_inverse;
  const double bracket = -(kappa * te.zeta + te.zeta_dot) * te.w + te.zeta * te.r - k * h - fuzzy;
  return in.load + in.inertia * te.zeta_inverse * bracket;
}

std::span<const std::string_view> AdaptiveFuzzyPpf::SignalNames() const noexcept {
  return kSignalNames;
}

std::span<const std::string_view> AdaptiveFuzzyPpf::StateNames() const noexcept {
  return kStateNames;
}

}  // namespace suspsim
