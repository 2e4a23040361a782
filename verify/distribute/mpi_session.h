#pragma once
/// @file
/// The process-wide MPI session: created once in main(), it initialises MPI only when the
/// process was started by a launcher (mpirun / mpiexec of Open MPI, Slurm's srun, any PMI or
/// PMIx launcher). A plain `dynlift ...` never calls MPI_Init: start-up and behaviour unchanged.
///
/// Launcher detection, from the environment the launcher sets for each rank:
/// `OMPI_COMM_WORLD_SIZE` (Open MPI's mpirun), `PMIX_RANK` (PMIx: Open MPI ≥ 4, srun
/// --mpi=pmix), `PMI_RANK` / `PMI_SIZE` (PMI-1/2: srun --mpi=pmi2, MPICH's hydra).
///
/// Threads: MPI is initialised with MPI_THREAD_FUNNELED: only the main thread of each rank calls
/// MPI (runDistributed() serves MPI from it while TBB threads compute).
///
/// The exit agreement (finish()): every rank ends with the same exit status. A failure inside
/// runDistributed() is already seen by every rank (DistributedFailure). A failure elsewhere on
/// rank 0 (its output files, after the work) reaches the other ranks waiting in finish(); if
/// they cannot be reached within a bounded time (they are still waiting for work rank 0 will not
/// hand out), MPI_Abort ends the job with rank 0's status, the last resort against a hang.

#include <string>

namespace dynlift {

/// RAII for MPI_Init_thread / MPI_Finalize. At most one per process.
class MpiSession {
 public:
  /// Initialises MPI when launched by an MPI launcher (launchedByMpiLauncher()), else nothing.
  /// @param argc main()'s argc (MPI may read it).
  /// @param argv main()'s argv.
  /// @throws std::runtime_error when MPI is asked for but cannot give MPI_THREAD_FUNNELED.
  MpiSession(int* argc, char*** argv);
  /// Finalizes MPI if this session initialised it (after finish() if main() did not call it).
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  /// The exit agreement: every rank calls it with its own exit status and returns the agreed one,
  /// the largest status over the ranks (0 on each when all succeeded). On rank 0, when the
  /// agreed status is not its own and it printed nothing, `line` receives a line naming the rank
  /// that failed. Without MPI: returns `code`.
  /// @param code this rank's exit status.
  /// @param line receives, on rank 0, an error line to print when another rank failed alone.
  /// @return the exit status this process should end with.
  int finish(int code, std::string& line);

  /// @return true when this session initialised MPI.
  bool active() const { return active_; }

 private:
  bool active_ = false;
  bool finished_ = false;
};

/// @return true when the environment says an MPI launcher started this process.
bool launchedByMpiLauncher();
/// @return true when MPI is initialised by the MpiSession and not yet finalized.
bool mpiActive();
/// @return this process's rank in MPI_COMM_WORLD (0 without MPI).
int worldRank();
/// @return the number of ranks (1 without MPI).
int worldSize();
/// @return the ranks on this node (1 without MPI).
int nodeSize();
/// @return true on rank 0, the rank that writes files and stdout (always true without MPI).
bool isRootRank();

/// For a command that does not distribute its work: from now on rank 0 works alone
/// (runDistributed() and checkOnRoot() use its threads only) and the other ranks are to do
/// nothing but finish(). Without MPI: no effect.
void runOnRootAlone();
/// @return true when runDistributed() spreads work over ranks: MPI active, more than one
///         rank, and not runOnRootAlone().
bool distributing();
/// @return the ranks runDistributed() spreads work over (1 unless distributing()).
int distributedRanks();

}  // namespace dynlift
