// Successive runDistributed() calls under mpirun, run by mpi_test for several rank counts: a
// study's phases, of item counts below, equal to and above the ranks, with chunks of one item
// and automatic chunks. Each result names its call and index; rank 0 checks that every index
// of every call arrives exactly once with its own call's result, prints "ok" and exits 0, or
// prints the first mismatch and exits 1. The items take a few milliseconds at most, unevenly,
// so that ranks finish a call at different times.
//   mpirun -n R build/tests/distribute_phases
#include <chrono>
#include <cstdio>
#include <numeric>
#include <string>
#include <thread>
#include <vector>

#include "verify/distribute/mpi_session.h"
#include "verify/distribute/work_distribution.h"

int main(int argc, char** argv) {
  dynlift::MpiSession mpi(&argc, &argv);
  // Fewer items than ranks (0, 1, 2), about as many, and more: in every order of size.
  const std::vector<std::size_t> sizes = {23, 1, 2, 0, 24, 3, 7, 1, 30, 2, 8, 12, 1};
  std::string error;
  for (std::size_t max_chunk : {std::size_t{1}, std::size_t{0}}) {
    for (std::size_t call = 0; call < sizes.size(); ++call) {
      std::vector<std::size_t> todo(sizes[call]);
      std::iota(todo.begin(), todo.end(), 0);
      const std::string tag = std::to_string(max_chunk) + "/" + std::to_string(call) + "/";
      const auto work = [&](std::size_t i) {
        // Uneven costs, so that one rank is done with a call while another still computes.
        std::this_thread::sleep_for(std::chrono::microseconds(((i * 7 + call) % 5) * 400));
        return tag + std::to_string(i);
      };
      std::vector<int> seen(todo.size(), 0);
      const auto on_result = [&](std::size_t i, const std::string& r) {
        if (!error.empty()) return;
        if (i >= seen.size())
          error = "call " + tag + ": index " + std::to_string(i) + " out of range (" + r + ")";
        else if (seen[i]++ > 0)
          error = "call " + tag + ": index " + std::to_string(i) + " delivered twice";
        else if (r != tag + std::to_string(i))
          error = "call " + tag + ": index " + std::to_string(i) + " got " + r;
      };
      const bool root = dynlift::runDistributed(todo, work, on_result, dynlift::WorkOptions{1, max_chunk});
      if (root && error.empty())
        for (std::size_t i = 0; i < seen.size(); ++i)
          if (seen[i] != 1) {
            error = "call " + tag + ": index " + std::to_string(i) + " never delivered";
            break;
          }
    }
  }
  const int code = error.empty() ? 0 : 1;
  if (dynlift::isRootRank()) std::printf("%s\n", error.empty() ? "ok" : error.c_str());
  std::string line;
  return mpi.finish(code, line);
}
