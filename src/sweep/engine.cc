/// @file sweep/engine.cc
/// One run (every case of the study on the run's scenario) and many runs on a oneTBB task
/// arena: each of the arena's threads takes the next run index from a shared counter, so runs
/// start in index order and the load balances itself (runs of 10 ms to 1 s are common).

#include "suspsim/sweep/engine.h"

#include <algorithm>
#include <atomic>
#include <mutex>
#include <stdexcept>

#include <fmt/format.h>

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/info.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>

#include "suspsim/io/run_case.h"
#include "suspsim/scenario/scenario.h"

namespace suspsim::sweep {
namespace {

/// The options that run case `c`: with its outside law when it has one (a fresh instance).
CaseOptions OptionsOfCase(const Study& study, const StudyCase& c) {
  CaseOptions options;
  if (c.external.empty()) return options;
  const auto contender =
      std::find_if(study.external_laws.begin(), study.external_laws.end(),
                   [&](const ExternalContender& e) { return e.name == c.external; });
  if (contender == study.external_laws.end()) {
    throw std::invalid_argument(fmt::format("case {}: no outside law of that name", CaseName(c)));
  }
  options.external_law = contender->make;
  options.external_law_name = contender->name;
  return options;
}

}  // namespace

RunResult ExecuteRun(const Study& study, long run, Trajectories trajectories) {
  RunResult result;
  result.point = DrawRun(study, run);
  Scenario scenario;
  std::string invalid_cause;
  try {
    scenario = BuildRunScenario(study, result.point);
  } catch (const std::exception& e) {
    invalid_cause = e.what();
  }
  for (const StudyCase& c : study.cases) {
    CaseResult r;
    r.study_case = c;
    if (!invalid_cause.empty()) {
      r.status = kStatusInvalid;
      r.cause = invalid_cause;
      result.cases.push_back(std::move(r));
      continue;
    }
    try {
      const Scenario s = CaseScenario(scenario, c);
      // metrics streamed; the trajectory is stored only when it is to be kept
      CaseOptions options = OptionsOfCase(study, c);
      options.keep_trajectory = trajectories == Trajectories::kKeep;
      suspsim::CaseRun simulated = RunCase(s, options);
      if (options.keep_trajectory && s.model == VehicleModelKind::kHalf) {
        r.trajectory = std::move(simulated.trajectory);
        r.columns.emplace(s.heave_envelope, s.pitch_envelope, ExtraColumnsOf(s));
      }
      const SimulationStatus& status = simulated.status;
      r.report = std::move(simulated.report);
      r.report.provenance.clear();
      r.report.controller = CaseControllerName(c);
      r.report.fault_enabled = c.fault;
      r.has_report = true;
      r.t_end_s = status.t_s;
      const double dt = s.simulation.log_period_s;
      for (const EnvelopeEpisode& e : r.report.envelope_exits) {
        // the full car's roll exits count among the exits and in the worst ratio only
        if (e.channel == "heave") r.envelope_exit_heave_s += e.end_s - e.start_s + dt;
        if (e.channel == "pitch") r.envelope_exit_pitch_s += e.end_s - e.start_s + dt;
        r.envelope_worst_ratio = std::max(r.envelope_worst_ratio, e.worst_ratio);
      }
      r.status = std::string(TerminationName(status.reason));
      if (!status.ok()) r.cause = status.message;
    } catch (const std::exception& e) {
      // e.g. gains a controller's constructor rejects
      r.status = kStatusInvalid;
      r.cause = e.what();
      r.has_report = false;
      r.trajectory = Trajectory{};
      r.columns.reset();
    }
    result.cases.push_back(std::move(r));
  }
  return result;
}

SimulationResult SimulateCase(const Study& study, long run, const StudyCase& c,
                              Scenario* scenario_out) {
  const Scenario s = CaseScenario(BuildRunScenario(study, DrawRun(study, run)), c);
  if (scenario_out != nullptr) *scenario_out = s;
  if (c.external.empty()) return Simulate(s);
  CaseOptions options = OptionsOfCase(study, c);
  options.keep_trajectory = true;
  CaseRun simulated = RunCase(s, options);
  return SimulationResult{std::move(simulated.trajectory), simulated.status};
}

int EffectiveThreads(int threads) {
  return threads > 0 ? threads : tbb::info::default_concurrency();
}

long RunSweep(const Study& study, std::span<const long> runs, int threads, const RunDone& done,
              Trajectories trajectories) {
  const int n_threads = EffectiveThreads(threads);
  tbb::task_arena arena(n_threads);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex report_mutex;
  long reported = 0;
  auto worker = [&](int) {
    try {
      while (!stop.load(std::memory_order_relaxed)) {
        const std::size_t i = next.fetch_add(1);
        if (i >= runs.size()) return;
        RunResult result = ExecuteRun(study, runs[i], trajectories);
        const std::lock_guard lock(report_mutex);
        if (stop.load()) return;
        ++reported;
        if (!done(std::move(result))) stop.store(true);
      }
    } catch (...) {
      stop.store(true);  // the other threads stop after their current run
      throw;             // rethrown by parallel_for in the calling thread
    }
  };
  arena.execute([&] {
    tbb::parallel_for(
        tbb::blocked_range<int>(0, n_threads, 1),
        [&](const tbb::blocked_range<int>& r) {
          for (int t = r.begin(); t != r.end(); ++t) worker(t);
        },
        tbb::simple_partitioner{});
  });
  return reported;
}

}  // namespace suspsim::sweep
