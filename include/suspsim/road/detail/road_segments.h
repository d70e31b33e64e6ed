#pragma once
/// @file road_segments.h
/// The pieces of a synthesised road that both its whole and its streamed form use: the sum of
/// cosines over a range of samples, the natural spline's moments over a range, and the cache of
/// segments under the wheels of a StreamedRoad.

#include <array>
#include <cstddef>
#include <vector>

#include "suspsim/road/road.h"

namespace suspsim::detail {

/// Every cosine is advanced along the grid by rotating its phasor and re-anchored with std::cos
/// and std::sin at every multiple of this many samples.
inline constexpr std::size_t kCosineAnchorSamples = 256;

/// The natural cubic spline between samples y0 and y1 with moments m0 and m1, at the fraction t
/// of an interval of length h: height and slope.
///   S(x) = s y0 + t y1 + h^2/6 [(s^3 - s) m0 + (t^3 - t) m1],  s = 1 - t
///   S'(x) = (y1 - y0)/h + h/6 [(3 t^2 - 1) m1 - (3 s^2 - 1) m0]
[[gnu::always_inline]] inline ProfileSample CubicSplineAt(double y0, double y1, double m0,
                                                          double m1, double h, double t) noexcept {
  const double s = 1.0 - t;
  double height_m = s * y0 + t * y1;
  double slope = (y1 - y0) / h;
  height_m += h * h / 6.0 * ((s * s * s - s) * m0 + (t * t * t - t) * m1);
  slope += h / 6.0 * ((3.0 * t * t - 1.0) * m1 - (3.0 * s * s - 1.0) * m0);
  return {height_m, slope};
}

/// Adds sum_i a_i cos(2 pi n_i k h + phi_i) to out[k - k_begin] for k_begin <= k < k_end.
/// k_begin must be a multiple of kCosineAnchorSamples: then every sample is computed by the same
/// operations, in the same order, whatever the range, so a segment equals the whole profile's
/// samples bit for bit.
void AddCosineSum(const CosineSum& cosines, double spacing_m, std::size_t k_begin,
                  std::size_t k_end, double* out);

/// The moments h'' of the natural cubic spline (h'' = 0 at both ends) through y[0..n) on a grid
/// of `spacing_m`, by the Thomas algorithm; `c_prime` is scratch of n entries. n >= 2.
void NaturalSplineMoments(const double* y, std::size_t n, double spacing_m, double* m,
                          double* c_prime);

/// The segments of a StreamedRoad under its wheels. Segment j holds the samples jC..(j+1)C,
/// C = kSegmentIntervals, with their moments from a natural spline over kSegmentMargin more
/// samples on each side: a natural spline's end condition fades by a factor 2 - sqrt(3) per
/// sample, so after 256 samples the moments are the whole profile's to rounding. Two segments
/// are kept (the front and the rear wheel may be on different ones), the least recently used
/// replaced.
class RoadSegments {
 public:
  static constexpr std::size_t kSegmentIntervals = 16 * kCosineAnchorSamples;  // 205 m at 5 cm
  static constexpr std::size_t kSegmentMargin = kCosineAnchorSamples;

  explicit RoadSegments(StreamedRoad road);
  const StreamedRoad& road() const noexcept { return road_; }

  /// Height and slope at distance x_m, with EvaluateProfile's rules.
  ProfileSample At(double x_m) noexcept;

  /// Segments synthesised so far (for tests and benchmarks).
  std::size_t segments_made() const noexcept { return segments_made_; }

 private:
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  struct Segment {
    std::size_t index{kNone};
    std::size_t first{0};  ///< the sample index of y[0]
    std::vector<double> y;
    std::vector<double> m;
    unsigned long last_use{0};
  };
  const Segment& Get(std::size_t index) noexcept;
  void Make(std::size_t index, Segment& s) noexcept;

  StreamedRoad road_;  ///< a copy: keeps the cosines alive
  std::array<Segment, 2> slots_;
  std::vector<double> scratch_;
  unsigned long clock_{0};
  std::size_t segments_made_{0};
};

}  // namespace suspsim::detail
