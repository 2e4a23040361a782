// The posture search (`dynlift optimize`, paper §VI future work): it improves the worst-case
// margin, its result verifies (in process and through the CLI), its scenario file round-trips,
// its best-split scoring is right, and bad inputs exit 2. Small budgets keep it to seconds.
#include "verify/studies/optimize.h"

#include <cmath>
#include <filesystem>
#include <random>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "model/support_sharing.h"
#include "tests/run_command.h"

namespace dynlift {
namespace {

namespace fs = std::filesystem;
using testing::readFile;
using testing::runDynlift;

OptimizeOptions quick() {
  OptimizeOptions o;
  o.max_evaluations = 60;
  o.starts = 1;
  return o;
}

// One search shared by the tests that only read it.
const OptimizeResult& quickResult() {
  static const OptimizeResult r = optimizePosture(loadScenario(""), quick());
  return r;
}

fs::path freshDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("dynlift_optimize_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

TEST(Optimize, ImprovesTheWorstCaseMargin) {
  const OptimizeResult& r = quickResult();
  ASSERT_TRUE(r.start_margins.simulated);
  ASSERT_TRUE(r.optimum_margins.simulated);
  EXPECT_GT(r.optimum_margins.worst, r.start_margins.worst + 0.03)
      << "default " << r.start_margins.worst << " (" << r.start_margins.binding << "), optimum "
      << r.optimum_margins.worst << " (" << r.optimum_margins.binding << ")";
  EXPECT_GT(r.optimum_margins.worst, 0.0);
  EXPECT_LE(r.evaluations, quick().max_evaluations);
  EXPECT_TRUE(r.box_height_met) << r.optimum_margins.box_height_end << " < " << r.required_box_height;
  EXPECT_NE(r.optimum_margins.outcome, LiftOutcome::fell_back);
  EXPECT_EQ(r.optimum_margins.policy_infeasible_samples, 0);
  // The optimum stays in its box.
  const PostureVariables &x = r.optimum_x, &lo = r.bounds.lower, &hi = r.bounds.upper;
  EXPECT_GE(x.torso_com.x(), lo.torso_com.x());
  EXPECT_LE(x.torso_com.x(), hi.torso_com.x());
  EXPECT_GE(x.torso_com.y(), lo.torso_com.y());
  EXPECT_LE(x.torso_com.y(), hi.torso_com.y());
  EXPECT_GE(x.torso_pitch_deg, lo.torso_pitch_deg);
  EXPECT_LE(x.torso_pitch_deg, hi.torso_pitch_deg);
  EXPECT_GE(x.path_length, lo.path_length);
  EXPECT_LE(x.path_length, hi.path_length);
}

TEST(Optimize, TheOptimumVerifies) {
  const OptimizeResult& r = quickResult();
  EXPECT_TRUE(r.verification.allIdentitiesHold());
  // And independently of the search's own copy.
  EXPECT_TRUE(calcVerification(r.optimum, DesignMode::exact).allIdentitiesHold());
}

TEST(Optimize, IsDeterministic) {
  OptimizeOptions o = quick();
  o.max_evaluations = 25;
  const OptimizeResult a = optimizePosture(loadScenario(""), o), b = optimizePosture(loadScenario(""), o);
  EXPECT_EQ(a.evaluations, b.evaluations);
  EXPECT_EQ(a.optimum_x.torso_com, b.optimum_x.torso_com);
  EXPECT_EQ(a.optimum_x.torso_pitch_deg, b.optimum_x.torso_pitch_deg);
  EXPECT_EQ(a.optimum_x.path_length, b.optimum_x.path_length);
  EXPECT_EQ(a.optimum_margins.worst, b.optimum_margins.worst);
}

TEST(Optimize, MarginsAreNormalisedAsDocumented) {
  const Scenario s = loadScenario("");
  const PostureMargins m = evaluatePosture(s, 0.005);
  ASSERT_TRUE(m.simulated);
  const double g = s.world.gravity, W = s.object.mass * g, Wall = (s.robot.mass + s.object.mass) * g;
  const double L = s.robot.toe - s.robot.heel;
  double worst = INFINITY;
  for (const NamedMargin& nm : m.margins) {
    worst = std::min(worst, nm.value);
    double norm = 0;
    if (nm.id == "15" || nm.id == "18") norm = W;
    if (nm.id == "16" || nm.id == "17") norm = W * s.object.base_length;
    if (nm.id == "19" || nm.id == "20") norm = Wall;
    if (nm.id == "foot_cop") norm = Wall * L;
    if (nm.id == "zmp_support" || nm.id == "zmp_foot" || nm.id == "lift") norm = L;
    if (norm > 0) {
      EXPECT_NEAR(nm.value, nm.raw / norm, 1e-12) << nm.id;
    }
  }
  EXPECT_EQ(m.worst, worst);
  EXPECT_EQ(m.margins.size(), 11u);
  EXPECT_NEAR(m.margins[9].value, std::min(1.0, (m.arm_stretch - 0.95) / 0.05), 1e-12);
  // The policy's own minimum-norm force sits on (17) (the reason the search does not score it).
  EXPECT_NEAR(m.policy_min[2], 0.0, 1e-12);
  EXPECT_EQ(m.split_infeasible_samples, m.policy_infeasible_samples);
}

TEST(Optimize, APoseOutOfReachIsScoredNotThrown) {
  Scenario s = loadScenario("");
  s.impact.torso_com = Vec2(0.05, 1.2);  // the hip 0.4 m above what the legs reach
  PostureMargins m;
  ASSERT_NO_THROW(m = evaluatePosture(s, 0.005));
  EXPECT_FALSE(m.simulated);
  EXPECT_EQ(m.worst, kInfeasibleMargin);
  EXPECT_NE(m.failure.find("out of reach"), std::string::npos) << m.failure;
}

// The best split is the LP optimum: no hand force does better, and the policy's own force
// (whose margins the simulation reports) scores exactly what those margins say.
TEST(Optimize, BestSplitIsTheOptimumOfItsLinearProgramme) {
  const Scenario s = loadScenario("");
  const WholeMotion w = simulateWholeMotion(s, DesignMode::exact, 0.02);
  const double g = s.world.gravity, W = s.object.mass * g, Wall = (s.robot.mass + s.object.mass) * g;
  const double L = s.robot.toe - s.robot.heel;
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  int checked = 0;
  for (const MotionSample& m : w.samples) {
    if (m.phase != MotionPhase::preliminary) continue;
    const SupportHalfPlanes H = calcSupportHalfPlanes(s, calcRobotLoad(m, w.design.C), w.design.C);
    const MaxMarginSupport sp = calcMaxMarginSupport(H);
    EXPECT_NEAR(calcMinSupportMargin(H, sp.f_hand), sp.t, 1e-12);
    for (double scale : {0.01, 1.0, 30.0})
      for (int k = 0; k < 200; ++k) {
        const Vec2 f = sp.f_hand + scale * Vec2(n(rng), n(rng));
        ASSERT_LE(calcMinSupportMargin(H, f), sp.t + 1e-12) << "t = " << m.t;
      }
    const ConstraintMargins& c = m.margins;
    const double R_z = m.f_foot.y();
    const double policy = std::min({c.m15 / W, c.m16 / (W * s.object.base_length), c.m17 / (W * s.object.base_length),
                                    c.m18 / W, c.m19 / Wall, c.m20 / Wall, (m.foot_cop_x - s.robot.heel) * R_z / (Wall * L),
                                    (s.robot.toe - m.foot_cop_x) * R_z / (Wall * L)});
    EXPECT_NEAR(calcMinSupportMargin(H, m.f_hand), policy, 1e-12) << "t = " << m.t;
    EXPECT_GE(sp.t, policy - 1e-12);
    ++checked;
  }
  EXPECT_GT(checked, 20);
}

TEST(Optimize, ScenarioTomlRoundTrips) {
  for (const Scenario& s : {loadScenario(""), quickResult().optimum,
                            loadScenario(std::string(DYNLIFT_SOURCE_DIR) + "/data/hrp2_box_light_limbs.toml")}) {
    const std::string text = formatScenarioToml(s, "line one\n\nline three");
    EXPECT_EQ(text.rfind("# line one\n#\n# line three\n", 0), 0u) << text.substr(0, 80);
    for (const ScenarioKey& k : scenarioSchema()) {
      const std::string name = k.key.substr(k.key.find('.') + 1);
      EXPECT_NE(text.find("\n" + name + " = "), std::string::npos) << k.key;
    }
    const Scenario back = parseScenario(text, "round trip");
    EXPECT_EQ(formatScenarioToml(back, ""), formatScenarioToml(s, ""));
    EXPECT_EQ(back.impact.torso_com, s.impact.torso_com);
    EXPECT_EQ(back.impact.torso_pitch_deg, s.impact.torso_pitch_deg);
    EXPECT_EQ(back.preliminary.path_length, s.preliminary.path_length);
    EXPECT_EQ(back.arms.forearm_com, s.arms.forearm_com);
    EXPECT_EQ(back.has_articulated, s.has_articulated);
  }
  // Without the articulated sections the file has none of them.
  Scenario reduced = loadScenario("");
  reduced.has_articulated = false;
  const std::string text = formatScenarioToml(reduced, "");
  EXPECT_EQ(text.find("[legs]"), std::string::npos);
  EXPECT_FALSE(parseScenario(text, "reduced").has_articulated);
}

TEST(OptimizeCli, WritesAScenarioThatVerifies) {
  const fs::path dir = freshDir("cli");
  const testing::CommandResult r = runDynlift("optimize --max-evals 40 --starts 1 --json --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_GT(j["optimum"]["margins"]["worst"].get<double>(), j["default"]["margins"]["worst"].get<double>());
  EXPECT_TRUE(j["verification"]["all_identities_hold"].get<bool>());
  for (const char* f : {"optimized.toml", "optimize.json", "default/motion.csv", "default/summary.json",
                        "optimum/motion.csv", "optimum/summary.json"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  EXPECT_EQ(nlohmann::json::parse(readFile((dir / "optimize.json").string())), j);
  const std::string toml = readFile((dir / "optimized.toml").string());
  EXPECT_EQ(toml.rfind("# Generated by `dynlift optimize`", 0), 0u);

  const testing::CommandResult v = runDynlift("verify --mode exact --scenario " + (dir / "optimized.toml").string());
  EXPECT_EQ(v.exit_code, 0) << v.out << v.err;
  // The file holds exactly the optimum: simulating it gives the optimum's motion, sample for sample.
  const fs::path sim = dir / "resim";
  const testing::CommandResult s =
      runDynlift("simulate --mode exact --scenario " + (dir / "optimized.toml").string() + " --out " + sim.string());
  ASSERT_EQ(s.exit_code, 0) << s.err;
  EXPECT_EQ(readFile((sim / "motion.csv").string()), readFile((dir / "optimum/motion.csv").string()));
  fs::remove_all(dir);
}

TEST(OptimizeCli, BadInputsExit2AndWriteNothing) {
  const fs::path dir = freshDir("bad");
  const std::string no_arms = testing::writeTempFile(
      "[world]\ngravity = 9.80665\n[robot]\nmass = 58.0\ninertia = 2.5\nheel = -0.1086\ntoe = 0.1086\nmu_foot = 0.8\n"
      "[object]\nmass = 4.5\ngrasp = [0.54, 0.495]\nbase_length = 0.3\ncom_from_edge = 0.15\nmu = 0.4\n"
      "[impact]\ntorso_com = [0.05, 0.72]\ntorso_pitch_deg = 20.0\nlift_angle_deg = 135.0\n"
      "[preliminary]\npath_length = 0.15\nfinish_time = 1.0\n");
  for (const std::string& args :
       {std::string("--mode paper"), std::string("--mode nonsense"), std::string("--max-evals 0"),
        std::string("--starts 0"), std::string("--search-dt 0"), std::string("--dt -1"),
        std::string("--algorithm simplex"), std::string("--set impact.torso_cm=[0.1,0.7]"),
        std::string("--set impact.torso_com=[0.05,1.4]"), std::string("--scenario /nonexistent.toml"),
        "--scenario " + no_arms, std::string("--max-evals many")}) {
    const testing::CommandResult r = runDynlift("optimize " + args + " --out " + dir.string());
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    EXPECT_EQ(r.errLines(), 1) << args << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << args;
    EXPECT_FALSE(fs::exists(dir)) << args;
  }
  std::remove(no_arms.c_str());
}

}  // namespace
}  // namespace dynlift
