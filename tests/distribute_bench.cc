// The cost of the work-distribution layer itself, run by hand under mpirun (not by ctest):
//   mpirun -n 2 build/tests/distribute_bench [ITEMS] [WORK_US]
// Each item spins WORK_US microseconds (0: returns at once) and returns 64 bytes. Rank 0 prints,
// for chunks of 1 item (one request/reply round trip per item) and automatic chunks: wall time,
// items per second, the time per item beyond the work itself, and (chunks of 1) the time of
// one request/reply round trip between a worker rank and rank 0.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <string>
#include <vector>

#include "verify/distribute/mpi_session.h"
#include "verify/distribute/work_distribution.h"

int main(int argc, char** argv) {
  dynlift::MpiSession mpi(&argc, &argv);
  const std::size_t items = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 20000;
  const double work_us = argc > 2 ? std::strtod(argv[2], nullptr) : 0;
  std::vector<std::size_t> todo(items);
  std::iota(todo.begin(), todo.end(), 0);
  const auto work = [&](std::size_t i) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double, std::micro>(work_us);
    while (std::chrono::steady_clock::now() < until) {
    }
    std::string r(64, static_cast<char>('a' + i % 26));
    r[0] = dynlift::worldRank() == 0 ? '0' : 'w';  // who evaluated it
    return r;
  };
  for (std::size_t max_chunk : {std::size_t{1}, std::size_t{0}}) {
    std::size_t received = 0, remote = 0;
    const auto t0 = std::chrono::steady_clock::now();
    const bool root = dynlift::runDistributed(
        todo, work, [&](std::size_t, const std::string& r) { ++received, remote += r[0] == 'w'; }, dynlift::WorkOptions{1, max_chunk});
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (root) {
      const int ranks = dynlift::distributedRanks();
      // Ideal: items x work / ranks; the rest is the layer's (and the idle tail's).
      const double ideal = items * work_us * 1e-6 / ranks;
      std::printf("ranks %d, chunk %s: %zu items of %.0f us in %.4f s: %.0f items/s, %.2f us per item beyond the work "
                  "(%.2f us of one rank per item); %zu items on other ranks",
                  ranks, max_chunk == 1 ? "1" : "auto", received, work_us, s, items / s, 1e6 * (s - ideal) / items,
                  1e6 * (s - ideal) * ranks / items, remote);
      // With chunks of 1, a worker's items are one round trip each: request, reply, the work.
      if (max_chunk == 1 && remote > 0 && ranks > 1)
        std::printf(", %.1f us per round trip of a worker (work included)", 1e6 * s * (ranks - 1) / remote);
      std::printf("\n");
    }
  }
  std::string line;
  return mpi.finish(0, line);
}
