// `dynlift robustness` on real forward lifts (a few samples, without boundary searches): the
// outputs, a process killed by SIGKILL and resumed ending with the same bytes, and the same
// bytes under mpirun -n 1, 2 and 3 (3 oversubscribe this 2-core machine). Open MPI refuses to
// run as root unless told: the variables are set on each mpirun's command line, never globally.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/run_command.h"

namespace dynlift {
namespace {

namespace fs = std::filesystem;

// Four lifts of ~1 s CPU each; a hang must not pass.
constexpr double kTimeout = 300;
const std::string kStudy = "robustness --samples 4 --seed 7 --boundary-steps 0";

std::string outputs(const std::string& dir) {
  return testing::readFile(dir + "/robustness.csv") + "\n--\n" + testing::readFile(dir + "/robustness_summary.json");
}

TEST(RobustnessCli, ResumeAfterSigkillAndMpiRanksGiveThePlainRunsBytes) {
  const std::string base = testing::tempDir("robustness_cli");
  const testing::CommandResult plain = testing::runDynliftTimed(kStudy + " --jobs 2 --out " + base + "/plain", kTimeout);
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_EQ(plain.out.find("dynlift robustness: 4 samples"), 0u) << plain.out;
  EXPECT_FALSE(fs::exists(base + "/plain/robustness.checkpoint"));  // removed once the outputs are written
  const std::string reference = outputs(base + "/plain");
  const nlohmann::json j = nlohmann::json::parse(testing::readFile(base + "/plain/robustness_summary.json"));
  for (const char* k : {"samples", "seed", "success_probability", "ci95", "by_outcome", "sensitivity"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["samples"], 4);
  // CSV: header + 4 rows, one column per uncertain key of the built-in table.
  const std::string csv = testing::readFile(base + "/plain/robustness.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);

  // Killed (SIGKILL) once the checkpoint holds a sample, then resumed: the same bytes.
  const std::string k = base + "/killed";
  const testing::CommandResult killed = testing::runShellTimed(
      std::string(DYNLIFT_BINARY) + " " + kStudy + " --jobs 1 --out " + k + " & p=$!; " +
          "while [ \"$(cat " + k + "/robustness.checkpoint 2>/dev/null | wc -l)\" -lt 2 ]; do sleep 0.05; done; " +
          "kill -9 $p; wait $p; exit 0",
      kTimeout);
  ASSERT_EQ(killed.exit_code, 0) << killed.err;
  ASSERT_TRUE(fs::exists(k + "/robustness.checkpoint"));
  ASSERT_FALSE(fs::exists(k + "/robustness.csv"));
  const testing::CommandResult refused = testing::runDynliftTimed(kStudy + " --out " + k, kTimeout);
  EXPECT_EQ(refused.exit_code, 2);  // a checkpoint without --resume
  EXPECT_EQ(refused.errLines(), 1) << refused.err;
  const testing::CommandResult resumed = testing::runDynliftTimed(kStudy + " --resume --out " + k, kTimeout);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(resumed.out.find("(0 resumed)"), std::string::npos) << resumed.out;
  EXPECT_EQ(outputs(k), reference);

  for (int ranks : {1, 2, 3}) {
    const std::string out = base + "/n" + std::to_string(ranks);
    const testing::CommandResult r = testing::runShellTimed(
        std::string("OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 ") + DYNLIFT_MPIEXEC +
            " -q --oversubscribe -n " + std::to_string(ranks) + " " + DYNLIFT_BINARY + " " + kStudy + " --out " + out,
        kTimeout);
    ASSERT_EQ(r.exit_code, 0) << ranks << " ranks: " << r.err;
    EXPECT_EQ(r.out.find("dynlift robustness:", 1), std::string::npos) << "one report, from rank 0: " << r.out;
    EXPECT_EQ(outputs(out), reference) << ranks << " ranks";
  }
  fs::remove_all(base);
}

}  // namespace
}  // namespace dynlift
