// Tests of the faster formulas of the control step and the metrics: the diagonal fuzzy basis by
// recurrence against the direct one, the one-log1p error transform against the two-log1p form,
// the shared exponential of the two envelopes, and the multi-window metrics against one window
// at a time.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <vector>

#include "suspsim/analysis/comfort.h"
#include "suspsim/analysis/metrics.h"
#include "suspsim/control/fuzzy_basis.h"
#include "suspsim/control/prescribed_performance.h"

namespace suspsim {
namespace {

/// max_k |S_recurrence - S_direct| at x.
double BasisDifference(const FuzzyRuleBase& rules, const DiagonalRuleBase& diagonal,
                       const double* x) {
  FuzzyVector direct{};
  FuzzyVector fast{};
  EvaluateBasis(rules, x, direct.data());
  EvaluateBasis(diagonal, x, fast.data());
  double worst = 0.0;
  for (int k = 0; k < rules.num_rules; ++k) {
    worst = std::max(worst, std::abs(direct[k] - fast[k]));
  }
  return worst;
}

TEST(FuzzyRecurrenceTest, EqualsTheDirectBasisTo1e14) {
  std::mt19937_64 rng(2024);
  for (int inputs = 1; inputs <= kMaxFuzzyInputs; ++inputs) {
    const FuzzyRuleBase rules = PaperRuleBase(inputs);
    const std::optional<DiagonalRuleBase> diagonal = MakeDiagonalRuleBase(rules);
    ASSERT_TRUE(diagonal.has_value()) << inputs;
    // beyond +-3 the direct form's own rounding (exponent cancellation, ulp(25) = 3.6e-15 per
    // term) is what a 1e-14 comparison would measure
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    double worst = 0.0;
    for (int i = 0; i < 20000; ++i) {
      double x[kMaxFuzzyInputs];
      // wide inputs, and the tiny ones of the paper's states (errata E8)
      const double scale = i % 3 == 0 ? 1e-3 : 1.0;
      for (int j = 0; j < inputs; ++j) x[j] = scale * u(rng);
      worst = std::max(worst, BasisDifference(rules, *diagonal, x));
    }
    EXPECT_LE(worst, 1e-14) << inputs << " inputs";
    // centres, midpoints and far out (where the memberships underflow)
    for (const double a : {-2.0, -1.5, 0.0, 0.5, 2.0, 2.5, -40.0, 50.0}) {
      const double x[kMaxFuzzyInputs] = {a, a, a, a};
      EXPECT_LE(BasisDifference(rules, *diagonal, x), 1e-14) << a;
    }
  }
}

TEST(FuzzyRecurrenceTest, OtherSpacingsWidthsAndCounts) {
  // a one-input grid is diagonal; unequal widths per input; one and many rules
  const double centres[7] = {-0.3, -0.2, -0.1, 0.0, 0.1, 0.2, 0.3};
  for (int n : {1, 2, 3, 7}) {
    const FuzzyRuleBase grid = GridRuleBase(1, centres, n, 0.02);
    const std::optional<DiagonalRuleBase> diagonal = MakeDiagonalRuleBase(grid);
    ASSERT_TRUE(diagonal.has_value()) << n;
    for (double x = -1.0; x <= 1.0; x += 0.01) {
      EXPECT_LE(BasisDifference(grid, *diagonal, &x), 1e-14) << n << " rules, x = " << x;
    }
  }
  FuzzyRuleBase uneven = PaperRuleBase(3);
  uneven.width_sq = {0.5, 4.0, 9.0, 1.0};
  const std::optional<DiagonalRuleBase> diagonal = MakeDiagonalRuleBase(uneven);
  ASSERT_TRUE(diagonal.has_value());
  for (double a = -3.0; a <= 3.0; a += 0.37) {
    for (double b = -3.0; b <= 3.0; b += 0.41) {
      const double x[3] = {a, b, 0.5 * (a - b)};
      EXPECT_LE(BasisDifference(uneven, *diagonal, x), 1e-14);
    }
  }
}

TEST(FuzzyRecurrenceTest, OnlyDiagonalEvenlySpacedRuleBases) {
  const double centres[3] = {-1.0, 0.0, 1.0};
  EXPECT_FALSE(MakeDiagonalRuleBase(GridRuleBase(2, centres, 3, 1.0)).has_value());
  const double uneven[3] = {-1.0, 0.0, 2.0};
  EXPECT_FALSE(MakeDiagonalRuleBase(GridRuleBase(1, uneven, 3, 1.0)).has_value());
  const double decreasing[3] = {1.0, 0.0, -1.0};
  EXPECT_FALSE(MakeDiagonalRuleBase(GridRuleBase(1, decreasing, 3, 1.0)).has_value());
  FuzzyRuleBase off_diagonal = PaperRuleBase(2);
  off_diagonal.centre[2][1] = 0.1;
  EXPECT_FALSE(MakeDiagonalRuleBase(off_diagonal).has_value());
  EXPECT_FALSE(MakeDiagonalRuleBase(FuzzyRuleBase{}).has_value());
}

TEST(FuzzyRecurrenceTest, GridBasisIsTheProductOfItsAxes) {
  // how afppf-ftc evaluates its 5 x 5 grid: S_5i+j(a, b) = S_i(a) S_j(b)
  const double centres[5] = {-1.0, -0.5, 0.0, 0.5, 1.0};
  const FuzzyRuleBase grid = GridRuleBase(2, centres, 5, 0.25);
  const DiagonalRuleBase axis = MakeDiagonalRuleBase(GridRuleBase(1, centres, 5, 0.25)).value();
  double worst = 0.0;
  for (double a = -2.0; a <= 2.0; a += 0.093) {
    for (double b = -2.0; b <= 2.0; b += 0.071) {
      const double x[2] = {a, b};
      FuzzyVector direct{};
      EvaluateBasis(grid, x, direct.data());
      FuzzyVector first{};
      FuzzyVector second{};
      EvaluateBasis(axis, &x[0], first.data());
      EvaluateBasis(axis, &x[1], second.data());
      for (int i = 0; i < 5; ++i) {
        for (int j = 0; j < 5; ++j) {
          worst = std::max(worst, std::abs(direct[5 * i + j] - first[i] * second[j]));
        }
      }
    }
  }
  EXPECT_LE(worst, 1e-14);
}

TEST(FuzzyRecurrenceTest, NonFiniteAndHugeInputsBehaveLikeTheDirectBasis) {
  const FuzzyRuleBase rules = PaperRuleBase(2);
  const DiagonalRuleBase diagonal = MakeDiagonalRuleBase(rules).value();
  FuzzyVector s{};
  for (const double bad : {std::nan(""), std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity(), 1e200}) {
    const double x[2] = {0.1, bad};
    FuzzyVector direct{};
    EvaluateBasis(rules, x, direct.data());
    EvaluateBasis(diagonal, x, s.data());
    for (int k = 0; k < 5; ++k) EXPECT_EQ(s[k], direct[k]) << bad << " rule " << k;
  }
  const double x[2] = {0.1, std::nan("")};
  EvaluateBasis(diagonal, x, s.data());
  for (int k = 0; k < 5; ++k) EXPECT_EQ(s[k], 0.2);
  EXPECT_EQ(s[5], 0.0);  // entries past num_rules are left untouched
}

TEST(FuzzyRecurrenceTest, OneExponentialAlsoWhenTheRatioStepUnderflows) {
  // narrow sets: 2 h^2 W = 2000, ratio_step = exp(-2000) = 0, so the second first-ratio takes
  // its own exponential instead of ratio_step / smaller
  const double centres[5] = {-2.0, -1.0, 0.0, 1.0, 2.0};
  const FuzzyRuleBase grid = GridRuleBase(1, centres, 5, 1e-3);
  const DiagonalRuleBase diagonal = MakeDiagonalRuleBase(grid).value();
  ASSERT_EQ(diagonal.ratio_step, 0.0);
  for (double x = -3.0; x <= 3.0; x += 0.013) {
    EXPECT_LE(BasisDifference(grid, diagonal, &x), 1e-14) << x;
  }
}

/// S(X) of eq. (7) in long double (64-bit mantissa on x86-64): the exact value, to compare both
/// double forms with.
std::array<long double, 5> ExactBasis(const FuzzyRuleBase& rules, const double* x) {
  std::array<long double, 5> e{};
  long double best = -std::numeric_limits<long double>::infinity();
  for (int k = 0; k < 5; ++k) {
    for (int i = 0; i < rules.num_inputs; ++i) {
      const long double d = static_cast<long double>(x[i]) - rules.centre[k][i];
      e[static_cast<std::size_t>(k)] -= d * d / rules.width_sq[i];
    }
    best = std::max(best, e[static_cast<std::size_t>(k)]);
  }
  long double sum = 0.0L;
  for (long double& v : e) {
    v = std::exp(v - best);
    sum += v;
  }
  for (long double& v : e) v /= sum;
  return e;
}

/// Inputs for the closed form: small, of the paper's states, moderate, and large ones on both
/// sides of the |u| <= 300 bound (for the paper's 2 inputs u = (x_1 + x_2)/2, so x_1 = x_2 = 300
/// is u = 300), huge, infinite and NaN.
std::vector<double> WideInputs() {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> v{0.0,    1e-4,  -2e-4, 0.3,   -0.7,
                        1.0,    1.5,   -2.0,  2.5,   -3.0,
                        7.25,   -40.0, 75.0,  149.9, 150.0,
                        -150.1, 299.9, 300.0, 300.1, -300.0,
                        -300.1, 600.5, 1e3,   -1e5,  1e100,
                        -1e101, 1e300, inf,   -inf,  std::numeric_limits<double>::quiet_NaN()};
  return v;
}

TEST(FiveRuleClosedFormTest, EqualsTheDirectBasisToItsRounding) {
  // vs EvaluateBasis(FuzzyRuleBase): every entry of at least 1e-290 (below, the absolute
  // difference is <= 1e-300) to 1e-15 (1 + E) relative, E = sum_i (|x_i| + 2)^2/w_i the size of
  // the direct form's largest exponent, whose cancellation is its own rounding (a few 1e-16 per
  // unit of E; the closed form is the more accurate one, see the next test): 1.5e-15 at x = 0,
  // <= 1.35e-14 for |x_i| <= 3 and 2 inputs. Past the bound both are the fallback, bit for bit
  // the recurrence.
  const std::vector<double> inputs = WideInputs();
  for (int n = 1; n <= kMaxFuzzyInputs; ++n) {
    const FuzzyRuleBase rules = PaperRuleBase(n);
    const DiagonalRuleBase diagonal = MakeDiagonalRuleBase(rules).value();
    const std::optional<FiveRuleDiagonal> five = MakeFiveRuleDiagonal(diagonal);
    ASSERT_TRUE(five.has_value()) << n;
    int closed_form = 0;
    for (const double a : inputs) {
      for (const double b : inputs) {
        const double x[kMaxFuzzyInputs] = {a, b, 0.5 * a, -0.25 * b};
        FuzzyVector direct{};
        FuzzyVector recurrence{};
        FuzzyVector fast{};
        fast[5] = 42.0;
        EvaluateBasis(rules, x, direct.data());
        EvaluateBasis(diagonal, x, recurrence.data());
        EvaluateBasis(*five, x, fast.data());
        EXPECT_EQ(fast[5], 42.0);  // entries past the 5 rules are left untouched
        double scale = 0.0;        // E
        double u = 0.0;
        bool tame = true;
        for (int i = 0; i < n; ++i) {
          scale += (std::abs(x[i]) + 2.0) * (std::abs(x[i]) + 2.0) / rules.width_sq[i];
          u += x[i] / rules.width_sq[i];
          tame = tame && std::abs(x[i]) <= 1e100;
        }
        u *= 2.0;  // 2 h (M - W c_2) with h = 1, c_2 = 0
        const bool closed = tame && std::abs(u) <= kFiveRuleMaxExponent;
        closed_form += closed ? 1 : 0;
        double sum = 0.0;
        for (int k = 0; k < 5; ++k) {
          ASSERT_TRUE(std::isfinite(fast[k]) && fast[k] >= 0.0) << a << ", " << b;
          sum += fast[k];
          if (!closed) {
            EXPECT_EQ(fast[k], recurrence[k]) << n << " inputs, x = " << a << ", " << b;
          } else if (direct[k] >= 1e-290) {
            EXPECT_LE(std::abs(fast[k] - direct[k]), 1e-15 * (1.0 + scale) * direct[k])
                << n << " inputs, x = " << a << ", " << b << ", rule " << k;
          } else {
            EXPECT_LE(std::abs(fast[k] - direct[k]), 1e-300) << a << ", " << b << " rule " << k;
          }
        }
        EXPECT_NEAR(sum, 1.0, 1e-15) << n << " inputs, x = " << a << ", " << b;
      }
    }
    EXPECT_GT(closed_form, 300) << n;  // the closed form itself was tested, not just the fallback
  }
  // NaN, infinite and huge inputs: the uniform vector of EvaluateBasis where it has one
  const FiveRuleDiagonal five =
      MakeFiveRuleDiagonal(MakeDiagonalRuleBase(PaperRuleBase(2)).value()).value();
  for (const double bad :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(), 1e200}) {
    const double x[2] = {0.1, bad};
    FuzzyVector s{};
    EvaluateBasis(five, x, s.data());
    for (int k = 0; k < 5; ++k) EXPECT_EQ(s[k], 0.2) << bad;
  }
}

TEST(FiveRuleClosedFormTest, WithinRoundingOfTheExactBasis) {
  // vs the long double basis: 2e-15 (1 + U) relative for every normal entry, U = 2 h sum_i
  // |x_i|/w_i (+ 2 h W |c_2|, 0 here): q^j carries the rounding of u = 2 h (M - W c_2), which is
  // eps U per unit of j however much the sum cancels. At random inputs over the whole range.
  std::mt19937_64 rng(7);
  for (int n = 1; n <= kMaxFuzzyInputs; ++n) {
    const FuzzyRuleBase rules = PaperRuleBase(n);
    const FiveRuleDiagonal five = MakeFiveRuleDiagonal(MakeDiagonalRuleBase(rules).value()).value();
    for (const double range : {3.0, 30.0, 150.0}) {
      std::uniform_real_distribution<double> dist(-range, range);
      double worst = 0.0;  // relative error over 1 + |u|
      for (int draw = 0; draw < 20000; ++draw) {
        double x[kMaxFuzzyInputs];
        double u_scale = 0.0;  // U = 2 sum_i |x_i|/4
        for (int i = 0; i < n; ++i) {
          x[i] = dist(rng);
          u_scale += 0.5 * std::abs(x[i]);
        }
        FuzzyVector s{};
        EvaluateBasis(five, x, s.data());
        const std::array<long double, 5> exact = ExactBasis(rules, x);
        for (std::size_t k = 0; k < 5; ++k) {
          if (exact[k] < 1e-290L) continue;
          const double rel = static_cast<double>(std::abs(s[k] - exact[k]) / exact[k]);
          worst = std::max(worst, rel / (1.0 + u_scale));
        }
      }
      EXPECT_LE(worst, 2e-15) << n << " inputs, |x| <= " << range;
    }
  }
}

TEST(FiveRuleClosedFormTest, PairIsBitForBitTwoSingleEvaluations) {
  // the pair goes through the same IEEE operations lane by lane (divpd rounds each lane as
  // divsd does, and nothing is contracted to an FMA), so it is equal exactly, not to an ulp;
  // also when one of the two falls back and the other does not
  const std::vector<double> inputs = WideInputs();
  for (int n : {1, 2}) {
    const FiveRuleDiagonal five =
        MakeFiveRuleDiagonal(MakeDiagonalRuleBase(PaperRuleBase(n)).value()).value();
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      for (std::size_t j = 0; j < inputs.size(); ++j) {
        const double x_first[2] = {inputs[i], 0.5 * inputs[j]};
        const double x_second[2] = {inputs[j], -0.3 * inputs[i]};
        FuzzyVector first{};
        FuzzyVector second{};
        FuzzyVector pair_first{};
        FuzzyVector pair_second{};
        EvaluateBasis(five, x_first, first.data());
        EvaluateBasis(five, x_second, second.data());
        EvaluateBasisPair(five, x_first, x_second, pair_first.data(), pair_second.data());
        for (int k = 0; k < 5; ++k) {
          EXPECT_EQ(pair_first[k], first[k]) << inputs[i] << ", " << inputs[j] << " rule " << k;
          EXPECT_EQ(pair_second[k], second[k]) << inputs[i] << ", " << inputs[j] << " rule " << k;
        }
        EXPECT_EQ(pair_first[5], 0.0);
        EXPECT_EQ(pair_second[5], 0.0);
      }
    }
  }
}

TEST(FiveRuleClosedFormTest, OnlyFiveRulesAndWidthsWhoseG2IsNormal) {
  const double centres[7] = {-3.0, -2.0, -1.0, 0.0, 1.0, 2.0, 3.0};
  for (int n : {1, 3, 7}) {
    const DiagonalRuleBase d = MakeDiagonalRuleBase(GridRuleBase(1, centres, n, 1.0)).value();
    EXPECT_FALSE(MakeFiveRuleDiagonal(d).has_value()) << n;
  }
  // 4 W h^2 = 4 / 1e-3 > 700: g_2 = exp(-4000) would underflow
  EXPECT_FALSE(
      MakeFiveRuleDiagonal(MakeDiagonalRuleBase(GridRuleBase(1, centres, 5, 1e-3)).value()));
  // afppf-ftc's axis: centres -1..1 step 0.5, width 0.25, W h^2 = 1; off-centre and uneven
  // widths (u = 2 h (M - W c_2) with c_2 != 0)
  const double axis[5] = {-1.0, -0.5, 0.0, 0.5, 1.0};
  const double shifted[5] = {0.5, 0.75, 1.0, 1.25, 1.5};
  for (const double* c : {axis, shifted}) {
    const FuzzyRuleBase grid = GridRuleBase(1, c, 5, 0.25);
    const FiveRuleDiagonal five = MakeFiveRuleDiagonal(MakeDiagonalRuleBase(grid).value()).value();
    for (double x = -100.0; x <= 100.0; x += 0.173) {
      FuzzyVector fast{};
      EvaluateBasis(five, &x, fast.data());
      const std::array<long double, 5> exact = ExactBasis(grid, &x);
      const double u_scale = 2.0 * 0.25 * (std::abs(x) + std::abs(c[2])) / 0.25;  // U
      for (std::size_t k = 0; k < 5; ++k) {
        if (exact[k] < 1e-290L) continue;
        EXPECT_LE(static_cast<double>(std::abs(fast[k] - exact[k]) / exact[k]),
                  2e-15 * (1.0 + u_scale))
            << "x = " << x << ", rule " << k;
      }
    }
  }
  FuzzyRuleBase uneven = PaperRuleBase(3);
  uneven.width_sq = {0.5, 4.0, 9.0, 1.0};
  const FiveRuleDiagonal five = MakeFiveRuleDiagonal(MakeDiagonalRuleBase(uneven).value()).value();
  for (double a = -3.0; a <= 3.0; a += 0.37) {
    const double x[3] = {a, -0.5 * a, 2.0 - a};
    FuzzyVector fast{};
    EvaluateBasis(five, x, fast.data());
    const std::array<long double, 5> exact = ExactBasis(uneven, x);
    for (std::size_t k = 0; k < 5; ++k) {
      EXPECT_LE(static_cast<double>(std::abs(fast[k] - exact[k]) / exact[k]), 2e-14) << a;
    }
  }
}

