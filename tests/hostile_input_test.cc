// Hostile input through the real binary: every rejection is a documented exit status, exactly one
// stderr line `dynlift: error: ...` naming the key (or flag) and the rule, nothing on stdout, no
// output folder, and it ends (each command runs under a kill timeout, so a hang fails the test).
// The exit-4 mapping is tested on the mapping function itself (verify/cli/exit_code.h), and a seeded
// random test drives values across and far outside every key's range through the library.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <new>
#include <random>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "model/closed_form.h"
#include "model/scenario.h"
#include "solver/motion/whole_motion.h"
#include "tests/run_command.h"
#include "verify/output/design_report.h"
#include "verify/cli/error_line.h"
#include "verify/cli/exit_code.h"
#include "verify/output/json_output.h"
#include "verify/studies/robustness.h"
#include "verify/studies/sweep.h"

namespace dynlift {
namespace {

namespace fs = std::filesystem;
using testing::CommandResult;
using testing::runDynlift;

// A rejected command must be killed long before this (the slowest rejection here is a
// validation after parsing, milliseconds); a run that reaches it has hung.
constexpr int kTimeoutSeconds = 60;

struct Hostile {
  std::string name;
  std::string args;  ///< "{D}" stands for an output folder that must not appear
  int exit_code;
  std::string fragment;  ///< must appear in the one stderr line
};

void PrintTo(const Hostile& h, std::ostream* os) { *os << h.args; }

std::string withDir(std::string args, const std::string& dir) {
  for (std::size_t p; (p = args.find("{D}")) != std::string::npos;) args.replace(p, 3, dir);
  return args;
}

class HostileInput : public ::testing::TestWithParam<Hostile> {};

TEST_P(HostileInput, OneLineNoStdoutNoFolder) {
  const Hostile& h = GetParam();
  const std::string parent = testing::tempDir("hostile");
  const std::string dir = parent + "/out";
  const CommandResult r = runDynlift(withDir(h.args, dir), kTimeoutSeconds);
  EXPECT_EQ(r.exit_code, h.exit_code) << h.args << "\n" << r.err;
  EXPECT_EQ(r.errLines(), 1) << r.err;
  EXPECT_EQ(r.err.rfind("dynlift: error: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(h.fragment), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "") << r.out;
  EXPECT_FALSE(fs::exists(dir)) << "a rejected run created " << dir;
  std::error_code ec;
  fs::remove_all(parent, ec);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, HostileInput,
    ::testing::Values(
        // Values the physics cannot hold: each names its key.
        Hostile{"tiny_object_inertia", "verify --set object.inertia=1e-9", 2, "object.inertia = 1e-09"},
        Hostile{"huge_object_mass", "verify --set object.mass=1e20", 2, "object.mass = 1e+20"},
        Hostile{"huge_path_length", "verify --set preliminary.path_length=1e308", 2, "preliminary.path_length"},
        Hostile{"short_finish_time", "simulate --set preliminary.finish_time=0.01 --out {D}", 2,
                "preliminary.finish_time = 0.01"},
        Hostile{"weak_gravity", "simulate --set world.gravity=0.01 --out {D}", 2, "world.gravity = 0.01"},
        Hostile{"forearm_inertia", "simulate --set arms.forearm_inertia=180 --out {D}", 2, "m L^2"},
        Hostile{"huge_finish_time", "simulate --set preliminary.finish_time=1e12 --out {D}", 2,
                "preliminary.finish_time"},
        Hostile{"design_gravity", "design --json --set world.gravity=1e308", 2, "world.gravity"},
        Hostile{"design_robot_mass", "design --json --set robot.mass=1e308", 2, "robot.mass"},
        Hostile{"design_torso_com", "design --json --set 'impact.torso_com=[1e300, 0.7]'", 2, "impact.torso_com"},
        Hostile{"design_finish_time", "design --json --set preliminary.finish_time=2e-308", 2,
                "preliminary.finish_time"},
        // Work that would not end or would not fit: the cap is named.
        Hostile{"sweep_1e12", "sweep --x object.mass=1:10:1000000 --y object.grasp.x=0.3:0.9:1000000 --out {D}", 2,
                "at most 1000000 points"},
        Hostile{"sweep_1e7", "sweep --x object.mass=1:10:10000 --y object.grasp.x=0.3:0.9:1000 --out {D}", 2,
                "at most 1000000 points"},
        Hostile{"sweep_threads", "sweep --x object.mass=1:10:3 --threads 2147483647 --out {D}", 2, "--threads"},
        Hostile{"sweep_negative_threads", "sweep --x object.mass=1:10:3 --threads -1 --out {D}", 2, "--threads"},
        Hostile{"sweep_nan_axis", "sweep --x object.mass=nan:10:3 --out {D}", 2, "finite"},
        Hostile{"dt_row_cap", "simulate --dt 1e-9 --out {D}", 2, "cap of 1000000 samples"},
        Hostile{"dt_nan", "simulate --dt nan --out {D}", 2, "--dt"},
        Hostile{"dt_inf", "simulate --dt inf --out {D}", 2, "--dt"},
        Hostile{"dt_static", "simulate --static --dt 1e-9 --out {D}", 2, "--dt"},
        // A key or a value with a newline still gives one line.
        Hostile{"newline_in_key", "design --set \"$(printf 'object.mass\\n=6')\"", 2, "one line"},
        Hostile{"newline_in_value", "design --set \"$(printf 'object.mass=6\\nrobot.mass = 1')\"", 2, "one line"},
        Hostile{"control_in_key", "design --set \"$(printf 'obj\\033[2Jct.mass=6')\"", 2, "--set"},
        // Commands that write folders: bad input leaves stdout empty and no folder.
        Hostile{"report_bad_mass", "report --out {D} --set object.mass=-1", 2, "object.mass = -1"},
        Hostile{"figures_bad_mass", "figures --out {D} --set object.mass=-1", 2, "object.mass = -1"},
        Hostile{"figures_jobs", "figures --out {D} --jobs -1", 2, "--jobs"},
        // Every numeric flag of optimize.
        Hostile{"min_box_height_nan", "optimize --min-box-height nan --out {D}", 2, "--min-box-height"},
        Hostile{"min_box_height_inf", "optimize --min-box-height inf --out {D}", 2, "--min-box-height"},
        Hostile{"min_box_height_negative", "optimize --min-box-height -1 --out {D}", 2, "--min-box-height"},
        Hostile{"optimize_search_dt_nan", "optimize --search-dt nan --out {D}", 2, "--search-dt"},
        Hostile{"optimize_dt_nan", "optimize --dt nan --out {D}", 2, "--dt"},
        Hostile{"optimize_max_evals", "optimize --max-evals 1000000000 --out {D}", 2, "--max-evals"},
        Hostile{"optimize_starts", "optimize --starts 17 --out {D}", 2, "--starts"},
        Hostile{"optimize_algorithm", "optimize --algorithm simplex --out {D}", 2, "--algorithm"},
        Hostile{"verify_unknown_flag", "verify --test-perturb copn.foot_impulse=nan", 2, "--test-perturb"},
        // Integer flags: a value beyond the variable's type is refused as typed, not clamped to it.
        Hostile{"robustness_seed_negative", "robustness --samples 2 --seed -1 --out {D}", 2, "--seed: -1 is negative"},
        Hostile{"robustness_seed_overflow", "robustness --samples 2 --seed 99999999999999999999999 --out {D}", 2,
                "--seed: 99999999999999999999999 is out of range"},
        Hostile{"robustness_seed_hex", "robustness --samples 2 --seed 0x10 --out {D}", 2, "--seed: 0x10 is not a whole number"},
        Hostile{"robustness_samples_overflow", "robustness --samples 99999999999999999999 --seed 1 --out {D}", 2,
                "--samples: 99999999999999999999 is out of range"},
        Hostile{"robustness_samples_float", "robustness --samples 1e3 --seed 1 --out {D}", 2, "--samples: 1e3 is not a whole number"},
        Hostile{"robustness_fifo_scenario", "robustness --samples 2 --seed 1 --scenario /dev/zero --out {D}", 2,
                "only a regular file is read"},
        Hostile{"report_robustness_overflow", "report --robustness 99999999999999999999 --out {D}", 2,
                "--robustness: 99999999999999999999 is out of range"},
        Hostile{"serve_port_float", "serve --port 1e9", 2, "--port: 1e9 is not a whole number"},
        // A study that cannot start creates nothing: the nominal lift runs before the folder.
        Hostile{"robustness_unreachable_box", "robustness --samples 2 --seed 1 --boundary-steps 0 --out {D} --set object.mass=45",
                2, "out of reach"},
        Hostile{"robustness_unreachable_box_nested",
                "robustness --samples 1 --seed 3 --boundary-steps 0 --out {D}/a/b --set object.mass=40", 2, "out of reach"},
        // An empty path is bad input, not an I/O failure.
        Hostile{"empty_out_simulate", "simulate --out ''", 2, "--out: '' is an empty path"},
        Hostile{"empty_out_robustness", "robustness --samples 1 --seed 1 --out ''", 2, "--out: '' is an empty path"},
        Hostile{"empty_out_sweep", "sweep --x object.mass=1:10:2 --out ''", 2, "--out: '' is an empty path"},
        Hostile{"empty_out_figures", "figures --out ''", 2, "--out: '' is an empty path"},
        Hostile{"empty_out_report", "report --out ''", 2, "--out: '' is an empty path"},
        Hostile{"empty_out_optimize", "optimize --out ''", 2, "--out: '' is an empty path"},
        Hostile{"empty_scenario_design", "design --scenario ''", 2, "--scenario: '' is an empty path"},
        Hostile{"empty_scenario_simulate", "simulate --scenario '' --out {D}", 2, "--scenario: '' is an empty path"},
        Hostile{"empty_scenario_serve", "serve --scenario '' --port 0", 2, "--scenario: '' is an empty path"},
        // Grid ends whose span overflows a double: the flag, the spec and the rule.
        Hostile{"sweep_span_overflow", "sweep --x object.mass=-1e308:1e308:3 --out {D}", 2, "--x: sweep axis 'object.mass=-1e308:1e308:3'"},
        Hostile{"sweep_step_overflow", "sweep --x object.mass=0:1.7e308:3 --out {D}", 2, "overflows"},
        Hostile{"sweep_step_overflow_many", "sweep --x object.mass=1e308:1.7976931348623157e308:1000000 --out {D}", 2,
                "overflows"},
        Hostile{"sweep_y_span_overflow",
                "sweep --x object.mass=1:10:2 --y object.grasp.x=-1.7e308:1.7e308:2 --out {D}", 2, "--y: sweep axis"},
        // --search-dt is held to --dt's rules.
        Hostile{"optimize_search_dt_tiny", "optimize --search-dt 1e-300 --out {D}", 2, "--search-dt"},
        Hostile{"optimize_search_dt_row_cap", "optimize --search-dt 1e-9 --out {D}", 2, "cap of 1000000 samples"},
        Hostile{"optimize_search_dt_negative", "optimize --search-dt -0.001 --out {D}", 2, "--search-dt"},
        // One key, one --set.
        Hostile{"set_twice", "design --set object.mass=5 --set object.mass=6", 2, "the key object.mass is already set"},
        Hostile{"set_twice_same_value", "simulate --set robot.mu_foot=0.5 --set robot.mu_foot=0.5 --out {D}", 2,
                "give each key once"},
        Hostile{"set_uncertainty_twice",
                "robustness --samples 1 --seed 1 --out {D} --set 'uncertainty.object.mass=\"uniform 1%\"' --set "
                "'uncertainty.object.mass=\"normal 1%\"'",
                2, "the key uncertainty.object.mass is already set"}),
    [](const auto& info) { return info.param.name; });

// A motion that asks the floor to pull is a result: exit 0, the outcome and its time in
// summary.json, the human summary says it.
TEST(LeftFloor, IsAnOutcomeWithItsTime) {
  const std::string parent = testing::tempDir("leftfloor");
  const CommandResult r = runDynlift("simulate --set preliminary.finish_time=0.05 --out " + parent, kTimeoutSeconds);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_NE(r.out.find("infeasible: the robot leaves the floor at t = "), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(testing::readFile(parent + "/summary.json"));
  EXPECT_EQ(j.at("outcome"), "left_floor");
  EXPECT_FALSE(j.at("success").get<bool>());
  const double t = j.at("left_floor_time").get<double>();
  EXPECT_GT(t, 0);
  EXPECT_LE(t, 0.05);
  EXPECT_LE(j.at("left_floor_reaction_z").get<double>(), 0);
  EXPECT_NO_THROW(checkFiniteJson(j, "summary.json"));

  const CommandResult js = runDynlift("simulate --json --set preliminary.finish_time=0.05 --out " + parent, kTimeoutSeconds);
  ASSERT_EQ(js.exit_code, 0) << js.err;
  EXPECT_EQ(nlohmann::json::parse(js.out), j);  // stdout is exactly the one JSON object
  std::error_code ec;
  fs::remove_all(parent, ec);
}

// First principles: right after the impact the upper body (torso, arms, box: nearly all the mass)
// turns about B with ω and angular acceleration α = −m_u g A_x / I_uB (gravity's moment about B).
// Its CoM's vertical acceleration is α A_x − ω² A_z, so it asks the floor for
// m_u (g + α A_x − ω² A_z): negative means it is flung upwards, and the motion must stop there.
TEST(LeftFloor, TheUpperBodyIsFlungUpAtTheReportedInstant) {
  Scenario s = loadScenario("", {"preliminary.finish_time=0.05"});
  const WholeMotion w = simulateWholeMotion(s, DesignMode::paper);
  ASSERT_EQ(w.outcome, LiftOutcome::left_floor);
  ASSERT_TRUE(w.impact_reached);
  EXPECT_EQ(w.left_floor_phase, "pendulum");
  EXPECT_NEAR(w.left_floor_time, w.design.finish_time / 2, 1e-3 + 1e-12);
  const ArticulatedImpact& i = w.impact;
  const double g = s.world.gravity, omega = i.omega_post;
  const double alpha = -i.m_upper * g * i.A_upper.x() / i.I_upperB;
  const double f_z_upper = i.m_upper * (g + alpha * i.A_upper.x() - omega * omega * i.A_upper.y());
  EXPECT_LT(f_z_upper, 0);
  EXPECT_LE(w.left_floor_reaction_z, 0);
  for (const MotionSample& m : w.samples) EXPECT_LT(m.t, w.left_floor_time);
  // The default scenario stays on the floor.
  EXPECT_NE(simulateWholeMotion(loadScenario(""), DesignMode::paper).outcome, LiftOutcome::left_floor);
}

TEST(LeftFloor, SweepClassifiesItAsInfeasible) {
  const Scenario base = loadScenario("");
  const SweepResult r = runSweep(base, DesignMode::paper, parseSweepAxis("preliminary.finish_time=0.05:1:2", base),
                                 std::nullopt, 1);
  ASSERT_EQ(r.points.size(), 2u);
  EXPECT_EQ(r.points[0].cls, PointClass::infeasible);
  EXPECT_NE(r.points[0].reason.find("the floor would have to pull from t = "), std::string::npos) << r.points[0].reason;
  EXPECT_EQ(r.points[0].verdict, LiftVerdictClass::hops);  // the floor cannot pull: a hop
  EXPECT_EQ(r.points[1].reason.find("leaves the floor"), std::string::npos) << r.points[1].reason;
}

// The one sample-spacing rule, for every caller.
TEST(SampleSpacing, OneRuleNamingTheQuantityAndTheCap) {
  try {
    checkSampleSpacing(1e-9, 2.0, "sample spacing dt");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.quantity(), "sample spacing dt");
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("sample spacing dt = 1e-09 s", 0), 0u) << m;
    EXPECT_NE(m.find(std::to_string(kMaxSamples)), std::string::npos) << m;
    EXPECT_NE(m.find("dt must be >= 2e-06 s"), std::string::npos) << m;
    EXPECT_EQ(m.find("--"), std::string::npos) << "the library names no flag: " << m;
  }
  EXPECT_NO_THROW(checkSampleSpacing(2e-6, 2.0));
  EXPECT_THROW(checkSampleSpacing(0.03, 0), InputError);
  EXPECT_THROW(checkSampleSpacing(std::nan(""), 0), InputError);
  EXPECT_THROW(simulateStaticLift(loadScenario(""), DesignMode::paper, 1e-9), InputError);
}

// ---- The mapping of every exception to its exit status and line -----------------------------

int codeOf(std::exception_ptr e, std::string& line) { return exitCodeFor(std::move(e), line); }

template <typename E>
int codeOf(const E& e, std::string& line) {
  return exitCodeFor(std::make_exception_ptr(e), line);
}

struct SimbodyLikeError : SimTK::Exception::Base {
  SimbodyLikeError() : Base("impact.cc", 42) { setMessage("factorization failed\n  (rank 3 of 4)"); }
};

TEST(ExitCodes, EveryExceptionMapsToItsStatusAndOneLine) {
  std::string line;
  EXPECT_EQ(codeOf(InputError("object.mass = -1: must be in [0.001, 1000] kg"), line), 2);
  EXPECT_EQ(line, "dynlift: error: object.mass = -1: must be in [0.001, 1000] kg\n");
  EXPECT_EQ(codeOf(ToolError("gnuplot failed"), line), 3);
  EXPECT_EQ(codeOf(std::filesystem::filesystem_error("cannot write", std::make_error_code(std::errc::no_space_on_device)), line), 3);
  EXPECT_EQ(codeOf(std::bad_alloc(), line), 3);
  EXPECT_EQ(line, "dynlift: error: out of memory\n");
  EXPECT_EQ(codeOf(NumericalError("L_B is nan"), line), 4);
  EXPECT_EQ(line, "dynlift: error: numerical failure: L_B is nan\n");
  EXPECT_EQ(codeOf(SimbodyLikeError(), line), 4);
  EXPECT_EQ(line.rfind("dynlift: error: numerical failure: Simbody: ", 0), 0u) << line;
  EXPECT_NE(line.find("factorization failed\\n  (rank 3 of 4)"), std::string::npos) << line;
  for (std::exception_ptr e : {std::make_exception_ptr(std::runtime_error("r")), std::make_exception_ptr(std::logic_error("l")),
                               std::make_exception_ptr(std::domain_error("d")), std::make_exception_ptr(std::invalid_argument("i")),
                               std::make_exception_ptr(std::out_of_range("o"))}) {
    EXPECT_EQ(codeOf(e, line), 4);
    EXPECT_EQ(line.rfind("dynlift: error: numerical failure: ", 0), 0u) << line;
  }
  EXPECT_EQ(codeOf(std::make_exception_ptr(42), line), 4);
  EXPECT_EQ(line, "dynlift: error: numerical failure: an exception of unknown type\n");
}

// The library's own messages are one line already: they quote what the user wrote.
TEST(ErrorLine, LibraryErrorsEscapeTheUsersText) {
  EXPECT_STREQ(InputError("key 'a\nb' = \"x\ry\"").what(), "key 'a\\nb' = \"x\\ry\"");
  EXPECT_STREQ(NumericalError("a\tb\x01").what(), "a\\tb\\x01");
  try {
    parseScenario(defaultScenarioToml() + "\n[\"wor\nld\"]\ngravity = 1\n", "t");
    ADD_FAILURE() << "accepted an unknown section";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
  }
  // An integer beyond 2^53 has no exact double: it is read as the nearest one and judged by its range.
  EXPECT_THROW(parseScenario(defaultScenarioToml(), "t", {"robot.mass=9223372036854775807"}), InputError);
}

TEST(ErrorLine, EscapesControlCharactersAndCapsTheLength) {
  EXPECT_EQ(sanitizeErrorMessage("a\nb\rc\td\x01" "e\x7f" "f\\g"), "a\\nb\\rc\\td\\x01e\\x7ff\\g");
  EXPECT_EQ(sanitizeErrorMessage("naïve"), "naïve");  // UTF-8 stays readable
  const std::string line = errorLine(std::string(5000, 'x') + "\n");
  EXPECT_EQ(std::count(line.begin(), line.end(), '\n'), 1);
  EXPECT_LE(line.size(), kMaxErrorMessage + 64);
  EXPECT_NE(line.find("(3001 more characters)"), std::string::npos);
}

TEST(JsonOutput, NamesThePathOfANonFiniteNumberOrNull) {
  nlohmann::json j = {{"a", {{"b", {1.0, std::nan("")}}}}};
  try {
    checkFiniteJson(j, "summary.json");
    ADD_FAILURE() << "accepted";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("summary.json: output /a/b/1 is nan"), std::string::npos) << e.what();
  }
  EXPECT_THROW(checkFiniteJson({{"x", nullptr}}, "x"), NumericalError);
  EXPECT_THROW(checkFiniteJson({{"x", -INFINITY}}, "x"), NumericalError);
  EXPECT_NO_THROW(checkFiniteJson({{"x", 1e308}, {"s", "text"}, {"b", true}, {"n", 3}}, "x"));
}

// ---- Seeded random values across and far outside every key's range --------------------------

// 2000 draws: one to three keys set at once to a value inside the key's range, at or just past
// an end, or far outside (±1e300, ±1e-300, 0, huge multiples). Every draw is either an
// InputError or a design whose every number is finite, in every mode.
TEST(RandomOverrides, AreRejectedOrGiveAFiniteDesign) {
  std::mt19937_64 rng(20070410);
  const std::vector<ScenarioKey>& schema = scenarioSchema();
  std::uniform_int_distribution<std::size_t> pick(0, schema.size() - 1);
  std::uniform_real_distribution<double> U(0, 1);
  auto draw = [&](const ScenarioKey& k) {
    const double span = k.max - k.min;
    switch (static_cast<int>(U(rng) * 8)) {
      case 0: return k.min + U(rng) * span;                     // inside
      case 1: return k.min;                                       // the ends
      case 2: return k.max;
      case 3: return k.min - U(rng) * span;                     // just outside
      case 4: return k.max + U(rng) * span;
      case 5: return (U(rng) < 0.5 ? -1 : 1) * std::pow(10.0, -300 + 600 * U(rng));  // anywhere
      case 6: return U(rng) < 0.5 ? 0.0 : (U(rng) < 0.5 ? 1e300 : -1e-300);
      default: return k.default_value[0] * std::pow(10.0, -12 + 24 * U(rng));  // scaled default
    }
  };
  char buf[128];
  int rejected = 0, accepted = 0;
  for (int n = 0; n < 2000; ++n) {
    std::vector<std::string> sets;
    const int keys = 1 + static_cast<int>(U(rng) * 3);
    for (int i = 0; i < keys; ++i) {
      const ScenarioKey& k = schema[pick(rng)];
      if (k.count == 1)
        std::snprintf(buf, sizeof buf, "%s=%.17g", k.key.c_str(), draw(k));
      else
        std::snprintf(buf, sizeof buf, "%s=[%.17g, %.17g]", k.key.c_str(), draw(k), draw(k));
      sets.emplace_back(buf);
    }
    SCOPED_TRACE(::testing::PrintToString(sets));
    Scenario s;
    try {
      s = parseScenario(defaultScenarioToml(), "random", sets);
    } catch (const InputError&) {
      ++rejected;
      continue;
    }
    for (DesignMode mode : {DesignMode::paper, DesignMode::printed, DesignMode::exact}) {
      try {
        const Design d = calcDesign(s, mode);
        EXPECT_NO_THROW(checkFiniteJson(toJson(d), "design")) << toString(mode);
        ++accepted;
      } catch (const InputError&) {
        ++rejected;
      }
    }
  }
  // Both sides are exercised.
  EXPECT_GT(rejected, 200);
  EXPECT_GT(accepted, 200);
}


// ---- Checked stdout ---------------------------------------------------------------------------

// A command whose stdout cannot be written (a full device, a closed descriptor) fails with
// exit 3 and one line; the same command with a good stdout succeeds (the falsifier).
TEST(Stdout, AFailedWriteExitsThreeWithOneLine) {
  const std::string parent = testing::tempDir("stdout");
  const std::string bin = DYNLIFT_BINARY;
  const std::vector<std::string> commands = {
      "design --json", "keys", "keys --json", "verify", "design --help",
      "sweep --x object.mass=4:5:2 --threads 1 --out " + parent + "/sweep",
      "simulate --out " + parent + "/simulate", "serve --port 0"};
  for (const std::string& c : commands)
    for (const char* redirect : {" >/dev/full", " >&-"}) {
      SCOPED_TRACE(c + redirect);
      const CommandResult r = testing::runShellTimed(bin + " " + c + redirect, kTimeoutSeconds);
      EXPECT_EQ(r.exit_code, 3) << r.err;
      EXPECT_EQ(r.errLines(), 1) << r.err;
      EXPECT_EQ(r.err.rfind("dynlift: error: cannot write the standard output", 0), 0u) << r.err;
    }
  const CommandResult ok = runDynlift("design --json", kTimeoutSeconds);
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_EQ(ok.err, "");
  EXPECT_NO_THROW((void)nlohmann::json::parse(ok.out));
  std::error_code ec;
  fs::remove_all(parent, ec);
}

// ---- TBB's thread count ------------------------------------------------------------------------

// More threads than cores: clamped before TBB sees them, so stderr stays empty on success.
TEST(Threads, ARequestAboveTheCoresIsClampedWithoutAWarning) {
  for (const char* threads : {"1024", "3"}) {
    const CommandResult r =
        runDynlift(std::string("optimize --threads ") + threads + " --independent-starts --max-evals 3 --json", 300);
    EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 1) << threads << ": " << r.err;  // 1: the optimum fails verify
    EXPECT_EQ(r.err, "") << threads;
    EXPECT_EQ(r.err.find("TBB"), std::string::npos) << r.err;
  }
}

// ---- Duplicate keys ----------------------------------------------------------------------------

// The built-in scenario ends with its [uncertainty] table: text appended lands in it.
void expectDuplicateRefused(const std::string& appended, const std::string& key) {
  SCOPED_TRACE(appended);
  const std::string path = testing::writeTempFile(defaultScenarioToml() + "\n" + appended);
  for (const std::string& cmd : {std::string("design"), std::string("robustness --samples 1 --seed 1 --out /nonexistent/x")}) {
    const CommandResult r = runDynlift(cmd + " --scenario " + path, kTimeoutSeconds);
    EXPECT_EQ(r.exit_code, 2) << cmd << ": " << r.err;
    EXPECT_EQ(r.errLines(), 1) << r.err;
    EXPECT_NE(r.err.find("uncertainty." + key + " is given twice"), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "");
  }
  EXPECT_THROW(parseScenario(defaultScenarioToml() + "\n" + appended, "t"), InputError);
  std::remove(path.c_str());
}

TEST(DuplicateKeys, AnUncertaintyKeyGivenTwiceIsRefused) {
  // A dotted and a quoted spelling of one key.
  expectDuplicateRefused("\"object.mass\" = \"normal 1%\"\n", "object.mass");
  // A component key, quoted as a whole and in part.
  expectDuplicateRefused("\"object.grasp.x\" = \"uniform 0.01\"\nobject.\"grasp.x\" = \"uniform 0.02\"\n",
                         "object.grasp.x");
  // A sub-table holding a key the table names again, quoted.
  expectDuplicateRefused("\"legs.shank_mass\" = \"uniform 1%\"\n", "legs.shank_mass");
  // The falsifier: a new key, once, is accepted; --set replaces a file's entry (it is not a
  // second key of the file).
  EXPECT_NO_THROW(parseScenario(defaultScenarioToml() + "\n\"robot.mass\" = \"uniform 1%\"\n", "t"));
  EXPECT_NO_THROW(parseScenario(defaultScenarioToml(), "t", {"uncertainty.object.mass=\"normal 1%\""}));
}

// ---- The robustness checkpoint as a file ---------------------------------------------------------

// Whatever sits at the checkpoint's path is read as a scenario is: never a FIFO (it would
// block), a device (endless), a folder or an oversized file. Refused at once, exit 2, in bounded
// time, with or without --resume, and the thing is left as it was.
TEST(CheckpointFile, OnlyARegularFileOfBoundedSizeIsRead) {
  const std::string parent = testing::tempDir("checkpoint_kind");
  struct Kind {
    std::string name, make, fragment;
  };
  const std::vector<Kind> kinds = {
      {"fifo", "mkfifo {C}", "is a FIFO: only a regular file is read"},
      {"dev_zero", "ln -s /dev/zero {C}", "is a character device"},
      {"dev_null", "ln -s /dev/null {C}", "is a character device"},
      {"folder", "mkdir {C}", "is a folder"},
      {"dangling_link", "ln -s {C}.gone {C}", "cannot read the file"},
      {"huge_sparse", "truncate -s 3G {C}", "too large for a robustness checkpoint"},
  };
  for (const Kind& k : kinds)
    for (const char* resume : {" --resume", ""}) {
      SCOPED_TRACE(k.name + resume);
      const std::string dir = parent + "/" + k.name + (*resume ? "_r" : "");
      const std::string cp = dir + "/robustness.checkpoint";
      fs::create_directories(dir);
      std::string make = k.make;
      for (std::size_t p; (p = make.find("{C}")) != std::string::npos;) make.replace(p, 3, cp);
      ASSERT_EQ(std::system(make.c_str()), 0) << make;
      const CommandResult r =
          runDynlift("robustness --samples 2 --seed 1 --boundary-steps 0 --out " + dir + resume, kTimeoutSeconds);
      EXPECT_EQ(r.exit_code, 2) << r.err;
      EXPECT_EQ(r.errLines(), 1) << r.err;
      EXPECT_NE(r.err.find(k.fragment), std::string::npos) << r.err;
      EXPECT_EQ(r.out, "");
      EXPECT_LT(r.seconds, 20) << "read without blocking, before any lift";
      EXPECT_FALSE(fs::exists(dir + "/robustness.csv"));
      std::error_code ec;
      EXPECT_TRUE(fs::exists(fs::symlink_status(cp, ec))) << "left as it was";
    }
  std::error_code ec;
  fs::remove_all(parent, ec);
}

// ---- The robustness checkpoint's records ---------------------------------------------------------

// A synthetic study (no forward lift): fails above 4.68 kg, one measure.
Scenario syntheticStudyScenario() {
  Scenario s = loadScenario("");
  Uncertainty m;
  m.key = "object.mass";
  m.shape = Uncertainty::Shape::uniform;
  m.percent = true;
  m.spread = 10;
  s.uncertainty = {m};
  return s;
}

SampleOutcome syntheticOutcome(const std::vector<double>& v) {
  SampleOutcome o;
  o.success = v[0] <= 4.68;
  o.classes = {o.success ? "lifted" : "foot_hopped"};
  o.measures = {v[0] - 4.68};
  return o;
}

RobustnessSpec syntheticSpec(std::uint64_t seed, const std::string& dir) {
  RobustnessSpec sp;
  sp.samples = 6;
  sp.seed = seed;
  sp.boundary_steps = 0;
  sp.binding_text = "synthetic";
  sp.measure_names = {"excess_mass"};
  sp.success_of = [](const std::vector<std::string>& c) { return c.size() == 1 && c[0] == "lifted"; };
  sp.out_dir = dir;
  return sp;
}

// A checkpoint of `kept` finished samples, as a kill leaves it.
std::string killedCheckpoint(std::uint64_t seed, const std::string& dir, std::uint64_t kept) {
  RobustnessSpec sp = syntheticSpec(seed, dir);
  sp.progress = [kept](std::uint64_t done, std::uint64_t) {
    if (done >= kept) throw std::runtime_error("killed");
  };
  EXPECT_THROW(runRobustness(syntheticStudyScenario(), sp, syntheticOutcome, serialRunner()), std::runtime_error);
  return testing::readFile(dir + "/" + kCheckpointName);
}

std::vector<std::string> linesOf(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l + "\n");
  return out;
}

