// The error contract of the forward integration, through the real binary and the library: the
// integrator's own diagnostics never reach stderr raw (one error line, or nothing on success); a
// quantity that does not apply is left out of forward_summary.json, never a failure; every run
// is bounded in wall-clock time and in steps, then exits 4 with one line; an input that drove
// Simbody's rigid impulse solver into its assertion (SIGABRT) is a result or one error line.
// Every command runs under a kill timeout, so a hang fails the test instead of holding it.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>
#include <limits>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "model/scenario.h"
#include "solver/forward/forward_simulation.h"
#include "solver/forward/stdout_silencer.h"
#include "solver/forward/tracking_controller.h"
#include "solver/motion/whole_motion.h"
#include "tests/run_command.h"
#include "verify/output/forward_report.h"
#include "verify/output/json_output.h"
#include "verify/serve/serve_api.h"

namespace dynlift {
namespace {

namespace fs = std::filesystem;
using testing::CommandResult;
using testing::runDynlift;

// A compliant run of data/hrp2_box.toml takes ~1 s and a rigid one up to ~18 s on a loaded
// machine; a command still running after this has hung (the cases with a time cap set it to 2 s).
constexpr int kTimeoutSeconds = 180;

// A run whose command must fail: exit status, exactly one `dynlift: error:` line holding
// `fragment`, nothing on stdout, no output folder.
void expectOneErrorLine(const std::string& args, int exit_code, const std::string& fragment) {
  const std::string parent = testing::tempDir("fwd_hostile");
  const std::string dir = parent + "/out";
  const CommandResult r = runDynlift(args + " --out " + dir, kTimeoutSeconds);
  EXPECT_FALSE(r.timed_out) << args;
  EXPECT_EQ(r.exit_code, exit_code) << args << "\n" << r.err;
  EXPECT_EQ(r.errLines(), 1) << args << "\n" << r.err;
  EXPECT_EQ(r.err.rfind("dynlift: error: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(fragment), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "") << r.out;
  EXPECT_FALSE(fs::exists(dir)) << "a failed run created " << dir;
  std::error_code ec;
  fs::remove_all(parent, ec);
}

// A run that must succeed with empty stderr; returns its --json summary (every number finite).
nlohmann::json expectCleanSuccess(const std::string& args) {
  const std::string parent = testing::tempDir("fwd_hostile");
  const CommandResult r = runDynlift(args + " --json --out " + parent + "/out", kTimeoutSeconds);
  std::error_code ec;
  fs::remove_all(parent, ec);
  EXPECT_FALSE(r.timed_out) << args;
  EXPECT_EQ(r.exit_code, 0) << args << "\n" << r.err;
  EXPECT_EQ(r.err, "") << args;
  const nlohmann::json j = nlohmann::json::parse(r.out, nullptr, false);
  EXPECT_FALSE(j.is_discarded()) << r.out;
  if (j.is_discarded()) return nlohmann::json::object();
  EXPECT_NO_THROW(checkFiniteJson(j, "forward_summary.json"));
  return j;
}

// --- Integrator diagnostics ---------------------------------------------------------------------

TEST(ForwardHostile, ImpossibleAccuracyIsOneErrorLineNotCpodesText) {
  // CPODES refuses the accuracy at the first step ("too much accuracy requested"), and used to
  // write five lines of its own to stderr.
  expectOneErrorLine("simulate --forward --set contact.accuracy=1e-300", 4, "CPODES");
}

TEST(ForwardHostile, StiffLockSucceedsWithEmptyStderr) {
  // The lock's stiffness makes CPODES hit its internal step limit (a warning it printed four
  // lines of), and the run still ends: a result, with nothing on stderr.
  const nlohmann::json j = expectCleanSuccess("simulate --forward --set contact.lock_stiffness=1e9");
  EXPECT_TRUE(j.contains("events"));
}

TEST(ForwardHostile, StiffLockTextOutputHasEmptyStderrToo) {
  const std::string parent = testing::tempDir("fwd_hostile");
  const CommandResult r =
      runDynlift("simulate --forward --set contact.lock_stiffness=1e9 --out " + parent + "/out", kTimeoutSeconds);
  std::error_code ec;
  fs::remove_all(parent, ec);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_NE(r.out.find("dynlift simulate --forward"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("CPODES"), std::string::npos) << r.out;
}

// CPODES writes with fprintf(stderr): while a silencer lives nothing reaches descriptor 2, and
// the last one to end hands it back (several runs overlap on a robustness study's threads).
TEST(StderrSilencer, SwallowsLibraryDiagnosticsAndRestores) {
  ::testing::internal::CaptureStderr();
  {
    StderrSilencer quiet;
    std::fprintf(stderr, "[CPODES ERROR]  CPode\n  At t = 0, hidden\n");
  }
  std::fprintf(stderr, "shown\n");
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "shown\n");
}

TEST(StderrSilencer, OverlappingLifetimesStaySilentUntilTheLastEnds) {
  ::testing::internal::CaptureStderr();
  auto first = std::make_unique<StderrSilencer>();
  auto second = std::make_unique<StderrSilencer>();
  first.reset();  // not the last: still silent
  std::fprintf(stderr, "[CPODES WARNING] hidden\n");
  std::cerr << "hidden too\n";
  second.reset();
  std::fprintf(stderr, "shown\n");
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "shown\n");
}

TEST(StderrSilencer, TheToolsOwnLinesPassThrough) {
  ::testing::internal::CaptureStderr();
  {
    StderrSilencer quiet;
    std::fprintf(stderr, "[CPODES WARNING] hidden\n");
    writeStderr("progress 1/2\n");
  }
  writeStderr("progress 2/2\n");
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "progress 1/2\nprogress 2/2\n");
}

TEST(StderrSilencer, TwoThreadsSilencingInTurnLeakNothing) {
  ::testing::internal::CaptureStderr();
  auto runs = [] {
    for (int i = 0; i < 2000; ++i) {
      const StderrSilencer quiet;
      std::fprintf(stderr, "[CPODES WARNING] %d\n", i);
    }
  };
  std::thread a(runs), b(runs);
  a.join();
  b.join();
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
}

// --- Quantities that do not apply ---------------------------------------------------------------

TEST(ForwardHostile, BoxThatNeverLeavesTheFloorIsAResult) {
  // 5 N m cannot lift the box: the lift-off time does not exist and is left out.
  const nlohmann::json j = expectCleanSuccess("simulate --forward --set control.torque_limit=5");
  EXPECT_FALSE(j.contains("box_liftoff_time")) << j.dump();
  // The falsifier: the box did leave the floor (both corners above the clearance at the end).
  EXPECT_LE(j.value("box_final_height", 1.0), OutcomeThresholds::kClear);
  for (const auto& c : j.value("events", nlohmann::json::array())) EXPECT_NE(c.get<std::string>(), "followed_plan");
}

TEST(ForwardHostile, RigidWithoutDampingOmitsTheInfiniteStepBound) {
  // control.kd = 0: the bound 2 / (k_d mu_max) is infinite, no bound applies.
  const nlohmann::json j = expectCleanSuccess("simulate --forward --contact rigid --set control.kd=0");
  EXPECT_FALSE(j.contains("rigid_step_bound")) << j.dump();
  EXPECT_EQ(j.value("contact", ""), "rigid");
}

TEST(ForwardHostile, SummaryLeavesOutEveryNonApplicableMeasure) {
  // A run that never lifted the box, never loaded a contact and has no step bound: built by
  // hand, so every non-applicable value is there at once.
  ForwardResult r{};
  r.contact = ContactModel::rigid;
  r.mode = DesignMode::paper;
  r.dt = 1e-3;
  r.step = 1e-3;
  r.t_impact = 0.5;
  r.t_end = 1.0;
  r.box_inertia = 0.1;
  r.box_liftoff_time = -1;
  r.rigid_step_bound = std::numeric_limits<double>::infinity();
  r.zmp_min = r.foot_zmp_min = std::numeric_limits<double>::infinity();
  r.zmp_max = r.foot_zmp_max = -std::numeric_limits<double>::infinity();
  const nlohmann::json j = summarize(r);
  EXPECT_NO_THROW(checkFiniteJson(j, "forward_summary.json"));
  for (const char* k : {"box_liftoff_time", "rigid_step_bound", "zmp_range", "foot_zmp_range"})
    EXPECT_FALSE(j.contains(k)) << k;
  // The falsifier: with the quantities present they are written.
  r.box_liftoff_time = 0.7;
  r.rigid_step_bound = 2.5e-5;
  r.zmp_min = r.foot_zmp_min = -0.1;
  r.zmp_max = r.foot_zmp_max = 0.1;
  const nlohmann::json k = summarize(r);
  EXPECT_DOUBLE_EQ(k.at("box_liftoff_time").get<double>(), 0.7);
  EXPECT_DOUBLE_EQ(k.at("rigid_step_bound").get<double>(), 2.5e-5);
  EXPECT_EQ(k.at("zmp_range").size(), 2u);
  EXPECT_EQ(k.at("foot_zmp_range").size(), 2u);
}

TEST(ForwardHostile, ServerAnswersABoxThatNeverLeavesTheFloor) {
  // /api/forward answered 422 for the same body: the summary is the command line's.
  const ServeApi api{ServeBase{}};
  const nlohmann::json j = nlohmann::json::parse(api.forward(R"({"set": {"control.torque_limit": 5}})"));
  EXPECT_FALSE(j.at("summary").contains("box_liftoff_time"));
  EXPECT_NO_THROW(checkFiniteJson(j.at("summary"), "summary"));
}

// --- Bounded integration --------------------------------------------------------------------------

TEST(ForwardHostile, SlowIntegrationStopsAtTheTimeLimit) {
  // At contact.transition_velocity = 1e-12 CPODES crawls (t = -0.19 s after 400 s); the run
  // must stop at its wall-clock limit with one line.
  expectOneErrorLine("simulate --forward --set contact.transition_velocity=1e-12 --compute-limit 2", 4,
                     "limit of 2 s of computation");
}

TEST(ForwardHostile, PlainSimulatesJudgingRunsAreBoundedToo) {
  // simulate without --forward judges the design in forward dynamics: the crawling compliant
  // run stops at the limit and counts as not run, the command still answers.
  const nlohmann::json j = expectCleanSuccess("simulate --set contact.transition_velocity=1e-12 --compute-limit 2");
  bool compliant_judged = false;
  for (const auto& judge : j.at("verdict").at("judges"))
    if (judge.value("model", "") == "forward (compliant)") {
      compliant_judged = true;
      EXPECT_EQ(judge.value("class", ""), "invalid") << judge.dump();
    }
  EXPECT_TRUE(compliant_judged) << j.at("verdict").dump();
}

TEST(ForwardHostile, ServersCrawlingForwardRunStopsAtItsLimit) {
  // /api/forward gave no reply in 120 s: one sample's integration held the check of the limit.
  ServeBase base;
  base.compute_limit = 1;
  const ServeApi api(base);
  try {
    (void)api.forward(R"({"set": {"contact.transition_velocity": 1e-12}})");
    ADD_FAILURE() << "the crawling run finished";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("past the limit of 1 s of computation"), std::string::npos) << e.what();
  }
}

TEST(ForwardHostile, RigidRunStopsAtTheTimeLimitToo) {
  // A rigid lift takes seconds of wall-clock time; a 0.3 s limit stops it, one line.
  expectOneErrorLine("simulate --forward --contact rigid --compute-limit 0.3", 4, "limit of 0.3 s of computation");
}

TEST(ForwardHostile, StepLimitStopsTheRun) {
  expectOneErrorLine("simulate --forward --max-steps 1000", 4, "limit of 1000 integrator steps");
  expectOneErrorLine("simulate --forward --contact rigid --max-steps 50", 4, "limit of 50 integrator steps");
}

TEST(ForwardHostile, BadLimitsAreBadInput) {
  expectOneErrorLine("simulate --forward --compute-limit -1", 2, "--compute-limit");
  expectOneErrorLine("simulate --forward --compute-limit inf", 2, "--compute-limit");
  expectOneErrorLine("simulate --forward --compute-limit nan", 2, "--compute-limit");
  expectOneErrorLine("simulate --forward --max-steps -5", 2, "--max-steps");
}

TEST(ForwardHostile, EveryRunHasAStepLimitByDefault) {
  EXPECT_GT(ForwardOptions{}.max_steps, 0);
  EXPECT_GT(kForwardComputeLimit, 0);
  // The library refuses a negative limit by its quantity's name.
  const Scenario s = loadScenario("");
  ForwardOptions o;
  o.max_steps = -1;
  try {
    simulateForward(s, DesignMode::paper, o);
    ADD_FAILURE() << "a negative step limit was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("step limit"), std::string::npos) << e.what();
  }
}

// --- Simbody's rigid impulse-solver assertion ---------------------------------------------------

TEST(ForwardHostile, UnloadedPlanFootGivesAFiniteHandForce) {
  // The root cause: object.mass = 30 in exact mode plans a foot load N <= 0 before the impact,
  // where the plan's foot CoP is 0/0 or x/0; the controller's CoP shift N (x_t - x_p) was then
  // NaN, and so its torque and the rigid stepper's impulse problem.
  const Scenario s = loadScenario("", {"object.mass=30"});
  const WholeMotion w = simulateWholeMotion(s, DesignMode::exact, 1e-3);
  bool unloaded = false;
  for (const MotionSample& m : w.samples) unloaded = unloaded || (m.t < w.design.finish_time / 2 && !(m.f_foot.y() > 0));
  ASSERT_TRUE(unloaded) << "the case no longer has an unloaded plan foot: pick another";
  const JointPlan plan(w, w.design.C.x(), s.control.foot_cop_target);
  for (const MotionSample& m : w.samples) {
    const JointReference r = plan.at(m.t);
    EXPECT_TRUE(std::isfinite(r.f_hand.x()) && std::isfinite(r.f_hand.y())) << "t = " << m.t;
  }
}

TEST(ForwardHostile, RigidExactHeavyBoxIsNoAbort) {
  // It aborted (SIGABRT, PGSImpulseSolver.cpp:184 'maxLen >= 0'); now the foot leaves the floor
  // and the run stops on the documented step bound, one line.
  expectOneErrorLine("simulate --forward --contact rigid --mode exact --set object.mass=30", 4, "the foot left the floor");
}

TEST(ForwardHostile, CompliantExactHeavyBoxIsAResult) {
  // The same NaN torque used to fail the compliant run with CPODES text on stderr.
  const nlohmann::json j = expectCleanSuccess("simulate --forward --mode exact --set object.mass=30");
  EXPECT_FALSE(j.value("events", nlohmann::json::array()).empty());
}

TEST(ForwardHostile, ReportWithTheHeavyBoxIsAReport) {
  // The report runs every mode forward with both contact models; it aborted in the rigid exact
  // run. Each run that cannot finish is now a finding of its mode, and the report is written.
  const std::string parent = testing::tempDir("fwd_hostile");
  const CommandResult r = runDynlift("report --jobs 1 --set object.mass=30 --out " + parent + "/out", kTimeoutSeconds);
  const bool page = fs::exists(parent + "/out/report.html");
  std::error_code ec;
  fs::remove_all(parent, ec);
  EXPECT_FALSE(r.timed_out);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");  // not a terminal: no progress lines, and nothing from the integrators
  EXPECT_TRUE(page);
}

}  // namespace
}  // namespace dynlift
