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
# The rigid whole lifts (20 µs stepper steps, ~25 s of one core each in Release) run in the
# Release suite only: under the sanitizers they would add ~10 min, and the rigid contact and
# impact code they use is exercised there by the short rigid tests.
exclude=()
if [ "${1:-}" = "--sanitize" ]; then
  exclude=(-E '^(ForwardRigidLift\.|ForwardCli\.RigidContact|ForwardRigidFalsifier\.(SlipperyFloorSlips|AFreeFootBeyondTheStepBoundStopsTheRun))')
fi
ctest --test-dir "$build" --output-on-failure -j"$(nproc)" "${exclude[@]}"