/// The error transform of one channel written out plainly from its documented formulas (the
/// model document, section 6), with none of the library's lanes, reciprocals or log1p pairing:
/// the reference the two-lane TransformErrors is checked against.
TransformedError PlainTransform(const PerformanceEnvelope& env, double t, double e, double e_dot) {
  const PerformanceFunction& f = env.delta;
  const double decay = std::exp(-f.rate_per_s * t);
  const double delta = (f.delta_0 - f.delta_inf) * decay + f.delta_inf;
  const double delta_dot = -f.rate_per_s * (f.delta_0 - f.delta_inf) * decay;
  const double delta_ddot = f.rate_per_s * f.rate_per_s * (f.delta_0 - f.delta_inf) * decay;
  const double bl = env.beta_lower;
  const double bu = env.beta_upper;
  TransformedError te;
  te.delta = {delta, delta_dot, delta_ddot};
  te.e = e;
  te.e_dot = e_dot;
  te.eta = e / delta;
  const double upper = env.eta_clamp_fraction * bu;
  const double lower = -env.eta_clamp_fraction * bl;
  if (std::isnan(te.eta) || te.eta >= upper || te.eta <= lower) {
    te.eta = (std::isnan(te.eta) || te.eta >= upper) ? upper : lower;
    te.e = te.eta * delta;
    te.e_dot = te.e * delta_dot / delta;
    te.clamped = true;
  }
  te.z = 0.5 * (std::log1p(te.eta / bl) - std::log1p(-te.eta / bu));  // ln(1 + x), accurately
  const double g = 1.0 / (te.eta + bl) + 1.0 / (bu - te.eta);
  const double g_prime =
      1.0 / ((bu - te.eta) * (bu - te.eta)) - 1.0 / ((te.eta + bl) * (te.eta + bl));
  te.zeta = g / (2.0 * delta);
  te.w = te.clamped ? 0.0 : te.e_dot - te.e * delta_dot / delta;
  te.eta_dot = te.w / delta;
  te.r = te.e_dot * delta_dot / delta +
         te.e * (delta_ddot / delta - (delta_dot / delta) * (delta_dot / delta));
  te.zeta_dot = -(delta_dot / delta) * te.zeta + g_prime * te.eta_dot / (2.0 * delta);
  te.zeta_inverse = 1.0 / te.zeta;
  te.rate = delta_dot / delta;
  return te;
}

