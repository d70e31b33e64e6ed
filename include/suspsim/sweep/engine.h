#pragma once
/// @file sweep/engine.h
/// Doing the runs of a study: one run simulates every case of the study on the run's scenario;
/// RunSweep does many runs in parallel with oneTBB (a task arena of the requested size, one
/// task per run). A bad draw or a failed simulation is a result with its cause, never an
/// exception and never dropped.

#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "suspsim/io/output.h"
#include "suspsim/sweep/draws.h"
#include "suspsim/sweep/study.h"

namespace suspsim::sweep {

/// "invalid" in runs.csv: the run's values were rejected (the scenario could not be built).
inline constexpr std::string_view kStatusInvalid = "invalid";

/// Whether the cases of a run keep their trajectories in memory (`suspsim sweep
/// --keep-trajectories`: until the run's results are handed over) or only stream metrics.
enum class Trajectories { kDrop, kKeep };

/// One case of one run.
struct CaseResult {
  StudyCase study_case;
  std::string status;      ///< TerminationName(...) or kStatusInvalid
  std::string cause;       ///< empty when the run reached its end
  bool has_report{false};  ///< false for an invalid run (no simulation)
  RunReport report;        ///< metrics per window and envelope exits (partial for a failed run)
  double t_end_s{0.0};     ///< where the simulation ended
  /// Time outside the envelope per channel (episodes at output-sample resolution, s) and the
  /// worst |e| / bound of all episodes (0 when none).
  double envelope_exit_heave_s{0.0}, envelope_exit_pitch_s{0.0}, envelope_worst_ratio{0.0};
  /// With Trajectories::kKeep: the samples (partial for a failed run, none for an invalid one)
  /// and the columns they are written with (the case's envelopes and optional groups).
  Trajectory trajectory;
  std::optional<HalfCarColumns> columns;
};

struct RunResult {
  RunPoint point;
  std::vector<CaseResult> cases;  ///< in Study::cases order
};

/// Simulates every case of run `run`. Never throws for a rejected value or a numerical
/// failure (they are recorded in the cases); throws std::out_of_range for a bad index.
RunResult ExecuteRun(const Study& study, long run, Trajectories trajectories = Trajectories::kDrop);

/// The full simulation of one case of one run (for the worst run's time history). Throws
/// what BuildRunScenario throws.
SimulationResult SimulateCase(const Study& study, long run, const StudyCase& c,
                              Scenario* scenario_out = nullptr);

/// Called once per finished run, never concurrently (the engine serialises the calls), in
/// completion order. Return false to stop: runs not yet started are skipped, and the calls
/// for runs that finish afterwards are left out.
using RunDone = std::function<bool(RunResult&&)>;

/// Does `runs` with at most `threads` threads (0: all cores, tbb::info::default_concurrency).
/// Returns the number of runs reported to `done`.
long RunSweep(const Study& study, std::span<const long> runs, int threads, const RunDone& done,
              Trajectories trajectories = Trajectories::kDrop);

/// The threads RunSweep uses for `threads` (0: all cores).
int EffectiveThreads(int threads);

}  // namespace suspsim::sweep
