// Speed of the vehicle models (docs/model.md, "Vehicle models"): a 15 s passive run of each on a
// sine road under the library's closed loop (Dormand-Prince, rtol 1e-9, 1 kHz log), the models
// behind VehiclePlant. Goals: the full car at most 3x the half car, the quarter car at most 0.5x.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <numbers>
#include <span>
#include <string_view>
#include <vector>

#include "suspsim/actuation/ideal_actuation.h"
#include "suspsim/simulation/closed_loop.h"
#include "suspsim/simulation/simulation_config.h"
#include "suspsim/vehicle/full_car.h"
#include "suspsim/vehicle/half_car_model.h"
#include "suspsim/vehicle/quarter_car.h"
#include "suspsim/vehicle/vehicle_model.h"

namespace {

using namespace suspsim;

constexpr double kW = 2.0 * std::numbers::pi * 1.5;  // rad/s
constexpr double kA = 0.02;                          // m

template <class Forces, class X>
struct Passive {
  using State = std::array<double, 0>;
  using Measurement = StateMeasurement<X>;
  State InitialState() const noexcept { return {}; }
  Forces Compute(const Measurement&, const State&, State&) const noexcept { return {}; }
  std::span<const std::string_view> SignalNames() const noexcept { return {}; }
  std::span<const std::string_view> StateNames() const noexcept { return {}; }
};

struct Count {
  long long n = 0;
  void Begin(const StreamInfo&) {}
  template <class S>
  void Consume(const S&) {
    ++n;
  }
};

template <class Model, class RoadFn>
void Run(benchmark::State& state, const Model& model, RoadFn road) {
  const VehiclePlant plant(model, road);
  SimulationConfig config;
  config.duration_s = 15.0;
  Validate(config);
  using Forces = typename Model::Forces;
  for (auto _ : state) {
    Count count;
    const auto status = SimulateClosedLoop(plant, Passive<Forces, typename Model::State>{},
                                           IdentityAllocation<Forces>{}, IdealActuation<Forces>{},
                                           config, typename Model::State{}, count);
    benchmark::DoNotOptimize(status);
    benchmark::DoNotOptimize(count.n);
  }
}

void BM_QuarterCarRun(benchmark::State& state) {
  Run(state, QuarterCar(QuarterCarParams{}), [](double t) {
    return QuarterCarRoad{kA * std::sin(kW * t), kA * kW * std::cos(kW * t)};
  });
}
void BM_HalfCarRun(benchmark::State& state) {
  Run(state, HalfCar(HalfCarParams{}, MomentArms::kConstant), [](double t) {
    return RoadInput{kA * std::sin(kW * t), -kA * std::sin(kW * t), kA * kW * std::cos(kW * t),
                     -kA * kW * std::cos(kW * t)};
  });
}
void BM_FullCarRun(benchmark::State& state) {
  Run(state, FullCar(FullCarParams{}, MomentArms::kConstant), [](double t) {
    const double z = kA * std::sin(kW * t), v = kA * kW * std::cos(kW * t);
    return FullCarRoad{{z, 0.5 * z, -z, -0.5 * z}, {v, 0.5 * v, -v, -0.5 * v}};
  });
}
BENCHMARK(BM_QuarterCarRun)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_HalfCarRun)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FullCarRun)->Unit(benchmark::kMillisecond);

}  // namespace

namespace {

// The same on a flat road, from rest (the steps are the 1 ms maximum step all the same): the cost
// of the model and the loop
// without the road's sin and cos (six stages per step evaluate the road).
void BM_QuarterCarFlat(benchmark::State& state) {
  Run(state, QuarterCar(QuarterCarParams{}), [](double) { return QuarterCarRoad{}; });
}
void BM_HalfCarFlat(benchmark::State& state) {
  Run(state, HalfCar(HalfCarParams{}, MomentArms::kConstant), [](double) { return RoadInput{}; });
}
void BM_FullCarFlat(benchmark::State& state) {
  Run(state, FullCar(FullCarParams{}, MomentArms::kConstant), [](double) { return FullCarRoad{}; });
}
BENCHMARK(BM_QuarterCarFlat)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_HalfCarFlat)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FullCarFlat)->Unit(benchmark::kMillisecond);

}  // namespace
