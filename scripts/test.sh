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
  flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DDYNLIFT_SANITIZE=ON)
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
fi
cmake -S . -B "$build" "${flags[@]}" >/dev/null
cmake --build "$build" -j"$(nproc)"
# The sanitizer pass leaves out, by name or label, what is long there and adds no code of its own:
# - the rigid whole lifts (1-18 s each in Release, 5x that under the sanitizers); the rigid
#   contact and impact code they use is exercised there by the short rigid tests;
# - label `slow`: the serve load test, the browser tests (Chromium drives the same server code
#   that serve_test exercises) and the robustness end-to-end runs (real forward lifts);
# - label `mpi`: the binary under mpirun; MPI's runtime is not instrumented, and the layer's
#   logic is exercised in-process by distribute_test.
exclude=()
if [ "${1:-}" = "--sanitize" ]; then
  exclude=(-LE '^(slow|mpi)$' -E '^(ForwardRigidLift\.|ForwardCli\.RigidContact|ForwardRigidFalsifier\.(SlipperyFloorSlips|AFreeFootBeyondTheStepBoundStopsTheRun))')
fi
ctest --test-dir "$build" --output-on-failure -j"$(nproc)" "${exclude[@]}"
