// Statistical tests of the random values a study draws (sweep/draws.h): for every kind of
// random variable, N draws made exactly as a study makes them (DrawValue of the loaded
// variable for draw indices 0..N-1) must have the mean and variance of the target distribution
// and pass a goodness-of-fit test against it (Kolmogorov-Smirnov for the continuous kinds,
// chi-square for the discrete ones). The bounds-only checks of sweep_draws_test.cc cannot see a
// wrong scale or a clamp in place of a rejection; these can.
//
// Tolerances come from the sample size, not from what the code happens to give:
//   - mean: 5 standard errors, sd / sqrt(N);
//   - sample variance: 5 standard errors, sqrt((mu4 - sigma^4) / N), with mu4 the fourth
//     central moment of the target, in closed form for every kind (no bound is needed);
//   - Kolmogorov-Smirnov: D_N <= sqrt(-ln(alpha / 2) / 2) / sqrt(N), the asymptotic critical
//     value (2.2253 / sqrt(N) at alpha = 1e-4);
//   - chi-square: the statistic below the (1 - alpha) quantile for k - 1 degrees of freedom at
//     alpha = 1e-4, computed from the closed-form survival function (cross-checked against
//     tabulated quantiles in ChiSquareCriticalValuesMatchTheTables).
// The seed is fixed, so the tests are deterministic; with a correct sampler a goodness-of-fit
// check would fail for about one seed in 10^4, a moment check for about one in 10^6.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <gtest/gtest.h>

#include "suspsim/sweep/draws.h"
#include "suspsim/sweep/study.h"

