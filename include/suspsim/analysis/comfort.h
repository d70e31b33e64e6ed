#pragma once
/// @file comfort.h
/// Ride comfort after ISO 2631-1: the frequency weightings Wk (vertical), Wd (horizontal) and
/// We (rotational), their digital realisation, the weighted RMS and the vibration dose value.
///
/// Analogue weighting (ISO 2631-1 as realised by open implementations; the parameters of Wk, Wd
/// and We are in docs/model.md section 10; s = j 2 pi f, omega_k = 2 pi f_k):
///   Hh = s^2 / (s^2 + sqrt(2) omega1 s + omega1^2)                      band-limit high-pass
///   Hl = omega2^2 / (s^2 + sqrt(2) omega2 s + omega2^2)                 band-limit low-pass
///   Ht = (1 + s / omega3) / (1 + s / (Q4 omega4) + s^2 / omega4^2)      a-v transition
///   Hs = (s^2 + s omega5 / Q5 + omega5^2) / (s^2 + s omega6 / Q6 + omega6^2), no extra gain
///   W  = Hh Hl Ht Hs  (Hs only for Wk).
///
/// Digital realisation: a cascade of second-order sections (direct form II transposed), one per
/// analogue factor, each obtained by the bilinear transform with frequency pre-warping at that
/// section's own characteristic frequency: s = K (1 - z^-1) / (1 + z^-1) with
/// K = omega_p / tan(omega_p T / 2), omega_p = omega1 for Hh, omega2 for Hl, omega4 for Ht and
/// sqrt(omega5 omega6) for Hs. Each section then matches its analogue factor exactly at its
/// corner; the remaining error is the bilinear frequency compression, which grows roughly as
/// (pi f T)^2 / 3 above the Ht corner.
///
/// Stated tolerance: |W_digital(f)| / |W_analogue(f)| - 1 within +-2 % at the one-third-octave
/// centres from 0.5 to 80 Hz for T = 1 ms (1 kHz), all three weightings. Achieved (checked by
/// tests/unit/comfort_test.cc; the digital magnitude is always the lower one above 16 Hz):
///   - T = 1 ms (1 kHz): |error| <= 0.05 % up to 12.5 Hz, 0.08 % at 16 Hz, 0.27 % at 31.5 Hz,
///     0.78 % at 63 Hz and 1.42 % at 80 Hz (worst case, Wd and We; Wk 1.40 %).
///     Plain bilinear (K = 2 / T) would give 3.3 % at 80 Hz, outside the tolerance.
///   - T = 2 ms (500 Hz): within 2 % up to 40 Hz (5.8 % low at 80 Hz).
///   - T = 4 ms (250 Hz, the slowest accepted): within 2 % only up to 16 Hz (1.3 %; 26 % low
///     at 80 Hz). Sample at 1 kHz or faster to weight the full 0.5 to 80 Hz band.
///   - T = 0.1 ms (10 kHz): within 0.015 % up to 80 Hz.
/// The digital response always falls to zero at the Nyquist frequency.
///
/// Units: the weightings are dimensionless, so the output has the unit of the input. For
/// translational acceleration (Wk, Wd) a_w is in m/s^2 and the VDV in m/s^1.75. ISO 2631-1
/// weights rotational vibration with We; applied to pitch acceleration in rad/s^2 it gives a_w
/// in rad/s^2 and the VDV in rad/s^1.75. The standard's direction-dependent multiplying factors
/// k (clause 7 for health, clause 8 for comfort; in m/rad for rotational axes) are NOT applied
/// by anything in this file: multiply the result by the factor you use and say so.

#include <array>
#include <cstddef>
#include <span>
#include <vector>

