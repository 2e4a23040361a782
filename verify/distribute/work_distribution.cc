#include "verify/distribute/work_distribution.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>

#include <mpi.h>
#include <tbb/blocked_range.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "verify/distribute/byte_codec.h"
#include "verify/distribute/mpi_session.h"

namespace dynlift {

namespace {

// Tags of the work protocol on MPI_COMM_WORLD. Ask and work tags carry the parity of the
// runDistributed() call (its phase): a worker told "no more" starts the next call and asks
// again while rank 0 still serves the other ranks in the current one, and that ask must wait
// for the next call instead of being answered with this call's chunks or a second "no more".
// Two tags suffice: a worker leaves call k only on rank 0's word from call k, and rank 0 leaves
// call k only when every worker has, so no two ranks are more than one call apart.
constexpr int kTagAsk[2] = {7101, 7111};   // rank r → 0: results of its last chunk and a request for more
constexpr int kTagWork[2] = {7102, 7112};  // 0 → rank r: a chunk, "no more", or a failure
constexpr int kTagCheck = 7103;  // 0 → every rank: the outcome of checkOnRoot()

// The phase of the next distributed call on this rank; every rank makes the same calls.
std::uint64_t& nextPhase() {
  static std::uint64_t phase = 0;
  return phase;
}

enum class AskKind : std::uint8_t { results, failure };
enum class WorkKind : std::uint8_t { chunk, done, failure };

// A chunk carries at most this many items, so that its message stays small (a sweep point's
// result is ~0.3 kB) and the last chunks are small enough to balance.
constexpr std::size_t kMaxChunk = 4096;
// Guided scheduling: a chunk is the remaining work over this many times the threads of the job.
constexpr std::size_t kChunksPerThread = 4;
// Rank 0's main thread polls for requests. Idle, it sleeps between polls, from kPollSleepMin
// doubling up to kPollSleepMax; any message or local result resets it. The longest sleep bounds
// the latency it adds to a round trip, the doubling its CPU use while the ranks compute (a
// 20 µs poll alone cost ~15 % of a core).
constexpr auto kPollSleepMin = std::chrono::microseconds(20);
constexpr auto kPollSleepMax = std::chrono::microseconds(200);

int defaultClassify(std::exception_ptr e, std::string& line) {
  try {
    std::rethrow_exception(e);
  } catch (const std::exception& x) {
    line = std::string("dynlift: error: ") + x.what() + "\n";
  } catch (...) {
    line = "dynlift: error: an exception of unknown type\n";
  }
  return 4;
}

FailureClassifier& classifier() {
  static FailureClassifier c = defaultClassify;
  return c;
}

// The test hook: DYNLIFT_TEST_FAIL_RANK=r makes every item that rank r evaluates throw, so that
// the tests can fail one worker rank of a real run.
std::optional<int> failRank() {
  const char* v = std::getenv("DYNLIFT_TEST_FAIL_RANK");
  if (!v || !*v) return std::nullopt;
  char* end = nullptr;
  const long r = std::strtol(v, &end, 10);
  if (*end != '\0') return std::nullopt;
  return static_cast<int>(r);
}

std::string evaluate(const WorkFunction& work, std::size_t i) {
  static const std::optional<int> fail = failRank();
  if (fail && *fail == worldRank())
    throw std::runtime_error("injected failure of work item " + std::to_string(i) + " on rank " +
                             std::to_string(worldRank()) + " (DYNLIFT_TEST_FAIL_RANK)");
  return work(i);
}

struct Failure {
  int code = 0;
  std::string line;
  int rank = 0;
};

Failure classify(std::exception_ptr e) {
  Failure f;
  f.rank = worldRank();
  try {
    std::rethrow_exception(e);
  } catch (const DistributedFailure& d) {
    f.code = d.exitCode();
    f.line = d.line();
    f.rank = d.rank();
    return f;
  } catch (...) {
  }
  f.code = classifier()(e, f.line);
  return f;
}

void sendBytes(const std::string& bytes, int dest, int tag) {
  MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, dest, tag, MPI_COMM_WORLD);
}

std::string recvBytes(int source, int tag, MPI_Status& st) {
  MPI_Probe(source, tag, MPI_COMM_WORLD, &st);
  int n = 0;
  MPI_Get_count(&st, MPI_BYTE, &n);
  std::string bytes(static_cast<std::size_t>(n), '\0');
  MPI_Recv(bytes.data(), n, MPI_BYTE, st.MPI_SOURCE, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return bytes;
}

std::string encodeFailure(std::uint8_t kind, const Failure& f) {
  ByteWriter w;
  w.put(kind).put<std::int32_t>(f.code).put<std::int32_t>(f.rank).putString(f.line);
  return w.take();
}

Failure decodeFailure(ByteReader& r) {
  Failure f;
  f.code = r.get<std::int32_t>();
  f.rank = r.get<std::int32_t>();
  f.line = r.getString();
  return f;
}

// Evaluates `items` on this rank's threads; results[k] belongs to items[k].
std::vector<std::string> evaluateChunk(tbb::task_arena& arena, const std::vector<std::size_t>& items,
                                       const WorkFunction& work) {
  std::vector<std::string> results(items.size());
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, items.size(), 1), [&](const tbb::blocked_range<std::size_t>& r) {
      for (std::size_t k = r.begin(); k != r.end(); ++k) results[k] = evaluate(work, items[k]);
    });
  });
  return results;
}

