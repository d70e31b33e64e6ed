// suspsim sweep: a study on the threads of one machine (oneTBB, in the library) and, when
// launched by mpirun, on several ranks. This file holds the only MPI code of the project:
// MPI is initialised here and only when the process was started by mpirun (OMPI_COMM_WORLD_SIZE
// or PMI_SIZE set), so `suspsim run`, the library and the Python module never touch MPI.
// Rank r does the missing runs j with j % size == r; the rows go to rank 0, which alone writes
// the files (docs/sweeps.md).

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#ifdef SUSPSIM_HAVE_MPI
#define OMPI_SKIP_MPICXX 1  // the C API only: no deprecated C++ bindings
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

#include "commands.h"
#include "suspsim/scenario_io.h"
#include "suspsim/sweep/engine.h"
#include "suspsim/sweep/progress.h"
#include "suspsim/sweep/runs_csv.h"
#include "suspsim/sweep/study.h"
#include "suspsim/sweep/sweep_output.h"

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
  cmd.add_flag("--no-figures", o.no_figures, "Skip the gnuplot figures");
  cmd.add_flag("--quiet,-q", o.quiet, "No progress output");
  // For tests of --resume: stop (exit 3) after this many runs, as if killed.
  cmd.add_option("--stop-after", o.stop_after, "")->group("")->check(CLI::PositiveNumber);
}

namespace {

using sweep::RunResult;

/// MPI when launched by mpirun (and built with MPI); a single process otherwise.
class MpiSession {
 public:
  MpiSession() {
    const bool launched =
        std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMI_SIZE") != nullptr;
#ifdef SUSPSIM_HAVE_MPI
    if (launched) {
      int provided = 0;
      MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
      MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
      MPI_Comm_size(MPI_COMM_WORLD, &size_);
      active_ = true;
    }
#else
    if (launched) {
      const char* n = std::getenv("OMPI_COMM_WORLD_SIZE");
      if (n == nullptr) n = std::getenv("PMI_SIZE");
      unsupported_ = n != nullptr && std::atoi(n) > 1;
    }
#endif
  }
  ~MpiSession() {
#ifdef SUSPSIM_HAVE_MPI
    if (active_) MPI_Finalize();
#endif
  }
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool root() const { return rank_ == 0; }
  bool unsupported() const { return unsupported_; }

  /// Rank 0's value of `value` on every rank.
  void Broadcast(int& value) const {
#ifdef SUSPSIM_HAVE_MPI
    if (active_) MPI_Bcast(&value, 1, MPI_INT, 0, MPI_COMM_WORLD);
#endif
    (void)value;
  }
  void Broadcast(std::vector<long>& values) const {
#ifdef SUSPSIM_HAVE_MPI
    if (!active_) return;
    long long n = static_cast<long long>(values.size());
    MPI_Bcast(&n, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
    values.resize(static_cast<std::size_t>(n));
    MPI_Bcast(values.data(), static_cast<int>(n), MPI_LONG, 0, MPI_COMM_WORLD);
#endif
    (void)values;
  }
  [[noreturn]] void Abort(int code) const {
#ifdef SUSPSIM_HAVE_MPI
    if (active_) MPI_Abort(MPI_COMM_WORLD, code);
#endif
    std::exit(code);
  }

#ifdef SUSPSIM_HAVE_MPI
  static constexpr int kTagRows = 1;
  static constexpr int kTagDone = 2;
  void Send(const std::string& text, int tag) const {
    MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, 0, tag, MPI_COMM_WORLD);
  }
  /// A message from any rank, if one is waiting: its tag, its text.
  bool Receive(int* tag, std::string* text) const {
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
    if (flag == 0) return false;
    int count = 0;
    MPI_Get_count(&status, MPI_CHAR, &count);
    text->resize(static_cast<std::size_t>(count));
    MPI_Recv(text->data(), count, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    *tag = status.MPI_TAG;
    return true;
  }
#endif

 private:
  int rank_{0};
  int size_{1};
  bool active_{false};
  bool unsupported_{false};
};

/// Rows finished by the worker thread, taken by the main thread (which alone talks MPI).
class RowQueue {
 public:
  void Push(std::string rows) {
    const std::lock_guard lock(mutex_);
    rows_.push_back(std::move(rows));
  }
  std::vector<std::string> Take() {
    const std::lock_guard lock(mutex_);
    return std::exchange(rows_, {});
  }

