// `dynlift robustness` on real forward lifts (a few samples): the outputs, a process killed by
// SIGKILL and resumed ending with the same bytes, and the same bytes under mpirun -n 1, 2 and 3
// (3 oversubscribe this 2-core machine), and with boundary searches under 3, 4 and 7 ranks.
// Open MPI refuses to run as root unless told: the variables are set on each mpirun's command
// line, never globally.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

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

// The boundary searches under more ranks than work items: a study of one uncertain key has two
// boundary searches and here three samples, fewer than the worker ranks of 4 and 7 ranks, and
// ranks that finish the samples early ask for boundary work while others still lift. Every rank
// count gives the plain run's bytes, with 0, 1 and 2 halvings, in bounded time (a hang fails).
TEST(RobustnessCli, BoundarySearchesUnderMoreRanksThanItemsGiveThePlainRunsBytes) {
  const std::string base = testing::tempDir("robustness_ranks");
  // The built-in scenario with an uncertainty table of one key (the table is the file's last).
  std::string toml = testing::readFile(std::string(DYNLIFT_SOURCE_DIR) + "/data/hrp2_box.toml");
  const std::size_t table = toml.find("\n[uncertainty]\n");
  ASSERT_NE(table, std::string::npos);
  toml = toml.substr(0, table) + "\n[uncertainty]\nobject.mass = \"uniform 10%\"\n";
  const std::string scenario = base + "/one_key.toml";
  { std::ofstream(scenario, std::ios::binary) << toml; }
  const auto mpirun = [&](int ranks, const std::string& args) {
    return testing::runShellTimed(std::string("OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 ") +
                                      DYNLIFT_MPIEXEC + " -q --oversubscribe -n " + std::to_string(ranks) + " " +
                                      DYNLIFT_BINARY + " " + args,
                                  kTimeout);
  };
  // A few lifts each: 3 samples, and with K halvings at most 2 x (K + 1) + 1 boundary lifts.
  const std::vector<std::pair<int, std::vector<int>>> cases = {{0, {4}}, {1, {3, 4, 7}}, {2, {3}}};
  for (const auto& [steps, rank_counts] : cases) {
    const std::string study = "robustness --scenario " + scenario + " --samples 3 --seed 9173 --mode exact " +
                              "--boundary-steps " + std::to_string(steps);
    const std::string plain_dir = base + "/plain" + std::to_string(steps);
    const testing::CommandResult plain = testing::runDynliftTimed(study + " --out " + plain_dir, kTimeout);
    ASSERT_EQ(plain.exit_code, 0) << plain.err;
    const std::string reference = outputs(plain_dir);
    const nlohmann::json j = nlohmann::json::parse(testing::readFile(plain_dir + "/robustness_summary.json"));
    // Not vacuous: with halvings both directions of the key were searched, without them none.
    ASSERT_TRUE(j.contains("boundaries"));
    EXPECT_EQ(j["boundaries"].size(), steps > 0 ? 2u : 0u) << steps << " halvings";
    for (int ranks : rank_counts) {
      const std::string out = base + "/s" + std::to_string(steps) + "n" + std::to_string(ranks);
      const testing::CommandResult r = mpirun(ranks, study + " --out " + out);
      ASSERT_EQ(r.exit_code, 0) << ranks << " ranks, " << steps << " halvings: " << r.err;
      EXPECT_FALSE(r.timed_out) << ranks << " ranks, " << steps << " halvings";
      EXPECT_EQ(r.err, "") << ranks << " ranks, " << steps << " halvings";
      EXPECT_EQ(outputs(out), reference) << ranks << " ranks, " << steps << " halvings";
    }
  }
  fs::remove_all(base);
}

// FNV-1a 64, written out here: the checkpoint's checksum and study hash, computed independently.
std::string fnvHex(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : text) h = (h ^ c) * 0x100000001b3ULL;
  char b[20];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(h));
  return b;
}

std::vector<std::string> linesOf(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l + "\n");
  return out;
}

