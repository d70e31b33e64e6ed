// Throughput of `suspsim sweep` on the shipped study studies/paper-robustness.toml (every
// controller, fault on, 15 s paper runs): runs per second on 1 and 2 threads, the scaling
// efficiency rate(2) / (2 rate(1)), and the projected time of the whole 1000-draw study.
// SUSPSIM_SWEEP_BENCH_DRAWS sets the number of draws measured (default 50).
//
//   build/release/bench/suspsim_bench --benchmark_filter=Sweep
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <numeric>
#include <vector>

#include <benchmark/benchmark.h>

#include "suspsim/sweep/engine.h"
#include "suspsim/sweep/study.h"

namespace {

namespace fs = std::filesystem;

const fs::path kStudy =
    fs::path(__FILE__).parent_path().parent_path() / "studies" / "paper-robustness.toml";

double RunsPerSecond(const suspsim::sweep::Study& study, int threads) {
  std::vector<long> runs(static_cast<std::size_t>(study.NumRuns()));
  std::iota(runs.begin(), runs.end(), 0L);
  const auto t0 = std::chrono::steady_clock::now();
  const long done = suspsim::sweep::RunSweep(study, runs, threads, [](auto&& r) {
    benchmark::DoNotOptimize(r.cases.data());
    return true;
  });
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return static_cast<double>(done) / s;
}

void BM_SweepPaperRobustness(benchmark::State& state) {
  suspsim::sweep::Study study = suspsim::sweep::LoadStudyFile(kStudy);
  const long full_draws = study.draws;
  const char* env = std::getenv("SUSPSIM_SWEEP_BENCH_DRAWS");
  suspsim::sweep::SetDraws(study, env != nullptr ? std::atol(env) : 50);
  for (auto _ : state) {
    const double one = RunsPerSecond(study, 1);
    const double two = RunsPerSecond(study, 2);
    state.counters["draws"] = static_cast<double>(study.draws);
    state.counters["cases_per_run"] = static_cast<double>(study.cases.size());
    state.counters["runs_per_s_1t"] = one;
    state.counters["runs_per_s_2t"] = two;
    state.counters["efficiency_pct"] = 100.0 * two / (2.0 * one);
    state.counters["full_study_s_2t"] = static_cast<double>(full_draws) / two;
  }
}
BENCHMARK(BM_SweepPaperRobustness)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace
