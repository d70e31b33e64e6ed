#include "suspsim/analysis/comfort.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace suspsim {
namespace {

using ::testing::HasSubstr;

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kT1kHz_s = 1e-3;
constexpr Iso2631Weighting kAllWeightings[] = {Iso2631Weighting::kWk, Iso2631Weighting::kWd,
                                               Iso2631Weighting::kWe};

// Nominal one-third-octave centre frequencies from 0.5 to 80 Hz.
const std::vector<double> kThirdOctaves_Hz = {0.5,  0.63, 0.8,  1.0,  1.25, 1.6,  2.0,  2.5,
                                              3.15, 4.0,  5.0,  6.3,  8.0,  10.0, 12.5, 16.0,
                                              20.0, 25.0, 31.5, 40.0, 50.0, 63.0, 80.0};

// |H(exp(j 2 pi f T))| computed here from the published coefficients, independently of
// WeightingFilter::MagnitudeAt.
double MagnitudeFromCoefficients(const WeightingFilter& filter, double f_Hz) {
  const double theta = kTwoPi * f_Hz * filter.sample_period_s();
  const std::complex<double> z = std::exp(std::complex<double>(0.0, theta));
  std::complex<double> h = 1.0;
  for (const Biquad& q : filter.sections()) {
    h *= (q.b0 * z * z + q.b1 * z + q.b2) / (z * z + q.a1 * z + q.a2);
  }
  return std::abs(h);
}

std::vector<double> Sine(double amplitude, double f_Hz, double T_s, std::size_t n) {
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = amplitude * std::sin(kTwoPi * f_Hz * static_cast<double>(i) * T_s);
  }
  return x;
}

static_assert(std::is_trivially_copyable_v<WeightingFilter>,
              "fixed-size storage: the filter owns no heap memory");

TEST(AnalogueWeighting, WkMatchesTheStandardsTable) {
  struct Row {
    double f_Hz, magnitude;
  };
  for (const Row row : {Row{1.0, 0.482}, Row{2.0, 0.531}, Row{4.0, 0.967}, Row{6.3, 1.054},
                        Row{8.0, 1.036}, Row{16.0, 0.768}}) {
    EXPECT_NEAR(AnalogueWeightingMagnitude(Iso2631Weighting::kWk, row.f_Hz), row.magnitude, 0.002)
        << "f = " << row.f_Hz << " Hz";
  }
}

TEST(AnalogueWeighting, ShapesOfWdAndWe) {
  for (const Iso2631Weighting w : kAllWeightings) {
    EXPECT_EQ(AnalogueWeightingMagnitude(w, 0.0), 0.0);
  }
  // Wd and We are flat (about 1) in their acceleration band and fall as 1/f above f3 = f4.
  EXPECT_NEAR(AnalogueWeightingMagnitude(Iso2631Weighting::kWd, 1.0), 1.0, 0.05);
  EXPECT_NEAR(AnalogueWeightingMagnitude(Iso2631Weighting::kWd, 20.0) * 20.0 / 2.0, 1.0, 0.02);
  EXPECT_NEAR(AnalogueWeightingMagnitude(Iso2631Weighting::kWe, 10.0) * 10.0 / 1.0, 1.0, 0.02);
}

TEST(AnalogueWeighting, RejectsBadFrequency) {
  EXPECT_THROW(AnalogueWeightingMagnitude(Iso2631Weighting::kWk, -1.0), std::invalid_argument);
  EXPECT_THROW(AnalogueWeightingMagnitude(Iso2631Weighting::kWk, std::nan("")),
               std::invalid_argument);
  EXPECT_THROW(AnalogueWeightingMagnitude(static_cast<Iso2631Weighting>(7), 1.0),
               std::invalid_argument);
}

TEST(WeightingFilter, SectionCountAndEndPoints) {
  EXPECT_EQ(WeightingFilter(Iso2631Weighting::kWk, kT1kHz_s).sections().size(), 4u);
  EXPECT_EQ(WeightingFilter(Iso2631Weighting::kWd, kT1kHz_s).sections().size(), 3u);
  EXPECT_EQ(WeightingFilter(Iso2631Weighting::kWe, kT1kHz_s).sections().size(), 3u);
  for (const Iso2631Weighting w : kAllWeightings) {
    const WeightingFilter filter(w, kT1kHz_s);
    EXPECT_NEAR(filter.MagnitudeAt(0.0), 0.0, 1e-12);    // high-pass: no DC
    EXPECT_NEAR(filter.MagnitudeAt(500.0), 0.0, 1e-12);  // bilinear low-pass: zero at Nyquist
  }
}

