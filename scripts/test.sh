#!/usr/bin/env bash
# Builds and runs the whole test suite. `--sanitize` builds a separate tree with
# AddressSanitizer + UndefinedBehaviorSanitizer and runs the same suite there.
set -euo pipefail
cd "$(dirname "$0")/.."
. scripts/deps.sh
dynlift_install_deps --tests

build=build
flags=(-DCMAKE_BUILD_TYPE=Release)
if [ "${1:-}" = "--sanitize" ]; then
  build=build-sanitize
  # Line tables only (-g1): the sanitizers' stack traces keep file and line, and the build of
  # Simbody- and Eigen-heavy sources is about a third faster than with full debug information.
  flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DDYNLIFT_SANITIZE=ON
         "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g1 -DNDEBUG" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O2 -g1 -DNDEBUG")
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
fi
# ccache (a test package) lets a second build of the same sources, in any clone, reuse the
# compiled objects: paths are hashed relative to the checkout.
if command -v ccache >/dev/null; then
  flags+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
  export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=true
fi
cmake -S . -B "$build" "${flags[@]}" >/dev/null
cmake --build "$build" -j"$(nproc)"
# The sanitizer pass leaves out, by name or label, what is long there and adds no code of its own:
# - the rigid whole lifts (1-18 s each in Release, 5x that under the sanitizers); the rigid
#   contact and impact code they use is exercised there by the short rigid tests;
# - label `slow`: the serve load test, the browser tests (Chromium drives the same server code
#   that serve_test exercises) and the robustness end-to-end runs (real forward lifts);
# - label `mpi`: the binary under mpirun; MPI's runtime is not instrumented, and the layer's
#   logic is exercised in-process by distribute_test;
# - Readme.EveryDynliftLineRunsAsPrinted: the README's lines run commands that the command tests
#   run there too (190 s there);
# - DesignVerdict.*, VerdictVocabulary.*: whole lifts in both contact models (rigid ones among
#   them) through the judge; the criterion's code is exercised there by LiftVerdict.*;
# - ReportCommand.*: its time is Chromium's (uninstrumented) rendering and printing of the page;
#   the report itself is built there by textbook_test (in-process) and the output-safety tests.
exclude=()
if [ "${1:-}" = "--sanitize" ]; then
  exclude=(-LE '^(slow|mpi)$' -E '^(ForwardRigidLift\.|ForwardCli\.RigidContact|ForwardRigidFalsifier\.(SlipperyFloorSlips|AFreeFootBeyondTheStepBoundStopsTheRun)|Readme\.EveryDynliftLineRunsAsPrinted|ReportCommand\.|DesignVerdict\.|VerdictVocabulary\.)')
fi
ctest --test-dir "$build" --output-on-failure -j"$(nproc)" "${exclude[@]}"
