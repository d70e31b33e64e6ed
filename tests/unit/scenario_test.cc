// BuildRoad (scenario.h): the road a scenario's plant drives on.

#include "suspsim/scenario/scenario.h"

#include <cstddef>
#include <variant>

#include <gtest/gtest.h>

namespace suspsim {
namespace {

/// The distance of a sampled road's last sample.
double EndOf(const SampledRoad& r) {
  return r.start_m + static_cast<double>(r.height_m.size() - 1) * r.spacing_m;
}

// An ISO 8608 profile shorter than the run is synthesised long enough for it (road.h: the
// profile starts at -wheelbase, where the rear wheel is at t = 0, and the front wheel is on it
// until t = (length_m - wheelbase) / V): BuildRoad asks for V T + c + d (true wheelbase) + 1 m.
TEST(BuildRoadTest, ShortIso8608ProfileIsExtendedToCoverTheRun) {
  Iso8608Spec spec;
  spec.speed_m_per_s = 20.0;  // 72 km/h
  spec.length_m = 100.0;
  spec.num_components = 50;
  HalfCarParams truth;
  truth.cg_to_front_axle_m = 1.2;
  truth.cg_to_rear_axle_m = 1.5;
  const double duration_s = 15.0;
  const RoadProfile road = BuildRoad(RoadConfig{spec}, truth, duration_s);
  const auto* sampled = std::get_if<SampledRoad>(&road);
  ASSERT_NE(sampled, nullptr);
  EXPECT_DOUBLE_EQ(sampled->wheelbase_m, 2.7);
  EXPECT_DOUBLE_EQ(sampled->speed_m_per_s, 20.0);
  EXPECT_DOUBLE_EQ(sampled->start_m, -2.7);
  const double front_at_end_m = 20.0 * duration_s;  // 300 m
  EXPECT_GE(EndOf(*sampled), front_at_end_m);
  EXPECT_LE(EndOf(*sampled), front_at_end_m + 1.0 + spec.spacing_m);  // no more than the margin
}

TEST(BuildRoadTest, LongEnoughIso8608ProfileKeepsItsLength) {
  Iso8608Spec spec;
  spec.speed_m_per_s = 10.0;
  spec.length_m = 500.0;
  spec.num_components = 50;
  const RoadProfile road = BuildRoad(RoadConfig{spec}, HalfCarParams{}, 5.0);  // needs 53.7 m
  const auto* sampled = std::get_if<SampledRoad>(&road);
  ASSERT_NE(sampled, nullptr);
  EXPECT_NEAR(EndOf(*sampled) - sampled->start_m, 500.0, spec.spacing_m);
}

TEST(BuildRoadTest, BumpGetsTheTrueWheelbase) {
  HalfCarParams truth;
  truth.cg_to_front_axle_m = 1.0;
  truth.cg_to_rear_axle_m = 1.75;
  const RoadProfile road = BuildRoad(RoadConfig{BumpRoad{}}, truth, 5.0);
  const auto* bump = std::get_if<BumpRoad>(&road);
  ASSERT_NE(bump, nullptr);
  EXPECT_DOUBLE_EQ(bump->wheelbase_m, 2.75);
}

}  // namespace
}  // namespace suspsim
