#include "suspsim/analysis/comfort.h"

#include <cmath>
#include <complex>
#include <iomanip>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

namespace suspsim {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kMaxSamplePeriod_s = 1.0 / kMinWeightingSampleRate_Hz;

// One analogue factor (B0 s^2 + B1 s + B2) / (A0 s^2 + A1 s + A2), with the angular frequency
// at which the bilinear transform is pre-warped.
struct AnalogueSection {
  double B0, B1, B2, A0, A1, A2;
  double prewarp_rad_per_s;
};

struct AnalogueCascade {
  std::array<AnalogueSection, WeightingFilter::kMaxSections> sections;
  std::size_t size;
};

// The parameters of ISO 2631-1 as realised by open implementations (docs/model.md section 10).
struct WeightingParams {
  double f1_Hz, f2_Hz, f3_Hz, f4_Hz, Q4;
  bool has_step;
  double f5_Hz, Q5, f6_Hz, Q6;
};

WeightingParams ParamsOf(Iso2631Weighting weighting) {
  switch (weighting) {
    case Iso2631Weighting::kWk: return {0.4, 100.0, 12.5, 12.5, 0.63, true, 2.37, 0.91, 3.35, 0.91};
    case Iso2631Weighting::kWd: return {0.4, 100.0, 2.0, 2.0, 0.63, false, 0.0, 0.0, 0.0, 0.0};
    case Iso2631Weighting::kWe: return {0.4, 100.0, 1.0, 1.0, 0.63, false, 0.0, 0.0, 0.0, 0.0};
  }
  throw std::invalid_argument("Iso2631Weighting: unknown enumerator " +
                              std::to_string(static_cast<int>(weighting)));
}

AnalogueCascade AnalogueSectionsOf(Iso2631Weighting weighting) {
  const WeightingParams p = ParamsOf(weighting);
  const double w1 = kTwoPi * p.f1_Hz;
  const double w2 = kTwoPi * p.f2_Hz;
  const double w3 = kTwoPi * p.f3_Hz;
  const double w4 = kTwoPi * p.f4_Hz;
  AnalogueCascade c{};
  // Hh: second-order Butterworth high-pass at f1.
  c.sections[0] = {1.0, 0.0, 0.0, 1.0, std::numbers::sqrt2 * w1, w1 * w1, w1};
  // Hl: second-order Butterworth low-pass at f2.
  c.sections[1] = {0.0, 0.0, w2 * w2, 1.0, std::numbers::sqrt2 * w2, w2 * w2, w2};
  // Ht: acceleration-velocity transition, resonance at f4.
  c.sections[2] = {0.0, 1.0 / w3, 1.0, 1.0 / (w4 * w4), 1.0 / (p.Q4 * w4), 1.0, w4};
  c.size = 3;
  if (p.has_step) {
    // Hs: upward step between f5 and f6, unity gain at high frequency.
    const double w5 = kTwoPi * p.f5_Hz;
    const double w6 = kTwoPi * p.f6_Hz;
    c.sections[3] = {1.0, w5 / p.Q5, w5 * w5, 1.0, w6 / p.Q6, w6 * w6, std::sqrt(w5 * w6)};
    c.size = 4;
  }
  return c;
}

std::string FormatValue(double value) {
  std::ostringstream out;
  out << std::setprecision(10) << value;
  return out.str();
}

void ValidateSamplePeriod(double sample_period_s) {
  if (!(std::isfinite(sample_period_s) && sample_period_s > 0.0 &&
        sample_period_s <= kMaxSamplePeriod_s)) {
    throw std::invalid_argument(
        "ISO 2631-1 weighting: sample_period_s = " + FormatValue(sample_period_s) +
        " s is outside the allowed range (0, " + FormatValue(kMaxSamplePeriod_s) +
        "] s (the sampling rate must be at least " + FormatValue(kMinWeightingSampleRate_Hz) +
        " Hz)");
  }
}

void ValidateFrequency(double f_Hz) {
  if (!(std::isfinite(f_Hz) && f_Hz >= 0.0)) {
    throw std::invalid_argument("ISO 2631-1 weighting: f_Hz = " + FormatValue(f_Hz) +
                                " is outside the allowed range [0, inf) Hz");
  }
}

// Bilinear transform s = K (1 - z^-1) / (1 + z^-1), normalised so that a0 = 1.
Biquad Bilinear(const AnalogueSection& a, double sample_period_s) {
  const double wp = a.prewarp_rad_per_s;
  const double K = wp / std::tan(0.5 * wp * sample_period_s);
  const double K2 = K * K;
  const double a0 = a.A0 * K2 + a.A1 * K + a.A2;
  return {
      (a.B0 * K2 + a.B1 * K + a.B2) / a0, 2.0 * (a.B2 - a.B0 * K2) / a0,
      (a.B0 * K2 - a.B1 * K + a.B2) / a0, 2.0 * (a.A2 - a.A0 * K2) / a0,
      (a.A0 * K2 - a.A1 * K + a.A2) / a0,
  };
}

}  // namespace