bool runThreads(const std::vector<std::size_t>& todo, const WorkFunction& work, const ResultFunction& on_result,
                int threads) {
  tbb::task_arena arena(threads);
  std::mutex deliver;
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, todo.size(), 1), [&](const tbb::blocked_range<std::size_t>& r) {
      for (std::size_t k = r.begin(); k != r.end(); ++k) {
        std::string bytes = evaluate(work, todo[k]);
        const std::lock_guard<std::mutex> lock(deliver);
        on_result(todo[k], bytes);
      }
    });
  });
  return true;
}

// The queue of rank 0: hands out the next chunk of `todo`, guided, until it is empty or stopped.
class ChunkQueue {
 public:
  ChunkQueue(const std::vector<std::size_t>& todo, std::size_t job_threads, std::size_t max_chunk)
      : todo_(todo), job_threads_(job_threads), max_chunk_(max_chunk > 0 ? max_chunk : kMaxChunk) {}
  std::vector<std::size_t> take() {
    const std::lock_guard<std::mutex> lock(m_);
    if (stopped_ || next_ == todo_.size()) return {};
    const std::size_t left = todo_.size() - next_;
    const std::size_t n = std::min({left, max_chunk_, std::max<std::size_t>(1, left / (kChunksPerThread * job_threads_))});
    std::vector<std::size_t> chunk(todo_.begin() + next_, todo_.begin() + next_ + n);
    next_ += n;
    return chunk;
  }
  void stop() {
    const std::lock_guard<std::mutex> lock(m_);
    stopped_ = true;
  }

 private:
  std::mutex m_;
  const std::vector<std::size_t>& todo_;
  std::size_t job_threads_;
  std::size_t max_chunk_;
  std::size_t next_ = 0;
  bool stopped_ = false;
};

bool runRoot(const std::vector<std::size_t>& todo, const WorkFunction& work, const ResultFunction& on_result,
             int threads, std::size_t max_chunk, int parity) {
  const int size = worldSize();
  const int tag_ask = kTagAsk[parity], tag_work = kTagWork[parity];
  ChunkQueue queue(todo, static_cast<std::size_t>(size) * threads, max_chunk);
  std::optional<Failure> failure;
  std::mutex local_m;
  std::vector<std::pair<std::size_t, std::string>> local_results;
  std::optional<Failure> local_failure;
  std::atomic<bool> local_done{false};

  // Rank 0's own share: its TBB threads take chunks from the same queue.
  std::thread local([&] {
    try {
      tbb::task_arena arena(threads);
      for (std::vector<std::size_t> chunk = queue.take(); !chunk.empty(); chunk = queue.take()) {
        std::vector<std::string> results = evaluateChunk(arena, chunk, work);
        const std::lock_guard<std::mutex> lock(local_m);
        for (std::size_t k = 0; k < chunk.size(); ++k) local_results.emplace_back(chunk[k], std::move(results[k]));
      }
    } catch (...) {
      const Failure f = classify(std::current_exception());
      queue.stop();
      const std::lock_guard<std::mutex> lock(local_m);
      local_failure = f;
    }
    local_done = true;
  });

  const auto fail = [&](const Failure& f) {
    if (!failure) failure = f;
    queue.stop();
  };
  const auto deliver = [&](std::size_t i, const std::string& bytes) {
    if (failure) return;  // after a failure nothing more is aggregated
    try {
      on_result(i, bytes);
    } catch (...) {
      fail(classify(std::current_exception()));
    }
  };

  int serving = size - 1;  // ranks that have not yet been told "no more" or a failure
  auto sleep = kPollSleepMin;
  while (true) {
    bool busy = false;
    std::vector<std::pair<std::size_t, std::string>> mine;
    {
      const std::lock_guard<std::mutex> lock(local_m);
      mine.swap(local_results);
      if (local_failure) fail(*local_failure), local_failure.reset();
    }
    for (const auto& [i, bytes] : mine) deliver(i, bytes);
    busy = !mine.empty();

    int flag = 0;
    MPI_Status st;
    if (serving > 0) MPI_Iprobe(MPI_ANY_SOURCE, tag_ask, MPI_COMM_WORLD, &flag, &st);
    if (flag) {
      busy = true;
      const std::string msg = recvBytes(st.MPI_SOURCE, tag_ask, st);
      ByteReader r(msg);
      const auto kind = static_cast<AskKind>(r.get<std::uint8_t>());
      if (kind == AskKind::failure) {
        fail(decodeFailure(r));
        --serving;  // a failed rank waits for nothing more
      } else {
        const auto n = r.get<std::uint64_t>();
        for (std::uint64_t k = 0; k < n; ++k) {
          const auto i = r.get<std::uint64_t>();
          deliver(static_cast<std::size_t>(i), r.getString());
        }
        std::vector<std::size_t> chunk = queue.take();
        ByteWriter w;
        if (failure) {
          sendBytes(encodeFailure(static_cast<std::uint8_t>(WorkKind::failure), *failure), st.MPI_SOURCE, tag_work);
          --serving;
        } else if (chunk.empty()) {
          w.put(static_cast<std::uint8_t>(WorkKind::done));
          sendBytes(w.bytes(), st.MPI_SOURCE, tag_work);
          --serving;
        } else {
          w.put(static_cast<std::uint8_t>(WorkKind::chunk)).put<std::uint64_t>(chunk.size());
          for (std::size_t i : chunk) w.put<std::uint64_t>(i);
          sendBytes(w.bytes(), st.MPI_SOURCE, tag_work);
        }
      }
    }
    if (serving == 0 && local_done) {
      const std::lock_guard<std::mutex> lock(local_m);
      if (local_results.empty() && !local_failure) break;
      continue;
    }
    if (busy) {
      sleep = kPollSleepMin;
    } else {
      std::this_thread::sleep_for(sleep);
      sleep = std::min(2 * sleep, kPollSleepMax);
    }
  }
  local.join();
  if (failure) throw DistributedFailure(failure->code, failure->line, failure->rank);
  return true;
}

