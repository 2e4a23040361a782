// Robustness studies: the statistics against hand-computed values, the counter-based streams,
// synthetic studies with a known answer (a cheap injected outcome instead of a forward lift),
// the checkpoint's resume, truncation, corruption and foreign-study rules, and the
// [uncertainty] table's validation.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "model/scenario.h"
#include "model/statistics.h"
#include "verify/output/robustness_report.h"
#include "verify/report/figures.h"
#include "verify/studies/robustness.h"
#include "tests/run_command.h"

namespace dynlift {
namespace {

namespace fs = std::filesystem;

// ---- Statistics -------------------------------------------------------------------------------

// Wilson intervals worked by hand (z = 1.959964, z² = 3.841459):
//  8/10: centre (0.8 + 0.192073)/1.384146 = 0.716740, half 1.959964·sqrt(0.016 + 0.0096037)/1.384146
//        = 0.226578 → [0.490162, 0.943318];
//  0/10: centre = half = 0.1920729/1.3841459 = 0.1387664 → [0, 0.277533];
//  50/100: half 1.959964·sqrt(0.0025 + 0.00009604)/1.038415 = 0.096170 → [0.403830, 0.596170].
// Six digits by hand: 2e-6.
TEST(Statistics, WilsonIntervalMatchesHandComputedValues) {
  constexpr double kHand = 2e-6;
  Interval i = wilsonInterval(8, 10);
  EXPECT_NEAR(i.low, 0.490162, kHand);
  EXPECT_NEAR(i.high, 0.943318, kHand);
  i = wilsonInterval(0, 10);
  EXPECT_EQ(i.low, 0.0);
  EXPECT_NEAR(i.high, 0.277533, kHand);
  i = wilsonInterval(10, 10);
  EXPECT_NEAR(i.low, 1 - 0.277533, kHand);
  EXPECT_EQ(i.high, 1.0);
  i = wilsonInterval(50, 100);
  EXPECT_NEAR(i.low, 0.403830, kHand);
  EXPECT_NEAR(i.high, 0.596170, kHand);
  EXPECT_THROW(wilsonInterval(0, 0), std::invalid_argument);
  EXPECT_THROW(wilsonInterval(3, 2), std::invalid_argument);
}

// SplitMix64 seeded with 0 gives 0xe220a8397b1dcdaf first (Vigna's reference splitmix64.c):
// its state after one step is γ, and its output is the finalizer of that.
TEST(Statistics, SplitMix64MatchesTheReferenceOutput) {
  EXPECT_EQ(mixSplitMix64(0x9e3779b97f4a7c15ULL), 0xe220a8397b1dcdafULL);
}

// A sample's stream depends on (seed, index) only: the same words whatever else was drawn before,
// different words for another index or seed; uniforms in (0, 1) and normals with the right moments.
TEST(Statistics, SampleStreamsAreKeyedBySeedAndIndex) {
  SampleStream a(7, 3), b(7, 3), c(7, 4), d(8, 3);
  for (int k = 0; k < 5; ++k) b.nextWord();  // another stream's use does not matter: re-create it
  SampleStream b2(7, 3);
  const std::uint64_t wa = a.nextWord();
  EXPECT_EQ(wa, b2.nextWord());
  EXPECT_NE(wa, c.nextWord());
  EXPECT_NE(wa, d.nextWord());
  // Moments over 2e5 draws of streams 0..2e5 (one draw each: the streams, not one stream's sequence).
  const int n = 200000;
  double su = 0, sn = 0, sn2 = 0;
  for (int i = 0; i < n; ++i) {
    SampleStream s(11, i);
    const double u = s.uniform();
    ASSERT_GT(u, 0.0);
    ASSERT_LT(u, 1.0);
    su += u;
    const double z = s.normal();
    sn += z;
    sn2 += z * z;
  }
  // Standard errors: uniform 0.289/sqrt(n) = 6.5e-4, normal mean 2.2e-3, variance 3.2e-3; 5 SE.
  EXPECT_NEAR(su / n, 0.5, 5 * 6.5e-4);
  EXPECT_NEAR(sn / n, 0.0, 5 * 2.2e-3);
  EXPECT_NEAR(sn2 / n, 1.0, 5 * 3.2e-3);
}

TEST(Statistics, BisectionBracketsAThreshold) {
  int calls = 0;
  const auto ok = [&](double x) { return ++calls, x < 0.3; };
  const Boundary b = bisectBoundary(ok, 0.0, true, 1.0, 10);
  EXPECT_TRUE(b.found);
  EXPECT_LE(b.last_success, 0.3);
  EXPECT_GE(b.first_failure, 0.3);
  EXPECT_NEAR(b.first_failure - b.last_success, 1.0 / 1024, 1e-15);
  EXPECT_EQ(calls, 11);
  const Boundary none = bisectBoundary(ok, 0.0, true, 0.2, 10);
  EXPECT_FALSE(none.found);
  EXPECT_EQ(none.last_success, 0.2);
  EXPECT_FALSE(bisectBoundary(ok, 0.0, false, 1.0, 10).nominal_succeeds);
}

// ---- Synthetic studies ------------------------------------------------------------------------

// The built-in scenario with a two-key uncertainty: object.mass uniform ±10 % ([4.05, 4.95] kg)
// and robot.mu_foot uniform ±20 %, which the synthetic outcome ignores.
Scenario synthetic() {
  Scenario s = loadScenario("");
  s.uncertainty.clear();
  Uncertainty m;
  m.key = "object.mass";
  m.shape = Uncertainty::Shape::uniform;
  m.percent = true;
  m.spread = 10;
  Uncertainty mu = m;
  mu.key = "robot.mu_foot";
  mu.spread = 20;
  s.uncertainty = {m, mu};
  return s;
}

// Fails exactly above 4.68 kg: P(success) = (4.68 − 4.05) / 0.9 = 0.7.
constexpr double kThreshold = 4.68;
SampleOutcome thresholdOutcome(const std::vector<double>& v) {
  SampleOutcome o;
  o.success = v[0] <= kThreshold;
  o.classes = {o.success ? "succeeds" : "hops"};
  o.measures = {v[0] - kThreshold};
  return o;
}

RobustnessSpec spec(std::uint64_t n, const std::string& dir = "") {
  RobustnessSpec sp;
  sp.samples = n;
  sp.seed = 42;
  sp.boundary_steps = 8;
  sp.binding_text = "synthetic threshold study";
  sp.measure_names = {"excess_mass"};
  sp.out_dir = dir;
  return sp;
}

TEST(Robustness, SyntheticStudyFindsTheKnownProbabilityAndRanksTheNoEffectKeyLast) {
  const Scenario s = synthetic();
  const RobustnessStudy st = runRobustness(s, spec(2000), thresholdOutcome, serialRunner());
  const nlohmann::json j = robustnessSummary(st);
  EXPECT_EQ(j["samples"], 2000);
  EXPECT_EQ(j["seed"], 42);
  const double p = j["success_probability"];
  EXPECT_LE(j["ci95"][0].get<double>(), 0.7);
  EXPECT_GE(j["ci95"][1].get<double>(), 0.7);
  EXPECT_NEAR(p, 0.7, 0.05);
  EXPECT_EQ(j["by_outcome"]["succeeds"].get<int>() + j["by_outcome"]["hops"].get<int>(), 2000);
  ASSERT_EQ(j["sensitivity"].size(), 2u);
  EXPECT_EQ(j["sensitivity"][0]["key"], "object.mass");
  EXPECT_EQ(j["sensitivity"][1]["key"], "robot.mu_foot");  // no effect: last
  EXPECT_LT(j["sensitivity"][0]["effect"].get<double>(), 0);  // heavier fails
  // The no-effect key's interval holds 0.
  EXPECT_LE(j["sensitivity"][1]["ci95"][0].get<double>(), 0);
  EXPECT_GE(j["sensitivity"][1]["ci95"][1].get<double>(), 0);
  // One-at-a-time: the mass fails above the threshold (bracketed to 0.9 / 2 / 2^8 kg), not below.
  ASSERT_EQ(st.boundaries.size(), 4u);
  EXPECT_FALSE(st.boundaries[0].bracket.found);  // mass below nominal
  EXPECT_TRUE(st.boundaries[1].bracket.found);   // mass above
  EXPECT_LE(st.boundaries[1].bracket.last_success, kThreshold);
  EXPECT_GT(st.boundaries[1].bracket.first_failure, kThreshold);
  EXPECT_LT(st.boundaries[1].bracket.first_failure - st.boundaries[1].bracket.last_success, 0.45 / 256 + 1e-12);
  EXPECT_FALSE(st.boundaries[2].bracket.found);
  EXPECT_FALSE(st.boundaries[3].bracket.found);
  // Every draw lies in the distribution's support.
  for (const RobustnessSample& x : st.samples) {
    EXPECT_GE(x.values[0], 4.05 - 1e-12);
    EXPECT_LE(x.values[0], 4.95 + 1e-12);
  }
}

// A falsifier: the same study with success when the no-effect key is high must rank it first.
TEST(Robustness, SensitivityFollowsTheKeyThatMatters) {
  const Scenario s = synthetic();
  const OutcomeFunction by_mu = [](const std::vector<double>& v) {
    SampleOutcome o;
    o.success = v[1] > 0.8;
    o.classes = {o.success ? "succeeds" : "slips"};
    o.measures = {0};
    return o;
  };
  const nlohmann::json j = robustnessSummary(runRobustness(s, spec(400), by_mu, serialRunner()));
  EXPECT_EQ(j["sensitivity"][0]["key"], "robot.mu_foot");
  EXPECT_GT(j["sensitivity"][0]["effect"].get<double>(), 0);
}

std::string outputsOf(const RobustnessStudy& st) {
  return formatRobustnessCsv(st) + robustnessSummary(st).dump(2);
}

TEST(Robustness, ThreadsGiveTheSameBytes) {
  const Scenario s = synthetic();
  const std::string a = outputsOf(runRobustness(s, spec(300), thresholdOutcome, serialRunner()));
  const std::string b = outputsOf(runRobustness(s, spec(300), thresholdOutcome, threadRunner(2)));
  EXPECT_EQ(a, b);
}

// The three figures of a study: their CSV columns are the registry's, one row per class, key or
// sample, and the scatter shows the two most influential keys.
TEST(Robustness, FiguresComeFromTheRegistry) {
  const Scenario s = synthetic();
  const RobustnessStudy st = runRobustness(s, spec(50), thresholdOutcome, serialRunner());
  const std::vector<FigureData> figs = calcFigures(FigureSource::robustness, {nullptr, nullptr, &st});
  ASSERT_EQ(figs.size(), 3u);
  std::map<std::string, std::size_t> rows;
  for (const FigureData& f : figs) {
    std::string header = f.csv.substr(0, f.csv.find('\n'));
    std::string expect;
    for (const std::string& c : figureEntry(f.name).columns) expect += (expect.empty() ? "" : ",") + c;
    EXPECT_EQ(header, expect) << f.name;
    rows[f.name] = std::count(f.csv.begin(), f.csv.end(), '\n') - 1;
    EXPECT_FALSE(f.caption.empty());
  }
  EXPECT_EQ(rows["robustness_success"], 3u);  // success, succeeds, hops
  EXPECT_EQ(rows["robustness_sensitivity"], 2u);
  EXPECT_EQ(rows["robustness_scatter"], 50u);
  EXPECT_NE(figs[2].csv.find(",object.mass,robot.mu_foot\n"), std::string::npos);
}

// ---- Checkpoint -------------------------------------------------------------------------------

std::string tempFolder(const std::string& tag) {
  const fs::path p = fs::temp_directory_path() / ("dynlift_robustness_" + tag + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  return p.string();
}

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A run stopped after `kill_after` samples, as a kill would leave it (the progress hook throws
// right after that sample's record was appended).
void runUntilKilled(const Scenario& s, RobustnessSpec sp, std::uint64_t kill_after) {
  sp.progress = [kill_after](std::uint64_t done, std::uint64_t) {
    if (done >= kill_after) throw std::runtime_error("killed");
  };
  EXPECT_THROW(runRobustness(s, sp, thresholdOutcome, serialRunner()), std::runtime_error);
}

// Killed at random points (fixed seed), sometimes with the last record half-written, then
// resumed (and killed again, and resumed): the same bytes as an uninterrupted run.
TEST(Checkpoint, KilledAtRandomPointsThenResumedIsByteIdentical) {
  const Scenario s = synthetic();
  const std::uint64_t n = 80;
  const std::string reference = outputsOf(runRobustness(s, spec(n), thresholdOutcome, threadRunner(2)));
  std::mt19937 rng(20261215);
  for (int trial = 0; trial < 6; ++trial) {
    const std::string dir = tempFolder("kill" + std::to_string(trial));
    RobustnessSpec sp = spec(n, dir);
    std::uint64_t done = 0;
    for (int kill = 0; kill < 3; ++kill) {
      done = std::min<std::uint64_t>(n - 1, done + 1 + rng() % 30);
      sp.resume = kill > 0;
      runUntilKilled(s, sp, done);
      if (rng() % 2) {  // the kill hit mid-write: cut the last record short
        const std::string path = dir + "/" + kCheckpointName;
        const auto size = fs::file_size(path);
        fs::resize_file(path, size - 1 - rng() % 20);
      }
    }
    sp.resume = true;
    const RobustnessStudy st = runRobustness(s, sp, thresholdOutcome, threadRunner(2));
    EXPECT_GT(st.resumed, 0u);
    EXPECT_EQ(outputsOf(st), reference) << "trial " << trial;
    fs::remove_all(dir);
  }
}

TEST(Checkpoint, TruncatedCheckpointKeepsItsValidPrefix) {
  const Scenario s = synthetic();
  const std::string dir = tempFolder("trunc");
  RobustnessSpec sp = spec(40, dir);
  runUntilKilled(s, sp, 10);
  const std::string path = dir + "/" + kCheckpointName;
  fs::resize_file(path, fs::file_size(path) - 5);  // the tenth record loses its checksum's end
  sp.resume = true;
  runUntilKilled(s, sp, 12);  // resumes 9, runs 3 more
  const std::string text = readAll(path);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1 + 12);  // header + 12 whole records
  EXPECT_EQ(text.back(), '\n');
  const RobustnessStudy st = runRobustness(s, sp, thresholdOutcome, serialRunner());
  EXPECT_EQ(st.resumed, 12u);
  // A checkpoint cut inside its header is no study yet: it starts anew.
  fs::resize_file(path, 10);
  EXPECT_EQ(runRobustness(s, sp, thresholdOutcome, serialRunner()).resumed, 0u);
  fs::remove_all(dir);
}

std::string inputErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Checkpoint, ForeignCorruptedOrUnrequestedCheckpointsAreRefused) {
  const Scenario s = synthetic();
  const std::string dir = tempFolder("foreign");
  RobustnessSpec sp = spec(40, dir);
  runUntilKilled(s, sp, 10);
  const std::string path = dir + "/" + kCheckpointName;
  const std::string original = readAll(path);
  // Without resume the study does not overwrite it.
  std::string e = inputErrorOf([&] { runRobustness(s, sp, thresholdOutcome, serialRunner()); });
  EXPECT_NE(e.find("unfinished study"), std::string::npos) << e;
  sp.resume = true;
  // Another scenario, seed or sample count: foreign.
  for (int which = 0; which < 3; ++which) {
    RobustnessSpec other = sp;
    Scenario t = s;
    if (which == 0) other.binding_text += " heavier box";
    if (which == 1) other.seed = 43;
    if (which == 2) other.samples = 41;
    e = inputErrorOf([&] { runRobustness(t, other, thresholdOutcome, serialRunner()); });
    EXPECT_NE(e.find("belongs to another study"), std::string::npos) << which << ": " << e;
    EXPECT_EQ(e.find('\n'), std::string::npos);
    EXPECT_EQ(readAll(path), original) << "a refused checkpoint is left as it was";
  }
  Scenario other_unc = s;
  other_unc.uncertainty[0].spread = 11;
  e = inputErrorOf([&] { runRobustness(other_unc, sp, thresholdOutcome, serialRunner()); });
  EXPECT_NE(e.find("belongs to another study"), std::string::npos) << e;
  // A complete record with a changed digit: corrupted.
  std::string bad = original;
  // Line 1 is the header; line 3 the second record.
  const std::size_t line3 = bad.find('\n', bad.find('\n') + 1) + 1;
  const std::size_t digit = bad.find_first_of("0123456789", bad.find(' ', line3) + 3);
  bad[digit] = bad[digit] == '9' ? '8' : bad[digit] + 1;
  { std::ofstream(path, std::ios::binary) << bad; }
  e = inputErrorOf([&] { runRobustness(s, sp, thresholdOutcome, serialRunner()); });
  EXPECT_NE(e.find("corrupted checkpoint record at line 3"), std::string::npos) << e;
  EXPECT_EQ(readAll(path), bad);
  // A corrupted header.
  bad = original;
  bad[5] = 'X';
  { std::ofstream(path, std::ios::binary) << bad; }
  e = inputErrorOf([&] { runRobustness(s, sp, thresholdOutcome, serialRunner()); });
  EXPECT_NE(e.find("corrupted checkpoint header"), std::string::npos) << e;
  fs::remove_all(dir);
}

// ---- The true world ---------------------------------------------------------------------------

TEST(Robustness, PerturbedWorldKeepsTheTorsoAndScalesTheLink) {
  Scenario s = loadScenario("");
  ASSERT_FALSE(s.uncertainty.empty());  // the built-in default carries the example table
  std::vector<double> v;
  for (const Uncertainty& u : s.uncertainty) v.push_back(getScenarioValue(s, u.key));
  std::size_t shank = 0, offset = 0;
  for (std::size_t j = 0; j < s.uncertainty.size(); ++j) {
    if (s.uncertainty[j].key == "legs.shank_mass") shank = j;
    if (s.uncertainty[j].key == kImpactTimeOffsetKey) offset = j;
  }
  v[shank] *= 1.1;
  v[offset] = 0.004;
  double lock = 0;
  const Scenario w = perturbedWorld(s, v, lock);
  EXPECT_EQ(lock, 0.004);
  EXPECT_NEAR(w.torsoMass(), s.torsoMass(), 1e-12);
  EXPECT_NEAR(w.legs.shank_inertia, 1.1 * s.legs.shank_inertia, 1e-15);
  EXPECT_EQ(w.legs.thigh_mass, s.legs.thigh_mass);
  EXPECT_NO_THROW(validateScenario(w));
  // Draws are the stream's: the same for a sample whatever else ran, different across samples.
  EXPECT_EQ(drawSample(s, 5, 17), drawSample(s, 5, 17));
  EXPECT_NE(drawSample(s, 5, 17), drawSample(s, 5, 18));
}

// ---- [uncertainty] validation -----------------------------------------------------------------

TEST(Uncertainty, TableParsesAndRoundTripsThroughOverrides) {
  const Scenario s = loadScenario("", {"uncertainty.object.mass=\"normal 5%\"", "uncertainty.object.grasp.x=\"uniform 0.01\""});
  std::map<std::string, std::string> got;
  for (const Uncertainty& u : s.uncertainty) got[u.key] = u.text();
  EXPECT_EQ(got["object.mass"], "normal 5%");  // the override replaced the file's entry
  EXPECT_EQ(got["object.grasp.x"], "uniform 0.01");
  EXPECT_EQ(got["robot.mu_foot"], "uniform 20%");
  for (const Uncertainty& u : s.uncertainty)
    if (u.key == "object.mass") {
      EXPECT_EQ(u.absoluteSpread(4.5), 0.225);
      EXPECT_EQ(u.reach(4.5), 3 * 0.225);
    }
}

TEST(Uncertainty, BadEntriesAreOneLineErrorsNamingKeyValueAndRule) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"uncertainty.object.weight=\"normal 5%\"", "must be a scalar scenario key"},
      {"uncertainty.object.grasp=\"normal 0.01\"", "must be a scalar scenario key"},
      {"uncertainty.object.mass=\"gauss 5%\"", "SHAPE normal"},
      {"uncertainty.object.mass=\"normal -5%\"", "SPREAD a positive number"},
      {"uncertainty.object.mass=\"normal 5 kg\"", "SHAPE normal"},
      {"uncertainty.object.mass=5", "must be a string"},
      {"uncertainty.object.mass=\"uniform 150%\"", "a percentage must be in (0, 100]"},
      {"uncertainty.control.foot_cop_target=\"normal 10%\"", "nonzero nominal value"},
      {"uncertainty.impact.time_offset=\"uniform 10%\"", "must be absolute"},
      {"uncertainty.impact.time_offset=\"normal 0.05\"", "at most 0.1 s"},
      {"uncertainty.object.mu=\"uniform 0.5\"", "must lie in the key's range"},
      {"uncertainty.object.mass=\"normal 40%\"", "must lie in the key's range"},
  };
  for (const auto& [o, rule] : bad) {
    try {
      validateUncertaintyForStudy(loadScenario("", {o}));
      ADD_FAILURE() << o << " was accepted";
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(rule), std::string::npos) << o << ": " << m;
      EXPECT_NE(m.find("uncertainty."), std::string::npos) << m;
      EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    }
  }
  // The same rules in a file.
  const std::string toml = defaultScenarioToml() + "\n";
  std::string text = toml;
  text.replace(text.find("object.mass = \"uniform 10%\""), 27, "object.mass = \"uniform 10\"");  // ±10 kg of 4.5
  EXPECT_THROW(validateUncertaintyForStudy(parseScenario(text, "test")), InputError);
}

