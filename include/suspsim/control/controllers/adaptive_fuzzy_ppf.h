#pragma once
/// @file adaptive_fuzzy_ppf.h
/// The paper's adaptive fuzzy PPF fault-tolerant controller, eqs. (23)-(25), (30)-(31),
/// (34), (39)-(40), in two readings (docs/model.md section 8; docs/errata.md E5):
///  - kPrinted: the law as printed, only E3 fixed:
///      h1 = kappa1 z1 + zeta1 w1,  F_v* = (SF - theta_v^T S_v(x1, x2) - k1 h1) / zeta1
///      h2 = kappa2 z2 + zeta2 w2,  F_psi* = (-M_s - theta_p^T S_p(x3, x4) - k2 h2) / zeta2
///  - kConsistent: the same design re-derived with consistent units:
///      F_v* = SF + (m/zeta1) [-(kappa1 zeta1 + zeta1_dot) w1 + zeta1 r1 - k1 h1 - theta_v^T S_v]
///      F_psi* = -M_s + (I/zeta2) [-(kappa2 zeta2 + zeta2_dot) w2 + zeta2 r2 - k2 h2 - theta_p^T
///      S_p]
/// Both use the adaptation laws (31), (40):
///      theta_v_dot = zeta_v (h1 S_v - rho_v theta_v), theta_p_dot = zeta_psi (h2 S_p - rho_psi
///      theta_p)

#include <optional>

#include "suspsim/control/channel_input.h"
#include "suspsim/control/controller.h"
#include "suspsim/control/fuzzy_basis.h"
#include "suspsim/control/prescribed_performance.h"

namespace suspsim {

enum class AfppfLaw { kPrinted, kConsistent };

struct AdaptiveFuzzyPpfGains {
  double k1{40.0};  ///< Table 2 (1/s in the consistent law)
  double k2{60.0};
  double kappa1_per_s{5.0};  ///< sliding-surface slope, eq. (25)
  double kappa2_per_s{3.0};  ///< eq. (34)
  double zeta_v{0.1};        ///< adaptation rate of eq. (31)
  double rho_v{10.0};        ///< sigma-modification of eq. (31)
  double zeta_psi{0.2};      ///< eq. (40)
  double rho_psi{5.0};
  PerformanceEnvelope heave{{0.058, 0.006, 1.2}, 0.98, 0.98, 0.999};
  PerformanceEnvelope pitch{
      {0.1 * 3.141592653589793, 0.01 * 3.141592653589793, 1.2}, 0.98, 0.98, 0.999};
  bool operator==(const AdaptiveFuzzyPpfGains&) const = default;
};
/// Throws std::invalid_argument naming the field unless k1, k2, kappa1, kappa2 are finite and
/// > 0, zeta_v, rho_v, zeta_psi, rho_psi are finite and >= 0 (0 switches adaptation or the
/// sigma-modification off, for ablations; the paper uses positive values), and both envelopes
/// are valid (field names prefixed "heave." / "pitch.").
void Validate(const AdaptiveFuzzyPpfGains& gains);

class AdaptiveFuzzyPpf {
 public:
  static constexpr int kRules = 5;  ///< the paper's 5 rules per channel
  /// theta_hat_v[0..5), theta_hat_psi[0..5), initialised at 0. Element j belongs to rule
  /// l = j + 1, centre l - 3 (StateNames: theta_v_1..theta_v_5, theta_psi_1..theta_psi_5).
  using State = std::array<double, std::size_t{2} * kRules>;
  using Measurement = suspsim::Measurement;
  AdaptiveFuzzyPpf(AfppfLaw law, const AdaptiveFuzzyPpfGains& gains, const HalfCarParams& nominal);
  State InitialState() const noexcept { return {}; }
  /// Signals (CSV names):
  ///   z1, z2                transformed errors of eq. (23), dimensionless
  ///   h1_per_s, h2_per_s    sliding variables h = kappa z + zeta w of eqs. (25), (34)
  ///   eta1, eta2            e/delta (clamped), dimensionless
  ///   theta_v_norm, theta_psi_norm   |theta_hat_v|, |theta_hat_psi| (Figure 11)
  ///   fuzzy_v, fuzzy_psi    theta_hat^T S(X); its unit is that of the law's bracket: 1/s^2 in
  ///                         kConsistent (h_dot = -k h - theta^T S on the nominal plant), the
  ///                         paper's (inconsistent) N-like unit in kPrinted
  /// The law uses the clamped TransformedError; the fuzzy inputs are the raw states
  /// X_v = [x1, x2], X_psi = [x3, x4] (unscaled, errata E8), with PaperRuleBase(2).
  ControlOutput Compute(const Measurement& y, const State& s, State& s_dot) const noexcept;

