// Speed goals of the simulator and the controllers, measured with Google Benchmark:
//   one plant right-hand side <= 50 ns; one control step <= 100 ns per controller;
//   a 15 s passive paper run <= 5 ms (Dormand-Prince rtol 1e-9, 1 ms max step), <= 15 ms
//   (RK4 at 1e-4 s); a 15 s back-ppf run <= 10 ms (Dormand-Prince).
#include <benchmark/benchmark.h>

#include "suspsim/control/controller_config.h"
#include "suspsim/io/builtin_scenarios.h"
#include "suspsim/simulation/metrics.h"
#include "suspsim/simulation/scenario.h"
#include "suspsim/simulation/simulator.h"

namespace {

using namespace suspsim;

void BM_PlantRhs(benchmark::State& state) {
  const Scenario s = BuiltinScenario("paper");
  HalfCarState x{0.01, 0.1, 0.02, -0.1, 0.005, 0.3, -0.004, 0.2};
  const RoadInput road{0.1, -0.1, 1.0, -1.0};
  const WheelForces f{100.0, -50.0};
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    benchmark::DoNotOptimize(CalcDerivatives(s.truth, s.arms, x, road, f));
  }
}
BENCHMARK(BM_PlantRhs);

void BM_RoadSine(benchmark::State& state) {
  const RoadProfile road = SineRoad{};
  double t = 0.1234;
  for (auto _ : state) {
    benchmark::DoNotOptimize(t);
    benchmark::DoNotOptimize(EvaluateRoad(road, t));
  }
}
BENCHMARK(BM_RoadSine);

void BM_ControlStep(benchmark::State& state) {
  Scenario s = BuiltinScenario("paper");
  s.controller.kind = static_cast<ControllerKind>(state.range(0));
  const AnyController controller = MakeController(s.controller, s.nominal);
  state.SetLabel(std::string(ControllerName(s.controller.kind)));
  Measurement y{1.0, {0.002, 0.01, 0.01, -0.02, 0.001, 0.1, -0.001, 0.05}};
  std::visit(
      [&](const auto& c) {
        auto cs = c.InitialState();
        auto ds = cs;
        for (auto _ : state) {
          benchmark::DoNotOptimize(y);
          benchmark::DoNotOptimize(c.Compute(y, cs, ds));
        }
      },
      controller);
}
BENCHMARK(BM_ControlStep)->DenseRange(0, static_cast<int>(ControllerKind::kAfppfFtc));

void BM_PaperRun(benchmark::State& state) {
  Scenario s = BuiltinScenario("paper");
  s.controller.kind = static_cast<ControllerKind>(state.range(0));
  s.simulation.integrator = static_cast<IntegratorKind>(state.range(1));
  const bool log_1kHz = state.range(2) != 0;
  if (!log_1kHz) s.simulation.log_period_s = s.simulation.duration_s;
  const AnyController controller = MakeController(s.controller, s.nominal);
  const Plant plant = BuildPlant(s);
  state.SetLabel(std::string(ControllerName(s.controller.kind)) +
                 (s.simulation.integrator == IntegratorKind::kRungeKutta4 ? " rk4 1e-4 s"
                                                                          : " dopri5 rtol 1e-9") +
                 (log_1kHz ? ", 1 kHz log" : ", integration alone"));
  for (auto _ : state) {
    auto r = Simulate(plant, controller, s.simulation, s.initial_state);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_PaperRun)
    ->Args({static_cast<int>(ControllerKind::kPassive),
            static_cast<int>(IntegratorKind::kDormandPrince45), 1})
    ->Args({static_cast<int>(ControllerKind::kPassive),
            static_cast<int>(IntegratorKind::kDormandPrince45), 0})
    ->Args({static_cast<int>(ControllerKind::kPassive),
            static_cast<int>(IntegratorKind::kRungeKutta4), 1})
    ->Args({static_cast<int>(ControllerKind::kPassive),
            static_cast<int>(IntegratorKind::kRungeKutta4), 0})
    ->Args({static_cast<int>(ControllerKind::kBacksteppingPpf),
            static_cast<int>(IntegratorKind::kDormandPrince45), 1})
    ->Args({static_cast<int>(ControllerKind::kBacksteppingPpf),
            static_cast<int>(IntegratorKind::kDormandPrince45), 0})
    ->Args({static_cast<int>(ControllerKind::kAfppf),
            static_cast<int>(IntegratorKind::kDormandPrince45), 1})
    ->Args({static_cast<int>(ControllerKind::kAfppf),
            static_cast<int>(IntegratorKind::kDormandPrince45), 0})
    ->Unit(benchmark::kMillisecond);

/// The paper's four metric windows of one back-ppf run: one window at a time (the comfort
/// filters run per window) against all at once (state.range(0) = 1; filtered once).
void BM_WindowMetrics(benchmark::State& state) {
  Scenario s = BuiltinScenario("paper");
  s.controller.kind = ControllerKind::kBacksteppingPpf;
  const SimulationResult r = Simulate(BuildPlant(s), MakeController(s.controller, s.nominal),
                                      s.simulation, s.initial_state);
  const std::vector<TimeWindow> windows{
      {"0-15s", 0.0, 15.0}, {"2-15s", 2.0, 15.0}, {"5-10s", 5.0, 10.0}, {"5.5-10s", 5.5, 10.0}};
  state.SetLabel(state.range(0) == 0 ? "one window at a time" : "all windows at once");
  for (auto _ : state) {
    if (state.range(0) == 0) {
      for (const TimeWindow& w : windows) {
        benchmark::DoNotOptimize(ComputeWindowMetrics(r.trajectory, w));
      }
    } else {
      benchmark::DoNotOptimize(ComputeAllWindowMetrics(r.trajectory, windows));
    }
  }
}
BENCHMARK(BM_WindowMetrics)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
