/// @file road_segments.cc
/// The sum of cosines and the natural spline of a synthesised road, over any range of samples,
/// and the segments of a StreamedRoad.

#include "suspsim/road/detail/road_segments.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "suspsim/base/units.h"

namespace suspsim::detail {

void AddCosineSum(const CosineSum& cosines, double spacing_m, std::size_t k_begin,
                  std::size_t k_end, double* out) {
  constexpr double kTwoPi = 2.0 * kPi;
  const double h = spacing_m;
  const std::size_t num_components = cosines.amplitude_m.size();
  // kLanes components are advanced together for instruction-level parallelism; their sum is
  // added in a fixed order, so the result does not depend on the compiler's vectorisation.
  // Re-anchoring every kCosineAnchorSamples keeps the rounding drift of the rotations at the
  // 1e-15 m level at a fraction of the cost of a cosine per sample.
  constexpr std::size_t kLanes = 8;  // the pairwise sum below is written for 8
  for (std::size_t i0 = 0; i0 < num_components; i0 += kLanes) {
    double n_i[kLanes] = {};
    double amplitude_m[kLanes] = {};  // zero for the padding lanes of the last block
    double phase[kLanes] = {};
    double cos_step[kLanes];
    double sin_step[kLanes];
    for (std::size_t j = 0; j < kLanes; ++j) {
      const std::size_t i = i0 + j;
      if (i < num_components) {
        n_i[j] = cosines.frequency_cycle_per_m[i];
        amplitude_m[j] = cosines.amplitude_m[i];
        phase[j] = cosines.phase_rad[i];
      }
      cos_step[j] = std::cos(kTwoPi * n_i[j] * h);
      sin_step[j] = std::sin(kTwoPi * n_i[j] * h);
    }
    for (std::size_t k0 = k_begin; k0 < k_end; k0 += kCosineAnchorSamples) {
      double c[kLanes];
      double s[kLanes];
      for (std::size_t j = 0; j < kLanes; ++j) {
        // Phase at sample k0, reduced to one cycle before scaling by 2 pi.
        const double cycles = n_i[j] * (static_cast<double>(k0) * h);
        const double angle = kTwoPi * (cycles - std::floor(cycles)) + phase[j];
        c[j] = amplitude_m[j] * std::cos(angle);
        s[j] = amplitude_m[j] * std::sin(angle);
      }
      const std::size_t k1 = std::min(k_end, k0 + kCosineAnchorSamples);
      for (std::size_t k = k0; k < k1; ++k) {
        // Pairwise sum (fixed order, short dependency chain).
        out[k - k_begin] += ((c[0] + c[1]) + (c[2] + c[3])) + ((c[4] + c[5]) + (c[6] + c[7]));
        for (std::size_t j = 0; j < kLanes; ++j) {
          const double c_next = c[j] * cos_step[j] - s[j] * sin_step[j];
          s[j] = s[j] * cos_step[j] + c[j] * sin_step[j];
          c[j] = c_next;
        }
      }
    }
  }
}

void NaturalSplineMoments(const double* y, std::size_t n, double spacing_m, double* m,
                          double* c_prime) {
  std::fill(m, m + n, 0.0);  // natural ends: M_0 = M_{n-1} = 0
  if (n <= 2) return;
  // Interior equations, i = 1..n-2:  M_{i-1} + 4 M_i + M_{i+1} = 6 (y_{i+1} - 2 y_i + y_{i-1}) /
  // h^2. Thomas algorithm: forward sweep storing the modified super-diagonal in `c_prime` and the
  // modified right-hand side in m, then back substitution. Diagonally dominant, so stable.
  const double scale = 6.0 / (spacing_m * spacing_m);
  double previous_c = 0.0;  // c'_{i-1}; zero for the first interior row
  double previous_d = 0.0;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double rhs = scale * (y[i + 1] - 2.0 * y[i] + y[i - 1]);
    const double denominator = 4.0 - previous_c;
    c_prime[i] = 1.0 / denominator;
    m[i] = (rhs - previous_d) / denominator;
    previous_c = c_prime[i];
    previous_d = m[i];
  }
  for (std::size_t i = n - 2; i >= 1; --i) {
    m[i] -= c_prime[i] * m[i + 1];  // m[n-1] = 0 closes the last row
  }
}

RoadSegments::RoadSegments(StreamedRoad road) : road_(std::move(road)) {
  constexpr std::size_t kCapacity = kSegmentIntervals + 1 + 2 * kSegmentMargin;
  for (Segment& s : slots_) {
    s.y.assign(kCapacity, 0.0);
    s.m.assign(kCapacity, 0.0);
  }
  scratch_.assign(kCapacity, 0.0);
}

void RoadSegments::Make(std::size_t index, Segment& s) noexcept {
  const std::size_t n = road_.num_samples;
  const std::size_t first_needed = index * kSegmentIntervals;
  const std::size_t first = first_needed > kSegmentMargin ? first_needed - kSegmentMargin : 0;
  const std::size_t end = std::min(n, first_needed + kSegmentIntervals + 1 + kSegmentMargin);
  const std::size_t count = end - first;
  std::fill(s.y.begin(), s.y.begin() + static_cast<std::ptrdiff_t>(count), 0.0);
  AddCosineSum(*road_.cosines, road_.spacing_m, first, end, s.y.data());
  // The spline is natural where the segment ends the profile, and at its margins, where the
  // end condition has faded by the samples the segment serves.
  NaturalSplineMoments(s.y.data(), count, road_.spacing_m, s.m.data(), scratch_.data());
  s.index = index;
  s.first = first;
  ++segments_made_;
}

const RoadSegments::Segment& RoadSegments::Get(std::size_t index) noexcept {
  ++clock_;
  for (Segment& s : slots_) {
    if (s.index == index) {
      s.last_use = clock_;
      return s;
    }
  }
  Segment& oldest = slots_[0].last_use <= slots_[1].last_use ? slots_[0] : slots_[1];
  Make(index, oldest);
  oldest.last_use = clock_;
  return oldest;
}

ProfileSample RoadSegments::At(double x_m) noexcept {
  const std::size_t n = road_.num_samples;
  const double h = road_.spacing_m;
  const double u = (x_m - road_.start_m) / h;
  // EvaluateProfile's rule outside [start, end) and for NaN: the end value, zero slope.
  if (!(u >= 0.0)) return {Get(0).y[0], 0.0};
  const double last_interval = static_cast<double>(n - 1);
  if (!(u < last_interval)) {
    const Segment& s = Get((n - 2) / kSegmentIntervals);
    return {s.y[n - 1 - s.first], 0.0};
  }
  std::size_t k = static_cast<std::size_t>(u);  // u in [0, n - 1), so k <= n - 2
  if (k > n - 2) k = n - 2;
  const double t = u - static_cast<double>(k);
  const Segment& s = Get(k / kSegmentIntervals);
  const std::size_t i = k - s.first;
  return CubicSplineAt(s.y[i], s.y[i + 1], s.m[i], s.m[i + 1], h, t);
}

}  // namespace suspsim::detail