  /// The adaptive law under a held measurement (zero-order hold): theta_dot =
  /// zeta (h S - rho theta) of eqs. (31)/(40) with the sliding variables h and the fuzzy bases S
  /// of the measurement fixed, so that between two control instants the weights follow their
  /// ODE without the law's output being computed at every stage. Filled by the four-argument
  /// Compute at the control instant.
  struct Hold {
    std::array<double, kRules> basis_v{};
    std::array<double, kRules> basis_psi{};
    double h_v_per_s{0.0};
    double h_psi_per_s{0.0};
    double zeta_v{0.0};
    double zeta_psi{0.0};
    double rho_v{0.0};
    double rho_psi{0.0};
    /// Compute(y, s, s_dot)'s s_dot at the held y, bit for bit.
    void Derivative(const State& s, State& s_dot) const noexcept;
  };
  /// Compute, and in `hold` what the law's derivative needs of y until the next instant.
  ControlOutput Compute(const Measurement& y, const State& s, State& s_dot,
                        Hold& hold) const noexcept;

  std::span<const std::string_view> SignalNames() const noexcept;
  /// The nominal parameters it was built from; the simulator splits its command by their
  /// axle distances (eq. 42 is the controller's allocation).
  const HalfCarParams& nominal() const noexcept { return nominal_; }
  std::span<const std::string_view> StateNames() const noexcept;

 private:
  /// Compute, and what a Hold keeps of y when `hold` is not null.
  ControlOutput Evaluate(const Measurement& y, const State& s, State& s_dot,
                         Hold* hold) const noexcept;

  AfppfLaw law_;
  AdaptiveFuzzyPpfGains gains_;
  HalfCarParams nominal_;
  FuzzyRuleBase rules_;
  /// rules_ in diagonal form (always present for PaperRuleBase): 1 exponential per basis
  std::optional<DiagonalRuleBase> diagonal_;
  /// and in the 5-rule closed form (also always present): both channels' bases as one pair
  std::optional<FiveRuleDiagonal> five_;
};

/// One body channel of the law above, for the laws that act channel by channel on every vehicle
/// model (vehicle_laws.h). Channel 0 (heave) takes the heave gains: k1, kappa1, zeta_v, rho_v
/// and the `heave` envelope. Every other channel (pitch, and the full car's roll) takes the
/// pitch gains: k2, kappa2, zeta_psi, rho_psi and the `pitch` envelope. The fuzzy inputs are
/// the raw X = [e, e_dot] with PaperRuleBase(2), and kStates = kRules weights per channel. On
/// the half car's two channels it is AdaptiveFuzzyPpf's arithmetic one channel at a time:
///   h = kappa z + zeta w,  theta_dot = zeta_a (h S(X) - rho theta),
///   F = (l - theta^T S - k h)/zeta                                  (kPrinted)
///   F = l + (J/zeta) [-(kappa zeta + zeta_dot) w + zeta r - k h - theta^T S]   (kConsistent)
class AdaptiveFuzzyPpfChannel {
 public:
  static constexpr std::size_t kStates = AdaptiveFuzzyPpf::kRules;
  AdaptiveFuzzyPpfChannel(AfppfLaw law, const AdaptiveFuzzyPpfGains& gains);
  /// The channel's force (N or N m); theta_dot gets the rates of its kStates weights.
  double operator()(const ChannelInput& in, const double* theta, double* theta_dot) const noexcept;

 private:
  AfppfLaw law_;
  AdaptiveFuzzyPpfGains gains_;
  FuzzyRuleBase rules_;
  std::optional<FiveRuleDiagonal> five_;  ///< rules_ in closed form (always present)
};

}  // namespace suspsim