// A study killed once its checkpoint holds one record: the checkpoint's lines.
std::vector<std::string> killedAfterOneRecord(const std::string& study, const std::string& dir) {
  const testing::CommandResult killed = testing::runShellTimed(
      std::string(DYNLIFT_BINARY) + " " + study + " --jobs 1 --out " + dir + " & p=$!; " +
          "while [ \"$(cat " + dir + "/robustness.checkpoint 2>/dev/null | wc -l)\" -lt 2 ]; do sleep 0.05; done; " +
          "kill -9 $p; wait $p; exit 0",
      kTimeout);
  EXPECT_EQ(killed.exit_code, 0) << killed.err;
  return linesOf(testing::readFile(dir + "/robustness.checkpoint"));
}

// A record of another study (another seed) or a record that is not physical is refused on
// --resume with one line, exit 2, and the checkpoint left as it is; the study's own records
// resume (the falsifier).
TEST(RobustnessCli, ResumeRefusesAForeignOrUnphysicalRecord) {
  const std::string base = testing::tempDir("robustness_records");
  const std::string study7 = "robustness --samples 2 --seed 7 --boundary-steps 0";
  const std::vector<std::string> seven = killedAfterOneRecord(study7, base + "/seven");
  const std::vector<std::string> eight =
      killedAfterOneRecord("robustness --samples 2 --seed 8 --boundary-steps 0", base + "/eight");
  ASSERT_GE(seven.size(), 2u);
  ASSERT_GE(eight.size(), 2u);
  const std::string dir = base + "/spliced", path = dir + "/robustness.checkpoint";
  fs::create_directories(dir);
  const auto resumeWith = [&](const std::string& text) {
    { std::ofstream(path, std::ios::binary) << text; }
    const testing::CommandResult r = testing::runDynliftTimed(study7 + " --resume --out " + dir, kTimeout);
    if (r.exit_code != 0) EXPECT_EQ(testing::readFile(path), text) << "a refused checkpoint is left as it is";
    return r;
  };
  testing::CommandResult r = resumeWith(seven[0] + eight[1]);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.errLines(), 1) << r.err;
  EXPECT_NE(r.err.find("record at line 2 belongs to another study"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");

  // The header's hash is the record's study field: a forger who knows the format can write a
  // record with a valid checksum, and it is still held to the physical rules.
  const std::string study_field = " study=" + fnvHex(seven[0]);
  ASSERT_NE(seven[1].find(study_field), std::string::npos) << seven[1];
  std::string payload = seven[1].substr(0, seven[1].find(study_field));
  // index success classes values... measures...: success=1 next to foot_hopped, a NaN measure.
  std::istringstream fields(payload);
  std::vector<std::string> t;
  for (std::string f; fields >> f;) t.push_back(f);
  ASSERT_GT(t.size(), 4u);
  t[1] = "1";
  t[2] = "foot_hopped";
  t.back() = "nan";
  std::string forged;
  for (const std::string& f : t) forged += (forged.empty() ? "" : " ") + f;
  forged += study_field;
  r = resumeWith(seven[0] + forged + " check=" + fnvHex(forged) + "\n");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.errLines(), 1) << r.err;
  EXPECT_NE(r.err.find("record at line 2 is not a physical record"), std::string::npos) << r.err;

  // The falsifier: the study's own record resumes and the study completes.
  r = resumeWith(seven[0] + seven[1]);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("(1 resumed)"), std::string::npos) << r.out;
  fs::remove_all(base);
}

// Bad input leaves no folder and no checkpoint: the same command run again gives the same
// error, not "holds the checkpoint of an unfinished study".
TEST(RobustnessCli, ARefusedStudyLeavesNothingBehind) {
  const std::string base = testing::tempDir("robustness_refused");
  for (const char* mass : {"45", "45", "60"}) {
    const testing::CommandResult r = testing::runDynliftTimed(
        std::string("robustness --samples 2 --seed 1 --boundary-steps 0 --set object.mass=") + mass + " --out " + base + "/x",
        kTimeout);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(r.errLines(), 1) << r.err;
    EXPECT_EQ(r.err.find("unfinished study"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(base + "/x")) << mass;
  }
  fs::remove_all(base);
}
}  // namespace
}  // namespace dynlift
