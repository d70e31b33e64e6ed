#pragma once
/// @file sweep/sweep_trajectories.h
/// OUT/trajectories.h5 of `suspsim sweep --keep-trajectories` (docs/sweeps.md): every case of
/// every run, in an HDF5 group per run and a group per case in it:
///
///   /                      study, scenario (the base scenario's name), suspsim_version
///   /run_000042            run, draw (the run's index and draw, as in runs.csv) and every
///                          varied value under its dotted key
///   /run_000042/afppf_fault-on   controller, fault, status, t_end_s, cause (when not empty),
///                          and one dataset per column as in a run's trajectory.h5 (none for a
///                          case whose values were invalid)
///
/// Runs are added as they finish (in completion order; a reader looks groups up by name), and
/// Commit() renames the complete file into place once every run is in: a sweep that stops or
/// fails leaves no trajectories.h5.

#include <filesystem>
#include <string>

#include "suspsim/io/hdf5_trajectory.h"
#include "suspsim/sweep/engine.h"
#include "suspsim/sweep/study.h"

namespace suspsim::sweep {

/// "run_000042": the run index with at least six digits, so that names sort by index up to a
/// million runs.
std::string RunGroupName(long run);

/// "afppf_fault-on": the case as the paper's run files name it (CaseName with '_' for '/').
std::string CaseGroupName(const StudyCase& c);

class SweepTrajectories {
 public:
  /// Starts DIR/trajectories.h5 (under a temporary name). Throws OutputError.
  SweepTrajectories(const std::filesystem::path& dir, const Study& study);

  /// The groups of one finished run, whose cases kept their trajectories
  /// (Trajectories::kKeep). Throws OutputError, and std::invalid_argument for a case without
  /// its trajectory.
  void Append(const RunResult& result);

  /// Renames the file into place.
  void Commit();

 private:
  Hdf5TrajectoryArchive archive_;
};

}  // namespace suspsim::sweep