namespace suspsim {

/// The ISO 2631-1 frequency weightings implemented here.
enum class Iso2631Weighting {
  kWk,  ///< vertical (z) whole-body vibration, seated / standing / recumbent
  kWd,  ///< horizontal (x, y) whole-body vibration
  kWe,  ///< rotational (r_x, r_y, r_z) vibration; input in rad/s^2
};

/// The lowest sampling rate accepted by every function of this file, Hz (the usual requirement
/// of ISO 2631-1 weighting: sample at 250 Hz or faster before filtering). The sample period must
/// lie in (0, 1 / 250] s.
inline constexpr double kMinWeightingSampleRate_Hz = 250.0;

/// |W(j 2 pi f)| of the analogue weighting (dimensionless); f_Hz >= 0, W(0) = 0.
/// Throws std::invalid_argument if f_Hz is negative or not finite.
double AnalogueWeightingMagnitude(Iso2631Weighting weighting, double f_Hz);

/// One second-order section H(z) = (b0 + b1 z^-1 + b2 z^-2) / (1 + a1 z^-1 + a2 z^-2).
struct Biquad {
  double b0, b1, b2, a1, a2;
};

/// The digital weighting filter: the cascade of biquads described in the file comment, with
/// fixed-size storage for its coefficients and state. Starts at rest (zero state).
class WeightingFilter {
 public:
  /// The largest number of sections (Hh, Hl, Ht, Hs).
  static constexpr std::size_t kMaxSections = 4;

  /// Designs the filter for the sample period T = sample_period_s, s.
  /// Throws std::invalid_argument with the value and the allowed range (0, 0.004] s unless T
  /// is finite, positive and at most 1 / kMinWeightingSampleRate_Hz.
  WeightingFilter(Iso2631Weighting weighting, double sample_period_s);

  /// Filters one sample: returns the weighted value of `input` (same unit). No allocation.
  double Step(double input) noexcept;

  /// Returns the filter to rest (zero state), keeping its coefficients.
  void Reset() noexcept;

  /// |H(exp(j 2 pi f T))| of the digital cascade, from its coefficients (dimensionless).
  /// Throws std::invalid_argument if f_Hz is negative or not finite.
  double MagnitudeAt(double f_Hz) const;

  /// The sections in cascade order (Hh, Hl, Ht, then Hs for Wk).
  std::span<const Biquad> sections() const noexcept { return {sections_.data(), num_sections_}; }

  Iso2631Weighting weighting() const noexcept { return weighting_; }
  double sample_period_s() const noexcept { return sample_period_s_; }

 private:
  Iso2631Weighting weighting_;
  double sample_period_s_;
  std::size_t num_sections_{0};
  std::array<Biquad, kMaxSections> sections_{};
  std::array<std::array<double, 2>, kMaxSections> state_{};  ///< DF-II-T delays s1, s2
};

/// Weights a whole signal sampled every sample_period_s, with a filter starting at rest; the
/// output has the same length and unit as the input. Throws like the WeightingFilter
/// constructor.
std::vector<double> ApplyWeighting(Iso2631Weighting weighting, double sample_period_s,
                                   std::span<const double> signal);

/// ISO 2631-1 comfort measures of one signal.
struct ComfortMetrics {
  double weighted_rms;  ///< a_w = sqrt(mean(a_weighted^2)): m/s^2 (Wk, Wd), rad/s^2 (We)
  double vdv;           ///< VDV = (integral a_weighted^4 dt)^(1/4): m/s^1.75 or rad/s^1.75
};

/// a_w and VDV of a signal that is already frequency-weighted. The mean is over all samples;
/// the integral is the rectangle rule, sum(a^4) * T. Throws std::invalid_argument if the
/// signal is empty or the sample period is not finite and positive (no rate limit here).
ComfortMetrics ComputeComfortOfWeighted(double sample_period_s,
                                        std::span<const double> weighted_acceleration);

/// Weights `acceleration` (m/s^2, or rad/s^2 for We) with a filter starting at rest, then
/// returns a_w and VDV over the whole record, the filter's start-up transient included (pass a
/// record that starts at rest, or discard the first seconds yourself with ApplyWeighting and
/// ComputeComfortOfWeighted). No multiplying factor k is applied. Throws std::invalid_argument
/// like the WeightingFilter constructor, or if the signal is empty.
ComfortMetrics ComputeComfort(Iso2631Weighting weighting, double sample_period_s,
                              std::span<const double> acceleration);

}  // namespace suspsim
