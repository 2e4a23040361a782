#pragma once
/// @file
/// Work distribution: independent work items evaluated across MPI ranks (dynamic load
/// balancing) and TBB threads within each rank, with results delivered to rank 0 only.
///
/// Run without `mpirun`/`srun` (no MpiSession active, or one rank) this is a TBB
/// `parallel_for` over the items and nothing of MPI is touched. Under MPI with R > 1 ranks,
/// rank 0 hands out chunks of indices as ranks ask for them (guided: a chunk is about
/// remaining / (4 × threads of all ranks), at least 1), since the items differ in cost (a
/// forward lift may take twice another's time). Rank 0 computes too: its main thread serves the
/// other ranks while its TBB threads evaluate chunks taken from the same queue.
///
/// Determinism: the layer guarantees that every index is evaluated exactly once and delivered
/// exactly once; the order of delivery is not fixed. Callers that must write the same bytes for
/// any number of ranks and threads store results by index (or sort them) and aggregate in index
/// order. The work itself must not depend on which rank or thread evaluates it (per-item seeds,
/// no shared mutable state).
///
/// Successive calls (a study's phases) may follow one another at once: every rank makes the
/// same calls in the same order, and a rank that finishes one call early may already ask for
/// work of the next while rank 0 still serves the others; the protocol keeps the two calls'
/// messages apart. Any number of ranks works, also more ranks than items (the idle ranks are
/// told "no more" at their first request).
///
/// Failure: an exception in work(i) on any rank ends runDistributed() on every rank, after the
/// chunks in flight, with the same DistributedFailure (exit status and one error line from the
/// classifier set by setFailureClassifier()). Without MPI, or with one rank, the original
/// exception propagates unchanged (as TBB propagates it from parallel_for).
///
/// Test hook: with the environment variable `DYNLIFT_TEST_FAIL_RANK=r`, every item rank r
/// evaluates throws std::runtime_error (exit 4 on the command line): a worker rank's failure in
/// a real run, for the tests.

#include <cstddef>
#include <exception>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace dynlift {

/// How runDistributed() uses the machine.
struct WorkOptions {
  /// TBB threads per rank; 0 = the cores of this node shared among its ranks
  /// (hardware_concurrency / ranks on the node, at least 1), and at most the cores the process
  /// is bound to (mpirun binds each rank to one core unless told `--bind-to none`).
  int threads = 0;
  /// The most items rank 0 hands to another rank at once; 0 = automatic (4096). A study that
  /// checkpoints bounds by it what a lost rank takes with it: its chunk in flight.
  std::size_t max_chunk = 0;
};

/// One work item's evaluation: its index → its result as bytes (see ByteWriter in
/// verify/distribute/byte_codec.h). Called concurrently from several threads and ranks.
using WorkFunction = std::function<std::string(std::size_t)>;
/// Receives one result: (index, bytes). Called on rank 0 only, from one thread at a time.
using ResultFunction = std::function<void(std::size_t, const std::string&)>;

/// Evaluates work(i) for every i in `todo` and hands each result to on_result on rank 0.
/// @param todo the indices to evaluate, any subset of [0, n), each at most once, in any order
///        (a resumed study passes only the missing ones). Every rank must pass the same list.
/// @param work evaluates one index; must be deterministic and thread-safe.
/// @param on_result receives each result on rank 0 as it arrives (any order), one call at a
///        time; it may aggregate, write a checkpoint, report progress.
/// @param options threads per rank.
/// @return true on rank 0 (which writes outputs), false on every other rank (which writes nothing).
/// @throws DistributedFailure on every rank when work() or on_result threw on some rank
///         under MPI with more than one rank; otherwise whatever work() or on_result threw.
bool runDistributed(const std::vector<std::size_t>& todo, const WorkFunction& work, const ResultFunction& on_result,
                    const WorkOptions& options = {});

/// Runs `check` on rank 0 only and shares its outcome: when it throws, every rank throws the
/// same DistributedFailure. For what only rank 0 may look at before the work starts (its output
/// folder), so that a refusal there cannot leave the other ranks waiting for work.
/// Without MPI, or with one rank: calls `check` (its exception propagates unchanged).
/// @param check the test, run on rank 0.
/// @throws DistributedFailure on every rank when `check` threw under MPI with several ranks.
void checkOnRoot(const std::function<void()>& check);

/// @param options as for runDistributed().
/// @return the TBB threads runDistributed() uses on this rank for those options (≥ 1): an
///         explicit count clamped to tbb::info::default_concurrency() (the cores this process
///         may use), since TBB warns on stderr at a larger arena.
int workThreads(const WorkOptions& options);

/// A failure of some rank, seen identically by every rank: the exit status and the one stderr
/// line the failing rank's classifier gave its exception.
class DistributedFailure : public std::runtime_error {
 public:
  /// @param exit_code the exit status every rank ends with.
  /// @param line the error line (as the classifier made it: one line, newline included).
  /// @param rank the rank that failed first.
  DistributedFailure(int exit_code, std::string line, int rank)
      : std::runtime_error(line), exit_code_(exit_code), line_(std::move(line)), rank_(rank) {}
  /// @return the exit status every rank ends with.
  int exitCode() const { return exit_code_; }
  /// @return the error line, newline included.
  const std::string& line() const { return line_; }
  /// @return the rank that failed first.
  int rank() const { return rank_; }

 private:
  int exit_code_;
  std::string line_;
  int rank_;
};

/// Maps an exception to (exit status, one error line). The command line sets its own
/// (exitCodeFor in verify/cli/exit_code.h); the default gives 4 and "dynlift: error: " + what().
using FailureClassifier = std::function<int(std::exception_ptr, std::string&)>;
/// @param classifier used on the rank where a work item fails, before the failure is sent to
///        every rank. Set it once, before any runDistributed().
void setFailureClassifier(FailureClassifier classifier);

}  // namespace dynlift
