// Timings of dynlift's hot paths on the built-in default scenario (HRP-2 and the 4.5 kg box),
// with Google Benchmark. Run by hand, not by ctest, on an otherwise quiet machine:
//
//   build/tests/dynlift_benchmarks --benchmark_min_time=0.5
//
// Each benchmark's label states the project's target for it. Everything the timed region
// needs (scenario, design, impact solver, inputs) is built before the loop, so a number is the
// cost of the one call named, not of its setup.

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "model/closed_form.h"
#include "model/scenario.h"
#include "solver/impact.h"
#include "solver/pendulum_cvode.h"
#include "solver/whole_motion.h"
#include "verify/report.h"
#include "verify/sweep.h"
#include "verify/verification.h"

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

// Alternating between two scenarios exposes the per-scenario (topology) cost that a solve on
// an unchanged scenario does not pay.
// same_reused: the same scenario with the solver keeping its factorization of G M⁻¹ Gᵀ
// (ImpactSolverOptions::reuse_factorization, the same numbers to the bit).
enum class ImpactInputs { same, same_reused, alternating };

std::vector<ImpactInput> impactInputs(ImpactInputs which) {
  std::vector<ImpactInput> inputs{
      makeImpactInput(calcDesign(defaultScenario(), DesignMode::paper))};
  if (which == ImpactInputs::alternating) {
    inputs.push_back(makeImpactInput(calcDesign(heavierBoxScenario(), DesignMode::paper)));
  }
  return inputs;
}

template <typename Solve>
void runImpactBenchmark(benchmark::State& state, ImpactInputs which, Solve solve) {
  const std::vector<ImpactInput> inputs = impactInputs(which);
  ImpactSolverOptions options = benchmarkImpactOptions();
  options.reuse_factorization = which == ImpactInputs::same_reused;
  ImpactSolver solver(options);
  std::size_t next = 0;
  for (auto _ : state) {
    auto result = solve(solver, inputs[next]);
    benchmark::DoNotOptimize(result);
    next = next + 1 == inputs.size() ? 0 : next + 1;
  }
  state.SetLabel("target <= 20 us");
}

void BM_ImpactFree(benchmark::State& state, ImpactInputs which) {
  runImpactBenchmark(state, which, [](ImpactSolver& solver, const ImpactInput& in) {
    return solver.calcFreeImpact(in);
  });
}
BENCHMARK_CAPTURE(BM_ImpactFree, same_scenario, ImpactInputs::same)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ImpactFree, same_scenario_reused, ImpactInputs::same_reused)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ImpactFree, alternating_scenarios, ImpactInputs::alternating)
    ->Unit(benchmark::kMicrosecond);

void BM_ImpactPinned(benchmark::State& state, ImpactInputs which) {
  runImpactBenchmark(state, which, [](ImpactSolver& solver, const ImpactInput& in) {
    return solver.calcPinnedImpact(in);
  });
}
BENCHMARK_CAPTURE(BM_ImpactPinned, same_scenario_reused, ImpactInputs::same_reused)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ImpactPinned, same_scenario, ImpactInputs::same)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ImpactPinned, alternating_scenarios, ImpactInputs::alternating)
    ->Unit(benchmark::kMicrosecond);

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
  for (auto _ : state) benchmark::DoNotOptimize(runSweep(defaultScenario(), DesignMode::exact, x, y, 0));
  state.counters["points"] = n * n;
  state.counters["us_per_point"] =
      benchmark::Counter(n * n * 1e-6, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.SetLabel(n == 100 ? "target <= 10 s for 10^4 points" : "");
}
BENCHMARK(BM_Sweep)->Arg(10)->Arg(32)->Arg(100)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

}  // namespace
}  // namespace dynlift

BENCHMARK_MAIN();