// The rules that depend on a key's nominal value are a study's: a key set to the end of its range
// (where the built-in ±10 % would reach beyond it), or a % entry's key set to 0, is a valid
// scenario for every other command.
TEST(Uncertainty, ANominalAtItsRangesEndIsRefusedOnlyByAStudy) {
  for (const std::string& o : {std::string("object.mass=1000"), std::string("control.kd=0"), std::string("robot.mu_foot=10")}) {
    const Scenario s = loadScenario("", {o});
    try {
      validateUncertaintyForStudy(s);
      ADD_FAILURE() << o << ": a study accepted draws beyond the range";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("uncertainty."), std::string::npos) << e.what();
    }
  }
  EXPECT_NO_THROW(validateUncertaintyForStudy(loadScenario("")));
  const auto design = testing::runDynlift("design --json --set object.mass=1000");
  EXPECT_EQ(design.exit_code, 0) << design.err;
  const auto study = testing::runDynlift("robustness --samples 2 --seed 1 --boundary-steps 0 --set object.mass=1000 --out " +
                                         tempFolder("range_end"));
  EXPECT_EQ(study.exit_code, 2);
  EXPECT_NE(study.err.find("uncertainty.object.mass"), std::string::npos) << study.err;
}

// Bad input on the command line: exit 2, one stderr line naming key, value and rule, nothing on
// stdout, no output folder (and no forward lift run: these return at once).
TEST(RobustnessCli, BadInputIsExit2OneLineNoFolder) {
  const std::string dir = tempFolder("cli_bad");
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"--set 'uncertainty.object.mass=\"normal 200%\"' --samples 2 --seed 1", "uncertainty.object.mass"},
      {"--set 'uncertainty.object.massx=\"normal 2%\"' --samples 2 --seed 1", "uncertainty.object.massx"},
      {"--samples 0 --seed 1", "--samples"},
      {"--samples 2", "--seed"},
      {"--samples 2 --seed 1 --boundary-steps -1", "--boundary-steps"},
      {"--samples 2 --seed 1 --scenario " + std::string(DYNLIFT_SOURCE_DIR) + "/data/hrp2_box_light_limbs.toml",
       "no [uncertainty] table"},
  };
  for (const auto& [args, named] : bad) {
    const testing::CommandResult r = testing::runDynlift("robustness " + args + " --out " + dir, 60);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    EXPECT_EQ(r.errLines(), 1) << args << ": " << r.err;
    EXPECT_NE(r.err.find(named), std::string::npos) << args << ": " << r.err;
    EXPECT_EQ(r.out, "") << args;
    EXPECT_FALSE(fs::exists(dir)) << args;
  }
}

// docs/scenario.md's [uncertainty] rules are uncertaintyRules(), rule for rule.
TEST(Uncertainty, DocsTableIsTheRules) {
  std::ifstream in(std::string(DYNLIFT_SOURCE_DIR) + "/docs/scenario.md");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string doc = ss.str();
  const std::string begin = "<!-- uncertainty rules: begin (tests/robustness_test.cc checks this table) -->\n";
  const std::string end = "<!-- uncertainty rules: end -->";
  std::string table = "| entry | rule |\n|---|---|\n";
  for (const UncertaintyRule& r : uncertaintyRules()) {
    std::string rule = r.rule;
    for (std::size_t p = 0; (p = rule.find('|', p)) != std::string::npos; p += 2) rule.replace(p, 1, "\\|");
    table += "| " + r.what + " | " + rule + " |\n";
  }
  const auto b = doc.find(begin), e = doc.find(end);
  ASSERT_NE(b, std::string::npos) << "docs/scenario.md has no [uncertainty] rules table";
  ASSERT_NE(e, std::string::npos);
  EXPECT_EQ(doc.substr(b + begin.size(), e - b - begin.size()), table) << "the rules are:\n" << table;
}

}  // namespace
}  // namespace dynlift
