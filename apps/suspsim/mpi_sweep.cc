// The MPI side of `suspsim sweep` (mpi_sweep.h). Rank r does the missing runs j with
// j % size == r; the rows go to rank 0, which alone writes the files (docs/sweeps.md).

#include "mpi_sweep.h"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>
#include <utility>

#include <fmt/format.h>
#include <unistd.h>

#ifdef SUSPSIM_HAVE_MPI
#define OMPI_SKIP_MPICXX 1  // the C API only: no deprecated C++ bindings
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

#include "commands.h"
#include "suspsim/sweep/engine.h"
#include "suspsim/sweep/progress.h"
#include "suspsim/sweep/runs_csv.h"
#include "suspsim/sweep/study.h"
#include "suspsim/sweep/sweep_output.h"

namespace suspsim::cli {

namespace {
bool LaunchedByMpirun() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMI_SIZE") != nullptr;
}
}  // namespace

void HandOverToMpiBuild(char** argv) {
#ifndef SUSPSIM_HAVE_MPI
  if (!LaunchedByMpirun()) return;
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return;
  const std::filesystem::path mpi_build = self.parent_path() / "suspsim-mpi";
  if (::access(mpi_build.c_str(), X_OK) != 0) return;  // MpiSession reports what is missing
  ::execv(mpi_build.c_str(), argv);                    // returns only on failure: go on without MPI
#else
  (void)argv;
#endif
}

MpiSession::MpiSession() {
  const bool launched = LaunchedByMpirun();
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

// NOLINTNEXTLINE(modernize-use-equals-default): empty only in the build without MPI
MpiSession::~MpiSession() {
#ifdef SUSPSIM_HAVE_MPI
  if (active_) MPI_Finalize();
#endif
}

void MpiSession::Broadcast(int& value) const {
#ifdef SUSPSIM_HAVE_MPI
  if (active_) MPI_Bcast(&value, 1, MPI_INT, 0, MPI_COMM_WORLD);
#endif
  (void)value;
}

void MpiSession::Broadcast(std::vector<long>& values) const {
#ifdef SUSPSIM_HAVE_MPI
  if (!active_) return;
  long long n = static_cast<long long>(values.size());
  MPI_Bcast(&n, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
  values.resize(static_cast<std::size_t>(n));
  MPI_Bcast(values.data(), static_cast<int>(n), MPI_LONG, 0, MPI_COMM_WORLD);
#endif
  (void)values;
}

void MpiSession::Abort(int code) const {
#ifdef SUSPSIM_HAVE_MPI
  if (active_) MPI_Abort(MPI_COMM_WORLD, code);
#endif
  std::exit(code);
}

#ifdef SUSPSIM_HAVE_MPI

namespace {

constexpr int kTagRows = 1;
constexpr int kTagDone = 2;

void SendToRoot(const std::string& text, int tag) {
  MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, 0, tag, MPI_COMM_WORLD);
}

/// A message from any rank, if one is waiting: its tag, its text.
bool Receive(int* tag, std::string* text) {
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

/// Where rows end up: rank 0's output (every rank aborts when it cannot be written).
struct RootSink {
  const MpiSession& mpi;
  sweep::SweepOutput* output;
  sweep::ProgressMeter* progress;

  void Append(const std::string& rows) const {
    try {
      output->Append(rows);
    } catch (const std::exception& e) {
      fmt::print(stderr, "\nsuspsim sweep: {}\n", e.what());
      mpi.Abort(kExitCannotWrite);
    }
    progress->Advance();
  }
};

/// This rank's finished rows: appended on rank 0, sent to it from the others. True when any.
bool ForwardRows(RowQueue& queue, const RootSink& sink) {
  bool any = false;
  for (std::string& rows : queue.Take()) {
    any = true;
    if (sink.mpi.root()) {
      sink.Append(rows);
    } else {
      SendToRoot(rows, kTagRows);
    }
  }
  return any;
}

/// The worker's end: a failed run ends every rank; otherwise the other ranks tell rank 0.
void ReportWorkerDone(const MpiSession& mpi, const std::exception_ptr& worker_error) {
  if (worker_error) {
    try {
      std::rethrow_exception(worker_error);
    } catch (const std::exception& e) {
      fmt::print(stderr, "suspsim sweep: rank {}: {}\n", mpi.rank(), e.what());
    }
    mpi.Abort(kExitStoppedEarly);
  }
  if (!mpi.root()) SendToRoot(std::string(), kTagDone);
}

/// On rank 0: appends the rows the other ranks sent, counting the ranks that are done. True
/// when any message came.
bool ReceiveRows(const RootSink& sink, int* ranks_done) {
  bool any = false;
  int tag = 0;
  std::string text;
  while (Receive(&tag, &text)) {
    any = true;
    if (tag == kTagDone) {
      ++*ranks_done;
      continue;
    }
    sink.Append(text);
  }
  return any;
}

}  // namespace

void RunSweepOnRanks(const MpiSession& mpi, const sweep::Study& study,
                     const std::vector<long>& mine, int threads, sweep::SweepOutput* output,
                     sweep::ProgressMeter* progress) {
  RowQueue queue;
  std::atomic<bool> worker_done{false};
  std::exception_ptr worker_error;
  std::thread worker([&] {
    try {
      sweep::RunSweep(study, mine, threads, [&](sweep::RunResult&& r) {
        queue.Push(sweep::RunsCsvRows(study, r));
        return true;
      });
    } catch (...) {
      worker_error = std::current_exception();
    }
    worker_done.store(true);
  });
  const RootSink sink{mpi, output, progress};
  int ranks_done = 0;
  bool self_done = false;
  while (true) {
    const bool finished = worker_done.load();  // read before taking: no row is left behind
    bool idle = !ForwardRows(queue, sink);
    if (finished && !self_done) {
      self_done = true;
      ReportWorkerDone(mpi, worker_error);
    }
    if (mpi.root()) {
      idle = !ReceiveRows(sink, &ranks_done) && idle;
      if (self_done && ranks_done == mpi.size() - 1) break;
    } else if (self_done) {
      break;
    }
    if (idle) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  worker.join();
}

#else

void RunSweepOnRanks(const MpiSession& /*mpi*/, const sweep::Study& /*study*/,
                     const std::vector<long>& /*mine*/, int /*threads*/,
                     sweep::SweepOutput* /*output*/, sweep::ProgressMeter* /*progress*/) {
  // Without MPI a session has one rank, so Sweep() never comes here.
  throw std::logic_error("suspsim sweep: several ranks in a build without MPI");
}

#endif

}  // namespace suspsim::cli
