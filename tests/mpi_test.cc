// The dynlift binary under Open MPI's mpirun: outputs byte-identical to a plain run for 1, 2 and 3
// ranks (3 oversubscribe this 2-core machine), only rank 0 writing, and a failure on any rank
// ending every rank with one status and one stderr line, in bounded time; and the layer's
// successive calls under 1 to 7 ranks (distribute_phases).
//
// Open MPI refuses to run as root unless told; the variables are set on each mpirun's command
// line here, never in this process or globally. `mpirun -q` keeps mpirun's own banner about a
// non-zero exit off stderr, so that stderr holds dynlift's one line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <mpi.h>
#include <nlohmann/json.hpp>

#include "tests/run_command.h"
#include "verify/distribute/mpi_session.h"

namespace dynlift {
namespace {

namespace fs = std::filesystem;

const std::string kSweep = "sweep --x object.grasp.x=0.3:0.9:13 --y object.mass=0.5:30:7 --mode exact";
// A one-axis sweep: sweep_line instead of the heat map, and points of the articulated model.
const std::string kLine = "sweep --x object.mass=1:8:5 --model articulated";
// Start-up of a few ranks and the work must end well within this (a hang must not pass).
constexpr double kTimeout = 60;

// In a sanitizer build LeakSanitizer would report Open MPI's own allocations at exit; the plain
// runs of the same commands keep dynlift's leak checks.
std::string mpirun(int ranks) {
  return std::string("OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 "
                     "ASAN_OPTIONS=\"${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0\" ") +
         DYNLIFT_MPIEXEC +
         " -q --oversubscribe -n " + std::to_string(ranks);
}

testing::CommandResult runUnder(int ranks, const std::string& args, const std::string& env = "") {
  return testing::runShellTimed(env + " " + mpirun(ranks) + " " + DYNLIFT_BINARY + " " + args, kTimeout);
}

// Every file of a folder; the summary without its timing and thread count (which describe the
// run, not the result: two plain runs differ there too).
std::map<std::string, std::string> folder(const std::string& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    std::string bytes = testing::readFile(e.path().string());
    if (e.path().filename() == "sweep_summary.json") {
      nlohmann::json j = nlohmann::json::parse(bytes);
      for (const char* k : {"seconds", "seconds_per_point", "threads"}) {
        EXPECT_TRUE(j.contains(k)) << k;
        j.erase(k);
      }
      bytes = j.dump();
    }
    files[e.path().filename().string()] = bytes;
  }
  return files;
}

void expectSameOutputs(const std::string& args, const std::string& tag) {
  const std::string base = testing::tempDir("mpi_" + tag);
  const testing::CommandResult plain = testing::runDynliftTimed(args + " --out " + base + "/plain", kTimeout);
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  const auto reference = folder(base + "/plain");
  ASSERT_GE(reference.size(), 5u);  // CSV, summary, the figure's CSV, script, SVG, PNG
  for (int ranks : {1, 2, 3}) {
    const std::string out = base + "/n" + std::to_string(ranks);
    const testing::CommandResult r = runUnder(ranks, args + " --out " + out);
    ASSERT_EQ(r.exit_code, 0) << ranks << " ranks: " << r.err;
    EXPECT_EQ(r.err, "") << ranks << " ranks";
    // One report on stdout, from rank 0.
    EXPECT_EQ(r.out.find("dynlift sweep:"), 0u) << r.out;
    EXPECT_EQ(r.out.find("dynlift sweep:", 1), std::string::npos) << r.out;
    if (ranks > 1) {
      EXPECT_NE(r.out.find(std::to_string(ranks) + " MPI ranks"), std::string::npos) << r.out;
    }
    const auto got = folder(out);
    EXPECT_EQ(got.size(), reference.size()) << ranks << " ranks";
    for (const auto& [name, bytes] : reference) {
      ASSERT_TRUE(got.count(name)) << name << " missing with " << ranks << " ranks";
      EXPECT_TRUE(got.at(name) == bytes) << name << " differs with " << ranks << " ranks";
    }
  }
  fs::remove_all(base);
}

TEST(Mpi, SweepOutputsAreByteIdenticalForOneTwoThreeRanks) { expectSameOutputs(kSweep, "sweep"); }

TEST(Mpi, ArticulatedLineSweepIsByteIdenticalForOneTwoThreeRanks) { expectSameOutputs(kLine, "line"); }

TEST(Mpi, ThreadsPerRankDoNotChangeTheCsv) {
  const std::string base = testing::tempDir("mpi_threads");
  const testing::CommandResult a = testing::runDynliftTimed(kSweep + " --threads 1 --out " + base + "/a", kTimeout);
  const testing::CommandResult b =
      runUnder(2, kSweep + " --threads 2 --out " + base + "/b", "");  // 2 ranks x 2 threads on 2 cores
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_TRUE(testing::readFile(base + "/a/sweep.csv") == testing::readFile(base + "/b/sweep.csv"));
  fs::remove_all(base);
}

// Every file of optimize's folder, optimize.json without its wall time.
std::map<std::string, std::string> optimizeFolder(const std::string& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    std::string bytes = testing::readFile(e.path().string());
    if (e.path().filename() == "optimize.json") {
      nlohmann::json j = nlohmann::json::parse(bytes);
      EXPECT_TRUE(j.contains("wall_time"));
      j.erase("wall_time");
      bytes = j.dump();
    }
    files[fs::relative(e.path(), dir).string()] = bytes;
  }
  return files;
}

