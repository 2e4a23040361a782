// Replays the fuzz targets' inputs in the ordinary build, under the same contract
// (tests/fuzz/fuzz_contract.h): every input of the seed corpus (tests/fuzz/corpus/) and every
// input a fuzzer once crashed or hung on (tests/fuzz/regressions/). Files under scenario/ are
// fuzz_scenario inputs, files under verify/ fuzz_verify inputs.
//
// DYNLIFT_FUZZ_REPLAY=DIR replays DIR/scenario and DIR/verify instead (e.g. a fuzz run's
// build-fuzz/artifacts/, to see which crashes a fix has mended).
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/fuzz/fuzz_contract.h"

namespace {

namespace fs = std::filesystem;
using dynlift::fuzz::Verdict;

struct ReplayInput {
  std::string target;  // "scenario" or "verify"
  fs::path path;
};

std::vector<fs::path> replayRoots() {
  const fs::path src = DYNLIFT_SOURCE_DIR;
  if (const char* dir = std::getenv("DYNLIFT_FUZZ_REPLAY"); dir != nullptr && *dir != '\0')
    return {fs::path(dir)};
  return {src / "tests/fuzz/corpus", src / "tests/fuzz/regressions"};
}

std::vector<ReplayInput> replayInputs() {
  std::vector<ReplayInput> inputs;
  for (const fs::path& root : replayRoots())
    for (const char* target : {"scenario", "verify"}) {
      const fs::path dir = root / target;
      if (!fs::is_directory(dir)) continue;
      std::vector<fs::path> files;
      for (const fs::directory_entry& e : fs::directory_iterator(dir))
        if (e.is_regular_file() && e.path().filename() != "README.md") files.push_back(e.path());
      std::sort(files.begin(), files.end());
      for (const fs::path& f : files) inputs.push_back({target, f});
    }
  return inputs;
}

std::string readBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void PrintTo(const ReplayInput& input, std::ostream* os) { *os << input.path.string(); }

class FuzzReplay : public ::testing::TestWithParam<ReplayInput> {};

TEST_P(FuzzReplay, KeepsTheContract) {
  const ReplayInput& in = GetParam();
  const std::string bytes = readBytes(in.path);
  const auto* data = reinterpret_cast<const std::uint8_t*>(bytes.data());
  Verdict verdict;
  std::string out;
  {
    const dynlift::fuzz::StdoutWatch watch;
    verdict = in.target == "scenario" ? dynlift::fuzz::checkScenarioBytes(data, bytes.size())
                                      : dynlift::fuzz::checkVerifyBytes(data, bytes.size());
    out = watch.written();
  }
  EXPECT_FALSE(verdict.violated()) << in.path << ": " << verdict.detail;
  EXPECT_EQ(out, "") << in.path << " wrote to stdout";
}

std::string replayName(const ::testing::TestParamInfo<ReplayInput>& info) {
  std::string name = info.param.path.parent_path().parent_path().filename().string() + "_" +
                     info.param.target + "_" + info.param.path.filename().string();
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Inputs, FuzzReplay, ::testing::ValuesIn(replayInputs()), replayName);

// The replay is only as good as its inputs: both targets have seeds.
TEST(FuzzReplayInputs, BothTargetsHaveInputs) {
  if (std::getenv("DYNLIFT_FUZZ_REPLAY") != nullptr) GTEST_SKIP() << "replaying another folder";
  const std::vector<ReplayInput> inputs = replayInputs();
  for (const char* target : {"scenario", "verify"})
    EXPECT_GE(std::count_if(inputs.begin(), inputs.end(),
                            [&](const ReplayInput& r) { return r.target == target; }),
              10)
        << target;
}

// ---- The contract's own falsifiers: each of these must be a violation. ----------------------

Verdict runThrowing(const std::function<void()>& step) {
  Verdict verdict;
  dynlift::fuzz::runStage("stage", verdict, step);
  return verdict;
}

TEST(FuzzContract, InputErrorOnOneLineIsARejection) {
  const Verdict v = runThrowing([] { throw dynlift::InputError("invalid scenario: x = 1: rule"); });
  EXPECT_EQ(v.kind, Verdict::Kind::rejected);
  EXPECT_EQ(v.detail, "invalid scenario: x = 1: rule");
}

// An InputError escapes the user's text, so it cannot carry two lines: the contract sees a
// rejection. An empty message is still a violation.
TEST(FuzzContract, InputErrorIsOneNonEmptyLine) {
  EXPECT_FALSE(runThrowing([] { throw dynlift::InputError("unknown key 'a\nb'"); }).violated());
  EXPECT_FALSE(runThrowing([] { throw dynlift::InputError("a\rb"); }).violated());
  EXPECT_TRUE(runThrowing([] { throw dynlift::InputError(""); }).violated());
}

TEST(FuzzContract, OtherExceptionsAreViolationsNamingTheirType) {
  const Verdict v = runThrowing([] { throw std::runtime_error("CVODE failed"); });
  ASSERT_TRUE(v.violated());
  EXPECT_NE(v.detail.find("std::runtime_error"), std::string::npos) << v.detail;
  EXPECT_NE(v.detail.find("CVODE failed"), std::string::npos) << v.detail;
  EXPECT_TRUE(runThrowing([] { throw 42; }).violated());
}

TEST(FuzzContract, EveryNumberOfTheDesignIsChecked) {
  const dynlift::Scenario s = dynlift::loadScenario("");
  const dynlift::Design good = dynlift::calcDesign(s, dynlift::DesignMode::paper);
  Verdict ok;
  dynlift::fuzz::requireFinite("design", good, ok);
  EXPECT_FALSE(ok.violated()) << ok.detail;
  // One NaN anywhere, first field, last field, inside a vector, is caught and named.
  const auto poisoned = [&](auto poison) {
    dynlift::Design d = good;
    poison(d);
    Verdict v;
    dynlift::fuzz::requireFinite("design", d, v);
    return v;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(poisoned([&](dynlift::Design& d) { d.g = nan; }).detail.find("g = nan"), std::string::npos);
  EXPECT_NE(poisoned([&](dynlift::Design& d) { d.z_lift = -nan; }).detail.find("z_lift"),
            std::string::npos);
  EXPECT_NE(poisoned([&](dynlift::Design& d) { d.V_rob_pre.z() = HUGE_VAL; }).detail.find("V_rob_pre[2] = inf"),
            std::string::npos);
}

TEST(FuzzContract, SetLinesFollowTheSeparator) {
  const auto in = dynlift::fuzz::splitScenarioInput("[a]\nb = 1\n--set\nobject.mass=6\n\nx=1");
  EXPECT_EQ(in.toml, "[a]\nb = 1\n");
  EXPECT_EQ(in.overrides, (std::vector<std::string>{"object.mass=6", "", "x=1"}));
  const auto none = dynlift::fuzz::splitScenarioInput("[a]\nb = \"--set\"\n--setx\n");
  EXPECT_EQ(none.toml, "[a]\nb = \"--set\"\n--setx\n");
  EXPECT_TRUE(none.overrides.empty());
  EXPECT_EQ(dynlift::fuzz::splitScenarioInput("--set").toml, "");
}

TEST(FuzzContract, VerifyDecoderStartsFromTheDefault) {
  const dynlift::Scenario def = dynlift::loadScenario("");
  const dynlift::fuzz::VerifyInput empty = dynlift::fuzz::decodeVerifyInput(nullptr, 0);
  EXPECT_EQ(empty.mode, dynlift::DesignMode::paper);
  EXPECT_EQ(empty.scenario.object.mass, def.object.mass);
  // Mode exact; object.mass (key 6) times 2 (op 0, s = 2048: one octave).
  const std::uint8_t bytes[] = {2, 6, 0, 0x00, 0x08};
  const dynlift::fuzz::VerifyInput in = dynlift::fuzz::decodeVerifyInput(bytes, sizeof bytes);
  EXPECT_EQ(dynlift::fuzz::verifyKeys()[6], "object.mass");
  EXPECT_EQ(in.mode, dynlift::DesignMode::exact);
  EXPECT_EQ(in.scenario.object.mass, 2 * def.object.mass);
  EXPECT_EQ(in.scenario.robot.mass, def.robot.mass);
  // The grasp moves, the handle follows it (as parseScenario() defaults it).
  const std::uint8_t grasp_z[] = {0, 9, 0, 0x00, 0x08};
  const dynlift::fuzz::VerifyInput moved = dynlift::fuzz::decodeVerifyInput(grasp_z, sizeof grasp_z);
  EXPECT_EQ(moved.scenario.object.grasp.y(), 2 * def.object.grasp.y());
  EXPECT_EQ(moved.scenario.object.handle.y(), moved.scenario.object.grasp.y());
  EXPECT_NO_THROW(dynlift::validateScenario(moved.scenario));
}

TEST(FuzzContract, StdoutWatchSeesWrites) {
  std::string before, after;
  {
    const dynlift::fuzz::StdoutWatch watch;  // GoogleTest's own output waits until it is gone
    before = watch.written();
    std::printf("DBG: noise\n");
    after = watch.written();
  }
  EXPECT_EQ(before, "");
  EXPECT_EQ(after, "DBG: noise\n");
}

}  // namespace
