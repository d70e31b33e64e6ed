/// @file fuzz_road.cc
/// libFuzzer driver for the measured-road CSV reader (ParseMeasuredTracks, the in-memory twin of
/// LoadMeasuredTracks, which reads one track as ParseMeasuredRoad does, or two): any bytes either
/// give a road or throw std::runtime_error (bad content) or std::invalid_argument. Each track
/// that loads is evaluated across and beyond its length, so that ASan and UBSan see the spline
/// lookups too. Anything else is a bug.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string_view>

#include "suspsim/road/road.h"
#include "suspsim/road/two_track.h"

namespace {

void Evaluate(const suspsim::SampledRoad& road) {
  const suspsim::RoadProfile profile = road;
  const double end_m =
      road.start_m + road.spacing_m * static_cast<double>(road.height_m.size() - 1);
  const double t_end_s = (end_m + road.wheelbase_m) / road.speed_m_per_s + 1.0;
  volatile double sink = 0.0;  // keeps the evaluations from being optimised away
  for (int k = -2; k <= 66; ++k) {
    const double t_s = t_end_s * static_cast<double>(k) / 64.0;
    const suspsim::RoadInput in = suspsim::EvaluateRoad(profile, t_s);
    sink = sink + in.z_front_m + in.z_rear_m + in.zdot_front_m_per_s + in.zdot_rear_m_per_s;
  }
  (void)suspsim::RoadBreakpoints(profile, t_end_s);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  suspsim::MeasuredTracks tracks;
  try {
    // The scenario defaults: 20 m/s, wheelbase 2.7 m, resampling at 0.05 m.
    tracks = suspsim::ParseMeasuredTracks(text, "fuzz-input.csv", 20.0, 2.7, 0.05);
  } catch (const std::runtime_error&) {
    return 0;
  } catch (const std::invalid_argument&) {
    return 0;
  }
  Evaluate(tracks.left);
  if (tracks.right) Evaluate(*tracks.right);
  return 0;
}
