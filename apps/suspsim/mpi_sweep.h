#pragma once
// The MPI side of `suspsim sweep`, the only MPI code of the project (apps/suspsim/mpi_sweep.cc):
// MPI is initialised only when the process was started by mpirun (OMPI_COMM_WORLD_SIZE or
// PMI_SIZE set), so `suspsim run`, the library and the Python module never touch MPI. This
// header has no MPI types, so that the rest of the CLI compiles without <mpi.h>.

#include <vector>

namespace suspsim::sweep {
class ProgressMeter;
struct Study;
class SweepOutput;
}  // namespace suspsim::sweep

namespace suspsim::cli {

/// In the `suspsim` executable, which does not link MPI: when the process was started by
/// mpirun, replaces it (execv, same arguments, same environment, same rank) by `suspsim-mpi`
/// from the same folder, if that exists. Returns otherwise, and always in `suspsim-mpi`.
void HandOverToMpiBuild(char** argv);

/// MPI when launched by mpirun (and built with MPI); a single process otherwise.
class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool root() const { return rank_ == 0; }
  /// Launched by mpirun with several ranks, but built without MPI.
  bool unsupported() const { return unsupported_; }

  /// Rank 0's value of `value` on every rank.
  void Broadcast(int& value) const;
  void Broadcast(std::vector<long>& values) const;
  /// Ends every rank with `code` (MPI_Abort under MPI, else exit).
  [[noreturn]] void Abort(int code) const;

 private:
  int rank_{0};
  int size_{1};
  bool active_{false};
  bool unsupported_{false};
};

/// The runs `mine` (this rank's share) of `study` when there are several ranks: a worker thread
/// runs the engine on `threads` threads while this (main) thread alone calls MPI. Rank 0 appends
/// every rank's rows to `output` and advances `progress` (both null on the other ranks, which
/// send their rows to rank 0). Returns when every rank is done; a failure ends every rank
/// (Abort): kExitCannotWrite when rank 0 cannot append, kExitStoppedEarly when a run throws.
void RunSweepOnRanks(const MpiSession& mpi, const sweep::Study& study,
                     const std::vector<long>& mine, int threads, sweep::SweepOutput* output,
                     sweep::ProgressMeter* progress);

}  // namespace suspsim::cli