void ExpectCloseTo(const TransformedError& got, const TransformedError& want,
                   const PerformanceEnvelope& env, double rel) {
  const auto near = [rel](double a, double b, const char* what) {
    EXPECT_NEAR(a, b, rel * std::max(std::abs(b), 1e-300)) << what;
  };
  near(got.delta.delta, want.delta.delta, "delta");
  near(got.delta.delta_dot, want.delta.delta_dot, "delta_dot");
  near(got.e, want.e, "e");
  near(got.e_dot, want.e_dot, "e_dot");
  near(got.eta, want.eta, "eta");
  near(got.z, want.z, "z");
  near(got.zeta, want.zeta, "zeta");
  near(got.zeta_inverse, want.zeta_inverse, "zeta_inverse");
  near(got.rate, want.rate, "rate");
  near(got.r, want.r, "r");
  // w and what follows from it are differences of nearly equal terms: compare them on the
  // scale of the terms, e_dot and e delta_dot/delta
  const double w_scale = std::abs(want.e_dot) + std::abs(want.e * want.rate) + 1e-300;
  EXPECT_NEAR(got.w, want.w, rel * w_scale) << "w";
  EXPECT_NEAR(got.eta_dot, want.eta_dot, rel * w_scale / want.delta.delta) << "eta_dot";
  // zeta_dot = -rate zeta + g' eta_dot / (2 delta): on the scale of its two terms
  const double g_prime_scale = 1.0 / ((env.beta_upper - want.eta) * (env.beta_upper - want.eta)) +
                               1.0 / ((want.eta + env.beta_lower) * (want.eta + env.beta_lower));
  EXPECT_NEAR(got.zeta_dot, want.zeta_dot,
              rel * (std::abs(want.rate * want.zeta) +
                     g_prime_scale * w_scale / (2.0 * want.delta.delta * want.delta.delta)))
      << "zeta_dot";
  EXPECT_EQ(got.clamped, want.clamped);
}

