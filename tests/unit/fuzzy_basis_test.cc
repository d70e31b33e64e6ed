// Tests of the fuzzy basis S(X) of eqs. (6)-(8), (11) and errata E8.
#include "suspsim/control/fuzzy_basis.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

namespace suspsim {
namespace {

using ::testing::HasSubstr;

double Sum(const FuzzyVector& s, int n) { return std::accumulate(s.begin(), s.begin() + n, 0.0); }

TEST(FuzzyBasisTest, PaperRuleBaseLayout) {
  const FuzzyRuleBase rules = PaperRuleBase(2);
  EXPECT_EQ(rules.num_rules, 5);
  EXPECT_EQ(rules.num_inputs, 2);
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(rules.centre[k][0], -2.0 + k);  // rule l = k + 1 has centre l - 3 (E8)
    EXPECT_EQ(rules.centre[k][1], -2.0 + k);
  }
  EXPECT_EQ(rules.width_sq[0], 4.0);
  EXPECT_EQ(rules.width_sq[1], 4.0);
  EXPECT_EQ(PaperRuleBase(3).num_inputs, 3);
  EXPECT_NO_THROW(Validate(rules));
  EXPECT_THROW(PaperRuleBase(0), std::invalid_argument);
  EXPECT_THROW(PaperRuleBase(kMaxFuzzyInputs + 1), std::invalid_argument);
}

TEST(FuzzyBasisTest, HandComputedValue) {
  const FuzzyRuleBase rules = PaperRuleBase(2);
  const double x[2] = {0.3, -0.7};
  FuzzyVector s{};
  EvaluateBasis(rules, x, s.data());
  // eq. (7): prod_i exp(-(x_i - c)^2/4), normalised over the 5 rules
  double m[5];
  double total = 0.0;
  for (int k = 0; k < 5; ++k) {
    const double c = k - 2.0;
    m[k] = std::exp(-(0.3 - c) * (0.3 - c) / 4.0) * std::exp(-(-0.7 - c) * (-0.7 - c) / 4.0);
    total += m[k];
  }
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(s[k], m[k] / total, 1e-15) << "rule " << k;
  // the same numbers, written out: rule 3 (centre 0) has exp(-(0.09 + 0.49)/4) = exp(-0.145)
  EXPECT_NEAR(s[2], std::exp(-0.145) / total, 1e-15);
  EXPECT_NEAR(Sum(s, 5), 1.0, 1e-15);
  EXPECT_EQ(s[5], 0.0);  // entries past num_rules are left untouched
}

TEST(FuzzyBasisTest, TinyInputsGiveTheConstantVectorOfErrataE8) {
  const FuzzyRuleBase rules = PaperRuleBase(2);
  const double x[2] = {1e-4, -2e-4};  // tiny inputs: S is practically constant
  FuzzyVector s{};
  EvaluateBasis(rules, x, s.data());
  const double expected[5] = {0.054, 0.244, 0.403, 0.244, 0.054};
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(s[k], expected[k], 5e-4) << "rule " << k;
  double norm_sq = 0.0;
  for (int k = 0; k < 5; ++k) norm_sq += s[k] * s[k];
  EXPECT_NEAR(norm_sq, 0.287, 5e-4);
  // at X = 0 exactly: exp(-c^2/2)/(1 + 2 e^-1/2 + 2 e^-2)
  const double zero[2] = {0.0, 0.0};
  EvaluateBasis(rules, zero, s.data());
  const double total = 1.0 + 2.0 * std::exp(-0.5) + 2.0 * std::exp(-2.0);
  EXPECT_NEAR(s[0], std::exp(-2.0) / total, 1e-15);
  EXPECT_NEAR(s[1], std::exp(-0.5) / total, 1e-15);
  EXPECT_NEAR(s[2], 1.0 / total, 1e-15);
  EXPECT_EQ(s[0], s[4]);
  EXPECT_EQ(s[1], s[3]);
}

TEST(FuzzyBasisTest, SumsToOneEverywhereAndNeverUnderflows) {
  const FuzzyRuleBase rules = PaperRuleBase(2);
  FuzzyVector s{};
  for (const double a : {-1e3, -50.0, -2.0, -0.3, 0.0, 0.7, 2.0, 60.0, 1e3}) {
    for (const double b : {-1e3, -3.0, 0.0, 1.5, 1e3}) {
      const double x[2] = {a, b};
      EvaluateBasis(rules, x, s.data());
      for (int k = 0; k < 5; ++k) {
        EXPECT_TRUE(std::isfinite(s[k]));
        EXPECT_GE(s[k], 0.0);
      }
      EXPECT_NEAR(Sum(s, 5), 1.0, 1e-14) << "x = (" << a << ", " << b << ")";
    }
  }
  // far out every membership underflows (exp(-1152) = 0 even for the best rule); the log-space
  // normalisation still picks the nearest rule
  const double far[2] = {50.0, 50.0};
  EvaluateBasis(rules, far, s.data());
  EXPECT_NEAR(s[4], 1.0, 1e-15);
  EXPECT_NEAR(s[3], std::exp(-(49.0 * 49.0 - 48.0 * 48.0) / 2.0), 1e-60);  // exp(-48.5)
  EXPECT_NEAR(s[0], std::exp(-(52.0 * 52.0 - 48.0 * 48.0) / 2.0), 1e-95);  // exp(-200)
  // and S(-x) is S(x) reversed
  const double x[2] = {0.8, -1.9};
  const double minus_x[2] = {-0.8, 1.9};
  FuzzyVector s_minus{};
  EvaluateBasis(rules, x, s.data());
  EvaluateBasis(rules, minus_x, s_minus.data());
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(s[k], s_minus[4 - k], 1e-15);
}

TEST(FuzzyBasisTest, NonFiniteInputGivesUniformVector) {
  const FuzzyRuleBase rules = PaperRuleBase(2);
  FuzzyVector s{};
  for (const double bad : {std::nan(""), std::numeric_limits<double>::infinity()}) {
    const double x[2] = {0.1, bad};
    EvaluateBasis(rules, x, s.data());
    for (int k = 0; k < 5; ++k) EXPECT_EQ(s[k], 0.2);
  }
}

TEST(FuzzyBasisTest, GridRuleBaseCountsOrderAndPeaks) {
  const double centres[3] = {-1.0, 0.0, 1.0};
  const FuzzyRuleBase grid = GridRuleBase(2, centres, 3, 0.5);
  EXPECT_EQ(grid.num_rules, 9);
  EXPECT_EQ(grid.num_inputs, 2);
  EXPECT_NO_THROW(Validate(grid));
  // lexicographic: the last input varies fastest
  EXPECT_EQ(grid.centre[0][0], -1.0);
  EXPECT_EQ(grid.centre[0][1], -1.0);
  EXPECT_EQ(grid.centre[1][0], -1.0);
  EXPECT_EQ(grid.centre[1][1], 0.0);
  EXPECT_EQ(grid.centre[3][0], 0.0);
  EXPECT_EQ(grid.centre[3][1], -1.0);
  EXPECT_EQ(grid.centre[8][0], 1.0);
  EXPECT_EQ(grid.centre[8][1], 1.0);
  EXPECT_EQ(grid.width_sq[1], 0.5);
  // at each grid point its own rule fires most
  FuzzyVector s{};
  for (int k = 0; k < grid.num_rules; ++k) {
    const double x[2] = {grid.centre[k][0], grid.centre[k][1]};
    EvaluateBasis(grid, x, s.data());
    EXPECT_EQ(std::max_element(s.begin(), s.begin() + 9) - s.begin(), k);
    EXPECT_NEAR(Sum(s, 9), 1.0, 1e-15);
  }
  EXPECT_EQ(GridRuleBase(4, centres, 3, 1.0).num_rules, 81);
  EXPECT_EQ(GridRuleBase(1, centres, 3, 1.0).num_rules, 3);
  const double seven[7] = {-3, -2, -1, 0, 1, 2, 3};
  EXPECT_EQ(GridRuleBase(2, seven, 7, 1.0).num_rules, 49);
}

TEST(FuzzyBasisTest, GridAndValidateRejectBadInput) {
  const double centres[4] = {-1.0, 0.0, 1.0, 2.0};
  auto message = [](auto&& f) {
    try {
      f();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no throw");
  };
  // 4^4 = 256 > 128 rules
  EXPECT_THAT(message([&] { GridRuleBase(4, centres, 4, 1.0); }), HasSubstr("kMaxFuzzyRules"));
  EXPECT_THAT(message([&] { GridRuleBase(2, centres, 4, 0.0); }), HasSubstr("width_sq = 0"));
  EXPECT_THAT(message([&] { GridRuleBase(2, centres, 0, 1.0); }), HasSubstr("num_centres = 0"));
  EXPECT_THAT(message([&] { GridRuleBase(0, centres, 4, 1.0); }), HasSubstr("num_inputs = 0"));

  FuzzyRuleBase rules = PaperRuleBase(2);
  rules.width_sq[1] = -4.0;
  EXPECT_THAT(message([&] { Validate(rules); }), HasSubstr("width_sq[1] = -4"));
  rules = PaperRuleBase(2);
  rules.num_rules = 0;
  EXPECT_THAT(message([&] { Validate(rules); }), HasSubstr("num_rules = 0"));
  rules = PaperRuleBase(2);
  rules.num_rules = kMaxFuzzyRules + 1;
  EXPECT_THAT(message([&] { Validate(rules); }), HasSubstr("num_rules = 129"));
  rules = PaperRuleBase(2);
  rules.centre[3][0] = std::nan("");
  EXPECT_THAT(message([&] { Validate(rules); }), HasSubstr("centre[3][0]"));
}

}  // namespace
}  // namespace suspsim
