#pragma once
/// @file fuzzy_basis.h
/// Fuzzy logic system of eqs. (6)-(8), (11): Gaussian memberships, product inference and the
/// normalised basis S(X), so that y(X) = theta^T S(X). Storage is fixed-size: evaluating the
/// basis never allocates.

#include <array>
#include <optional>

namespace suspsim {

inline constexpr int kMaxFuzzyRules = 128;
inline constexpr int kMaxFuzzyInputs = 4;

/// Rule k fires with prod_i exp(-(x_i - centre[k][i])^2 / width_sq[i]) for input i.
struct FuzzyRuleBase {
  int num_rules{0};
  int num_inputs{0};
  std::array<std::array<double, kMaxFuzzyInputs>, kMaxFuzzyRules> centre{};
  std::array<double, kMaxFuzzyInputs> width_sq{};  ///< denominator of the Gaussian exponent
};

/// The paper's rule base (eq. 11, errata E8): `num_inputs` inputs, 5 rules on the diagonal,
/// rule l uses centre -2, -1, 0, 1, 2 for every input, exp(-(x - c)^2 / 4). Throws
/// std::invalid_argument unless 1 <= num_inputs <= kMaxFuzzyInputs.
FuzzyRuleBase PaperRuleBase(int num_inputs = 2);

/// A full grid: every combination of the given centres for every input (centres^inputs rules),
/// in lexicographic order (the last input varies fastest). Throws std::invalid_argument when
/// that exceeds kMaxFuzzyRules, or for bad counts, non-finite centres or width_sq <= 0.
FuzzyRuleBase GridRuleBase(int num_inputs, const double* centres, int num_centres, double width_sq);

/// Throws std::invalid_argument for counts out of range or non-positive widths.
void Validate(const FuzzyRuleBase& rules);

using FuzzyVector = std::array<double, kMaxFuzzyRules>;

/// Fills s[0..num_rules) with the normalised basis S(X) of eq. (7); the rest is left as is.
/// Memberships are computed in log space relative to the best rule, so the sum never underflows
/// and S always sums to 1. A NaN input (or one so large that every exponent is -inf) gives the
/// uniform vector 1/num_rules. `rules` must be valid (see Validate).
void EvaluateBasis(const FuzzyRuleBase& rules, const double* x, double* s) noexcept;

/// A diagonal rule base with evenly spaced centres (PaperRuleBase is one): rule k puts every
/// input on the same centre c_k = first_centre + k spacing, input i has width_sq[i]. Its
/// exponents -sum_i (x_i - c_k)^2 / w_i are a quadratic in k, so the ratio of neighbouring
/// memberships is exp(2 spacing (M - W m_k)) with W = sum_i 1/w_i, M = sum_i x_i/w_i and m_k the
/// midpoint (c_k + c_{k+1})/2, and each further ratio is the previous one times
/// exp(-2 spacing^2 W). The first ratios up and down from one rule multiply to that factor, so
/// S(X) costs 1 exponential (and a division) instead of num_rules.
struct DiagonalRuleBase {
  int num_rules{0};
  int num_inputs{0};
  double first_centre{};                               ///< c_0
  double spacing{};                                    ///< c_{k+1} - c_k, > 0
  std::array<double, kMaxFuzzyInputs> inv_width_sq{};  ///< 1 / width_sq[i]
  double sum_inv_width_sq{};                           ///< W
  /// The best rule is the nearest integer to M position_scale - position_offset, i.e.
  /// (M / W - c_0) / spacing: position_scale = 1 / (W spacing), position_offset = c_0 / spacing.
  double position_scale{};
  double position_offset{};
  double ratio_step{};  ///< exp(-2 spacing^2 W)
};

/// The diagonal form of `rules` when every rule has one centre on all inputs and the centres
/// increase evenly (to a few ulps); std::nullopt otherwise. `rules` must be valid.
std::optional<DiagonalRuleBase> MakeDiagonalRuleBase(const FuzzyRuleBase& rules) noexcept;

/// The same normalised basis S(X) as EvaluateBasis on the rule base it was made from (equal to
/// rounding, about 1e-15), by the recurrence above, starting from the rule whose centre is
/// nearest the weighted input mean M/W (the best rule), so that every ratio is <= 1 and nothing
/// overflows. NaN, infinite or huge (|x_i| > 1e100) inputs take the direct path, with the same
/// results as EvaluateBasis (the uniform vector for NaN).
void EvaluateBasis(const DiagonalRuleBase& rules, const double* x, double* s) noexcept;

}  // namespace suspsim