TEST(ErrorTransformSpeedTest, PairEqualsThePlainFormulasAndItsLanesAreIndependent) {
  // inside, on and beyond the clamp, at NaN and infinite errors, with unequal envelopes and
  // decay rates
  const PerformanceEnvelope heave{{0.058, 0.006, 1.2}, 0.98, 0.7, 0.999};
  const PerformanceEnvelope pitch{{0.3, 0.03, 0.7}, 0.5, 1.3, 0.99};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<double> errors{0.0, 1e-12, -3e-4, 0.004, -0.05, 0.2, -1.0, nan, inf, -inf};
  const auto bits_equal = [](const TransformedError& a, const TransformedError& b) {
    EXPECT_EQ(a.e, b.e);
    EXPECT_EQ(a.e_dot, b.e_dot);
    EXPECT_EQ(a.eta, b.eta);
    EXPECT_EQ(a.z, b.z);
    EXPECT_EQ(a.zeta, b.zeta);
    EXPECT_EQ(a.zeta_dot, b.zeta_dot);
    EXPECT_EQ(a.w, b.w);
    EXPECT_EQ(a.r, b.r);
    EXPECT_EQ(a.zeta_inverse, b.zeta_inverse);
    EXPECT_EQ(a.rate, b.rate);
    EXPECT_EQ(a.eta_dot, b.eta_dot);
    EXPECT_EQ(a.clamped, b.clamped);
  };
  int compared = 0;
  for (const double t : {0.0, 0.9, 6.0}) {
    for (std::size_t i = 0; i < errors.size(); ++i) {
      const double e1 = errors[i];
      const double e2 = errors[errors.size() - 1 - i];
      SCOPED_TRACE(testing::Message() << "t = " << t << ", e1 = " << e1 << ", e2 = " << e2);
      const TransformedErrorPair pair = TransformErrors(heave, pitch, t, e1, 0.3, e2, -0.7);
      ExpectCloseTo(pair.first, PlainTransform(heave, t, e1, 0.3), heave, 1e-13);
      ExpectCloseTo(pair.second, PlainTransform(pitch, t, e2, -0.7), pitch, 1e-13);
      ++compared;
      // one lane never sees the other: another second channel leaves the first bit for bit
      for (const double other : {0.0, 0.01, nan, -inf}) {
        bits_equal(TransformErrors(heave, pitch, t, e1, 0.3, other, 5.0).first, pair.first);
        bits_equal(TransformErrors(heave, pitch, t, other, -2.0, e2, -0.7).second, pair.second);
      }
      for (const TransformedError* te : {&pair.first, &pair.second}) {
        EXPECT_TRUE(std::isfinite(te->z) && std::isfinite(te->zeta_dot) && std::isfinite(te->r));
        if (te->clamped) {
          EXPECT_EQ(te->w, 0.0);
          EXPECT_EQ(te->eta_dot, 0.0);
        }
      }
    }
  }
  EXPECT_EQ(compared, 30);
}