// The stated tolerance of comfort.h: 2 % from 0.5 to 80 Hz at 1 kHz (achieved: 1.42 % at 80 Hz,
// at most 0.05 % up to 12.5 Hz).
TEST(WeightingFilter, DigitalMatchesAnalogueAt1kHz) {
  for (const Iso2631Weighting w : kAllWeightings) {
    const WeightingFilter filter(w, kT1kHz_s);
    for (const double f : kThirdOctaves_Hz) {
      const double analogue = AnalogueWeightingMagnitude(w, f);
      const double digital = MagnitudeFromCoefficients(filter, f);
      EXPECT_NEAR(digital / analogue, 1.0, 0.02)
          << "weighting " << static_cast<int>(w) << ", f = " << f << " Hz";
      if (f <= 12.5) {
        EXPECT_NEAR(digital / analogue, 1.0, 1e-3) << "f = " << f << " Hz";
      }
      // same coefficients, evaluated in a different order: rounding only
      EXPECT_NEAR(filter.MagnitudeAt(f) / digital, 1.0, 1e-9);
    }
  }
}

// At the slowest accepted rate the band is narrower (comfort.h: 2 % up to 16 Hz, 1.3 % there;
// 2 % up to 40 Hz at 500 Hz); at 10 kHz it is much tighter (0.015 % at 80 Hz).
TEST(WeightingFilter, AccuracyAtOtherRates) {
  for (const Iso2631Weighting w : kAllWeightings) {
    const WeightingFilter slow(w, 1.0 / 250.0);
    const WeightingFilter medium(w, 1.0 / 500.0);
    const WeightingFilter fast(w, 1e-4);
    for (const double f : kThirdOctaves_Hz) {
      const double analogue = AnalogueWeightingMagnitude(w, f);
      if (f <= 16.0) {
        EXPECT_NEAR(slow.MagnitudeAt(f) / analogue, 1.0, 0.02) << f << " Hz";
      }
      if (f <= 40.0) {
        EXPECT_NEAR(medium.MagnitudeAt(f) / analogue, 1.0, 0.02) << f << " Hz";
      }
      EXPECT_NEAR(fast.MagnitudeAt(f) / analogue, 1.0, 3e-4) << f << " Hz";
    }
  }
}

TEST(WeightingFilter, SteadySineHasRmsOfAmplitudeTimesMagnitudeOverRoot2) {
  constexpr double kAmplitude = 1.7;
  constexpr std::size_t kSettle = 10000;   // 10 s: the 0.4 Hz high-pass transient is gone
  constexpr std::size_t kMeasure = 10000;  // 10 s: an integer number of periods below
  struct Case {
    Iso2631Weighting w;
    double f_Hz;
  };
  for (const Case c : {Case{Iso2631Weighting::kWk, 1.0}, Case{Iso2631Weighting::kWk, 4.0},
                       Case{Iso2631Weighting::kWk, 8.0}, Case{Iso2631Weighting::kWk, 31.5},
                       Case{Iso2631Weighting::kWe, 0.5}, Case{Iso2631Weighting::kWe, 6.3},
                       Case{Iso2631Weighting::kWd, 2.0}}) {
    WeightingFilter filter(c.w, kT1kHz_s);
    const std::vector<double> x = Sine(kAmplitude, c.f_Hz, kT1kHz_s, kSettle + kMeasure);
    double sum2 = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double y = filter.Step(x[i]);
      if (i >= kSettle) sum2 += y * y;
    }
    const double rms = std::sqrt(sum2 / static_cast<double>(kMeasure));
    const double expected = kAmplitude * AnalogueWeightingMagnitude(c.w, c.f_Hz) / std::sqrt(2.0);
    EXPECT_NEAR(rms / expected, 1.0, 0.01)
        << "weighting " << static_cast<int>(c.w) << ", " << c.f_Hz << " Hz";
  }
}

