// One vocabulary: every verdict string that simulate, simulate --forward, sweep, optimize and
// robustness write is a name of LiftVerdictClass (model/lift_verdict.h). The report and the
// page are checked by report_test and the browser tests with the same rule.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "model/lift_verdict.h"
#include "tests/run_command.h"

namespace dynlift {
namespace {

bool inVocabulary(const std::string& name) {
  LiftVerdictClass c;
  return parseLiftVerdictClass(name, &c);
}

// Every string under a key `verdict`, `class` (inside a verdict) or `run_verdict`, anywhere.
void collect(const nlohmann::json& j, bool in_verdict, std::vector<std::string>& out) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      const bool verdictish = it.key() == "verdict" || it.key() == "run_verdict";
      if (verdictish && it->is_string()) out.push_back(it->get<std::string>());
      if (in_verdict && it.key() == "class" && it->is_string()) out.push_back(it->get<std::string>());
      collect(*it, in_verdict || verdictish || it.key() == "models", out);
    }
  } else if (j.is_array()) {
    for (const nlohmann::json& e : j) collect(e, in_verdict, out);
  }
}

std::string readFile(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The values of one CSV column (no quoting in dynlift's CSVs).
std::vector<std::string> column(const std::string& csv, const std::string& name) {
  std::istringstream in(csv);
  std::string line, cell;
  std::getline(in, line);
  std::vector<std::string> head;
  for (std::istringstream h(line); std::getline(h, cell, ',');) head.push_back(cell);
  const auto at = std::find(head.begin(), head.end(), name) - head.begin();
  std::vector<std::string> out;
  while (std::getline(in, line)) {
    std::istringstream r(line);
    for (long k = 0; std::getline(r, cell, ','); ++k)
      if (k == at) out.push_back(cell);
  }
  return out;
}

TEST(VerdictVocabulary, EveryOutputSpeaksTheOneVocabulary) {
  const std::filesystem::path dir = ::testing::TempDir() + "verdict_vocabulary";
  std::filesystem::remove_all(dir);
  std::vector<std::string> found;
  const auto json = [&](const std::string& args) {
    const testing::CommandResult r = testing::runDynlift(args);
    EXPECT_EQ(r.exit_code, 0) << args << ": " << r.err;
    if (r.exit_code == 0) collect(nlohmann::json::parse(r.out), false, found);
  };
  json("simulate --json --mode paper --out " + (dir / "sim").string());
  json("simulate --forward --json --mode exact --out " + (dir / "fwd").string());
  json("optimize --max-evals 8 --starts 1 --json --out " + (dir / "opt").string());
  json("robustness --samples 2 --seed 3 --boundary-steps 0 --json --out " + (dir / "rob").string());
  const testing::CommandResult sweep =
      testing::runDynlift("sweep --x object.mass=2:8:4 --out " + (dir / "sweep").string());
  ASSERT_EQ(sweep.exit_code, 0) << sweep.err;
  const std::vector<std::string> sweep_verdicts = column(readFile(dir / "sweep" / "sweep.csv"), "verdict");
  ASSERT_EQ(sweep_verdicts.size(), 4u);
  found.insert(found.end(), sweep_verdicts.begin(), sweep_verdicts.end());
  // robustness.csv: each sample's classes, '|'-separated.
  for (const std::string& cell : column(readFile(dir / "rob" / "robustness.csv"), "outcomes")) {
    std::istringstream classes(cell);
    for (std::string c; std::getline(classes, c, '|');) found.push_back(c);
  }
  const nlohmann::json rob = nlohmann::json::parse(readFile(dir / "rob" / "robustness_summary.json"));
  for (auto it = rob.at("by_outcome").begin(); it != rob.at("by_outcome").end(); ++it) found.push_back(it.key());

  ASSERT_GT(found.size(), 20u);  // the collector saw the verdicts it is meant to check
  for (const std::string& name : found) EXPECT_TRUE(inVocabulary(name)) << "'" << name << "' is not a verdict class";
}

}  // namespace
}  // namespace dynlift
