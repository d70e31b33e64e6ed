/// @file road.cc
/// Road profiles: evaluation (pure, O(1), allocation-free), ISO 8608 synthesis, measured-road
/// loading and the natural cubic spline shared by both.

#include "suspsim/road/road.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>

#include <fmt/format.h>

#include "suspsim/base/units.h"
#include "suspsim/base/validation_error.h"
#include "suspsim/road/detail/road_segments.h"
#include "suspsim/vehicle/detail/fast_sincos.h"

namespace suspsim {
namespace {

constexpr double kTwoPi = 2.0 * kPi;
constexpr double kIsoN0_cycle_per_m = 0.1;
// A streamed profile keeps two segments in memory whatever its length; 1e10 samples (500 000 km
// at 5 cm) only keeps positions far inside double precision.
constexpr double kMaxSamples = 1e10;
constexpr int kMaxComponents = 1'000'000;
// components x samples of one ISO 8608 synthesis: 1e10 is about 10 s (the default spec: 1.6e7)
constexpr double kMaxSynthesisTerms = 1e10;

// ---- evaluation --------------------------------------------------------------------------

/// sin and cos of the rear phase, a constant of the road that every Runge-Kutta stage needs:
/// the last phase is remembered per thread (the same libm values, without the two calls).
detail::SinCosValue PhaseSinCos(double phase_rad) noexcept {
  thread_local double cached_phase_rad = std::numeric_limits<double>::quiet_NaN();
  thread_local detail::SinCosValue cached{};
  if (!(phase_rad == cached_phase_rad)) {
    cached = {std::sin(phase_rad), std::cos(phase_rad)};
    cached_phase_rad = phase_rad;
  }
  return cached;
}

/// The sine road given sin and cos of its rear phase.
[[gnu::always_inline]] inline RoadInput EvaluateSine(const SineRoad& road,
                                                     detail::SinCosValue phase,
                                                     double t_s) noexcept {
  // Reduce the phase to one period before the trigonometry, so that long runs keep full
  // accuracy; the reduced phase in cycles goes to the quadrant-reducing kernel (fast_sincos.h).
  const double cycles = road.frequency_Hz * t_s;
  const detail::SinCosValue front = detail::SinCosCycles(cycles - detail::RoundToInteger(cycles));
  const double s = front.sin;
  const double c = front.cos;
  const double sp = phase.sin;
  const double cp = phase.cos;
  const double a = road.amplitude_m;
  const double a_omega = a * kTwoPi * road.frequency_Hz;
  RoadInput out;
  out.z_front_m = a * s;
  out.zdot_front_m_per_s = a_omega * c;
  // sin(theta + phase) and its derivative by the angle-sum formulas.
  out.z_rear_m = a * (s * cp + c * sp);
  out.zdot_rear_m_per_s = a_omega * (c * cp - s * sp);
  return out;
}

/// The bump's constants: duration L/V (s), angular rate 2 pi/duration (rad/s), rear delay wb/V (s).
struct BumpTiming {
  double duration_s{};
  double omega_rad_per_s{};
  double delay_s{};
};
BumpTiming TimingOf(const BumpRoad& road) noexcept {
  const double duration_s = road.length_m / road.speed_m_per_s;
  return {duration_s, kTwoPi / duration_s, road.wheelbase_m / road.speed_m_per_s};
}

// Height and velocity of the cosine bump at time tau after the wheel reaches it.
void EvaluateBumpAt(const BumpRoad& road, const BumpTiming& timing, double tau_s, double* z_m,
                    double* zdot_m_per_s) {
  if (tau_s >= 0.0 && tau_s <= timing.duration_s) {
    const double angle = timing.omega_rad_per_s * tau_s;
    *z_m = 0.5 * road.height_m * (1.0 - std::cos(angle));
    *zdot_m_per_s = 0.5 * road.height_m * timing.omega_rad_per_s * std::sin(angle);
  } else {
    *z_m = 0.0;
    *zdot_m_per_s = 0.0;
  }
}

RoadInput EvaluateBump(const BumpRoad& road, const BumpTiming& timing, double t_s) noexcept {
  RoadInput out;
  const double tau_front_s = t_s - road.start_s;
  EvaluateBumpAt(road, timing, tau_front_s, &out.z_front_m, &out.zdot_front_m_per_s);
  EvaluateBumpAt(road, timing, tau_front_s - timing.delay_s, &out.z_rear_m, &out.zdot_rear_m_per_s);
  return out;
}

/// Both wheels on a profile: the front at x = V t, the rear a wheelbase behind; `profile(x)`
/// gives height and slope, the velocity is V dh/dx.
template <class Profile>
RoadInput EvaluateWheelsOnProfile(double speed_m_per_s, double wheelbase_m, double t_s,
                                  Profile&& profile) noexcept {
  const double x_front_m = speed_m_per_s * t_s;
  const ProfileSample front = profile(x_front_m);
  const ProfileSample rear = profile(x_front_m - wheelbase_m);
  RoadInput out;
  out.z_front_m = front.height_m;
  out.z_rear_m = rear.height_m;
  out.zdot_front_m_per_s = speed_m_per_s * front.slope_m_per_m;
  out.zdot_rear_m_per_s = speed_m_per_s * rear.slope_m_per_m;
  return out;
}

RoadInput EvaluateSampled(const SampledRoad& road, double t_s) noexcept {
  return EvaluateWheelsOnProfile(road.speed_m_per_s, road.wheelbase_m, t_s,
                                 [&](double x_m) { return EvaluateProfile(road, x_m); });
}

RoadInput EvaluateStreamed(detail::RoadSegments& segments, double t_s) noexcept {
  const StreamedRoad& road = segments.road();
  return EvaluateWheelsOnProfile(road.speed_m_per_s, road.wheelbase_m, t_s,
                                 [&](double x_m) { return segments.At(x_m); });
}

/// A streamed road evaluated without a PreparedRoad: through segments kept per thread for the
/// last road asked for (the cache's copy of the road keeps its cosines alive, so a road at the
/// same address is never mistaken for it).
RoadInput EvaluateStreamedCached(const StreamedRoad& road, double t_s) noexcept {
  thread_local std::unique_ptr<detail::RoadSegments> cache;
  if (road.num_samples < 2 || !road.cosines) return {};
  if (!cache || !(cache->road() == road)) cache = std::make_unique<detail::RoadSegments>(road);
  return EvaluateStreamed(*cache, t_s);
}

// ---- validation helpers -------------------------------------------------------------------

// The owner is the type (or the function) the field belongs to, which a scenario replaces by
// the road's table.
[[noreturn]] void ThrowField(std::string_view owner, std::string_view field, double value,
                             std::string_view allowed) {
  throw ValidationError({.key = std::string(field),
                         .value = fmt::format("{}", value),
                         .problem = fmt::format("is invalid; allowed: {}", allowed),
                         .form = ValidationError::Form::kClause,
                         .owner = std::string(owner)});
}

void RequireFinite(std::string_view owner, std::string_view field, double value) {
  if (!std::isfinite(value)) ThrowField(owner, field, value, "finite");
}
void RequirePositive(std::string_view owner, std::string_view field, double value) {
  if (!(std::isfinite(value) && value > 0.0)) ThrowField(owner, field, value, "finite and > 0");
}
void RequireNonNegative(std::string_view owner, std::string_view field, double value) {
  if (!(std::isfinite(value) && value >= 0.0)) {
    ThrowField(owner, field, value, "finite and >= 0");
  }
}

/// The grid and the wheels of a sampled or streamed road.
template <class Road>
void ValidateGrid(std::string_view owner, const Road& road) {
  RequireFinite(owner, "start_m", road.start_m);
  RequirePositive(owner, "spacing_m", road.spacing_m);
  RequireNonNegative(owner, "speed_m_per_s", road.speed_m_per_s);
  RequireNonNegative(owner, "wheelbase_m", road.wheelbase_m);
}

void ValidateSampled(const SampledRoad& road) {
  constexpr std::string_view kOwner = "SampledRoad";
  if (road.height_m.size() < 2) {
    throw ValidationError(
        {.key = "height_m",
         .problem = fmt::format("has {} samples; allowed: at least 2", road.height_m.size()),
         .form = ValidationError::Form::kClause,
         .owner = std::string(kOwner)});
  }
  ValidateGrid(kOwner, road);
  for (std::size_t k = 0; k < road.height_m.size(); ++k) {
    if (!std::isfinite(road.height_m[k])) {
      ThrowField(kOwner, fmt::format("height_m[{}]", k), road.height_m[k], "finite");
    }
  }
  if (road.second_derivative_per_m.size() != road.height_m.size()) {
    throw ValidationError(
        {.key = "second_derivative_per_m",
         .problem = fmt::format("has {} entries for {} samples; call PrepareSpline",
                                road.second_derivative_per_m.size(), road.height_m.size()),
         .form = ValidationError::Form::kClause,
         .owner = std::string(kOwner)});
  }
}

void ValidateStreamed(const StreamedRoad& road) {
  constexpr std::string_view kOwner = "StreamedRoad";
  if (road.num_samples < 2) {
    throw ValidationError({.key = "num_samples",
                           .problem = fmt::format("is {}; allowed: at least 2", road.num_samples),
                           .form = ValidationError::Form::kClause,
                           .owner = std::string(kOwner)});
  }
  ValidateGrid(kOwner, road);
  const CosineSum* c = road.cosines.get();
  if (c == nullptr || c->amplitude_m.size() != c->frequency_cycle_per_m.size() ||
      c->phase_rad.size() != c->amplitude_m.size()) {
    throw ValidationError({.key = "cosines",
                           .problem = "are missing or their lists differ in length",
                           .form = ValidationError::Form::kClause,
                           .owner = std::string(kOwner)});
  }
  for (std::size_t i = 0; i < c->amplitude_m.size(); ++i) {
    RequireFinite(kOwner, fmt::format("cosines.amplitude_m[{}]", i), c->amplitude_m[i]);
    RequireFinite(kOwner, fmt::format("cosines.frequency_cycle_per_m[{}]", i),
                  c->frequency_cycle_per_m[i]);
    RequireFinite(kOwner, fmt::format("cosines.phase_rad[{}]", i), c->phase_rad[i]);
  }
}

void AddIfInside(double t_s, double t_end_s, std::vector<double>* times) {
  if (std::isfinite(t_s) && t_s > 0.0 && t_s < t_end_s) times->push_back(t_s);
}

}  // namespace

// ---- public API ---------------------------------------------------------------------------

ProfileSample EvaluateProfile(const SampledRoad& road, double x_m) noexcept {
  const std::size_t n = road.height_m.size();
  if (n == 0) return {};
  const double* y = road.height_m.data();
  if (n == 1) return {y[0], 0.0};
  const double h = road.spacing_m;
  const double u = (x_m - road.start_m) / h;
  // Outside [start, end) (and for NaN) hold the end value with zero slope. Right-continuous
  // in x, like the time-forward integration that uses it: the slope at x = start is the
  // spline's, at x = end it is zero.
  if (!(u >= 0.0)) return {y[0], 0.0};
  const double last_interval = static_cast<double>(n - 1);
  if (!(u < last_interval)) return {y[n - 1], 0.0};

  std::size_t k = static_cast<std::size_t>(u);  // u in [0, n - 1), so k <= n - 2
  if (k > n - 2) k = n - 2;
  const double t = u - static_cast<double>(k);  // in [0, 1]
  const double y0 = y[k];
  const double y1 = y[k + 1];
  if (road.second_derivative_per_m.size() == n) {
    const double* m = road.second_derivative_per_m.data();
    return detail::CubicSplineAt(y0, y1, m[k], m[k + 1], h, t);
  }
  return {(1.0 - t) * y0 + t * y1, (y1 - y0) / h};
}

RoadInput EvaluateRoad(const RoadProfile& road, double t_s) noexcept {
  // get_if rather than std::visit: no bad_variant_access path in a noexcept function.
  if (const auto* sine = std::get_if<SineRoad>(&road)) {
    return EvaluateSine(*sine, PhaseSinCos(sine->rear_phase_rad), t_s);
  }
  if (const auto* bump = std::get_if<BumpRoad>(&road)) {
    return EvaluateBump(*bump, TimingOf(*bump), t_s);
  }
  if (const auto* sampled = std::get_if<SampledRoad>(&road)) {
    return EvaluateSampled(*sampled, t_s);
  }
  if (const auto* streamed = std::get_if<StreamedRoad>(&road)) {
    return EvaluateStreamedCached(*streamed, t_s);
  }
  return {};  // FlatRoad
}

PreparedRoad::PreparedRoad(const RoadProfile& road) : road_(&road) {
  if (const auto* sine = std::get_if<SineRoad>(&road)) {
    kind_ = Kind::kSine;
    const detail::SinCosValue phase = PhaseSinCos(sine->rear_phase_rad);
    phase_sin_ = phase.sin;
    phase_cos_ = phase.cos;
  } else if (const auto* bump = std::get_if<BumpRoad>(&road)) {
    kind_ = Kind::kBump;
    const BumpTiming timing = TimingOf(*bump);
    bump_duration_s_ = timing.duration_s;
    bump_rate_rad_per_s_ = timing.omega_rad_per_s;
    bump_delay_s_ = timing.delay_s;
  } else if (std::holds_alternative<SampledRoad>(road)) {
    kind_ = Kind::kSampled;
  } else if (const auto* streamed = std::get_if<StreamedRoad>(&road)) {
    if (streamed->num_samples >= 2 && streamed->cosines) {
      kind_ = Kind::kStreamed;
      segments_ = std::make_unique<detail::RoadSegments>(*streamed);
    }
  }
}

PreparedRoad::PreparedRoad(const PreparedRoad& other) : PreparedRoad(*other.road_) {}

PreparedRoad::~PreparedRoad() = default;

RoadInput PreparedRoad::Evaluate(double t_s) const noexcept {
  switch (kind_) {
    case Kind::kSine:
      return EvaluateSine(*std::get_if<SineRoad>(road_), {phase_sin_, phase_cos_}, t_s);
    case Kind::kBump:
      return EvaluateBump(*std::get_if<BumpRoad>(road_),
                          {bump_duration_s_, bump_rate_rad_per_s_, bump_delay_s_}, t_s);
    case Kind::kSampled: return EvaluateSampled(*std::get_if<SampledRoad>(road_), t_s);
    case Kind::kStreamed: return EvaluateStreamed(*segments_, t_s);
    case Kind::kFlat: break;
  }
  return {};
}

std::vector<double> RoadBreakpoints(const RoadProfile& road, double t_end_s) {
  std::vector<double> times;
  if (const auto* bump = std::get_if<BumpRoad>(&road)) {
    const double duration_s = bump->length_m / bump->speed_m_per_s;
    const double rear_start_s = bump->start_s + bump->wheelbase_m / bump->speed_m_per_s;
    AddIfInside(bump->start_s, t_end_s, &times);
    AddIfInside(bump->start_s + duration_s, t_end_s, &times);
    AddIfInside(rear_start_s, t_end_s, &times);
    AddIfInside(rear_start_s + duration_s, t_end_s, &times);
  } else if (std::holds_alternative<SampledRoad>(road) ||
             std::holds_alternative<StreamedRoad>(road)) {
    const auto* sampled = std::get_if<SampledRoad>(&road);
    const auto* streamed = std::get_if<StreamedRoad>(&road);
    const double v = sampled ? sampled->speed_m_per_s : streamed->speed_m_per_s;
    const std::size_t n = sampled ? sampled->height_m.size() : streamed->num_samples;
    const double spacing_m = sampled ? sampled->spacing_m : streamed->spacing_m;
    if (n >= 2 && v > 0.0) {
      const double start_m = sampled ? sampled->start_m : streamed->start_m;
      const double end_m = start_m + static_cast<double>(n - 1) * spacing_m;
      AddIfInside(start_m / v, t_end_s, &times);
      AddIfInside(end_m / v, t_end_s, &times);
      const double wheelbase_m = sampled ? sampled->wheelbase_m : streamed->wheelbase_m;
      AddIfInside((start_m + wheelbase_m) / v, t_end_s, &times);
      AddIfInside((end_m + wheelbase_m) / v, t_end_s, &times);
    }
  }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  return times;
}

void Validate(const RoadProfile& road) {
  if (const auto* sine = std::get_if<SineRoad>(&road)) {
    RequireFinite("SineRoad", "amplitude_m", sine->amplitude_m);
    RequireNonNegative("SineRoad", "frequency_Hz", sine->frequency_Hz);
    RequireFinite("SineRoad", "rear_phase_rad", sine->rear_phase_rad);
  } else if (const auto* bump = std::get_if<BumpRoad>(&road)) {
    RequireFinite("BumpRoad", "height_m", bump->height_m);
    RequirePositive("BumpRoad", "length_m", bump->length_m);
    RequirePositive("BumpRoad", "speed_m_per_s", bump->speed_m_per_s);
    RequireFinite("BumpRoad", "start_s", bump->start_s);
    RequireNonNegative("BumpRoad", "wheelbase_m", bump->wheelbase_m);
  } else if (const auto* sampled = std::get_if<SampledRoad>(&road)) {
    ValidateSampled(*sampled);
  } else if (const auto* streamed = std::get_if<StreamedRoad>(&road)) {
    ValidateStreamed(*streamed);
  }
}

namespace {

constexpr std::string_view kIso8608ClassesAllowed = "one of A, B, C, D, E, F, G, H (either case)";

/// 'A' to 'H' for a class in either case, 0 for anything else.
char UpperIso8608Class(char road_class) {
  const char upper = (road_class >= 'a' && road_class <= 'h')
                         ? static_cast<char>(road_class - 'a' + 'A')
                         : road_class;
  return (upper >= 'A' && upper <= 'H') ? upper : '\0';
}

std::string Iso8608ClassText(char road_class) {
  const bool printable = road_class >= 0x20 && road_class < 0x7f;
  return printable ? fmt::format("'{}'", road_class)
                   : fmt::format("code {}", static_cast<int>(road_class));
}

}  // namespace

double Iso8608ClassCentre_m3(char road_class) {
  static constexpr double kCentres_m3[] = {16e-6,   64e-6,    256e-6,   1024e-6,
                                           4096e-6, 16384e-6, 65536e-6, 262144e-6};
  const char upper = UpperIso8608Class(road_class);
  if (upper == '\0') {
    throw std::invalid_argument(fmt::format("ISO 8608 road class {} is invalid; allowed: {}",
                                            Iso8608ClassText(road_class), kIso8608ClassesAllowed));
  }
  return kCentres_m3[upper - 'A'];
}

void Validate(const Iso8608Spec& spec) {
  constexpr std::string_view kOwner = "Iso8608Spec";
  if (UpperIso8608Class(spec.road_class) == '\0') {
    throw ValidationError(
        {.key = "class",
         .value = Iso8608ClassText(spec.road_class),
         .problem = fmt::format("is invalid; allowed: {}", kIso8608ClassesAllowed),
         .form = ValidationError::Form::kClause,
         .owner = std::string(kOwner)});
  }
  RequirePositive(kOwner, "speed_m_per_s", spec.speed_m_per_s);
  RequirePositive(kOwner, "length_m", spec.length_m);
  RequirePositive(kOwner, "spacing_m", spec.spacing_m);
  RequireNonNegative(kOwner, "wheelbase_m", spec.wheelbase_m);
  if (!(spec.wheelbase_m < spec.length_m)) {
    ThrowField(kOwner, "wheelbase_m", spec.wheelbase_m,
               fmt::format("less than length_m = {}", spec.length_m));
  }
  RequirePositive(kOwner, "n_min_cycle_per_m", spec.n_min_cycle_per_m);
  RequirePositive(kOwner, "n_max_cycle_per_m", spec.n_max_cycle_per_m);
  if (!(spec.n_max_cycle_per_m > spec.n_min_cycle_per_m)) {
    ThrowField(kOwner, "n_max_cycle_per_m", spec.n_max_cycle_per_m,
               fmt::format("greater than n_min_cycle_per_m = {}", spec.n_min_cycle_per_m));
  }
  const double nyquist_cycle_per_m = 0.5 / spec.spacing_m;
  if (!(spec.n_max_cycle_per_m <= nyquist_cycle_per_m)) {
    ThrowField(kOwner, "n_max_cycle_per_m", spec.n_max_cycle_per_m,
               fmt::format("<= 1 / (2 spacing_m) = {} (Nyquist)", nyquist_cycle_per_m));
  }
  if (spec.num_components < 1 || spec.num_components > kMaxComponents) {
    throw ValidationError({.key = "num_components",
                           .value = fmt::format("{}", spec.num_components),
                           .problem = fmt::format("is invalid; allowed: 1 to {}", kMaxComponents),
                           .form = ValidationError::Form::kClause,
                           .owner = std::string(kOwner)});
  }
  if (!(spec.length_m / spec.spacing_m <= kMaxSamples)) {
    ThrowField(
        kOwner, "spacing_m", spec.spacing_m,
        fmt::format(">= length_m / 1e10 = {} (at most 1e10 samples)", spec.length_m / kMaxSamples));
  }
  // A profile synthesised whole costs one phasor rotation per component and sample (about
  // 1 ns) before the run starts: cap the product, so that a valid spec cannot ask for hours of
  // work up front. A streamed profile is synthesised as the run advances, at a cost in
  // proportion to the run's.
  if (Iso8608SampleCount(spec) > kMaxWholeRoadSamples) return;
  const double terms = static_cast<double>(spec.num_components) * spec.length_m / spec.spacing_m;
  if (!(terms <= kMaxSynthesisTerms)) {
    throw ValidationError(
        {.key = "num_components",
         .value = fmt::format("{}", spec.num_components),
         .problem = fmt::format("is invalid for length_m / spacing_m = {:.6g} samples: {:.3g} "
                                "component-samples; allowed: at most {:.0e} (fewer components, a "
                                "shorter road or a coarser spacing)",
                                spec.length_m / spec.spacing_m, terms, kMaxSynthesisTerms),
         .form = ValidationError::Form::kClause,
         .owner = std::string(kOwner)});
  }
}

std::size_t Iso8608SampleCount(const Iso8608Spec& spec) noexcept {
  // Samples at s = k h for k = 0..n-1, up to length_m (with a relative tolerance, so that
  // 400 / 0.05 gives 8001 samples whatever the rounding of the division).
  if (!(spec.length_m > 0.0 && spec.spacing_m > 0.0)) return 1;
  return static_cast<std::size_t>(std::floor(spec.length_m / spec.spacing_m * (1.0 + 1e-12))) + 1;
}

CosineSum MakeIso8608Cosines(const Iso8608Spec& spec) {
  Validate(spec);
  const double gd_n0_m3 = Iso8608ClassCentre_m3(spec.road_class);
  const auto num_components = static_cast<std::size_t>(spec.num_components);
  const double dn =
      (spec.n_max_cycle_per_m - spec.n_min_cycle_per_m) / static_cast<double>(num_components);
  CosineSum cosines;
  cosines.frequency_cycle_per_m.resize(num_components);
  cosines.amplitude_m.resize(num_components);
  cosines.phase_rad.resize(num_components);
  // Every phase is drawn first, in component order, so that the stream does not depend on how
  // the sum is evaluated.
  std::mt19937_64 gen(spec.seed);
  for (double& phase : cosines.phase_rad) {
    phase = static_cast<double>(gen() >> 11) * 0x1.0p-53 * kTwoPi;
  }
  for (std::size_t i = 0; i < num_components; ++i) {
    const double n_i = spec.n_min_cycle_per_m + (static_cast<double>(i) + 0.5) * dn;
    const double ratio = n_i / kIsoN0_cycle_per_m;
    cosines.frequency_cycle_per_m[i] = n_i;
    cosines.amplitude_m[i] = std::sqrt(2.0 * gd_n0_m3 / (ratio * ratio) * dn);
  }
  return cosines;
}

SampledRoad MakeIso8608Road(const Iso8608Spec& spec, const CosineSum& cosines) {
  Validate(spec);
  const std::size_t num_samples = Iso8608SampleCount(spec);
  SampledRoad road;
  road.start_m = -spec.wheelbase_m;
  road.spacing_m = spec.spacing_m;
  road.speed_m_per_s = spec.speed_m_per_s;
  road.wheelbase_m = spec.wheelbase_m;
  road.height_m.assign(num_samples, 0.0);
  detail::AddCosineSum(cosines, spec.spacing_m, 0, num_samples, road.height_m.data());
  PrepareSpline(road);
  return road;
}

SampledRoad MakeIso8608Road(const Iso8608Spec& spec) {
  return MakeIso8608Road(spec, MakeIso8608Cosines(spec));
}

StreamedRoad MakeStreamedIso8608Road(const Iso8608Spec& spec, CosineSum cosines) {
  Validate(spec);
  StreamedRoad road;
  road.cosines = std::make_shared<const CosineSum>(std::move(cosines));
  road.start_m = -spec.wheelbase_m;
  road.spacing_m = spec.spacing_m;
  road.speed_m_per_s = spec.speed_m_per_s;
  road.wheelbase_m = spec.wheelbase_m;
  road.num_samples = Iso8608SampleCount(spec);
  return road;
}

StreamedRoad MakeStreamedIso8608Road(const Iso8608Spec& spec) {
  return MakeStreamedIso8608Road(spec, MakeIso8608Cosines(spec));
}

RoadProfile MakeIso8608Profile(const Iso8608Spec& spec, CosineSum cosines) {
  // both builders validate the spec first
  if (Iso8608SampleCount(spec) <= kMaxWholeRoadSamples) return MakeIso8608Road(spec, cosines);
  return MakeStreamedIso8608Road(spec, std::move(cosines));
}

RoadProfile MakeIso8608Profile(const Iso8608Spec& spec) {
  return MakeIso8608Profile(spec, MakeIso8608Cosines(spec));
}

void PrepareSpline(SampledRoad& road) {
  const std::size_t n = road.height_m.size();
  if (n < 2) {
    throw std::invalid_argument(
        fmt::format("PrepareSpline: SampledRoad.height_m has {} samples; allowed: at least 2", n));
  }
  if (!(std::isfinite(road.spacing_m) && road.spacing_m > 0.0)) {
    ThrowField("SampledRoad", "spacing_m", road.spacing_m, "finite and > 0");
  }
  const std::vector<double>& y = road.height_m;
  for (std::size_t k = 0; k < n; ++k) {
    if (!std::isfinite(y[k])) {
      ThrowField("SampledRoad", fmt::format("height_m[{}]", k), y[k], "finite");
    }
  }
  road.second_derivative_per_m.assign(n, 0.0);
  std::vector<double> c_prime(n, 0.0);
  detail::NaturalSplineMoments(y.data(), n, road.spacing_m, road.second_derivative_per_m.data(),
                               c_prime.data());
}

}  // namespace suspsim