namespace suspsim::sweep {
namespace {

constexpr long kN = 40000;       // draws per variable: the file runs in about 0.2 s
constexpr double kSigmas = 5.0;  // standard errors allowed on the mean and the variance
constexpr double kAlpha = 1e-4;  // significance of the goodness-of-fit tests

// One variable of each kind, declared as a study file declares them (docs/sweeps.md). The
// bounds of the truncated normals, in standard deviations sd from the mean mu:
//   spring_front: [mu - 0.5 sd, mu + 2 sd], two-sided, asymmetric;
//   spring_rear: [mu + 0.5 sd, mu + 8 sd], one-sided: only the lower bound matters (the mass
//     above mu + 8 sd is 6e-16), and the kept part is a tail of the normal;
//   damper_front: [mu - 0.3 sd, mu + 0.3 sd], two-sided and narrow (24 % of the mass kept).
constexpr std::string_view kStudy = R"(
name = "draw statistics"
scenario = "paper"
controllers = ["passive"]
draws = 1
seed = 20240917
[[vary]]
key = "plant.truth.sprung_mass_kg"
uniform = { min = 1200.0, max = 1600.0 }
[[vary]]
key = "plant.truth.pitch_inertia_kg_m2"
normal = { mean = 600.0, std = 45.0 }
[[vary]]
key = "plant.truth.spring_front_N_per_m"
apply = "scale"
truncated_normal = { mean = 1.0, std = 0.1, min = 0.95, max = 1.2 }
[[vary]]
key = "plant.truth.spring_rear_N_per_m"
apply = "scale"
truncated_normal = { mean = 1.0, std = 0.1, min = 1.05, max = 1.8 }
[[vary]]
key = "plant.truth.damper_front_Ns_per_m"
apply = "scale"
truncated_normal = { mean = 1.0, std = 0.1, min = 0.97, max = 1.03 }
[[vary]]
key = "sensors.seed"
uniform_integer = { min = 3, max = 9 }
[[vary]]
key = "plant.truth.damper_rear_Ns_per_m"
apply = "scale"
choice = [0.5, 0.75, 1.0, 1.5, 2.5]
[[vary]]
key = "description"
choice = ["calm", "rough", "gusty"]
)";

// The study with kN draws, so run d is draw d (there is no grid).
const Study& TheStudy() {
  static const Study study = [] {
    Study s = LoadStudyString(kStudy, "draw_statistics.toml");
    SetDraws(s, kN);
    return s;
  }();
  return study;
}

const Variable& VariableOf(std::string_view key) {
  for (const Variable& v : TheStudy().variables) {
    if (v.keys.front() == key) return v;
  }
  throw std::invalid_argument("no variable " + std::string(key));
}

// The values a study gives the variable in draws 0..kN-1 (before `apply`), as DrawRun does
// for a random variable (grid index 0).
std::vector<ScenarioValue> Draw(const Variable& v) {
  std::vector<ScenarioValue> out;
  out.reserve(static_cast<std::size_t>(kN));
  for (long d = 0; d < kN; ++d) out.push_back(DrawValue(v, TheStudy().seed, d, 0));
  return out;
}

std::vector<double> DrawNumbers(const Variable& v) {
  std::vector<double> x;
  x.reserve(static_cast<std::size_t>(kN));
  for (const ScenarioValue& value : Draw(v)) x.push_back(std::get<double>(value));
  return x;
}

double Phi(double z) { return 0.5 * std::erfc(-z / std::numbers::sqrt2); }
double PhiDensity(double z) { return std::exp(-0.5 * z * z) / std::sqrt(2.0 * std::numbers::pi); }

// Mean, variance and fourth central moment of a distribution.
struct Moments {
  double mean, variance, mu4;
};

// Normal(mu, sigma) restricted to [lo, hi]. Raw moments of the standardised variable on
// [a, b] by integration by parts: m0 = 1, m1 = (phi(a) - phi(b)) / Z,
// m_k = (k - 1) m_{k-2} + (a^{k-1} phi(a) - b^{k-1} phi(b)) / Z, Z = Phi(b) - Phi(a); so
// mean = mu + sigma m1 and variance = sigma^2 [1 + (a phi(a) - b phi(b)) / Z - m1^2].
Moments TruncatedNormalMoments(double mu, double sigma, double lo, double hi) {
  const double a = (lo - mu) / sigma;
  const double b = (hi - mu) / sigma;
  const double z = Phi(b) - Phi(a);
  double m[5] = {1.0, (PhiDensity(a) - PhiDensity(b)) / z, 0.0, 0.0, 0.0};
  for (int k = 2; k <= 4; ++k) {
    m[k] = (k - 1) * m[k - 2] +
           (std::pow(a, k - 1) * PhiDensity(a) - std::pow(b, k - 1) * PhiDensity(b)) / z;
  }
  const double c2 = m[2] - m[1] * m[1];
  const double c4 = m[4] - 4.0 * m[1] * m[3] + 6.0 * m[1] * m[1] * m[2] - 3.0 * std::pow(m[1], 4);
  return {mu + sigma * m[1], sigma * sigma * c2, std::pow(sigma, 4) * c4};
}

// The distribution over `values`, each alike.
Moments DiscreteUniformMoments(const std::vector<double>& values) {
  const auto n = static_cast<double>(values.size());
  double mean = 0.0;
  for (const double x : values) mean += x / n;
  double c2 = 0.0, c4 = 0.0;
  for (const double x : values) {
    c2 += std::pow(x - mean, 2) / n;
    c4 += std::pow(x - mean, 4) / n;
  }
  return {mean, c2, c4};
}

// Sample mean and variance (two-pass, unbiased) against the target, each within kSigmas
// standard errors.
void ExpectMoments(const std::vector<double>& x, const Moments& target, std::string_view what) {
  const auto n = static_cast<double>(x.size());
  double mean = 0.0;
  for (const double v : x) mean += v;
  mean /= n;
  double ss = 0.0;
  for (const double v : x) ss += (v - mean) * (v - mean);
  const double variance = ss / (n - 1.0);
  const double se_mean = std::sqrt(target.variance / n);
  const double se_variance = std::sqrt((target.mu4 - target.variance * target.variance) / n);
  EXPECT_NEAR(mean, target.mean, kSigmas * se_mean) << what << ": sample mean";
  EXPECT_NEAR(variance, target.variance, kSigmas * se_variance) << what << ": sample variance";
}

// Kolmogorov-Smirnov distance between the sample and the target CDF, against the asymptotic
// critical value sqrt(-ln(alpha / 2) / 2) / sqrt(N).
void ExpectKolmogorovSmirnov(std::vector<double> x, const std::function<double(double)>& cdf,
                             std::string_view what) {
  std::sort(x.begin(), x.end());
  const auto n = static_cast<double>(x.size());
  double d = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double f = cdf(x[i]);
    d = std::max({d, static_cast<double>(i + 1) / n - f, f - static_cast<double>(i) / n});
  }
  const double critical = std::sqrt(-std::log(kAlpha / 2.0) / 2.0) / std::sqrt(n);
  EXPECT_LE(d, critical) << what << ": Kolmogorov-Smirnov D = " << d << " (N = " << x.size() << ")";
}