TEST(ErrorTransformSpeedTest, OneLog1pEqualsTheTwoLog1pForm) {
  const PerformanceEnvelope env{{0.058, 0.006, 1.2}, 0.98, 0.7, 0.999};
  const double t = 0.8;
  const double delta = Evaluate(env.delta, t).delta;
  double worst = 0.0;
  for (double eta = -0.97; eta < 0.69; eta += 1e-4) {
    const TransformedError te = TransformError(env, t, eta * delta, 0.0);
    const double two_logs =
        0.5 * (std::log1p(te.eta / env.beta_lower) - std::log1p(-te.eta / env.beta_upper));
    if (te.eta != 0.0) worst = std::max(worst, std::abs(te.z - two_logs) / std::abs(two_logs));
  }
  EXPECT_LE(worst, 1e-14);
  EXPECT_EQ(TransformError(env, t, 0.0, 0.0).z, 0.0);
  // full relative accuracy for tiny errors:
  // z = eta (1/b_l + 1/b_u)/2 + eta^2 (1/b_u^2 - 1/b_l^2)/4 + O(eta^3)
  const TransformedError tiny = TransformError(env, t, 1e-12 * delta, 0.0);
  const double eta = tiny.eta;
  const double series = 0.5 * eta * (1.0 / 0.98 + 1.0 / 0.7) +
                        0.25 * eta * eta * (1.0 / (0.7 * 0.7) - 1.0 / (0.98 * 0.98));
  EXPECT_NEAR(tiny.z, series, 1e-15 * tiny.z);
}

