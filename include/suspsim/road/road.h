#pragma once
/// @file road.h
/// Road profiles under the two wheels. Each profile is prepared once and then evaluated as a
/// pure function of time, giving heights and exact vertical velocities.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "suspsim/vehicle/half_car.h"

namespace suspsim {

/// Section 4.1: z_rf = A sin(2 pi f t), z_rr = A sin(2 pi f t + phase).
struct SineRoad {
  double amplitude_m{0.2};
  double frequency_Hz{2.0};
  double rear_phase_rad{3.141592653589793};
  bool operator==(const SineRoad&) const = default;
};

/// The cosine bump of the active-suspension literature:
/// z = (A/2)(1 - cos(2 pi V (t - t0) / L)) for 0 <= t - t0 <= L/V, else 0, at the front wheel;
/// the rear wheel sees the same bump delayed by wheelbase / V.
struct BumpRoad {
  double height_m{0.1};        ///< A
  double length_m{5.0};        ///< L
  double speed_m_per_s{12.5};  ///< V (45 km/h)
  double start_s{0.5};         ///< t0, when the front wheel reaches the bump
  double wheelbase_m{2.7};     ///< c + d, sets the rear delay
  bool operator==(const BumpRoad&) const = default;
};

/// A road sampled on a uniform spatial grid and interpolated by a natural cubic spline, so that
/// height, slope and curvature are continuous: used for ISO 8608 synthesis and measured
/// profiles.
///
/// Wheel positions: the front wheel is at distance x_f = V t, the rear at x_r = V t - wheelbase,
/// so z_rear(t) = z_front(t - wheelbase / V) exactly. Sample k lies at x = start_m + k spacing_m;
/// the profile covers [start_m, end] with end = start_m + (n - 1) spacing_m. A wheel outside
/// that interval sees the nearest end height with zero velocity (the slope jumps there, see
/// RoadBreakpoints); at the jumps the slope is right-continuous (the spline's at x = start_m,
/// zero at x = end), matching forward integration. Velocity is V dh/dx of the spline, exactly.
struct SampledRoad {
  double start_m{0.0};                          ///< distance of the first sample
  double spacing_m{0.05};                       ///< grid spacing
  double speed_m_per_s{20.0};                   ///< V
  double wheelbase_m{2.7};                      ///< c + d
  std::vector<double> height_m;                 ///< samples, at least 2
  std::vector<double> second_derivative_per_m;  ///< spline moments h'' (1/m), by PrepareSpline
  bool operator==(const SampledRoad&) const = default;
};

/// A flat road (zero height and velocity): for free responses and tests.
struct FlatRoad {
  bool operator==(const FlatRoad&) const = default;
};

/// The cosines of a synthesised profile h(s) = sum_i amplitude_i cos(2 pi n_i s + phase_i), in
/// the order of summation (see MakeIso8608Road).
struct CosineSum {
  std::vector<double> frequency_cycle_per_m;  ///< n_i
  std::vector<double> amplitude_m;
  std::vector<double> phase_rad;
  bool operator==(const CosineSum&) const = default;
};

/// A synthesised road too long to keep whole in memory: the samples of a SampledRoad (at
/// x = start_m + k spacing_m, k < num_samples) are summed and splined in segments as the wheels
/// reach them (PreparedRoad keeps the segments under the wheels), so that memory does not grow
/// with the length. It gives the profile that MakeIso8608Road would give for the same spec, to
/// rounding (docs/model.md, "Roads in segments"), with the same out-of-range rule.
struct StreamedRoad {
  double start_m{0.0};
  double spacing_m{0.05};
  double speed_m_per_s{20.0};
  double wheelbase_m{2.7};
  std::size_t num_samples{0};
  std::shared_ptr<const CosineSum> cosines;  ///< shared by the road's copies, never changed
  bool operator==(const StreamedRoad& o) const {
    return start_m == o.start_m && spacing_m == o.spacing_m && speed_m_per_s == o.speed_m_per_s &&
           wheelbase_m == o.wheelbase_m && num_samples == o.num_samples &&
           (cosines == o.cosines || (cosines && o.cosines && *cosines == *o.cosines));
  }
};

using RoadProfile = std::variant<FlatRoad, SineRoad, BumpRoad, SampledRoad, StreamedRoad>;

namespace detail {
class RoadSegments;
}

/// Which wheels of a car with a left and a right side drive on a single-track profile: both
/// sides, or one side with the other on a flat road (a bump under the left wheels only).
enum class RoadSides { kBoth, kLeft, kRight };

/// Heights and velocities under both wheels at time t. Pure, noexcept, allocation-free and O(1).
/// A SampledRoad whose moments do not match its samples (PrepareSpline not called) is evaluated
/// as piecewise linear; one with no sample is flat, one with a single sample is constant.
/// A StreamedRoad is evaluated through segments kept per thread (the synthesis of a segment
/// costs about a millisecond, so evaluate it through a PreparedRoad where speed matters).
RoadInput EvaluateRoad(const RoadProfile& road, double t_s) noexcept;

/// A road profile made ready to be evaluated at many times: the constants of its formula (the
/// sine's rear phase as its sine and cosine, the bump's duration, rate and rear delay) are
/// computed once, and the alternative is chosen once. Evaluate(t) equals EvaluateRoad(road, t)
/// exactly. Refers to `road`, which must outlive it. The simulator's right-hand side uses it.
/// For a StreamedRoad it owns the segments under the wheels (a copy starts with none), so one
/// PreparedRoad must not be evaluated by two threads at once.
class PreparedRoad {
 public:
  explicit PreparedRoad(const RoadProfile& road);
  PreparedRoad(const PreparedRoad& other);
  PreparedRoad& operator=(const PreparedRoad&) = delete;
  ~PreparedRoad();
  RoadInput Evaluate(double t_s) const noexcept;