double AnalogueWeightingMagnitude(Iso2631Weighting weighting, double f_Hz) {
  ValidateFrequency(f_Hz);
  const AnalogueCascade c = AnalogueSectionsOf(weighting);
  const std::complex<double> s(0.0, kTwoPi * f_Hz);
  std::complex<double> h(1.0, 0.0);
  for (std::size_t i = 0; i < c.size; ++i) {
    const AnalogueSection& a = c.sections[i];
    h *= (a.B0 * s * s + a.B1 * s + a.B2) / (a.A0 * s * s + a.A1 * s + a.A2);
  }
  return std::abs(h);
}

WeightingFilter::WeightingFilter(Iso2631Weighting weighting, double sample_period_s)
    : weighting_(weighting), sample_period_s_(sample_period_s) {
  ValidateSamplePeriod(sample_period_s);
  const AnalogueCascade c = AnalogueSectionsOf(weighting);
  num_sections_ = c.size;
  for (std::size_t i = 0; i < c.size; ++i) {
    sections_[i] = Bilinear(c.sections[i], sample_period_s);
  }
}

double WeightingFilter::Step(double input) noexcept {
  // direct form II transposed, section by section
  double x = input;
  for (std::size_t i = 0; i < num_sections_; ++i) {
    const Biquad& q = sections_[i];
    std::array<double, 2>& d = state_[i];
    const double y = q.b0 * x + d[0];
    d[0] = q.b1 * x - q.a1 * y + d[1];
    d[1] = q.b2 * x - q.a2 * y;
    x = y;
  }
  return x;
}

void WeightingFilter::Reset() noexcept { state_ = {}; }

double WeightingFilter::MagnitudeAt(double f_Hz) const {
  ValidateFrequency(f_Hz);
  const std::complex<double> z_inv = std::polar(1.0, -kTwoPi * f_Hz * sample_period_s_);
  const std::complex<double> z_inv2 = z_inv * z_inv;
  std::complex<double> h(1.0, 0.0);
  for (std::size_t i = 0; i < num_sections_; ++i) {
    const Biquad& q = sections_[i];
    h *= (q.b0 + q.b1 * z_inv + q.b2 * z_inv2) / (1.0 + q.a1 * z_inv + q.a2 * z_inv2);
  }
  return std::abs(h);
}

std::vector<double> ApplyWeighting(Iso2631Weighting weighting, double sample_period_s,
                                   std::span<const double> signal) {
  WeightingFilter filter(weighting, sample_period_s);
  std::vector<double> out;
  out.reserve(signal.size());
  for (const double x : signal) out.push_back(filter.Step(x));
  return out;
}

ComfortMetrics ComputeComfortOfWeighted(double sample_period_s,
                                        std::span<const double> weighted_acceleration) {
  if (!(std::isfinite(sample_period_s) && sample_period_s > 0.0)) {
    throw std::invalid_argument(
        "ComputeComfortOfWeighted: sample_period_s = " + FormatValue(sample_period_s) +
        " s is outside the allowed range (0, inf) s");
  }
  if (weighted_acceleration.empty()) {
    throw std::invalid_argument("ComputeComfortOfWeighted: empty signal (need >= 1 sample)");
  }
  double sum2 = 0.0;
  double sum4 = 0.0;
  for (const double a : weighted_acceleration) {
    const double a2 = a * a;
    sum2 += a2;
    sum4 += a2 * a2;
  }
  const double n = static_cast<double>(weighted_acceleration.size());
  return {std::sqrt(sum2 / n), std::sqrt(std::sqrt(sum4 * sample_period_s))};
}

ComfortMetrics ComputeComfort(Iso2631Weighting weighting, double sample_period_s,
                              std::span<const double> acceleration) {
  ValidateSamplePeriod(sample_period_s);
  if (acceleration.empty()) {
    throw std::invalid_argument("ComputeComfort: empty signal (need >= 1 sample)");
  }
  const std::vector<double> weighted = ApplyWeighting(weighting, sample_period_s, acceleration);
  return ComputeComfortOfWeighted(sample_period_s, weighted);
}

}  // namespace suspsim
