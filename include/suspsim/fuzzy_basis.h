#pragma once
/// @file fuzzy_basis.h
/// Fuzzy logic system of eqs. (6)-(8), (11): Gaussian memberships, product inference and the
/// normalised basis S(X), so that y(X) = theta^T S(X). Storage is fixed-size: evaluating the
/// basis never allocates.

#include <array>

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
FuzzyRuleBase GridRuleBase(int num_inputs, const double* centres, int num_centres,
                           double width_sq);

/// Throws std::invalid_argument for counts out of range or non-positive widths.
void Validate(const FuzzyRuleBase& rules);

using FuzzyVector = std::array<double, kMaxFuzzyRules>;

/// Fills s[0..num_rules) with the normalised basis S(X) of eq. (7); the rest is left as is.
/// Memberships are computed in log space relative to the best rule, so the sum never underflows
/// and S always sums to 1. A NaN input (or one so large that every exponent is -inf) gives the
/// uniform vector 1/num_rules. `rules` must be valid (see Validate).
void EvaluateBasis(const FuzzyRuleBase& rules, const double* x, double* s) noexcept;

}  // namespace suspsim