// A record with a valid checksum, as a forger (or another tool) would write it.
std::string forgedRecord(const std::string& payload_with_study) {
  char check[20];
  std::snprintf(check, sizeof check, "%016llx", static_cast<unsigned long long>(fnv1a64(payload_with_study)));
  return payload_with_study + " check=" + check + "\n";
}

std::string resumeErrorOf(std::uint64_t seed, const std::string& dir) {
  RobustnessSpec sp = syntheticSpec(seed, dir);
  sp.resume = true;
  try {
    runRobustness(syntheticStudyScenario(), sp, syntheticOutcome, serialRunner());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CheckpointRecords, ARecordOfAnotherStudyOrAnUnphysicalRecordIsRefused) {
  const std::string parent = testing::tempDir("checkpoint_records");
  const std::vector<std::string> seven = linesOf(killedCheckpoint(7, parent + "/seven", 2));
  const std::vector<std::string> eight = linesOf(killedCheckpoint(8, parent + "/eight", 2));
  ASSERT_EQ(seven.size(), 3u);
  ASSERT_EQ(eight.size(), 3u);
  const std::string dir = parent + "/spliced", path = dir + "/" + kCheckpointName;
  fs::create_directories(dir);
  const auto write = [&](const std::string& text) { std::ofstream(path, std::ios::binary) << text; };
  const std::string study = seven[1].substr(seven[1].find(" study="), 7 + 16);
  const std::string payload7 = seven[1].substr(0, seven[1].find(" study="));  // "0 1 lifted 4.4 -0.2"

  // A seed-8 record (its own checksum intact) under the seed-7 header.
  write(seven[0] + seven[1] + eight[2]);
  std::string e = resumeErrorOf(7, dir);
  EXPECT_NE(e.find("checkpoint record at line 3 belongs to another study"), std::string::npos) << e;
  // A record without the study field (the earlier format), with a valid checksum.
  write(seven[0] + forgedRecord(payload7));
  e = resumeErrorOf(7, dir);
  EXPECT_NE(e.find("record at line 2 belongs to another study (no study field"), std::string::npos) << e;

  // Forged records of this study that are not physical.
  const std::vector<std::pair<std::string, std::string>> forged = {
      {"0 1 foot_hopped 4.5 nan", "success = 1 next to the classes foot_hopped"},
      {"0 1 lifted 4.5 nan", "a success without measure 1"},
      {"0 0 lifted 4.5 -0.1", "success = 0 next to the classes lifted"},
      {"0 0 foot_hopped 4.5 inf", "measure 1 = inf"},
      {"0 0 foot_hopped nan -0.1", "uncertain value 1 = nan is not finite"},
      {"0 1 " + std::string(kSimulationFailedClass) + " 4.5 -0.1",
       "success = 1 next to the class " + std::string(kSimulationFailedClass)},
      {"0 1 lifted," + std::string(kInvalidWorldClass) + " 4.5 -0.1",
       "success = 1 next to the class " + std::string(kInvalidWorldClass)},
      {"0 0 Lifted! 4.5 0.3", "outcome class 'Lifted!' is not a class name"},
  };
  for (const auto& [payload, why] : forged) {
    SCOPED_TRACE(payload);
    write(seven[0] + forgedRecord(payload + study));
    e = resumeErrorOf(7, dir);
    EXPECT_NE(e.find("record at line 2 is not a physical record (" + why), std::string::npos) << e;
    EXPECT_EQ(e.find('\n'), std::string::npos);
  }
  // A physical record whose values are not sample 0's draws (4.5 kg is the nominal, not a draw).
  write(seven[0] + forgedRecord("0 1 lifted 4.5 -0.18" + study));
  e = resumeErrorOf(7, dir);
  EXPECT_NE(e.find("record at line 2: its uncertain values are not the draws of sample 0"), std::string::npos) << e;
  // Sample 1's record relabelled as sample 0.
  write(seven[0] + forgedRecord("0" + seven[2].substr(1, seven[2].find(" study=") - 1) + study));
  e = resumeErrorOf(7, dir);
  EXPECT_NE(e.find("are not the draws of sample 0"), std::string::npos) << e;
  // The falsifier: this study's own records resume, and a forged but physical one is merged.
  write(seven[0] + seven[1] + seven[2]);
  EXPECT_EQ(resumeErrorOf(7, dir), "");
  write(seven[0] + forgedRecord(payload7 + study));
  EXPECT_EQ(resumeErrorOf(7, dir), "");
  std::error_code ec;
  fs::remove_all(parent, ec);
}

// A bounded fuzz of the checkpoint reader: 400 seeded mutations (a byte changed, deleted or
// inserted, the file cut) of a real checkpoint. Each resume either refuses (InputError, one
// line) or gives exactly the uninterrupted study's samples: never a crash, never a merge of
// something else.
TEST(CheckpointRecords, RandomMutationsAreRefusedOrChangeNothing) {
  const std::string parent = testing::tempDir("checkpoint_fuzz");
  const std::string dir = parent + "/study", path = dir + "/" + kCheckpointName;
  const auto samplesOf = [](const RobustnessStudy& st) {
    std::string t;
    for (const RobustnessSample& x : st.samples) t += encodeSample(x) + "\n";
    return t;
  };
  RobustnessSpec plain = syntheticSpec(7, "");
  const std::string reference = samplesOf(runRobustness(syntheticStudyScenario(), plain, syntheticOutcome, serialRunner()));
  const std::string original = killedCheckpoint(7, dir, 3);
  std::mt19937_64 rng(20261224);
  int refused = 0, resumed = 0;
  for (int trial = 0; trial < 400; ++trial) {
    std::string text = original;
    const int edits = 1 + static_cast<int>(rng() % 3);
    for (int k = 0; k < edits && !text.empty(); ++k) {
      const std::size_t at = rng() % text.size();
      switch (rng() % 4) {
        case 0: text[at] = static_cast<char>(rng() % 256); break;
        case 1: text.erase(at, 1); break;
        case 2: text.insert(at, 1, "0123456789 .,-enaif=\n"[rng() % 21]); break;
        default: text.resize(at); break;
      }
    }
    std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
    RobustnessSpec sp = syntheticSpec(7, dir);
    sp.resume = true;
    try {
      const std::string got = samplesOf(runRobustness(syntheticStudyScenario(), sp, syntheticOutcome, serialRunner()));
      EXPECT_EQ(got, reference) << "trial " << trial << " merged a changed checkpoint:\n" << text;
      ++resumed;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
      ++refused;
    }
  }
  // Both sides are exercised: cuts keep a valid prefix, changed bytes are refused.
  EXPECT_GT(refused, 100);
  EXPECT_GT(resumed, 20);
  std::error_code ec;
  fs::remove_all(parent, ec);
}

// A study that fails before its first record leaves no checkpoint and no folder behind.
TEST(CheckpointRecords, AStudyThatFailsBeforeItsFirstRecordLeavesNothing) {
  const std::string parent = testing::tempDir("checkpoint_fresh");
  const std::string dir = parent + "/a/b";
  RobustnessSpec sp = syntheticSpec(1, dir);
  const auto failing = [](const std::vector<double>& v) -> SampleOutcome {
    if (v[0] != 4.5) throw InputError("a sample world the lift refuses");  // the nominal (4.5 kg) runs
    return syntheticOutcome(v);
  };
  EXPECT_THROW(runRobustness(syntheticStudyScenario(), sp, failing, serialRunner()), InputError);
  EXPECT_FALSE(fs::exists(parent + "/a"));
  // A nominal world the lift refuses: nothing is created at all.
  const auto refused = [](const std::vector<double>&) -> SampleOutcome { throw InputError("beyond the arms' reach"); };
  EXPECT_THROW(runRobustness(syntheticStudyScenario(), sp, refused, serialRunner()), InputError);
  EXPECT_FALSE(fs::exists(parent + "/a"));
  // The falsifier: a study that records a sample keeps its checkpoint when it is killed.
  killedCheckpoint(1, dir, 1);
  EXPECT_TRUE(fs::exists(dir + "/" + kCheckpointName));
  std::error_code ec;
  fs::remove_all(parent, ec);
}
}  // namespace
}  // namespace dynlift
