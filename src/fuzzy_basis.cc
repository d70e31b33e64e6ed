#include "suspsim/fuzzy_basis.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace suspsim {
namespace {

void RequireInputCount(int num_inputs) {
  if (num_inputs < 1 || num_inputs > kMaxFuzzyInputs) {
    throw std::invalid_argument(
        fmt::format("num_inputs = {}: must be in [1, {}]", num_inputs, kMaxFuzzyInputs));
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
    throw std::invalid_argument(
        fmt::format("num_centres = {}: must be >= 1 (with a centre array)", num_centres));
  }
  for (int j = 0; j < num_centres; ++j) {
    if (!std::isfinite(centres[j])) {
      throw std::invalid_argument(fmt::format("centres[{}] = {}: must be finite", j, centres[j]));
    }
  }
  if (!std::isfinite(width_sq) || width_sq <= 0.0) {
    throw std::invalid_argument(fmt::format("width_sq = {}: must be finite and > 0", width_sq));
  }
  long long count = 1;
  for (int i = 0; i < num_inputs; ++i) {
    count *= num_centres;
    if (count > kMaxFuzzyRules) {
      throw std::invalid_argument(fmt::format(
          "num_centres = {} for {} inputs: the grid has more than kMaxFuzzyRules = {} rules",
          num_centres, num_inputs, kMaxFuzzyRules));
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
    throw std::invalid_argument(
        fmt::format("num_rules = {}: must be in [1, {}]", rules.num_rules, kMaxFuzzyRules));
  }
  for (int i = 0; i < rules.num_inputs; ++i) {
    if (!std::isfinite(rules.width_sq[i]) || rules.width_sq[i] <= 0.0) {
      throw std::invalid_argument(
          fmt::format("width_sq[{}] = {}: must be finite and > 0", i, rules.width_sq[i]));
    }
  }
  for (int k = 0; k < rules.num_rules; ++k) {
    for (int i = 0; i < rules.num_inputs; ++i) {
      if (!std::isfinite(rules.centre[k][i])) {
        throw std::invalid_argument(
            fmt::format("centre[{}][{}] = {}: must be finite", k, i, rules.centre[k][i]));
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

}  // namespace suspsim
