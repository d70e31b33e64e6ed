// Speed goals of the deployment chain (docs/deployment.md), measured with Google Benchmark:
//   one Kalman update (prediction and correction, 12 states, 6 channels) <= 300 ns;
//   a deployed 15 s paper run (1 kHz control, delay, lagged actuators, production sensors and
//   the Kalman filter) <= 2x the ideal run of the same controller.
#include <benchmark/benchmark.h>

#include "suspsim/estimation/kalman_filter.h"
#include "suspsim/io/builtin_scenarios.h"
#include "suspsim/scenario/scenario.h"
#include "suspsim/simulation/simulator.h"

namespace {

using namespace suspsim;

void BM_KalmanUpdate(benchmark::State& state) {
  VehicleSensorConfig sensors;
  sensors.wheel_accelerometers = state.range(0) != 0;
  const KalmanDesign design = DesignKalman(HalfCarParams{}, sensors, EstimatorConfig{}, 1e-3);
  KalmanFilter filter(design);
  filter.Start(HalfCarState{});
  VehicleReading y{0.1, -0.2, 0.003, -0.002, 1.0, -2.0};
  state.SetLabel(sensors.wheel_accelerometers ? "6 channels" : "4 channels");
  for (auto _ : state) {
    benchmark::DoNotOptimize(y);
    benchmark::DoNotOptimize(filter.Update(y));
    filter.Command(WheelForces{100.0, -50.0});
  }
}
BENCHMARK(BM_KalmanUpdate)->Arg(0)->Arg(1);

void BM_KalmanDesign(benchmark::State& state) {
  VehicleSensorConfig sensors;
  sensors.wheel_accelerometers = true;
  for (auto _ : state) {
    benchmark::DoNotOptimize(DesignKalman(HalfCarParams{}, sensors, EstimatorConfig{}, 1e-3));
  }
}
BENCHMARK(BM_KalmanDesign)->Unit(benchmark::kMicrosecond);

/// The paper run of one controller (range 0), ideal (range 1 = 0) or deployed (1).
void BM_PaperChain(benchmark::State& state) {
  Scenario s = BuiltinScenario("paper");
  s.controller.kind = static_cast<ControllerKind>(state.range(0));
  const bool deployed = state.range(1) != 0;
  if (deployed) s = DeployedVariant(s);
  const AnyController controller = MakeController(s.controller, s.nominal);
  const Plant plant = BuildPlant(s);
  state.SetLabel(std::string(ControllerName(s.controller.kind)) +
                 (deployed ? " deployed" : " ideal"));
  for (auto _ : state) {
    auto r = Simulate(plant, controller, s.simulation, s.initial_state);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_PaperChain)
    ->ArgsProduct({{static_cast<int>(ControllerKind::kBackstepping),
                    static_cast<int>(ControllerKind::kBacksteppingPpf),
                    static_cast<int>(ControllerKind::kAfppf),
                    static_cast<int>(ControllerKind::kAfppfFtc)},
                   {0, 1}})
    ->Unit(benchmark::kMillisecond);

}  // namespace
