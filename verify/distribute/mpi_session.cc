#include "verify/distribute/mpi_session.h"

#include <chrono>
#include <cstdlib>
#include <stdexcept>
#include <thread>

#include <mpi.h>

namespace dynlift {

namespace {

bool g_active = false;
int g_rank = 0;
int g_size = 1;
int g_node_size = 1;
bool g_root_alone = false;

// Rank 0's own failure outranks the others' in the exit agreement: it printed the line.
constexpr int kRootFailureBias = 1000;
// How long rank 0, when it failed, waits for the other ranks to reach the exit agreement before
// MPI_Abort: they are either there already (they finished their work, or saw the failure) or
// wait for work that will not come.
constexpr auto kRootFailureWait = std::chrono::seconds(5);
// Ranks waiting in the agreement poll it, so that they do not spin on a core rank 0 needs.
constexpr auto kAgreementPoll = std::chrono::milliseconds(1);

}  // namespace

bool launchedByMpiLauncher() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(name)) return true;
  return false;
}

MpiSession::MpiSession(int* argc, char*** argv) {
  if (!launchedByMpiLauncher()) return;
  int provided = 0;
  MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
  active_ = g_active = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_size);
  MPI_Comm node;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, g_rank, MPI_INFO_NULL, &node);
  MPI_Comm_size(node, &g_node_size);
  MPI_Comm_free(&node);
  if (provided < MPI_THREAD_FUNNELED)
    throw std::runtime_error("MPI provides thread level " + std::to_string(provided) +
                             ": dynlift needs MPI_THREAD_FUNNELED (threads compute, the main thread communicates)");
}

MpiSession::~MpiSession() {
  if (!active_) return;
  g_active = false;
  MPI_Finalize();
}

int MpiSession::finish(int code, std::string& line) {
  if (!active_ || finished_ || g_size == 1) return code;
  finished_ = true;
  int mine[2] = {g_rank == 0 && code != 0 ? kRootFailureBias + code : code, g_rank};
  int agreed[2] = {0, 0};
  MPI_Request request;
  MPI_Iallreduce(mine, agreed, 1, MPI_2INT, MPI_MAXLOC, MPI_COMM_WORLD, &request);
  const auto deadline = std::chrono::steady_clock::now() + kRootFailureWait;
  for (int done = 0;;) {
    MPI_Test(&request, &done, MPI_STATUS_IGNORE);
    if (done) break;
    if (g_rank == 0 && code != 0 && std::chrono::steady_clock::now() > deadline) MPI_Abort(MPI_COMM_WORLD, code);
    std::this_thread::sleep_for(kAgreementPoll);
  }
  const int status = agreed[0] >= kRootFailureBias ? agreed[0] - kRootFailureBias : agreed[0];
  if (g_rank == 0 && code == 0 && status != 0)
    line = "dynlift: error: MPI rank " + std::to_string(agreed[1]) + " failed with exit status " +
           std::to_string(status) + "\n";
  return status;
}

bool mpiActive() { return g_active; }
int worldRank() { return g_rank; }
int worldSize() { return g_size; }
int nodeSize() { return g_node_size; }
bool isRootRank() { return g_rank == 0; }
void runOnRootAlone() { g_root_alone = true; }
bool distributing() { return g_active && g_size > 1 && !g_root_alone; }
int distributedRanks() { return distributing() ? g_size : 1; }

}  // namespace dynlift