TEST(ErrorTransformSpeedTest, SharedExponentialIsExactlyEachEvaluation) {
  const PerformanceFunction heave{0.058, 0.006, 1.2};
  const PerformanceFunction pitch{0.3, 0.03, 1.2};
  const PerformanceFunction other{0.3, 0.03, 0.7};
  for (const double t : {0.0, 0.3, 1.0, 7.5, 15.0}) {
    for (const PerformanceFunction& second : {pitch, other}) {
      const PerformanceValuePair pair = Evaluate(heave, second, t);
      const PerformanceValue a = Evaluate(heave, t);
      const PerformanceValue b = Evaluate(second, t);
      EXPECT_EQ(pair.first.delta, a.delta);
      EXPECT_EQ(pair.first.delta_dot, a.delta_dot);
      EXPECT_EQ(pair.first.delta_ddot, a.delta_ddot);
      EXPECT_EQ(pair.second.delta, b.delta);
      EXPECT_EQ(pair.second.delta_dot, b.delta_dot);
      EXPECT_EQ(pair.second.delta_ddot, b.delta_ddot);
    }
    const PerformanceEnvelope env{heave, 0.98, 0.98, 0.999};
    const TransformedError by_time = TransformError(env, t, 0.004, -0.01);
    const TransformedError by_value = TransformError(env, Evaluate(heave, t), 0.004, -0.01);
    EXPECT_EQ(by_time.z, by_value.z);
    EXPECT_EQ(by_time.zeta, by_value.zeta);
    EXPECT_EQ(by_time.zeta_dot, by_value.zeta_dot);
    EXPECT_EQ(by_time.r, by_value.r);
  }
}

/// RMS and peak of |v| over the samples k in [first, last] of a signal: the reference.
struct PlainStats {
  double rms;
  double peak;
};
template <class Get>
PlainStats StatsOf(const Trajectory& tr, std::size_t first, std::size_t last, Get get) {
  double sum_sq = 0.0, peak = 0.0;
  for (std::size_t k = first; k <= last; ++k) {
    const double v = get(tr.samples[k]);
    sum_sq += v * v;
    peak = std::max(peak, std::abs(v));
  }
  return {std::sqrt(sum_sq / static_cast<double>(last - first + 1)), peak};
}

