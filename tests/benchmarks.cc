// Timings of dynlift's hot paths on the built-in default scenario (HRP-2 and the 4.5 kg box),
// with Google Benchmark. Run by hand, not by ctest, on an otherwise quiet machine:
//
//   build/tests/dynlift_benchmarks --benchmark_min_time=0.5
//
// Each benchmark's label states the project's target for it. Everything the timed region
// needs (scenario, design, impact solver, inputs) is built before the loop, so a number is the
// cost of the one call named, not of its setup.

#include <benchmark/benchmark.h>

#include <sstream>
#include <string>
#include <vector>

#include "model/closed_form.h"
#include "model/scenario.h"
#include "solver/impact/impact.h"
#include "solver/forward/forward_simulation.h"
#include "solver/cvode/pendulum_cvode.h"
#include "solver/motion/whole_motion.h"
#include "verify/report/report.h"
#include "verify/serve/serve_api.h"
#include "verify/studies/robustness.h"
#include "verify/studies/sweep.h"
#include "verify/verification.h"

#include <chrono>
#include <filesystem>
#include <sstream>

namespace dynlift {
namespace {

const Scenario& defaultScenario() {
  static const Scenario scenario = loadScenario("");
  return scenario;
}

// A second scenario that differs in a mass, so that the impact solver cannot keep what it
// derived for the first one (Simbody holds mass properties at Stage::Topology).
const Scenario& heavierBoxScenario() {
  static const Scenario scenario = loadScenario("", {"object.mass=6"});
  return scenario;
}

// The impact benchmarks time the solve, not the dense-KKT cross-check, which costs about as
// much again and is a test aid.
ImpactSolverOptions benchmarkImpactOptions() {
  ImpactSolverOptions options;
  options.cross_check_kkt = false;
  return options;
}

void BM_Design(benchmark::State& state, DesignMode mode) {
  const Scenario& scenario = defaultScenario();
  for (auto _ : state) {
    Design design = calcDesign(scenario, mode);
    benchmark::DoNotOptimize(design);
    benchmark::ClobberMemory();
  }
  state.SetLabel("target <= 100 ns");
}
BENCHMARK_CAPTURE(BM_Design, paper, DesignMode::paper)->Unit(benchmark::kNanosecond);
BENCHMARK_CAPTURE(BM_Design, exact, DesignMode::exact)->Unit(benchmark::kNanosecond);

// The impact benchmarks. "System built once, solved per scenario": an ImpactSolver keeps a
// System per scenario (masses, inertias, D, C: Simbody 3.7 holds mass properties at
// Stage::Topology) with its factorization of W = G M⁻¹ Gᵀ, which depends on the configuration
// and the masses only; a solve then sets the pre-impact speeds, realizes Stage::Velocity,
// back-substitutes and measures. The target variant cycles through the three designs of the
// default scenario (paper, printed, exact: same bodies and configuration, three different
// pre-impact velocities), so nothing that depends on the speeds can be carried over between
// iterations. The other variants put numbers on what the target leaves out:
//   refactor_each_solve  the reference path, solveForConstraintImpulses forming and factoring W
//                        on every call (ImpactSolverOptions::reuse_factorization = false);
//   kept_scenarios       alternating between two scenarios that both keep their System;
//   new_scenario         every call on a scenario the solver no longer holds (max_scenarios =
//                        1, two scenarios alternating): a topology realization, a State and
//                        the factorization, i.e. what one sweep point pays once.
enum class ImpactVariant { design_velocities, refactor_each_solve, kept_scenarios, new_scenario };

std::vector<ImpactInput> impactInputs(ImpactVariant which) {
  std::vector<ImpactInput> inputs;
  if (which == ImpactVariant::design_velocities || which == ImpactVariant::refactor_each_solve) {
    for (DesignMode m : {DesignMode::paper, DesignMode::printed, DesignMode::exact}) {
      inputs.push_back(makeImpactInput(calcDesign(defaultScenario(), m)));
    }
  } else {
    inputs.push_back(makeImpactInput(calcDesign(defaultScenario(), DesignMode::paper)));
    inputs.push_back(makeImpactInput(calcDesign(heavierBoxScenario(), DesignMode::paper)));
  }
  return inputs;
}

template <typename Solve>
void runImpactBenchmark(benchmark::State& state, ImpactVariant which, Solve solve) {
  const std::vector<ImpactInput> inputs = impactInputs(which);
  ImpactSolverOptions options = benchmarkImpactOptions();
  options.reuse_factorization = which != ImpactVariant::refactor_each_solve;
  if (which == ImpactVariant::new_scenario) options.max_scenarios = 1;
  ImpactSolver solver(options);
  std::size_t next = 0;
  for (auto _ : state) {
    auto result = solve(solver, inputs[next]);
    benchmark::DoNotOptimize(result);
    next = next + 1 == inputs.size() ? 0 : next + 1;
  }
  state.SetLabel(which == ImpactVariant::design_velocities ? "target <= 20 us" : "reference, no target");
}

void BM_ImpactFree(benchmark::State& state, ImpactVariant which) {
  runImpactBenchmark(state, which, [](ImpactSolver& solver, const ImpactInput& in) {
    return solver.calcFreeImpact(in);
  });
}
void BM_ImpactPinned(benchmark::State& state, ImpactVariant which) {
  runImpactBenchmark(state, which, [](ImpactSolver& solver, const ImpactInput& in) {
    return solver.calcPinnedImpact(in);
  });
}
#define DYNLIFT_IMPACT_BENCHMARKS(fn)                                                        \
  BENCHMARK_CAPTURE(fn, design_velocities, ImpactVariant::design_velocities)                 \
      ->Unit(benchmark::kMicrosecond);                                                       \
  BENCHMARK_CAPTURE(fn, refactor_each_solve, ImpactVariant::refactor_each_solve)             \
      ->Unit(benchmark::kMicrosecond);                                                       \
  BENCHMARK_CAPTURE(fn, kept_scenarios, ImpactVariant::kept_scenarios)                       \
      ->Unit(benchmark::kMicrosecond);                                                       \
  BENCHMARK_CAPTURE(fn, new_scenario, ImpactVariant::new_scenario)->Unit(benchmark::kMicrosecond)
DYNLIFT_IMPACT_BENCHMARKS(BM_ImpactFree);
DYNLIFT_IMPACT_BENCHMARKS(BM_ImpactPinned);

// The post-impact pendulum of the default paper design, started from the pinned post-impact
// state: the pinned impact conserves angular momentum about B, so ω_pin = L_B_pre / I_allB.
struct PaperPendulum {
  PendulumParams params;
  double theta0;
  double thetadot0;
};

PaperPendulum paperPendulum() {
  const Design d = calcDesign(defaultScenario(), DesignMode::paper);
  return {PendulumParams{d.I_allB, d.m_all, d.g, d.r_AB}, d.phi_A, -d.L_B_pre / d.I_allB};
}

void BM_PendulumRun(benchmark::State& state) {
  const PaperPendulum p = paperPendulum();
  PendulumRun run{};
  for (auto _ : state) {
    run = runPendulum(p.params, p.theta0, p.thetadot0);
    benchmark::DoNotOptimize(run);
  }
  // The cost scales with CVODE's steps, which grow as the start nears the separatrix.
  state.counters["steps"] = static_cast<double>(run.steps);
  state.counters["event_time_s"] = run.event_time;
  state.SetLabel(std::string("target <= 200 us, ") + toString(run.outcome));
}
BENCHMARK(BM_PendulumRun)->Unit(benchmark::kMicrosecond);

void BM_CriticalL_B(benchmark::State& state) {
  const PaperPendulum p = paperPendulum();
  CriticalSearch search{};
  for (auto _ : state) {
    search = findCriticalL_B(p.params, p.theta0);
    benchmark::DoNotOptimize(search);
  }
  state.counters["runs"] = search.runs;
  state.SetLabel("target <= 5 ms");
}
BENCHMARK(BM_CriticalL_B)->Unit(benchmark::kMillisecond);

void BM_Verify(benchmark::State& state) {
  const Scenario& scenario = defaultScenario();
  for (auto _ : state) {
    Verification v = calcVerification(scenario, DesignMode::paper);
    benchmark::DoNotOptimize(v);
  }
  state.SetLabel("target <= 50 ms");
}
BENCHMARK(BM_Verify)->Unit(benchmark::kMillisecond);

// The whole lift on the articulated model at the default 1 ms sampling.
void BM_Simulate(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(simulateWholeMotion(defaultScenario(), DesignMode::paper));
  state.SetLabel("target <= 1 s");
}
BENCHMARK(BM_Simulate)->Unit(benchmark::kMillisecond);

// `dynlift serve`, server side: one slider move re-runs design + verify + simulate on the
// request's scenario, body parsing, scenario validation and the JSON replies included (no
// HTTP). Target ≤ 50 ms.
static void BM_ServeDesignVerifySimulate(benchmark::State& state) {
  const dynlift::ServeApi api{dynlift::ServeBase{}};
  const std::string body = R"({"mode": "paper", "set": {"object.mass": 4.5}})";
  std::size_t bytes = 0;
  for (auto _ : state) {
    bytes = api.design(body).size() + api.verify(body).size() + api.simulate(body).size();
    benchmark::DoNotOptimize(bytes);
  }
  state.counters["reply_bytes"] = static_cast<double>(bytes);
  state.SetLabel("target <= 50 ms");
}
BENCHMARK(BM_ServeDesignVerifySimulate)->Unit(benchmark::kMillisecond);

// `dynlift report`: every mode, the figures (gnuplot included) and the feasibility map, wall time.
void BM_Report(benchmark::State& state) {
  const std::string dir = (std::filesystem::temp_directory_path() / "dynlift_bench_report").string();
  for (auto _ : state) {
    std::ostringstream progress;
    writeReport(defaultScenario(), DesignMode::paper, RunDescription{}, dir, 2, progress);
  }
  std::filesystem::remove_all(dir);
  state.SetLabel("target <= 10 s wall");
}
BENCHMARK(BM_Report)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

// The sweep's cost per point must stay flat as the grid grows: 10², 10³, 10⁴ points on every
// core, object mass against distance in exact mode (the feasibility map's grid).
void BM_Sweep(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const SweepAxis x{"object.grasp.x", 0.3, 0.9, n};
  const SweepAxis y{"object.mass", 0.5, 30, n};
  double wall_s = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(runSweep(defaultScenario(), DesignMode::exact, x, y, 0));
    wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  state.counters["points"] = n * n;
  // A plain number: Google Benchmark's inverted rates print as seconds whatever the scale.
  state.counters["us_per_point"] = wall_s * 1e6 / (static_cast<double>(state.iterations()) * n * n);
  state.SetLabel(n == 100 ? "target <= 10 s for 10^4 points" : "");
}
BENCHMARK(BM_Sweep)->Arg(10)->Arg(32)->Arg(100)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

// The whole forward lift on compliant contacts: 0.2 s of settling, the plan (t = 0 … end of
// the pendulum) and 1 s of hold, sampled at 1 ms.
void BM_ForwardLiftCompliant(benchmark::State& state, DesignMode mode) {
  const Scenario& scenario = defaultScenario();
  ForwardResult r;
  for (auto _ : state) {
    r = simulateForward(scenario, mode, ForwardOptions{});
    benchmark::DoNotOptimize(r);
  }
  state.counters["steps"] = r.steps;
  state.counters["simulated_s"] = r.t_end;
  state.SetLabel("target <= 2 s");
}
BENCHMARK_CAPTURE(BM_ForwardLiftCompliant, paper, DesignMode::paper)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_ForwardLiftCompliant, exact, DesignMode::exact)->Unit(benchmark::kMillisecond)->Iterations(3);

// The same lift on rigid contacts: SemiExplicitEulerTimeStepper at its adaptive step (1 ms
// while heel and toe stick, 20 µs while the foot is free; forward_simulation.h), the PGS lock
// impact, locked mobilizers after it. The same 0.2 s of settling, plan and 1 s of hold.
void BM_ForwardLiftRigid(benchmark::State& state, DesignMode mode) {
  const Scenario& scenario = defaultScenario();
  ForwardOptions o;
  o.contact = ContactModel::rigid;
  ForwardResult r;
  for (auto _ : state) {
    r = simulateForward(scenario, mode, o);
    benchmark::DoNotOptimize(r);
  }
  state.counters["steps"] = r.steps;
  state.counters["held_steps"] = r.held_steps;
  state.counters["simulated_s"] = r.t_end;
  state.SetLabel("target <= 1 s");
}
BENCHMARK_CAPTURE(BM_ForwardLiftRigid, paper, DesignMode::paper)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_ForwardLiftRigid, exact, DesignMode::exact)->Unit(benchmark::kMillisecond)->Iterations(3);

