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

/// The 5-rule diagonal basis (the paper's eq. 11 is one) in closed form. With the middle rule as
/// the reference, j = k - 2 in -2..2, the exponents of the comment above give
///   m_{2+j} / m_2 = q^j g_j,   q = exp(u),  u = 2 h (M - W c_2),  g_j = exp(-W h^2 j^2),
/// so S(X) costs one exponential, one reciprocal (1/q) and one reciprocal of the sum, with g_1
/// and g_2 fixed at construction. The closed form holds for |u| <= kFiveRuleMaxExponent and tame
/// inputs (|x_i| <= 1e100, as the recurrence); everything else takes EvaluateBasis(general, ...).
struct FiveRuleDiagonal {
  DiagonalRuleBase general;  ///< the rule base; its recurrence is the fallback
  double weighted_middle{};  ///< W c_2
  double two_spacing{};      ///< 2 h
  double g1{};               ///< exp(-W h^2)
  double g2{};               ///< exp(-4 W h^2), a normal number (see MakeFiveRuleDiagonal)
};

/// |u| bound of the closed form: q^2 and q^-2 stay within exp(+-600), finite and normal
/// (DBL_MAX = exp(709.78), DBL_MIN = exp(-708.4)), so no term overflows, none is 0 * inf, and
/// the sum (<= 5 exp(600)) and its reciprocal (>= exp(-602)) are finite and normal. Beyond it
/// one rule dominates by more than exp(300) anyway, and the recurrence is as cheap.
inline constexpr double kFiveRuleMaxExponent = 300.0;

/// The closed form of `rules` when it has 5 rules and 4 W h^2 <= 700 (g_2 is then a normal
/// number: a g_2 that underflowed would lose terms that still matter for |u| near the bound);
/// std::nullopt otherwise.
std::optional<FiveRuleDiagonal> MakeFiveRuleDiagonal(const DiagonalRuleBase& rules) noexcept;

/// S(X) in s[0..5), equal to EvaluateBasis(rules.general, x, s) and to EvaluateBasis of the rule
/// base it was made from to rounding: each entry within 2e-15 (1 + U) relative of the exact
/// value, U = 2 h (sum_i |x_i|/w_i + W |c_2|) the scale of u's own rounding (more accurate than
/// the direct form, whose exponents cancel). NaN, infinite or huge inputs take the fallback,
/// with its semantics (the uniform vector for NaN).
void EvaluateBasis(const FiveRuleDiagonal& rules, const double* x, double* s) noexcept;

/// Two inputs at once (e.g. afppf's heave X_v and pitch X_psi), equal bit for bit to
/// EvaluateBasis(rules, x_first, s_first) and EvaluateBasis(rules, x_second, s_second): the two
/// go through the same IEEE operations in the two lanes of SSE2 registers, so that their two
/// reciprocals cost one divpd each.
void EvaluateBasisPair(const FiveRuleDiagonal& rules, const double* x_first, const double* x_second,
                       double* s_first, double* s_second) noexcept;

}  // namespace suspsim