 private:
  enum class Kind { kFlat, kSine, kBump, kSampled, kStreamed };
  const RoadProfile* road_;
  Kind kind_{Kind::kFlat};
  std::unique_ptr<detail::RoadSegments> segments_;  ///< a StreamedRoad's
  // sine: the sine and cosine of the rear wheel's phase
  double phase_sin_{};
  double phase_cos_{};
  // bump: its duration L/V (s), angular rate 2 pi/duration (rad/s), the rear wheel's delay (s)
  double bump_duration_s_{};
  double bump_rate_rad_per_s_{};
  double bump_delay_s_{};
};

/// Height (m) and slope dh/dx (m/m) of a SampledRoad's spline at distance x_m, with the same
/// out-of-range rule as EvaluateRoad (end height held, zero slope).
struct ProfileSample {
  double height_m{};
  double slope_m_per_m{};
};
ProfileSample EvaluateProfile(const SampledRoad& road, double x_m) noexcept;

/// Times in (0, t_end), sorted and without duplicates, where the road input is not smooth: for
/// a BumpRoad the start and end of the bump at each wheel, t0, t0 + L/V, (t0 + wb/V) and
/// (t0 + wb/V) + L/V (computed in that order); for a SampledRoad the times at which each wheel
/// enters and leaves the sampled interval, start/V, end/V, (start + wb)/V, (end + wb)/V (the
/// same for a StreamedRoad). The simulator makes each one a step boundary. Flat and sine roads
/// have none.
std::vector<double> RoadBreakpoints(const RoadProfile& road, double t_end_s);

/// Throws ValidationError (validation_error.h) naming the field, with the type as its owner
/// ("SineRoad.amplitude_m"), its value and the allowed range for a sine road (amplitude finite,
/// frequency finite and >= 0, phase finite), a bump (height finite, length, speed > 0, start and
/// wheelbase finite, wheelbase >= 0) or a sampled road (>= 2 finite samples, spacing > 0, start
/// finite, speed finite and >= 0, wheelbase finite and >= 0, moments prepared), or a streamed
/// road (>= 2 samples, the same geometry, cosines present with three lists of one length, every
/// value finite).
void Validate(const RoadProfile& road);

/// ISO 8608 class centres Gd(n0), m^3, for classes 'A'..'H' (also 'a'..'h'): 16e-6 * 4^k
/// (n0 = 0.1 cycle/m, waviness 2, spatial frequency in cycle/m, not rad/m). Throws
/// std::invalid_argument naming the allowed set for any other letter.
double Iso8608ClassCentre_m3(char road_class);

/// Parameters of an ISO 8608 synthesis by a sum of cosines with seeded uniform phases.
struct Iso8608Spec {
  char road_class{'C'};
  double speed_m_per_s{20.0};
  double length_m{400.0};  ///< profile length to synthesise (>= V * duration + wheelbase)
  double wheelbase_m{2.7};
  std::uint64_t seed{1};
  double n_min_cycle_per_m{0.011};
  double n_max_cycle_per_m{2.83};
  int num_components{2000};
  double spacing_m{0.05};  ///< grid on which the sum is sampled before splining
  bool operator==(const Iso8608Spec&) const = default;
};

/// Throws ValidationError naming the field (owner "Iso8608Spec"), its value and the allowed
/// range unless:
/// road_class in A..H (either case); speed, length, spacing finite and > 0; wheelbase finite,
/// >= 0 and < length; 0 < n_min < n_max, both finite; n_max <= 1 / (2 spacing) (Nyquist);
/// 1 <= num_components <= 1e6; and, for a profile synthesised whole (at most
/// kMaxWholeRoadSamples samples), num_components x length / spacing <= 1e10 (the synthesis'
/// cost before the run starts, about 10 s). A longer profile is synthesised in segments
/// during the run, so its cost is part of the run's, and length / spacing <= 1e12.
void Validate(const Iso8608Spec& spec);

/// The number of samples of a spec's profile, at s = 0, spacing, ..., up to length_m.
std::size_t Iso8608SampleCount(const Iso8608Spec& spec) noexcept;

/// The longest profile synthesised whole (1 MB of heights and moments, 3.3 km at 5 cm); a
/// longer one is a StreamedRoad (MakeIso8608Profile).
inline constexpr std::size_t kMaxWholeRoadSamples = std::size_t{1} << 16;

/// The cosines of a spec's synthesis (frequencies, amplitudes, phases as MakeIso8608Road
/// describes them). Validates the spec first.
CosineSum MakeIso8608Cosines(const Iso8608Spec& spec);

/// Synthesises h(s) = sum_i sqrt(2 Gd(n_i) dn) cos(2 pi n_i s + phi_i), Gd(n) = Gd(n0)(n/n0)^-2,
/// with dn = (n_max - n_min) / num_components and n_i = n_min + (i + 1/2) dn (bin centres). The
/// phases phi_i, i = 0, 1, ..., are (g() >> 11) 2^-53 2 pi for successive draws g() of
/// std::mt19937_64 seeded with `seed`: the same on every platform. The sum is sampled at
/// s = 0, spacing, ..., up to length_m, and the road is placed with start_m = -wheelbase_m, so
/// that at t = 0 the rear wheel is on the first sample and both wheels stay on the synthesised
/// profile until t = (length_m - wheelbase_m) / V. Validates the spec first (see Validate).
SampledRoad MakeIso8608Road(const Iso8608Spec& spec);

/// The same profile as a StreamedRoad, whatever its length.
StreamedRoad MakeStreamedIso8608Road(const Iso8608Spec& spec);

/// The spec's road as the simulator takes it: whole (MakeIso8608Road) up to kMaxWholeRoadSamples
/// samples, streamed beyond.
RoadProfile MakeIso8608Profile(const Iso8608Spec& spec);

/// The three builders above for other cosines on the spec's grid and geometry (the second track
/// of two_track.h): the spec gives the samples' spacing, the length, the speed and the wheelbase.
SampledRoad MakeIso8608Road(const Iso8608Spec& spec, const CosineSum& cosines);
StreamedRoad MakeStreamedIso8608Road(const Iso8608Spec& spec, CosineSum cosines);
RoadProfile MakeIso8608Profile(const Iso8608Spec& spec, CosineSum cosines);

/// Reads a measured road from a CSV file of `distance_m,height_m` rows (comma separated, spaces
/// around fields allowed). Blank lines and lines starting with '#' are ignored; the first other
/// line is a header, and skipped, if its first field is not a number. At least 2 rows are
/// required, distances strictly increasing and finite, heights finite. start_m is the first
/// distance. If the distances are uniform (every interval within 1e-6 relative of their mean),
/// the samples are splined as they are, on their own spacing, and `spacing_m` is unused;
/// otherwise the rows are resampled by linear interpolation on first + k spacing_m, k = 0, 1, ...,
/// up to the last distance (a tail shorter than spacing_m is dropped), at most 1e7 points
/// (span / spacing_m <= 1e7), then splined.
/// Throws std::runtime_error "FILE:LINE: what is wrong, what is allowed" for bad content and
/// "FILE: cannot open" for an unreadable file; std::invalid_argument for a non-finite or
/// negative speed or wheelbase, or a non-positive spacing_m.
SampledRoad LoadMeasuredRoad(const std::filesystem::path& csv_path, double speed_m_per_s,
                             double wheelbase_m, double spacing_m = 0.05);

/// The same rules for CSV text already in memory (the fuzzer's entry point, and for callers
/// that do not read files); `source_name` stands for FILE in the messages.
SampledRoad ParseMeasuredRoad(std::string_view csv_text, std::string_view source_name,
                              double speed_m_per_s, double wheelbase_m, double spacing_m = 0.05);

/// The checks of the parameters that LoadMeasuredRoad and ParseMeasuredRoad make before reading
/// (ValidationError, owner "LoadMeasuredRoad"): for validating a road's settings without its file.
void ValidateMeasuredRoadParameters(double speed_m_per_s, double wheelbase_m, double spacing_m);

/// Computes the natural-spline moments (h'' = 0 at both ends) of `road.height_m` by the Thomas
/// algorithm; must be called after filling it. Throws std::invalid_argument for fewer than 2
/// samples, a non-finite or non-positive spacing, or a non-finite sample.
void PrepareSpline(SampledRoad& road);

}  // namespace suspsim