TEST(MetricsSpeedTest, WindowMetricsEqualAPlainLoopOverTheWindowsSamples) {
  // 15 s at 1 ms; the windows are selected here by sample index: [start/T, end/T), and the
  // horizon's last sample when the window ends at the horizon
  constexpr double kT = 1e-3;
  Trajectory tr;
  for (int k = 0; k <= 15000; ++k) {
    Sample s;
    s.t_s = kT * k;
    s.x[kZs] = 0.01 * std::sin(7.0 * s.t_s);
    s.x[kPitch] = 0.002 * std::cos(3.0 * s.t_s);
    s.zs_ddot_m_per_s2 = std::sin(31.0 * s.t_s) + 0.2 * std::cos(90.0 * s.t_s);
    s.pitch_ddot_rad_per_s2 = 0.3 * std::sin(11.0 * s.t_s);
    s.applied = {100.0 * std::sin(s.t_s), -20.0 + s.t_s};
    s.wheels = {30.0 * std::cos(5.0 * s.t_s), -40.0 * std::cos(s.t_s)};
    s.out.rsd_front = 0.5 * std::sin(4.0 * s.t_s);
    s.out.rsd_rear = -0.25 * std::cos(4.0 * s.t_s);
    s.out.rtf_front = 1.1 * std::sin(2.0 * s.t_s);
    s.out.rtf_rear = 1.3 * std::cos(2.5 * s.t_s);
    s.out.rtf_sum = s.out.rtf_front + s.out.rtf_rear;
    s.saturated_front = (k % 7) == 0;
    s.saturated_rear = (k % 3) == 1;
    tr.samples.push_back(s);
  }
  struct Window {
    TimeWindow window;
    std::size_t first, last;  // sample indices, inclusive
  };
  const std::vector<Window> windows{{{"0-15s", 0.0, 15.0}, 0, 15000},
                                    {{"2-15s", 2.0, 15.0}, 2000, 15000},
                                    {{"5-10s", 5.0, 10.0}, 5000, 9999},
                                    {{"5.5-10s", 5.5, 10.0}, 5500, 9999},
                                    {{"0-0.5s", 0.0, 0.5}, 0, 499}};
  std::vector<TimeWindow> time_windows;
  for (const Window& w : windows) time_windows.push_back(w.window);
  std::vector<double> heave_acc, pitch_acc;
  for (const Sample& s : tr.samples) {
    heave_acc.push_back(s.zs_ddot_m_per_s2);
    pitch_acc.push_back(s.pitch_ddot_rad_per_s2);
  }
  const std::vector<double> wk = ApplyWeighting(Iso2631Weighting::kWk, kT, heave_acc);
  const std::vector<double> we = ApplyWeighting(Iso2631Weighting::kWe, kT, pitch_acc);

  const std::vector<WindowMetrics> all = ComputeAllWindowMetrics(tr, time_windows);
  ASSERT_EQ(all.size(), windows.size());
  constexpr double kRel = 1e-12;
  const auto expect_stats = [&](double rms, double peak, PlainStats want, const char* what) {
    EXPECT_NEAR(rms, want.rms, kRel * want.rms) << what;
    EXPECT_EQ(peak, want.peak) << what;
  };
  for (std::size_t i = 0; i < windows.size(); ++i) {
    const Window& w = windows[i];
    SCOPED_TRACE(w.window.name);
    for (const WindowMetrics& m : {all[i], ComputeWindowMetrics(tr, w.window)}) {
      EXPECT_EQ(m.window, w.window);
      EXPECT_EQ(m.num_samples, static_cast<int>(w.last - w.first + 1));
      const auto stats = [&](auto get) { return StatsOf(tr, w.first, w.last, get); };
      expect_stats(m.rms_zs_m, m.peak_zs_m, stats([](const Sample& s) { return s.x[kZs]; }), "zs");
      expect_stats(m.rms_pitch_rad, m.peak_pitch_rad,
                   stats([](const Sample& s) { return s.x[kPitch]; }), "pitch");
      expect_stats(m.rms_zs_ddot_m_per_s2, m.peak_zs_ddot_m_per_s2,
                   stats([](const Sample& s) { return s.zs_ddot_m_per_s2; }), "zs_ddot");
      expect_stats(m.rms_pitch_ddot_rad_per_s2, m.peak_pitch_ddot_rad_per_s2,
                   stats([](const Sample& s) { return s.pitch_ddot_rad_per_s2; }), "pitch_ddot");
      EXPECT_EQ(m.peak_abs_rsd_front, stats([](const Sample& s) { return s.out.rsd_front; }).peak);
      EXPECT_EQ(m.peak_abs_rsd_rear, stats([](const Sample& s) { return s.out.rsd_rear; }).peak);
      EXPECT_EQ(m.peak_abs_rtf_sum, stats([](const Sample& s) { return s.out.rtf_sum; }).peak);
      EXPECT_EQ(m.peak_abs_rtf_front, stats([](const Sample& s) { return s.out.rtf_front; }).peak);
      EXPECT_EQ(m.peak_abs_rtf_rear, stats([](const Sample& s) { return s.out.rtf_rear; }).peak);
      const auto rms = [&](auto get) { return stats(get).rms; };
      EXPECT_NEAR(m.rms_heave_force_N, rms([](const Sample& s) { return s.applied.heave_N; }),
                  kRel * 100.0);
      EXPECT_NEAR(m.rms_pitch_moment_Nm, rms([](const Sample& s) { return s.applied.pitch_Nm; }),
                  kRel * 100.0);
      EXPECT_NEAR(m.rms_front_force_N, rms([](const Sample& s) { return s.wheels.front_N; }),
                  kRel * 100.0);
      EXPECT_NEAR(m.rms_rear_force_N, rms([](const Sample& s) { return s.wheels.rear_N; }),
                  kRel * 100.0);
      // times: the sample period for every sample in the condition
      std::size_t lift_f = 0, lift_r = 0, sat_f = 0, sat_r = 0;
      double wk2 = 0.0, wk4 = 0.0, we2 = 0.0;
      for (std::size_t k = w.first; k <= w.last; ++k) {
        const Sample& s = tr.samples[k];
        lift_f += s.out.rtf_front >= 1.0 ? 1 : 0;
        lift_r += s.out.rtf_rear >= 1.0 ? 1 : 0;
        sat_f += s.saturated_front ? 1 : 0;
        sat_r += s.saturated_rear ? 1 : 0;
        wk2 += wk[k] * wk[k];
        wk4 += wk[k] * wk[k] * wk[k] * wk[k];
        we2 += we[k] * we[k];
      }
      if (w.window.name == "0-15s") {
        EXPECT_GT(lift_f, 0U);  // the condition occurs
      }
      EXPECT_NEAR(m.liftoff_time_front_s, kT * static_cast<double>(lift_f), 1e-9);
      EXPECT_NEAR(m.liftoff_time_rear_s, kT * static_cast<double>(lift_r), 1e-9);
      EXPECT_NEAR(m.saturation_time_front_s, kT * static_cast<double>(sat_f), 1e-9);
      EXPECT_NEAR(m.saturation_time_rear_s, kT * static_cast<double>(sat_r), 1e-9);
      const double n = static_cast<double>(w.last - w.first + 1);
      EXPECT_NEAR(m.wk_rms_zs_ddot_m_per_s2, std::sqrt(wk2 / n), kRel * std::sqrt(wk2 / n));
      EXPECT_NEAR(m.we_rms_pitch_ddot_rad_per_s2, std::sqrt(we2 / n), kRel * std::sqrt(we2 / n));
      EXPECT_NEAR(m.vdv_zs_ddot_m_per_s175, std::pow(wk4 * kT, 0.25),
                  kRel * std::pow(wk4 * kT, 0.25));
    }
  }
  EXPECT_TRUE(ComputeAllWindowMetrics(tr, {}).empty());
}

}  // namespace
}  // namespace suspsim