// Robustness throughput: forward lifts per core-second. Each iteration is one sample of a study
// of the built-in [uncertainty] table (its own perturbed world, drawn from stream (1, i)), run
// on one thread; CPU time is the process's.
void BM_RobustnessSample(benchmark::State& state) {
  const Scenario& scenario = defaultScenario();
  const OutcomeFunction lift = forwardOutcome(scenario, DesignMode::paper, ForwardOptions{});
  std::uint64_t i = 0, lifted = 0;
  for (auto _ : state) {
    const SampleOutcome o = lift(drawSample(scenario, 1, i++));
    lifted += o.success;
    benchmark::DoNotOptimize(lifted);
  }
  state.counters["lifts_per_core_s"] = benchmark::Counter(static_cast<double>(i), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RobustnessSample)->Unit(benchmark::kMillisecond)->Iterations(8);

}  // namespace
}  // namespace dynlift

// Debian's libbenchmark is compiled without NDEBUG, so its context header warns that the
// *library* was built as DEBUG; the code timed here is dynlift's Release build. The console
// reporter prints its context (date, CPUs, load average) without that one line, and on stdout
// with the table rather than on stderr: a run that went well writes nothing to stderr.
class ReleaseConsoleReporter : public benchmark::ConsoleReporter {
 public:
  bool ReportContext(const Context& context) override {
    std::ostream& err = GetErrorStream();
    std::ostringstream text;
    SetErrorStream(&text);
    const bool ok = benchmark::ConsoleReporter::ReportContext(context);
    SetErrorStream(&err);
    std::istringstream lines(text.str());
    for (std::string line; std::getline(lines, line);)
      if (line.find("Library was built as DEBUG") == std::string::npos) GetOutputStream() << line << "\n";
    return ok;
  }
};

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  // The reporter --benchmark_format asks for (owned by the library); the console one without
  // the DEBUG line replaces only the console format, so that json and csv print as documented.
  benchmark::BenchmarkReporter* requested = benchmark::CreateDefaultDisplayReporter();
  ReleaseConsoleReporter console;
  benchmark::RunSpecifiedBenchmarks(dynamic_cast<benchmark::ConsoleReporter*>(requested) ? &console : requested);
  benchmark::Shutdown();
  return 0;
}

