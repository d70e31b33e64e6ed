// suspsim sweep: a study on the threads of one machine (oneTBB, in the library) and, when
// launched by mpirun, on several ranks (mpi_sweep.h, which holds the only MPI code of the
// project). Rank r does the missing runs j with j % size == r; the rows go to rank 0, which
// alone writes the files (docs/sweeps.md).

#include <cstdio>
#include <exception>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "commands.h"
#include "mpi_sweep.h"
#include "suspsim/io/scenario_io.h"
#include "suspsim/report/html_report.h"
#include "suspsim/sweep/engine.h"
#include "suspsim/sweep/progress.h"
#include "suspsim/sweep/runs_csv.h"
#include "suspsim/sweep/study.h"
#include "suspsim/sweep/sweep_output.h"
#include "suspsim/sweep/sweep_trajectories.h"

namespace suspsim::cli {

void AddSweepOptions(CLI::App& cmd, SweepOptions& o) {
  cmd.add_option("study", o.study_file, "Study file (.toml, docs/sweeps.md)")->required();
  cmd.add_option("--out", o.out_dir, "Output folder: runs.csv, summary.md, summary.json, figures/")
      ->required();
  cmd.add_option("--draws", o.draws, "Number of random draws (default: the study's)")
      ->check(CLI::PositiveNumber);
  cmd.add_option("--threads", o.threads, "Threads per process (default: all cores)")
      ->check(CLI::PositiveNumber);
  cmd.add_flag("--resume", o.resume,
               "Continue the study in --out: do only the runs missing from its runs.csv");
  cmd.add_flag("--keep-trajectories", o.keep_trajectories,
               "Write every case of every run to OUT/trajectories.h5 (HDF5, a group per run "
               "and case; half-car studies only, not with --resume or several MPI ranks)");
  cmd.add_flag("--no-figures", o.no_figures, "Skip the gnuplot figures");
  cmd.add_flag("--html", o.html,
               "Also write OUT/report.html: one self-contained interactive page (the summary, "
               "box plots per case and window, the failed and worst runs, the study; half-car "
               "studies only)");
  cmd.add_flag("--quiet,-q", o.quiet, "No progress output");
  // For tests of --resume: stop (exit 3) after this many runs, as if killed.
  cmd.add_option("--stop-after", o.stop_after, "")->group("")->check(CLI::PositiveNumber);
}

namespace {

using sweep::RunResult;

void PrintOutcome(const sweep::SweepOutput& output, bool figures, bool trajectories, bool html) {
  fmt::print("suspsim sweep: wrote {0}/runs.csv, {0}/summary.md, {0}/summary.json{1}{2}{3}\n",
             output.dir().string(),
             trajectories ? fmt::format(", {}/trajectories.h5", output.dir().string()) : "",
             figures ? fmt::format(", {}/figures/", output.dir().string()) : "",
             html ? fmt::format(", {}/report.html", output.dir().string()) : "");
}

// Kept trajectories cover every run only when this process does all of them at once: a resumed
// study has no trajectories of the runs done before, and other ranks would have to send theirs.
int CheckKeepTrajectories(const SweepOptions& o, const MpiSession& mpi) {
  if (!o.keep_trajectories) return kExitOk;
  std::string why;
  if (o.resume) {
    why = "--keep-trajectories with --resume: the runs done before have no trajectories to keep";
  } else if (mpi.size() > 1) {
    why = fmt::format("--keep-trajectories with {} MPI ranks: only one process writes them",
                      mpi.size());
  }
  if (why.empty()) return kExitOk;
  if (mpi.root()) {
    fmt::print(stderr,
               "suspsim sweep: {}; allowed: a whole study in one process (--threads N) into a "
               "new --out\n",
               why);
  }
  return kExitBadInput;
}

// Reads the study file and applies --draws.
int LoadStudy(const SweepOptions& o, bool root, sweep::Study* study) {
  try {
    *study = sweep::LoadStudyFile(o.study_file);
    if (o.draws > 0) sweep::SetDraws(*study, o.draws);
  } catch (const std::exception& e) {
    if (root) fmt::print(stderr, "suspsim sweep: {}\n", e.what());
    return kExitBadInput;
  }
  if (study->base.model != VehicleModelKind::kHalf && (o.html || o.keep_trajectories)) {
    if (root) {
      fmt::print(stderr,
                 "suspsim sweep: {}: available for the half car only; study '{}' runs "
                 "plant.model = \"{}\" (runs.csv, summary.md and summary.json have its metrics)\n",
                 o.html ? "--html" : "--keep-trajectories", o.study_file,
                 ModelName(study->base.model));
    }
    return kExitBadInput;
  }
  return kExitOk;
}

// Rank 0 opens (or resumes) the output folder and tells every rank which runs are missing.
int OpenOutput(const SweepOptions& o, const MpiSession& mpi, const sweep::Study& study,
               std::unique_ptr<sweep::SweepOutput>* output, std::vector<long>* missing) {
  int status = kExitOk;
  if (mpi.root()) {
    try {
      *output = std::make_unique<sweep::SweepOutput>(o.out_dir, study, o.resume);
      *missing = (*output)->missing_runs();
    } catch (const std::invalid_argument& e) {
      fmt::print(stderr, "suspsim sweep: {}\n", e.what());
      status = kExitBadInput;
    } catch (const std::exception& e) {
      fmt::print(stderr, "suspsim sweep: {}\n", e.what());
      status = kExitCannotWrite;
    }
  }
  mpi.Broadcast(status);
  if (status != kExitOk) return status;
  mpi.Broadcast(*missing);
  return kExitOk;
}

// This rank's share of the missing runs: run j goes to rank j % size.
std::vector<long> RunsOfThisRank(const std::vector<long>& missing, const MpiSession& mpi) {
  std::vector<long> mine;
  for (std::size_t j = 0; j < missing.size(); ++j) {
    if (static_cast<int>(j % static_cast<std::size_t>(mpi.size())) == mpi.rank()) {
      mine.push_back(missing[j]);
    }
  }
  return mine;
}

void PrintPlan(const SweepOptions& o, const sweep::Study& study, const sweep::SweepOutput& output,
               std::size_t num_missing, int processes) {
  const int threads = sweep::EffectiveThreads(o.threads);
  fmt::print(stderr,
             "suspsim sweep: study \"{}\": {} runs x {} cases; {} to do{}; {} thread{} x {} "
             "process{}\n",
             study.name, study.NumRuns(), study.cases.size(), num_missing,
             output.done_before() > 0 ? fmt::format(" ({} done before)", output.done_before())
                                      : std::string(),
             threads, threads == 1 ? "" : "s", processes, processes == 1 ? "" : "es");
  if (output.dropped_rows() > 0) {
    fmt::print(stderr, "suspsim sweep: --resume: dropped {} torn or incomplete row(s)\n",
               output.dropped_rows());
  }
}

struct LocalOutcome {
  int status{kExitOk};
  long appended{0};
  bool stopped{false};  // by --stop-after
};

// One process: the engine's callback appends directly (the engine serialises the calls, so
// the HDF5 file of `trajectories`, when kept, is written by one thread at a time).
LocalOutcome RunInThisProcess(const SweepOptions& o, const sweep::Study& study,
                              const std::vector<long>& runs, sweep::SweepOutput& output,
                              sweep::SweepTrajectories* trajectories,
                              sweep::ProgressMeter& progress) {
  LocalOutcome outcome;
  const sweep::Trajectories keep =
      trajectories != nullptr ? sweep::Trajectories::kKeep : sweep::Trajectories::kDrop;
  try {
    sweep::RunSweep(
        study, runs, o.threads,
        [&](RunResult&& r) {
          output.Append(sweep::RunsCsvRows(study, r));
          if (trajectories != nullptr) trajectories->Append(r);
          progress.Advance();
          ++outcome.appended;
          if (o.stop_after > 0 && outcome.appended >= o.stop_after) {
            outcome.stopped = true;
            return false;
          }
          return true;
        },
        keep);
    if (trajectories != nullptr && !outcome.stopped) trajectories->Commit();
  } catch (const std::exception& e) {
    fmt::print(stderr, "\nsuspsim sweep: {}\n", e.what());
    outcome.status = kExitCannotWrite;
  }
  return outcome;
}

// The summaries and figures, once every run is in runs.csv.
int WriteSummaries(const SweepOptions& o, sweep::SweepOutput& output) {
  try {
    for (const std::string& notice : output.Finish(!o.no_figures, o.html)) {
      fmt::print(stderr, "suspsim sweep: {}\n", notice);
    }
  } catch (const std::exception& e) {
    fmt::print(stderr, "suspsim sweep: {}\n", e.what());
    return kExitCannotWrite;
  }
  const bool figures = !o.no_figures && output.DrawsFigures();
  if (!o.quiet) PrintOutcome(output, figures, o.keep_trajectories, o.html);
  return kExitOk;
}

}  // namespace

int Sweep(const SweepOptions& o) {
  MpiSession mpi;
  if (mpi.unsupported()) {
    fmt::print(stderr,
               "suspsim sweep: launched by mpirun with several ranks, but this suspsim was built "
               "without MPI and has no suspsim-mpi next to it; allowed: one process, or a build "
               "with OpenMPI (docs/sweeps.md)\n");
    return kExitUsage;
  }
  const bool root = mpi.root();
  if (const int status = CheckKeepTrajectories(o, mpi); status != kExitOk) return status;
  sweep::Study study;
  // the study first: a model without an HTML report is refused before a missing HTML asset
  if (const int status = LoadStudy(o, root, &study); status != kExitOk) return status;
  if (o.html && !HtmlReportAvailable()) {
    if (root) fmt::print(stderr, "suspsim sweep: --html: {}\n", HtmlUnavailableMessage());
    return kExitCannotWrite;
  }
  std::unique_ptr<sweep::SweepOutput> output;  // rank 0 only
  std::vector<long> missing;
  if (const int status = OpenOutput(o, mpi, study, &output, &missing); status != kExitOk) {
    return status;
  }
  std::unique_ptr<sweep::SweepTrajectories> trajectories;  // one process only
  if (o.keep_trajectories) {
    try {
      trajectories = std::make_unique<sweep::SweepTrajectories>(output->dir(), study);
    } catch (const std::exception& e) {
      fmt::print(stderr, "suspsim sweep: {}\n", e.what());
      return kExitCannotWrite;
    }
  }
  const std::vector<long> mine = RunsOfThisRank(missing, mpi);
  std::unique_ptr<sweep::ProgressMeter> progress;  // rank 0 only
  if (root) {
    if (!o.quiet) PrintPlan(o, study, *output, missing.size(), mpi.size());
    progress = std::make_unique<sweep::ProgressMeter>(
        static_cast<long>(missing.size()), output->done_before(),
        sweep::ProgressMeter::StyleFor(stderr, o.quiet));
  }

  LocalOutcome outcome;
  if (mpi.size() == 1) {
    outcome = RunInThisProcess(o, study, mine, *output, trajectories.get(), *progress);
    if (outcome.status != kExitOk) return outcome.status;
  } else {
    RunSweepOnRanks(mpi, study, mine, o.threads, output.get(), progress.get());
  }
  if (!root) return kExitOk;
  progress->Finish();
  if (outcome.stopped) {
    fmt::print(stderr, "suspsim sweep: stopped after {} runs (--stop-after); --resume continues\n",
               outcome.appended);
    return kExitStoppedEarly;
  }
  return WriteSummaries(o, *output);
}

}  // namespace suspsim::cli
