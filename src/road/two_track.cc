// The right track of an ISO 8608 road with a coherence to the left (two_track.h).
#include "suspsim/road/two_track.h"

#include <cmath>
#include <cstddef>
#include <random>
#include <string>

#include <fmt/format.h>

#include "suspsim/base/units.h"
#include "suspsim/base/validation_error.h"

namespace suspsim {

double TrackCoherenceAt(TrackCoherence coherence, double n_cycle_per_m,
                        double track_width_m) noexcept {
  switch (coherence) {
    case TrackCoherence::kIdentical: return 1.0;
    case TrackCoherence::kIndependent: return 0.0;
    case TrackCoherence::kIsotropic: break;
  }
  const double x = 2.0 * kPi * n_cycle_per_m * track_width_m;
  if (!(x > 0.0)) return 1.0;  // x K1(x) -> 1 as x -> 0
  if (x > 700.0) return 0.0;   // K1 underflows; x K1(x) < 1e-300 there
  return x * std::cyl_bessel_k(1.0, x);
}

CosineSum MakeRightTrackCosines(const Iso8608Spec& spec, const CosineSum& left,
                                TrackCoherence coherence, double track_width_m) {
  if (coherence == TrackCoherence::kIdentical) return left;
  if (!(std::isfinite(track_width_m) && track_width_m > 0.0)) {
    throw ValidationError({.key = "track_width_m",
                           .value = fmt::format("{}", track_width_m),
                           .problem = "is invalid; allowed: finite and > 0",
                           .form = ValidationError::Form::kClause,
                           .owner = "RoadTracks"});
  }
  const std::size_t n = left.frequency_cycle_per_m.size();
  // the left track took the first n draws of the spec's generator; the right's own phases are
  // the next n
  std::mt19937_64 gen(spec.seed);
  gen.discard(n);
  CosineSum right;
  right.frequency_cycle_per_m.reserve(2 * n);
  right.amplitude_m.reserve(2 * n);
  right.phase_rad.reserve(2 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const double psi = static_cast<double>(gen() >> 11) * 0x1.0p-53 * 2.0 * kPi;
    const double nu = left.frequency_cycle_per_m[i];
    const double gamma = TrackCoherenceAt(coherence, nu, track_width_m);
    const double own = std::sqrt(std::max(0.0, 1.0 - gamma * gamma));
    if (gamma > 0.0) {
      right.frequency_cycle_per_m.push_back(nu);
      right.amplitude_m.push_back(gamma * left.amplitude_m[i]);
      right.phase_rad.push_back(left.phase_rad[i]);
    }
    if (own > 0.0) {
      right.frequency_cycle_per_m.push_back(nu);
      right.amplitude_m.push_back(own * left.amplitude_m[i]);
      right.phase_rad.push_back(psi);
    }
  }
  return right;
}

}  // namespace suspsim