// optimize --independent-starts: the starts spread over ranks and threads, the same files.
TEST(Mpi, OptimizeIndependentStartsAreByteIdenticalForAnyRanksAndThreads) {
  const std::string args = "optimize --independent-starts --starts 4 --max-evals 60";
  const std::string base = testing::tempDir("mpi_opt");
  const testing::CommandResult plain = testing::runDynliftTimed(args + " --threads 1 --out " + base + "/plain", kTimeout);
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  const auto reference = optimizeFolder(base + "/plain");
  ASSERT_EQ(reference.size(), 6u);  // optimize.json, optimized.toml, {default,optimum}/{motion.csv,summary.json}
  const testing::CommandResult two = testing::runDynliftTimed(args + " --threads 2 --out " + base + "/t2", kTimeout);
  ASSERT_EQ(two.exit_code, 0) << two.err;
  EXPECT_TRUE(optimizeFolder(base + "/t2") == reference) << "2 threads";
  for (int ranks : {1, 2, 3}) {
    const std::string out = base + "/n" + std::to_string(ranks);
    const testing::CommandResult r = runUnder(ranks, args + " --out " + out);
    ASSERT_EQ(r.exit_code, 0) << ranks << " ranks: " << r.err;
    EXPECT_EQ(r.err, "");
    EXPECT_EQ(r.out.find("wrote " + out), r.out.rfind("wrote " + out)) << "printed once: " << r.out;
    const auto got = optimizeFolder(out);
    EXPECT_EQ(got.size(), reference.size());
    for (const auto& [name, bytes] : reference) EXPECT_TRUE(got.count(name) && got.at(name) == bytes) << name << ", " << ranks << " ranks";
  }
  fs::remove_all(base);
}