 private:
  std::mutex mutex_;
  std::vector<std::string> rows_;
};

void PrintOutcome(const sweep::SweepOutput& output, bool figures) {
  fmt::print("suspsim sweep: wrote {0}/runs.csv, {0}/summary.md, {0}/summary.json{1}\n",
             output.dir().string(),
             figures ? fmt::format(", {}/figures/", output.dir().string()) : "");
}

}  // namespace

int Sweep(const SweepOptions& o) {
  MpiSession mpi;
  if (mpi.unsupported()) {
    fmt::print(stderr,
               "suspsim sweep: launched by mpirun with several ranks, but this suspsim was built "
               "without MPI; allowed: one process, or a build with OpenMPI (docs/sweeps.md)\n");
    return kExitUsage;
  }
  const bool root = mpi.root();

  sweep::Study study;
  try {
    study = sweep::LoadStudyFile(o.study_file);
    if (o.draws > 0) sweep::SetDraws(study, o.draws);
  } catch (const std::exception& e) {
    if (root) fmt::print(stderr, "suspsim sweep: {}\n", e.what());
    return kExitBadInput;
  }

  // Rank 0 opens (or resumes) the output folder and tells every rank which runs are missing.
  std::unique_ptr<sweep::SweepOutput> output;
  std::vector<long> missing;
  int status = kExitOk;
  if (root) {
    try {
      output = std::make_unique<sweep::SweepOutput>(o.out_dir, study, o.resume);
      missing = output->missing_runs();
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
  mpi.Broadcast(missing);

  std::vector<long> mine;
  for (std::size_t j = 0; j < missing.size(); ++j) {
    if (static_cast<int>(j % static_cast<std::size_t>(mpi.size())) == mpi.rank()) {
      mine.push_back(missing[j]);
    }
  }
  const int threads = sweep::EffectiveThreads(o.threads);
  if (root && !o.quiet) {
    fmt::print(stderr,
               "suspsim sweep: study \"{}\": {} runs x {} cases; {} to do{}; {} thread{} x {} "
               "process{}\n",
               study.name, study.NumRuns(), study.cases.size(), missing.size(),
               output->done_before() > 0 ? fmt::format(" ({} done before)", output->done_before())
                                         : std::string(),
               threads, threads == 1 ? "" : "s", mpi.size(), mpi.size() == 1 ? "" : "es");
    if (output->dropped_rows() > 0) {
      fmt::print(stderr, "suspsim sweep: --resume: dropped {} torn or incomplete row(s)\n",
                 output->dropped_rows());
    }
  }
  std::unique_ptr<sweep::ProgressMeter> progress;
  if (root) {
    progress = std::make_unique<sweep::ProgressMeter>(
        static_cast<long>(missing.size()), output->done_before(),
        sweep::ProgressMeter::StyleFor(stderr, o.quiet));
  }

  long appended = 0;
  bool stopped = false;
  if (mpi.size() == 1) {
    // One process: the engine's callback appends directly (the engine serialises the calls).
    try {
      sweep::RunSweep(study, mine, o.threads, [&](RunResult&& r) {
        output->Append(sweep::RunsCsvRows(study, r));
        progress->Advance();
        ++appended;
        if (o.stop_after > 0 && appended >= o.stop_after) {
          stopped = true;
          return false;
        }
        return true;
      });
    } catch (const std::exception& e) {
      fmt::print(stderr, "\nsuspsim sweep: {}\n", e.what());
      return kExitCannotWrite;
    }
  } else {
#ifdef SUSPSIM_HAVE_MPI
    // Several ranks: a worker thread runs the engine; this (main) thread alone calls MPI.
    RowQueue queue;
    std::atomic<bool> worker_done{false};
    std::exception_ptr worker_error;
    std::thread worker([&] {
      try {
        sweep::RunSweep(study, mine, o.threads, [&](RunResult&& r) {
          queue.Push(sweep::RunsCsvRows(study, r));
          return true;
        });
      } catch (...) {
        worker_error = std::current_exception();
      }
      worker_done.store(true);
    });
    int ranks_done = 0;
    bool self_done = false;
    while (true) {
      bool idle = true;
      const bool finished = worker_done.load();  // read before taking: no row is left behind
      for (std::string& rows : queue.Take()) {
        idle = false;
        if (root) {
          try {
            output->Append(rows);
          } catch (const std::exception& e) {
            fmt::print(stderr, "\nsuspsim sweep: {}\n", e.what());
            mpi.Abort(kExitCannotWrite);
          }
          progress->Advance();
        } else {
          mpi.Send(rows, MpiSession::kTagRows);
        }
      }
      if (finished && !self_done) {
        self_done = true;
        if (worker_error) {
          try {
            std::rethrow_exception(worker_error);
          } catch (const std::exception& e) {
            fmt::print(stderr, "suspsim sweep: rank {}: {}\n", mpi.rank(), e.what());
          }
          mpi.Abort(kExitStoppedEarly);
        }
        if (!root) mpi.Send(std::string(), MpiSession::kTagDone);
      }
      if (root) {
        int tag = 0;
        std::string text;
        while (mpi.Receive(&tag, &text)) {
          idle = false;
          if (tag == MpiSession::kTagDone) {
            ++ranks_done;
            continue;
          }
          try {
            output->Append(text);
          } catch (const std::exception& e) {
            fmt::print(stderr, "\nsuspsim sweep: {}\n", e.what());
            mpi.Abort(kExitCannotWrite);
          }
          progress->Advance();
        }
        if (self_done && ranks_done == mpi.size() - 1) break;
      } else if (self_done) {
        break;
      }
      if (idle) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    worker.join();
#endif
  }

  if (!root) return kExitOk;
  progress->Finish();
  if (stopped) {
    fmt::print(stderr, "suspsim sweep: stopped after {} runs (--stop-after); --resume continues\n",
               appended);
    return kExitStoppedEarly;
  }
  try {
    for (const std::string& notice : output->Finish(!o.no_figures)) {
      fmt::print(stderr, "suspsim sweep: {}\n", notice);
    }
  } catch (const std::exception& e) {
    fmt::print(stderr, "suspsim sweep: {}\n", e.what());
    return kExitCannotWrite;
  }
  if (!o.quiet) PrintOutcome(*output, !o.no_figures);
  return kExitOk;
}

}  // namespace suspsim::cli