bool runWorker(const WorkFunction& work, int threads, int parity) {
  const int tag_ask = kTagAsk[parity], tag_work = kTagWork[parity];
  tbb::task_arena arena(threads);
  ByteWriter results;
  results.put(static_cast<std::uint8_t>(AskKind::results)).put<std::uint64_t>(0);
  while (true) {
    sendBytes(results.bytes(), 0, tag_ask);
    MPI_Status st;
    const std::string msg = recvBytes(0, tag_work, st);
    ByteReader r(msg);
    const auto kind = static_cast<WorkKind>(r.get<std::uint8_t>());
    if (kind == WorkKind::done) return false;
    if (kind == WorkKind::failure) {
      const Failure f = decodeFailure(r);
      throw DistributedFailure(f.code, f.line, f.rank);
    }
    const auto n = r.get<std::uint64_t>();
    std::vector<std::size_t> chunk(n);
    for (std::size_t& i : chunk) i = static_cast<std::size_t>(r.get<std::uint64_t>());
    std::vector<std::string> out;
    try {
      out = evaluateChunk(arena, chunk, work);
    } catch (...) {
      const Failure f = classify(std::current_exception());
      // Rank 0 counts this rank as finished: it sends nothing more to it.
      sendBytes(encodeFailure(static_cast<std::uint8_t>(AskKind::failure), f), 0, tag_ask);
      throw DistributedFailure(f.code, f.line, f.rank);
    }
    results = ByteWriter();
    results.put(static_cast<std::uint8_t>(AskKind::results)).put<std::uint64_t>(chunk.size());
    for (std::size_t k = 0; k < chunk.size(); ++k) results.put<std::uint64_t>(chunk[k]).putString(out[k]);
  }
}

}  // namespace

int workThreads(const WorkOptions& options) {
  // TBB warns on stderr when an arena asks for more threads than it may run (its default
  // concurrency: the cores this process may use): a larger request is clamped before TBB sees it.
  if (options.threads > 0) return std::min(options.threads, std::max(1, tbb::info::default_concurrency()));
  // The node's cores shared among its ranks, and no more than this process may run on: a
  // launcher that binds each rank to its cores (mpirun binds to a core by default) limits TBB's
  // own default_concurrency() to them.
  const unsigned cores = std::thread::hardware_concurrency();
  const int share = std::max(1, static_cast<int>(cores > 0 ? cores : 1) / std::max(1, nodeSize()));
  return std::max(1, std::min(share, tbb::info::default_concurrency()));
}

void setFailureClassifier(FailureClassifier c) { classifier() = c ? std::move(c) : FailureClassifier(defaultClassify); }

bool runDistributed(const std::vector<std::size_t>& todo, const WorkFunction& work, const ResultFunction& on_result,
                    const WorkOptions& options) {
  const int threads = workThreads(options);
  if (!distributing()) return runThreads(todo, work, on_result, threads);
  const int parity = static_cast<int>(nextPhase()++ % 2);
  return worldRank() == 0 ? runRoot(todo, work, on_result, threads, options.max_chunk, parity)
                          : runWorker(work, threads, parity);
}

void checkOnRoot(const std::function<void()>& check) {
  if (!distributing()) return check();
  std::string msg;
  std::optional<Failure> failure;
  if (worldRank() == 0) {
    try {
      check();
    } catch (...) {
      failure = classify(std::current_exception());
    }
    msg = failure ? encodeFailure(1, *failure) : std::string(1, '\0');
    for (int r = 1; r < worldSize(); ++r) sendBytes(msg, r, kTagCheck);
  } else {
    MPI_Status st;
    msg = recvBytes(0, kTagCheck, st);
    ByteReader r(msg);
    if (r.get<std::uint8_t>() != 0) failure = decodeFailure(r);
  }
  if (failure) throw DistributedFailure(failure->code, failure->line, failure->rank);
}

}  // namespace dynlift
