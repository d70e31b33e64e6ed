#include "suspsim/control/fuzzy_basis.h"
#include "control/simd_lanes.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "suspsim/base/validation_error.h"

namespace suspsim {
namespace {

using detail::Lanes;  // two channels in the lanes of one SSE2 register (simd_lanes.h)

/// u = 2 h (M - W c_2) of FiveRuleDiagonal at x, and whether the closed form applies there
/// (tame inputs, as the recurrence requires, and |u| within the bound; a NaN fails both tests).
struct FiveRuleExponent {
  double u;
  bool closed;
};

FiveRuleExponent Exponent(const FiveRuleDiagonal& rules, const double* x) noexcept {
  const DiagonalRuleBase& d = rules.general;
  bool tame = true;
  double weighted_sum = 0.0;  // M = sum_i x_i / w_i
  for (int i = 0; i < d.num_inputs; ++i) {
    tame = tame && std::abs(x[i]) <= 1e100;
    weighted_sum += x[i] * d.inv_width_sq[i];
  }
  const double u = rules.two_spacing * (weighted_sum - rules.weighted_middle);
  return {u, tame && std::abs(u) <= kFiveRuleMaxExponent};
}

/// S_0..S_4 from q = exp(u): terms q^j g_j over their sum. V is double or Lanes; both go through
/// the same operations in the same order, so a lane of the pair equals the single evaluation
/// bit for bit (no FMA contraction on the x86-64 baseline this is built for).
template <class V>
std::array<V, 5> FiveRuleClosedForm(V q, double g1, double g2) noexcept {
  const V r = 1.0 / q;
  const V t0 = g2 * (r * r);
  const V t1 = g1 * r;
  const V t3 = g1 * q;
  const V t4 = g2 * (q * q);
  // the middle term is 1, so the sum is >= 1 and its reciprocal is finite
  const V inv_sum = 1.0 / (((t0 + t4) + (t1 + t3)) + 1.0);
  return {t0 * inv_sum, t1 * inv_sum, inv_sum, t3 * inv_sum, t4 * inv_sum};
}

void RequireInputCount(int num_inputs) {
  if (num_inputs < 1 || num_inputs > kMaxFuzzyInputs) {
    throw ValidationError("num_inputs", fmt::format("{}", num_inputs),
                          fmt::format("must be in [1, {}]", kMaxFuzzyInputs));
  }
}

}  // namespace

FuzzyRuleBase PaperRuleBase(int num_inputs) {
  RequireInputCount(num_inputs);
  FuzzyRuleBase rules;
  rules.num_inputs = num_inputs;
  rules.num_rules = 5;
  // eq. (11), errata E8: rule l = 1..5 uses the set with centre l - 3 on every input
  for (int k = 0; k < rules.num_rules; ++k) {
    for (int i = 0; i < num_inputs; ++i) rules.centre[k][i] = -2.0 + k;
  }
  for (int i = 0; i < num_inputs; ++i) rules.width_sq[i] = 4.0;
  return rules;
}

FuzzyRuleBase GridRuleBase(int num_inputs, const double* centres, int num_centres,
                           double width_sq) {
  RequireInputCount(num_inputs);
  if (num_centres < 1 || centres == nullptr) {
    throw ValidationError("num_centres", fmt::format("{}", num_centres),
                          "must be >= 1 (with a centre array)");
  }
  for (int j = 0; j < num_centres; ++j) {
    if (!std::isfinite(centres[j])) {
      throw ValidationError(fmt::format("centres[{}]", j), fmt::format("{}", centres[j]),
                            "must be finite");
    }
  }
  if (!std::isfinite(width_sq) || width_sq <= 0.0) {
    throw ValidationError("width_sq", fmt::format("{}", width_sq), "must be finite and > 0");
  }
  long long count = 1;
  for (int i = 0; i < num_inputs; ++i) {
    count *= num_centres;
    if (count > kMaxFuzzyRules) {
      throw ValidationError(
          {.key = "num_centres",
           .value = fmt::format("{}", num_centres),
           .problem = fmt::format("for {} inputs: the grid has more than kMaxFuzzyRules = {} rules",
                                  num_inputs, kMaxFuzzyRules),
           .form = ValidationError::Form::kClause});
    }
  }

  FuzzyRuleBase rules;
  rules.num_inputs = num_inputs;
  rules.num_rules = static_cast<int>(count);
  // lexicographic order: the last input varies fastest, as nested loops over x_1 .. x_n
  for (int k = 0; k < rules.num_rules; ++k) {
    int rest = k;
    for (int i = num_inputs - 1; i >= 0; --i) {
      rules.centre[k][i] = centres[rest % num_centres];
      rest /= num_centres;
    }
  }
  for (int i = 0; i < num_inputs; ++i) rules.width_sq[i] = width_sq;
  return rules;
}

void Validate(const FuzzyRuleBase& rules) {
  RequireInputCount(rules.num_inputs);
  if (rules.num_rules < 1 || rules.num_rules > kMaxFuzzyRules) {
    throw ValidationError("num_rules", fmt::format("{}", rules.num_rules),
                          fmt::format("must be in [1, {}]", kMaxFuzzyRules));
  }
  for (int i = 0; i < rules.num_inputs; ++i) {
    if (!std::isfinite(rules.width_sq[i]) || rules.width_sq[i] <= 0.0) {
      throw ValidationError(fmt::format("width_sq[{}]", i), fmt::format("{}", rules.width_sq[i]),
                            "must be finite and > 0");
    }
  }
  for (int k = 0; k < rules.num_rules; ++k) {
    for (int i = 0; i < rules.num_inputs; ++i) {
      if (!std::isfinite(rules.centre[k][i])) {
        throw ValidationError(fmt::format("centre[{}][{}]", k, i),
                              fmt::format("{}", rules.centre[k][i]), "must be finite");
      }
    }
  }
}

void EvaluateBasis(const FuzzyRuleBase& rules, const double* x, double* s) noexcept {
  const int n = rules.num_rules;
  // log of each rule's firing strength, prod_i exp(-(x_i - c_ki)^2 / w_i); s holds it for now
  double best = -std::numeric_limits<double>::infinity();
  bool has_nan = false;
  for (int k = 0; k < n; ++k) {
    double exponent = 0.0;
    for (int i = 0; i < rules.num_inputs; ++i) {
      const double d = x[i] - rules.centre[k][i];
      exponent -= d * d / rules.width_sq[i];
    }
    s[k] = exponent;
    has_nan = has_nan || std::isnan(exponent);
    best = std::max(best, exponent);
  }
  // eq. (7) relative to the best rule: the largest term is exp(0) = 1, so the sum is >= 1.
  // A NaN input, or one so far out that every exponent is -inf, gives the uniform vector.
  if (has_nan || !std::isfinite(best)) {
    for (int k = 0; k < n; ++k) s[k] = 1.0 / n;
    return;
  }
  double sum = 0.0;
  for (int k = 0; k < n; ++k) {
    s[k] = std::exp(s[k] - best);
    sum += s[k];
  }
  for (int k = 0; k < n; ++k) s[k] /= sum;
}

std::optional<DiagonalRuleBase> MakeDiagonalRuleBase(const FuzzyRuleBase& rules) noexcept {
  const int n = rules.num_rules;
  const int m = rules.num_inputs;
  if (n < 1 || n > kMaxFuzzyRules || m < 1 || m > kMaxFuzzyInputs) return std::nullopt;
  DiagonalRuleBase d;
  d.num_rules = n;
  d.num_inputs = m;
  d.first_centre = rules.centre[0][0];
  d.spacing = n > 1 ? rules.centre[1][0] - rules.centre[0][0] : 1.0;
  if (!(d.spacing > 0.0) || !std::isfinite(d.spacing) || !std::isfinite(d.first_centre)) {
    return std::nullopt;
  }
  // the recurrence assumes c_k = c_0 + k spacing exactly; accept the rounding of a centre
  // table written as c_0 + k spacing (or read from a file), nothing more
  constexpr double kUlps = 8.0 * std::numeric_limits<double>::epsilon();
  for (int k = 0; k < n; ++k) {
    const double c = d.first_centre + k * d.spacing;
    for (int i = 0; i < m; ++i) {
      const double actual = rules.centre[k][i];
      if (!(std::abs(actual - c) <= kUlps * std::max(std::abs(c), d.spacing))) {
        return std::nullopt;
      }
    }
  }
  d.sum_inv_width_sq = 0.0;
  for (int i = 0; i < m; ++i) {
    if (!(rules.width_sq[i] > 0.0) || !std::isfinite(rules.width_sq[i])) return std::nullopt;
    d.inv_width_sq[i] = 1.0 / rules.width_sq[i];
    d.sum_inv_width_sq += d.inv_width_sq[i];
  }
  d.ratio_step = std::exp(-2.0 * d.spacing * d.spacing * d.sum_inv_width_sq);
  d.position_scale = 1.0 / (d.sum_inv_width_sq * d.spacing);
  d.position_offset = d.first_centre / d.spacing;
  return d;
}

void EvaluateBasis(const DiagonalRuleBase& rules, const double* x, double* s) noexcept {
  const int n = rules.num_rules;
  const double c0 = rules.first_centre;
  const double h = rules.spacing;
  // NaN, infinite or huge inputs: the direct computation, for EvaluateBasis's semantics (the
  // uniform vector when an exponent is NaN or every one is -inf). The test is written so that a
  // NaN fails it.
  bool tame = true;
  double weighted_sum = 0.0;  // M = sum_i x_i / w_i
  for (int i = 0; i < rules.num_inputs; ++i) {
    tame = tame && std::abs(x[i]) <= 1e100;
    weighted_sum += x[i] * rules.inv_width_sq[i];
  }
  if (!tame) {
    double best = -std::numeric_limits<double>::infinity();
    bool has_nan = false;
    for (int k = 0; k < n; ++k) {
      double exponent = 0.0;
      for (int i = 0; i < rules.num_inputs; ++i) {
        const double d = x[i] - (c0 + k * h);
        exponent -= d * d * rules.inv_width_sq[i];
      }
      s[k] = exponent;
      has_nan = has_nan || std::isnan(exponent);
      best = std::max(best, exponent);
    }
    if (has_nan || !std::isfinite(best)) {
      for (int k = 0; k < n; ++k) s[k] = 1.0 / n;
      return;
    }
    double sum = 0.0;
    for (int k = 0; k < n; ++k) {
      s[k] = std::exp(s[k] - best);
      sum += s[k];
    }
    for (int k = 0; k < n; ++k) s[k] /= sum;
    return;
  }

  // The exponent is largest at the centre nearest the weighted mean M/W; that rule gets
  // membership 1 and the others follow by ratios <= 1 outwards, so nothing overflows and the
  // far rules underflow gracefully, as in the log-space direct computation.
  const double w = rules.sum_inv_width_sq;
  // the index of the centre nearest M/W; rounding here only picks the starting rule (a
  // neighbour of the best one would do as well, its ratios staying near 1)
  const double position = weighted_sum * rules.position_scale - rules.position_offset;
  const double clamped = std::clamp(position + 0.5, 0.0, static_cast<double>(n - 1));
  const int best = static_cast<int>(clamped);  // truncation of a value >= 0: the floor
  const double c_best = c0 + best * h;
  // m_{k+1}/m_k = exp(t - h^2 W) and m_{k-1}/m_k = exp(-t - h^2 W) at k = best, with
  // t = 2 h (M - W c_best); each further rule multiplies by ratio_step = exp(-2 h^2 W). The
  // two first ratios multiply to ratio_step, so ONE exponential gives both. The smaller one,
  // exp(-|t| - h^2 W), is on the side away from M/W and never overflows. The larger one, on
  // the side of M/W, is needed only when rules lie on that side, and then c_best is the centre
  // nearest M/W (no clamping to an end), so |t| <= h^2 W: smaller >= ratio_step, and
  // larger = ratio_step / smaller <= 1 to rounding.
  const double t = 2.0 * h * (weighted_sum - w * c_best);
  const double half_log_step = h * h * w;  // -ln(ratio_step)/2
  const double smaller = std::exp(-std::abs(t) - half_log_step);
  const bool has_up = best + 1 < n;
  const bool has_down = best > 0;
  const bool up_is_larger = t >= 0.0;  // M/W lies at or above c_best
  double larger = 0.0;
  if (up_is_larger ? has_up : has_down) {
    // the quotient has full precision while ratio_step is a normal number; a rule base whose
    // ratio_step underflows (2 h^2 W > 708, extreme) takes its own exponential
    larger = rules.ratio_step >= std::numeric_limits<double>::min()
                 ? rules.ratio_step / smaller
                 : std::exp(std::abs(t) - half_log_step);
  }
  const double up_ratio = up_is_larger ? larger : smaller;
  const double down_ratio = up_is_larger ? smaller : larger;
  s[best] = 1.0;
  double sum = 1.0;
  if (has_up) {
    double ratio = up_ratio;
    double value = 1.0;
    for (int k = best + 1; k < n; ++k) {
      value *= ratio;
      s[k] = value;
      sum += value;
      ratio *= rules.ratio_step;
    }
  }
  if (has_down) {
    double ratio = down_ratio;
    double value = 1.0;
    for (int k = best - 1; k >= 0; --k) {
      value *= ratio;
      s[k] = value;
      sum += value;
      ratio *= rules.ratio_step;
    }
  }
  const double inv_sum = 1.0 / sum;
  for (int k = 0; k < n; ++k) s[k] *= inv_sum;
}

std::optional<FiveRuleDiagonal> MakeFiveRuleDiagonal(const DiagonalRuleBase& rules) noexcept {
  if (rules.num_rules != 5) return std::nullopt;
  const double h = rules.spacing;
  const double w = rules.sum_inv_width_sq;
  const double log_g1 = h * h * w;  // W h^2; g_2 = exp(-4 W h^2) must be normal (and W finite)
  if (!(4.0 * log_g1 <= 700.0)) return std::nullopt;
  FiveRuleDiagonal f;
  f.general = rules;
  f.weighted_middle = w * (rules.first_centre + 2.0 * h);
  f.two_spacing = 2.0 * h;
  // each its own exponential (not g1^4), for full precision
  f.g1 = std::exp(-log_g1);
  f.g2 = std::exp(-4.0 * log_g1);
  return f;
}

void EvaluateBasis(const FiveRuleDiagonal& rules, const double* x, double* s) noexcept {
  const FiveRuleExponent e = Exponent(rules, x);
  if (!e.closed) {
    EvaluateBasis(rules.general, x, s);
    return;
  }
  const std::array<double, 5> t = FiveRuleClosedForm(std::exp(e.u), rules.g1, rules.g2);
  for (int k = 0; k < 5; ++k) s[k] = t[static_cast<std::size_t>(k)];
}

void EvaluateBasisPair(const FiveRuleDiagonal& rules, const double* x_first, const double* x_second,
                       double* s_first, double* s_second) noexcept {
  const FiveRuleExponent a = Exponent(rules, x_first);
  const FiveRuleExponent b = Exponent(rules, x_second);
  if (!(a.closed && b.closed)) {
    // rare (far out or non-finite): each on its own, which is what the pair must equal
    EvaluateBasis(rules, x_first, s_first);
    EvaluateBasis(rules, x_second, s_second);
    return;
  }
  // two exponentials (glibc has no packed one), then both channels' 1/q and 1/sum as one divpd
  const std::array<Lanes, 5> t =
      FiveRuleClosedForm(Lanes{std::exp(a.u), std::exp(b.u)}, rules.g1, rules.g2);
  for (int k = 0; k < 5; ++k) {
    s_first[k] = t[static_cast<std::size_t>(k)][0];
    s_second[k] = t[static_cast<std::size_t>(k)][1];
  }
}

}  // namespace suspsim
