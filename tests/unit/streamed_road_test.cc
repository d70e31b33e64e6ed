// The streamed form of a synthesised road (road.h, StreamedRoad; detail/road_segments.h): the
// same profile as the whole one, in two segments of memory whatever its length.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <random>
#include <variant>
#include <vector>

#include "suspsim/base/validation_error.h"
#include "suspsim/road/detail/road_segments.h"
#include "suspsim/road/road.h"

namespace suspsim {
namespace {

using detail::RoadSegments;

// 1500 m at 5 cm: 30 001 samples, 8 segments (the last one short), few components for speed.
Iso8608Spec SevenAndAHalfSegments() {
  Iso8608Spec spec;
  spec.length_m = 1500.0;
  spec.num_components = 300;
  spec.seed = 4242;
  return spec;
}

void ExpectSameInput(const RoadInput& a, const RoadInput& b, double t_s) {
  EXPECT_EQ(a.z_front_m, b.z_front_m) << t_s;
  EXPECT_EQ(a.z_rear_m, b.z_rear_m) << t_s;
  EXPECT_EQ(a.zdot_front_m_per_s, b.zdot_front_m_per_s) << t_s;
  EXPECT_EQ(a.zdot_rear_m_per_s, b.zdot_rear_m_per_s) << t_s;
}

// Every sample of a segment is the whole profile's sum of cosines bit for bit (the same
// anchors, the same rotations), and a natural spline's end condition fades by 2 - sqrt(3) per
// sample, so 256 samples of margin leave the moments the whole spline's: the two forms agree
// exactly, at sample points, between them, across segment boundaries and beyond both ends.
TEST(StreamedRoadTest, EqualsTheWholeProfileBitForBit) {
  const Iso8608Spec spec = SevenAndAHalfSegments();
  const RoadProfile whole{MakeIso8608Road(spec)};
  const RoadProfile streamed{MakeStreamedIso8608Road(spec)};
  ASSERT_EQ(std::get<StreamedRoad>(streamed).num_samples, 30001u);
  const PreparedRoad whole_eval(whole);
  const PreparedRoad streamed_eval(streamed);
  const double v = spec.speed_m_per_s;
  std::vector<double> times;
  for (double t = -0.5; t < 76.0; t += 3.1e-4) times.push_back(t);  // forward, as a run goes
  // the segment boundaries (sample 4096 k) under the front and under the rear wheel
  for (std::size_t k = 0; k <= 8; ++k) {
    const double x_m = -spec.wheelbase_m + static_cast<double>(k * 4096) * spec.spacing_m;
    times.push_back(x_m / v);
    times.push_back((x_m + spec.wheelbase_m) / v);
  }
  for (const double t : times)
    ExpectSameInput(streamed_eval.Evaluate(t), whole_eval.Evaluate(t), t);

  // random access (every evaluation may need another segment) and the free function
  std::mt19937_64 gen(3);
  std::shuffle(times.begin(), times.end(), gen);
  times.resize(300);
  const PreparedRoad fresh(streamed);
  for (const double t : times) {
    ExpectSameInput(fresh.Evaluate(t), whole_eval.Evaluate(t), t);
    ExpectSameInput(EvaluateRoad(streamed, t), EvaluateRoad(whole, t), t);
  }
}

// Driving forward, each segment is synthesised once, although the rear wheel is 2.7 m behind
// the front one and on the previous segment for 54 samples of each.
TEST(StreamedRoadTest, DrivingForwardMakesEachSegmentOnce) {
  const StreamedRoad road = MakeStreamedIso8608Road(SevenAndAHalfSegments());
  RoadSegments segments(road);
  for (double x_m = -2.7; x_m < 1500.0; x_m += 0.013) {
    segments.At(x_m);
    segments.At(x_m - road.wheelbase_m);
  }
  const std::size_t intervals = road.num_samples - 1;
  const std::size_t expected =
      (intervals + RoadSegments::kSegmentIntervals - 1) / RoadSegments::kSegmentIntervals;
  EXPECT_EQ(expected, 8u);
  EXPECT_EQ(segments.segments_made(), expected);
}

// Up to kMaxWholeRoadSamples samples the profile is kept whole, beyond it streamed; the
// breakpoints (the wheels entering and leaving the profile) are the same for both forms.
TEST(StreamedRoadTest, ProfileIsStreamedBeyondTheWholeRoadLimit) {
  Iso8608Spec spec;
  spec.num_components = 20;
  spec.length_m = static_cast<double>(kMaxWholeRoadSamples - 1) * spec.spacing_m;
  ASSERT_EQ(Iso8608SampleCount(spec), kMaxWholeRoadSamples);
  EXPECT_TRUE(std::holds_alternative<SampledRoad>(MakeIso8608Profile(spec)));
  spec.length_m += spec.spacing_m;
  ASSERT_EQ(Iso8608SampleCount(spec), kMaxWholeRoadSamples + 1);
  const RoadProfile streamed = MakeIso8608Profile(spec);
  ASSERT_TRUE(std::holds_alternative<StreamedRoad>(streamed));
  const double t_end_s = 1e4;
  EXPECT_EQ(RoadBreakpoints(streamed, t_end_s),
            RoadBreakpoints(RoadProfile{MakeIso8608Road(spec)}, t_end_s));
  EXPECT_EQ(RoadBreakpoints(streamed, t_end_s).size(), 2u);  // the wheels leaving the profile
  EXPECT_NO_THROW(Validate(streamed));
}

// The synthesis-cost cap guards the work done before a run starts: a streamed profile does its
// work as the run advances, so only the whole one is capped.
TEST(StreamedRoadTest, SynthesisCostCapAppliesToWholeProfilesOnly) {
  Iso8608Spec spec;
  spec.num_components = 1'000'000;
  spec.length_m = 2000.0;  // 40 001 samples: whole, 4e10 component-samples
  EXPECT_THROW(Validate(spec), ValidationError);
  spec.length_m = 72'000.0;  // one hour at 72 km/h: 1.44 million samples, streamed
  EXPECT_NO_THROW(Validate(spec));
}

TEST(StreamedRoadTest, ValidateRejectsAStreamedRoadWithoutCosines) {
  StreamedRoad road = MakeStreamedIso8608Road(SevenAndAHalfSegments());
  road.cosines = nullptr;
  EXPECT_THROW(Validate(RoadProfile{road}), ValidationError);
  // and evaluates it as flat rather than touching the missing cosines
  const RoadInput flat = EvaluateRoad(RoadProfile{road}, 1.0);
  EXPECT_EQ(flat.z_front_m, 0.0);
  road = MakeStreamedIso8608Road(SevenAndAHalfSegments());
  road.num_samples = 1;
  EXPECT_THROW(Validate(RoadProfile{road}), ValidationError);
}

}  // namespace
}  // namespace suspsim
