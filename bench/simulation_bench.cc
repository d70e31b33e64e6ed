// Speed goals of the simulator and the controllers, measured with Google Benchmark:
//   one plant right-hand side <= 50 ns; one control step <= 100 ns per controller;
//   a 15 s passive paper run <= 5 ms (Dormand-Prince rtol 1e-9, 1 ms max step), <= 15 ms
//   (RK4 at 1e-4 s); a 15 s back-ppf run <= 10 ms (Dormand-Prince); the trajectory file of a
//   15 s run <= 40 ms as CSV, <= 10 ms as HDF5.
#include <unistd.h>

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include "suspsim/analysis/metrics.h"
#include "suspsim/control/controller_config.h"
#include "suspsim/io/builtin_scenarios.h"
#include "suspsim/io/hdf5_trajectory.h"
#include "suspsim/io/output.h"
#include "suspsim/road/road.h"
#include "suspsim/scenario/scenario.h"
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

/// The default ISO 8608 synthesis of 400 m (8001 samples, 2000 cosines) and its spline.
void BM_Iso8608Synthesis(benchmark::State& state) {
  const Iso8608Spec spec;
  for (auto _ : state) {
    SampledRoad road = MakeIso8608Road(spec);
    benchmark::DoNotOptimize(road.height_m.data());
  }
  state.SetLabel("400 m, 2000 components");
}
BENCHMARK(BM_Iso8608Synthesis)->Unit(benchmark::kMillisecond);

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

/// afppf-ftc as the deployment chain builds it (docs/ftc-design.md, section 7): the law for a
/// lagging, force-limited actuator.
void BM_ControlStepDeployedFtc(benchmark::State& state) {
  const Scenario s = DeployedVariant(BuiltinScenario("paper"));
  const AfppfFtc law(s.controller.afppf_ftc, s.nominal);
  Measurement y{1.0, {0.002, 0.01, 0.01, -0.02, 0.001, 0.1, -0.001, 0.05}};
  AfppfFtc::State cs = law.InitialState();
  cs[AfppfFtc::kActuatorModel] = 900.0;  // a modelled force behind the command
  AfppfFtc::State ds{};
  for (auto _ : state) {
    benchmark::DoNotOptimize(y);
    benchmark::DoNotOptimize(law.Compute(y, cs, ds));
  }
  state.SetLabel("afppf-ftc, deployed design");
}
BENCHMARK(BM_ControlStepDeployedFtc);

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

/// The trajectory file of `suspsim run --out` for the 15 s paper run of back-ppf with the fault
/// (15 001 rows, 48 columns), fed from a recorded trajectory so that only the writing is timed:
/// trajectory.csv (state.range(0) = 0) or trajectory.h5 (1), each through its streaming writer
/// into a new file (in a folder of $TMPDIR, default /tmp) renamed into place.
void BM_TrajectoryFile(benchmark::State& state) {
  Scenario s = BuiltinScenario("paper");
  s.controller.kind = ControllerKind::kBacksteppingPpf;
  const SimulationResult r = Simulate(s);
  const std::vector<std::string_view> signals(r.trajectory.signal_names.begin(),
                                              r.trajectory.signal_names.end());
  const StreamInfo info{signals, static_cast<long long>(r.trajectory.samples.size()),
                        s.simulation.log_period_s};
  const bool hdf5 = state.range(0) != 0;
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("suspsim_bench_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::filesystem::path path = dir / (hdf5 ? "trajectory.h5" : "trajectory.csv");
  const auto write = [&](auto&& writer) {
    writer.Begin(info);
    for (const Sample& sample : r.trajectory.samples) writer.Consume(sample);
    writer.Commit();
  };
  for (auto _ : state) {
    // a new file each time, as into a new --out folder: not timed, the removal of the last one
    // (a rename onto an existing file would also make ext4 start writing the new one back)
    state.PauseTiming();
    std::filesystem::remove(path);
    state.ResumeTiming();
    if (hdf5) {
      write(Hdf5TrajectoryWriter(path, HalfCarColumns(s.heave_envelope, s.pitch_envelope),
                                 CaseAttributes(s)));
    } else {
      write(TrajectoryCsvWriter(path, s.heave_envelope, s.pitch_envelope));
    }
  }
  state.SetLabel(fmt::format("{}, {} rows, {:.1f} MB", hdf5 ? "HDF5" : "CSV",
                             r.trajectory.samples.size(),
                             1e-6 * static_cast<double>(std::filesystem::file_size(path))));
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_TrajectoryFile)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
