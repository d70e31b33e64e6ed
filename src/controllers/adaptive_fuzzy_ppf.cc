#include "suspsim/controllers/adaptive_fuzzy_ppf.h"
#include "../require.h"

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

/// One channel of the proposed law.
struct ChannelLaw {
  double command{};  ///< F_v* (N) or F_psi* (N m)
  double h{};        ///< sliding variable, 1/s
  double theta_norm{};
  double fuzzy{};  ///< theta_hat^T S(X)
};

/// `load` is the suspension term the channel cancels: SF (heave) or -M_s (pitch); `inertia` is
/// the nominal m or I. basis is S(X) of the channel; theta and theta_dot point at its 5
/// adaptive weights.
ChannelLaw AfppfChannel(AfppfLaw law, const TransformedError& te, const Basis& basis,
                        const double* theta, double* theta_dot, double load, double inertia,
                        double k, double kappa, double adapt_rate, double sigma) noexcept {
  double fuzzy = 0.0;
  double norm_sq = 0.0;
  for (int j = 0; j < AdaptiveFuzzyPpf::kRules; ++j) {
    fuzzy += theta[j] * basis[j];
    norm_sq += theta[j] * theta[j];
  }

  // eqs. (25)/(34) with E3: h = kappa z + z_dot, z_dot = zeta w
  const double h = kappa * te.z + te.zeta * te.w;

  double command = 0.0;
  if (law == AfppfLaw::kPrinted) {
    // eqs. (30)/(39) as printed
    command = (load - fuzzy - k * h) * te.zeta_inverse;
  } else {
    // section C: h_dot = (kappa zeta + zeta_dot) w - zeta r + zeta e_ddot = -k h - theta^T S
    // on the nominal model
    const double bracket = -(kappa * te.zeta + te.zeta_dot) * te.w + te.zeta * te.r - k * h - fuzzy;
    command = load + inertia * te.zeta_inverse * bracket;
  }

  // eqs. (31)/(40): theta_dot = zeta (h S - rho theta)
  for (int j = 0; j < AdaptiveFuzzyPpf::kRules; ++j) {
    theta_dot[j] = adapt_rate * (h * basis[j] - sigma * theta[j]);
  }
  return {.command = command, .h = h, .theta_norm = std::sqrt(norm_sq), .fuzzy = fuzzy};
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
  if (law_ != AfppfLaw::kPrinted && law_ != AfppfLaw::kConsistent) {
    throw std::invalid_argument(
        fmt::format("law = {}: must be kPrinted or kConsistent", static_cast<int>(law_)));
  }
  Validate(gains_);
  Validate(nominal_);
}

ControlOutput AdaptiveFuzzyPpf::Compute(const Measurement& y, const State& s,
                                        State& s_dot) const noexcept {
  // both envelopes at once (one exponential when they decay at the same rate), both
  // transforms in lockstep
  const TransformedErrorPair te = TransformErrors(gains_.heave, gains_.pitch, y.t_s, y.x[kZs],
                                                  y.x[kZsDot], y.x[kPitch], y.x[kPitchDot]);
  const TransformedError& heave = te.first;
  const TransformedError& pitch = te.second;
  const BodyLoads loads = CalcSuspensionBodyLoads(nominal_, y.x);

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
  const ChannelLaw law1 = AfppfChannel(law_, heave, basis_v, s.data(), s_dot.data(), loads.heave_N,
                                       nominal_.sprung_mass_kg, gains_.k1, gains_.kappa1_per_s,
                                       gains_.zeta_v, gains_.rho_v);
  const ChannelLaw law2 =
      AfppfChannel(law_, pitch, basis_psi, s.data() + kRules, s_dot.data() + kRules,
                   -loads.pitch_Nm, nominal_.pitch_inertia_kg_m2, gains_.k2, gains_.kappa2_per_s,
                   gains_.zeta_psi, gains_.rho_psi);

  ControlOutput out;
  out.command.heave_N = law1.command;
  out.command.pitch_Nm = law2.command;
  out.signals = {heave.z,   pitch.z,         law1.h,          law2.h,     heave.eta,
                 pitch.eta, law1.theta_norm, law2.theta_norm, law1.fuzzy, law2.fuzzy};
  out.clamped_heave = heave.clamped;
  out.clamped_pitch = pitch.clamped;
  return out;
}

std::span<const std::string_view> AdaptiveFuzzyPpf::SignalNames() const noexcept {
  return kSignalNames;
}

std::span<const std::string_view> AdaptiveFuzzyPpf::StateNames() const noexcept {
  return kStateNames;
}

}  // namespace suspsim