// A worker rank's failure (the layer's test hook makes every item of that rank throw): every
// rank ends with the status of that failure, rank 0 prints its one line, nothing is written.
TEST(Mpi, AFailingWorkerRankEndsEveryRankWithOneLine) {
  for (int ranks : {2, 3}) {
    const std::string out = testing::tempDir("mpi_fail") + "/out";
    const testing::CommandResult r = runUnder(ranks, kSweep + " --out " + out, "DYNLIFT_TEST_FAIL_RANK=1");
    EXPECT_FALSE(r.timed_out);
    EXPECT_EQ(r.exit_code, 4) << r.err;
    EXPECT_EQ(r.errLines(), 1) << r.err;
    EXPECT_NE(r.err.find("dynlift: error: numerical failure: injected failure of work item"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("on rank 1"), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_FALSE(fs::exists(out));
    fs::remove_all(fs::path(out).parent_path());
  }
}

TEST(Mpi, AFailureOnRankZeroEndsEveryRank) {
  const testing::CommandResult r = runUnder(2, kSweep + " --out /tmp/dynlift_mpi_never", "DYNLIFT_TEST_FAIL_RANK=0");
  EXPECT_FALSE(r.timed_out);
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_EQ(r.errLines(), 1) << r.err;
  EXPECT_NE(r.err.find("on rank 0"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists("/tmp/dynlift_mpi_never"));
}

// Bad input is seen by every rank alike; a refused output folder by rank 0 alone, before the work.
TEST(Mpi, BadInputIsOneLineAndExitTwo) {
  const std::string dir = testing::tempDir("mpi_badout");
  const std::string file = dir + "/a_file";
  { std::ofstream(file) << "x"; }
  for (const std::string& args : {kSweep + " --set object.mass=-1 --out " + dir + "/o", kSweep + " --out " + file,
                                  std::string("sweep --x object.colour=1:2:3 --out ") + dir + "/o"}) {
    const testing::CommandResult r = runUnder(3, args);
    EXPECT_FALSE(r.timed_out) << args;
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    EXPECT_EQ(r.errLines(), 1) << args << ": " << r.err;
    EXPECT_EQ(r.out, "") << args;
  }
  EXPECT_FALSE(fs::exists(dir + "/o"));
  EXPECT_EQ(testing::readFile(file), "x");
  fs::remove_all(dir);
}

// Rank 0 fails after the work, writing its outputs (a figure script gnuplot refuses): the other
// ranks, already done, end with rank 0's status.
TEST(Mpi, AFailureWhileRankZeroWritesEndsEveryRankWithItsStatus) {
  const std::string dir = testing::tempDir("mpi_gp");
  fs::create_directories(dir + "/gp");
  { std::ofstream(dir + "/gp/sweep_heatmap.gp") << "this is not gnuplot\n"; }
  const testing::CommandResult r = runUnder(3, kSweep + " --out " + dir + "/o", "DYNLIFT_FIGURES_DIR=" + dir + "/gp");
  EXPECT_FALSE(r.timed_out);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_EQ(r.errLines(), 1) << r.err;
  EXPECT_NE(r.err.find("gnuplot failed on sweep_heatmap"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/o"));
  fs::remove_all(dir);
}

// A study's phases are successive runDistributed() calls, and a rank done with one call asks for
// the next one's work while rank 0 still serves the others. distribute_phases makes 26 calls of
// 0 to 30 items (fewer items than ranks among them, chunks of one and automatic) and checks that
// every index of every call arrives once with its own call's result. Before the calls' messages
// were kept apart, 3 and 4 ranks failed it; 1 and 2 ranks passed, as the studies did.
TEST(Mpi, SuccessiveCallsDeliverEveryIndexOnceForAnyRankCount) {
  for (int ranks : {1, 2, 3, 4, 7}) {
    const testing::CommandResult r =
        testing::runShellTimed(mpirun(ranks) + " " + DYNLIFT_PHASES, kTimeout);
    EXPECT_EQ(r.exit_code, 0) << ranks << " ranks: " << r.out << r.err;
    EXPECT_EQ(r.out, "ok\n") << ranks << " ranks";
    EXPECT_EQ(r.err, "") << ranks << " ranks";
  }
}

// A command that does not distribute runs on rank 0 alone: one result on stdout, the plain one.
TEST(Mpi, OtherCommandsRunOnRankZeroAlone) {
  const testing::CommandResult plain = testing::runDynliftTimed("design --json --mode exact", kTimeout);
  const testing::CommandResult r = runUnder(3, "design --json --mode exact");
  ASSERT_EQ(plain.exit_code, 0);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(r.out, plain.out);
  const testing::CommandResult bad = runUnder(2, "design --set object.mass=-1");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(bad.errLines(), 1) << bad.err;
}

// Without a launcher the session leaves MPI alone: MPI_Initialized (callable before MPI_Init)
// stays false. ctest starts this binary directly.
TEST(Mpi, NoLauncherNoMpi) {
  ASSERT_FALSE(launchedByMpiLauncher());
  int argc = 0;
  char** argv = nullptr;
  {
    MpiSession session(&argc, &argv);
    EXPECT_FALSE(session.active());
    EXPECT_FALSE(mpiActive());
    int initialized = 1;
    MPI_Initialized(&initialized);
    EXPECT_EQ(initialized, 0);
    std::string line;
    EXPECT_EQ(session.finish(3, line), 3);
    EXPECT_EQ(line, "");
  }
  int finalized = 1;
  MPI_Finalized(&finalized);
  EXPECT_EQ(finalized, 0);
}

}  // namespace
}  // namespace dynlift