TEST(WeightingFilter, ResetReturnsToRestAndApplyWeightingMatchesStep) {
  const std::vector<double> x = Sine(2.0, 5.0, kT1kHz_s, 500);
  WeightingFilter filter(Iso2631Weighting::kWk, kT1kHz_s);
  std::vector<double> first;
  for (const double v : x) first.push_back(filter.Step(v));
  filter.Reset();
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_EQ(filter.Step(x[i]), first[i]);
  EXPECT_EQ(ApplyWeighting(Iso2631Weighting::kWk, kT1kHz_s, x), first);
  EXPECT_TRUE(ApplyWeighting(Iso2631Weighting::kWk, kT1kHz_s, {}).empty());
}

TEST(Comfort, VdvOfAWeightedSineIsTheClosedForm) {
  // a(t) = A_w sin(2 pi f t) over a whole number of periods: integral a^4 = 3/8 A_w^4 T.
  constexpr double kAw = 0.8;
  constexpr double kDuration_s = 10.0;
  const std::vector<double> a = Sine(kAw, 3.0, kT1kHz_s, 10000);
  const ComfortMetrics m = ComputeComfortOfWeighted(kT1kHz_s, a);
  EXPECT_NEAR(m.vdv / std::pow(3.0 / 8.0 * std::pow(kAw, 4) * kDuration_s, 0.25), 1.0, 1e-9);
  EXPECT_NEAR(m.weighted_rms / (kAw / std::sqrt(2.0)), 1.0, 1e-9);
}

TEST(Comfort, ComputeComfortOfASineThroughWk) {
  // Unweighted sine, amplitude A at 8 Hz for 30 s; weighted amplitude A_w = A |Wk(8 Hz)|. The
  // filter starts at rest, so the (small, fast) start-up transient is included.
  constexpr double kA = 1.5;
  constexpr double kF = 8.0;
  constexpr double kDuration_s = 30.0;
  const std::vector<double> a = Sine(kA, kF, kT1kHz_s, 30000);
  const ComfortMetrics m = ComputeComfort(Iso2631Weighting::kWk, kT1kHz_s, a);
  const double a_w = kA * AnalogueWeightingMagnitude(Iso2631Weighting::kWk, kF);
  EXPECT_NEAR(m.vdv / std::pow(3.0 / 8.0 * std::pow(a_w, 4) * kDuration_s, 0.25), 1.0, 0.01);
  EXPECT_NEAR(m.weighted_rms / (a_w / std::sqrt(2.0)), 1.0, 0.01);
}

TEST(Comfort, ZeroInputGivesZero) {
  const std::vector<double> zeros(2000, 0.0);
  for (const Iso2631Weighting w : kAllWeightings) {
    for (const double y : ApplyWeighting(w, kT1kHz_s, zeros)) EXPECT_EQ(y, 0.0);
    const ComfortMetrics m = ComputeComfort(w, kT1kHz_s, zeros);
    EXPECT_EQ(m.weighted_rms, 0.0);
    EXPECT_EQ(m.vdv, 0.0);
  }
}

TEST(Comfort, RejectsTooLargeOrBadSamplePeriod) {
  try {
    WeightingFilter filter(Iso2631Weighting::kWk, 0.005);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("sample_period_s = 0.005"));
    EXPECT_THAT(e.what(), HasSubstr("(0, 0.004]"));
    EXPECT_THAT(e.what(), HasSubstr("250 Hz"));
  }
  const std::vector<double> x(10, 1.0);
  for (const double T : {0.0, -1e-3, 0.01, std::nan(""), HUGE_VAL}) {
    EXPECT_THROW(WeightingFilter(Iso2631Weighting::kWe, T), std::invalid_argument) << T;
    EXPECT_THROW(ApplyWeighting(Iso2631Weighting::kWd, T, x), std::invalid_argument) << T;
    EXPECT_THROW(ComputeComfort(Iso2631Weighting::kWk, T, x), std::invalid_argument) << T;
  }
  EXPECT_NO_THROW(WeightingFilter(Iso2631Weighting::kWk, 1.0 / 250.0));
  EXPECT_THROW(ComputeComfort(Iso2631Weighting::kWk, kT1kHz_s, {}), std::invalid_argument);
  EXPECT_THROW(ComputeComfortOfWeighted(0.0, x), std::invalid_argument);
  EXPECT_THROW(WeightingFilter(Iso2631Weighting::kWk, kT1kHz_s).MagnitudeAt(-1.0),
               std::invalid_argument);
}

}  // namespace
}  // namespace suspsim