// P(chi-square with `dof` degrees of freedom > x), in closed form: for even dof = 2k,
// exp(-x/2) sum_{i<k} (x/2)^i / i!; for odd dof = 2k + 1,
// erfc(sqrt(x/2)) + exp(-x/2) sum_{i=1..k} (x/2)^(i-1/2) / Gamma(i + 1/2).
double ChiSquareSurvival(double x, int dof) {
  const double h = 0.5 * x;
  double sum = 0.0;
  if (dof % 2 == 0) {
    double term = 1.0;
    for (int i = 0; i < dof / 2; ++i) {
      sum += term;
      term *= h / (i + 1);
    }
    return std::exp(-h) * sum;
  }
  sum = std::erfc(std::sqrt(h));
  for (int i = 1; i <= (dof - 1) / 2; ++i) {
    sum += std::exp(-h) * std::pow(h, i - 0.5) / std::tgamma(i + 0.5);
  }
  return sum;
}

// The (1 - alpha) quantile of chi-square with `dof` degrees of freedom (bisection; the
// survival function decreases).
double ChiSquareCriticalValue(int dof, double alpha) {
  double lo = 0.0, hi = 1000.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (ChiSquareSurvival(mid, dof) > alpha) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

// Chi-square goodness of fit of the counts of each category against equal probabilities.
// Values outside the categories are a failure on their own.
void ExpectUniformOverCategories(const std::vector<ScenarioValue>& draws,
                                 const std::vector<ScenarioValue>& categories,
                                 std::string_view what) {
  std::map<ScenarioValue, long> counts;
  for (const ScenarioValue& c : categories) counts[c] = 0;
  long outside = 0;
  for (const ScenarioValue& value : draws) {
    const auto it = counts.find(value);
    if (it == counts.end()) {
      ++outside;
    } else {
      ++it->second;
    }
  }
  EXPECT_EQ(outside, 0) << what << ": values outside the categories";
  const double expected = static_cast<double>(draws.size()) / static_cast<double>(counts.size());
  double chi2 = 0.0;
  for (const auto& [category, count] : counts) {
    chi2 += std::pow(static_cast<double>(count) - expected, 2) / expected;
  }
  const int dof = static_cast<int>(counts.size()) - 1;
  EXPECT_LE(chi2, ChiSquareCriticalValue(dof, kAlpha))
      << what << ": chi-square " << chi2 << " with " << dof << " degrees of freedom";
}

TEST(SweepDrawStatistics, TheStudyDeclaresEveryKind) {
  EXPECT_EQ(VariableOf("plant.truth.sprung_mass_kg").distribution, Distribution::kUniform);
  EXPECT_EQ(VariableOf("plant.truth.pitch_inertia_kg_m2").distribution, Distribution::kNormal);
  EXPECT_EQ(VariableOf("plant.truth.pitch_inertia_kg_m2").std_dev, 45.0);
  for (const char* key : {"plant.truth.spring_front_N_per_m", "plant.truth.spring_rear_N_per_m",
                          "plant.truth.damper_front_Ns_per_m"}) {
    EXPECT_EQ(VariableOf(key).distribution, Distribution::kTruncatedNormal) << key;
  }
  EXPECT_EQ(VariableOf("sensors.seed").distribution, Distribution::kUniformInteger);
  EXPECT_EQ(VariableOf("plant.truth.damper_rear_Ns_per_m").distribution, Distribution::kChoice);
  EXPECT_EQ(VariableOf("description").distribution, Distribution::kChoice);
  // Run d of the study takes the values DrawValue gives for draw d (before apply; these two
  // variables are "set").
  ASSERT_EQ(TheStudy().NumRuns(), kN);
  for (const long run : {0L, 17L, kN - 1}) {
    const RunPoint p = DrawRun(TheStudy(), run);
    EXPECT_EQ(p.draw, run);
    EXPECT_EQ(p.values[0].second,
              DrawValue(VariableOf("plant.truth.sprung_mass_kg"), TheStudy().seed, run, 0));
    EXPECT_EQ(p.values[7].second, DrawValue(VariableOf("description"), TheStudy().seed, run, 0));
  }
}

// The closed forms used below, checked against the standard chi-square table (1 - 1e-4
// quantiles) and the truncated-normal moments against a direct quadrature of the density.
TEST(SweepDrawStatistics, ChiSquareCriticalValuesMatchTheTables) {
  EXPECT_NEAR(ChiSquareCriticalValue(1, 1e-4), 15.137, 1e-3);
  EXPECT_NEAR(ChiSquareCriticalValue(2, 1e-4), 18.421, 1e-3);
  EXPECT_NEAR(ChiSquareCriticalValue(4, 1e-4), 23.513, 1e-3);
  EXPECT_NEAR(ChiSquareCriticalValue(6, 1e-4), 27.856, 1e-3);
  EXPECT_NEAR(ChiSquareSurvival(3.841, 1), 0.05, 1e-4);
}

TEST(SweepDrawStatistics, TruncatedNormalMomentsMatchQuadrature) {
  struct Case {
    double lo, hi;  // in standard deviations from the mean
  };
  for (const Case c : {Case{-0.5, 2.0}, Case{0.5, 8.0}, Case{-0.3, 0.3}}) {
    // Simpson's rule on the standard normal density over [lo, hi].
    constexpr int kIntervals = 20000;  // even
    const double h = (c.hi - c.lo) / kIntervals;
    double m[5] = {0.0, 0.0, 0.0, 0.0, 0.0};
    for (int i = 0; i <= kIntervals; ++i) {
      const double z = c.lo + i * h;
      const double w = (i == 0 || i == kIntervals) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
      for (int k = 0; k <= 4; ++k) m[k] += w * std::pow(z, k) * PhiDensity(z) * h / 3.0;
    }
    const double mean = m[1] / m[0];
    double c2 = 0.0, c4 = 0.0;
    for (int i = 0; i <= kIntervals; ++i) {
      const double z = c.lo + i * h;
      const double w = (i == 0 || i == kIntervals) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
      c2 += w * std::pow(z - mean, 2) * PhiDensity(z) * h / 3.0 / m[0];
      c4 += w * std::pow(z - mean, 4) * PhiDensity(z) * h / 3.0 / m[0];
    }
    const Moments closed = TruncatedNormalMoments(0.0, 1.0, c.lo, c.hi);
    EXPECT_NEAR(closed.mean, mean, 1e-9) << c.lo << ", " << c.hi;
    EXPECT_NEAR(closed.variance, c2, 1e-9) << c.lo << ", " << c.hi;
    EXPECT_NEAR(closed.mu4, c4, 1e-9) << c.lo << ", " << c.hi;
  }
}

TEST(SweepDrawStatistics, UniformHasItsMomentsAndCdf) {
  const Variable& v = VariableOf("plant.truth.sprung_mass_kg");
  const std::vector<double> x = DrawNumbers(v);
  const double w = v.max - v.min;
  // Uniform on [a, b): variance w^2 / 12, fourth central moment w^4 / 80.
  ExpectMoments(x, {0.5 * (v.min + v.max), w * w / 12.0, std::pow(w, 4) / 80.0}, "uniform");
  ExpectKolmogorovSmirnov(
      x, [&](double t) { return std::clamp((t - v.min) / w, 0.0, 1.0); }, "uniform");
  for (const double t : x) {
    ASSERT_GE(t, v.min);
    ASSERT_LT(t, v.max);
  }
}

TEST(SweepDrawStatistics, NormalHasItsMomentsAndCdf) {
  const Variable& v = VariableOf("plant.truth.pitch_inertia_kg_m2");
  const std::vector<double> x = DrawNumbers(v);
  const double s2 = v.std_dev * v.std_dev;
  // Normal: fourth central moment 3 sigma^4.
  ExpectMoments(x, {v.mean, s2, 3.0 * s2 * s2}, "normal");
  ExpectKolmogorovSmirnov(
      x, [&](double t) { return Phi((t - v.mean) / v.std_dev); }, "normal");
}

TEST(SweepDrawStatistics, TruncatedNormalsHaveTheirMomentsAndCdf) {
  for (const char* key : {"plant.truth.spring_front_N_per_m", "plant.truth.spring_rear_N_per_m",
                          "plant.truth.damper_front_Ns_per_m"}) {
    const Variable& v = VariableOf(key);
    const std::vector<double> x = DrawNumbers(v);
    for (const double t : x) {
      ASSERT_GE(t, v.min) << key;
      ASSERT_LE(t, v.max) << key;
    }
    // Fourth central moment in closed form (TruncatedNormalMoments).
    ExpectMoments(x, TruncatedNormalMoments(v.mean, v.std_dev, v.min, v.max), key);
    const double a = Phi((v.min - v.mean) / v.std_dev);
    const double z = Phi((v.max - v.mean) / v.std_dev) - a;
    ExpectKolmogorovSmirnov(
        x, [&](double t) { return std::clamp((Phi((t - v.mean) / v.std_dev) - a) / z, 0.0, 1.0); },
        key);
  }
}

TEST(SweepDrawStatistics, UniformIntegerHasItsMomentsAndCounts) {
  const Variable& v = VariableOf("sensors.seed");
  const std::vector<double> x = DrawNumbers(v);
  std::vector<double> support;
  std::vector<ScenarioValue> categories;
  for (double k = v.min; k <= v.max; k += 1.0) {
    support.push_back(k);
    categories.emplace_back(k);
  }
  ASSERT_EQ(support.size(), 7u);
  for (const double t : x) ASSERT_EQ(t, std::floor(t));
  // n values alike: variance (n^2 - 1) / 12, fourth central moment (n^2 - 1)(3 n^2 - 7) / 240
  // (DiscreteUniformMoments gives the same from the values themselves).
  const auto n = static_cast<double>(support.size());
  const Moments closed{0.5 * (v.min + v.max), (n * n - 1.0) / 12.0,
                       (n * n - 1.0) * (3.0 * n * n - 7.0) / 240.0};
  const Moments direct = DiscreteUniformMoments(support);
  EXPECT_DOUBLE_EQ(closed.mean, direct.mean);
  EXPECT_DOUBLE_EQ(closed.variance, direct.variance);
  EXPECT_DOUBLE_EQ(closed.mu4, direct.mu4);
  ExpectMoments(x, closed, "uniform_integer");
  std::vector<ScenarioValue> draws;
  for (const double t : x) draws.emplace_back(t);
  ExpectUniformOverCategories(draws, categories, "uniform_integer");
}

TEST(SweepDrawStatistics, ChoiceHasItsMomentsAndCounts) {
  const Variable& numbers = VariableOf("plant.truth.damper_rear_Ns_per_m");
  std::vector<double> values;
  for (const ScenarioValue& c : numbers.values) values.push_back(std::get<double>(c));
  ASSERT_EQ(values.size(), 5u);
  ExpectMoments(DrawNumbers(numbers), DiscreteUniformMoments(values), "numeric choice");
  ExpectUniformOverCategories(Draw(numbers), numbers.values, "numeric choice");

  const Variable& text = VariableOf("description");
  ASSERT_EQ(text.values.size(), 3u);
  ExpectUniformOverCategories(Draw(text), text.values, "text choice");
}

}  // namespace
}  // namespace suspsim::sweep
