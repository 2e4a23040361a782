#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz with clang in build-fuzz/ (DYNLIFT_FUZZ=ON) and
# runs both side by side for SECONDS (default 60) each, on a copy of its seed corpus in
# build-fuzz/corpus/, so the repository is not modified. Prints one line per target (executions, crashes); crash, hang
# and out-of-memory inputs go to build-fuzz/artifacts/TARGET/. Exits 1 if any target crashed.
# Installs nothing: clang and libclang-rt-14-dev come from scripts/deps.sh (--tests).
#   bash scripts/fuzz.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."

seconds="${1:-60}"
if ! [[ "$seconds" =~ ^[1-9][0-9]*$ ]]; then
  echo "fuzz.sh: SECONDS = '$seconds': must be a whole number of seconds > 0" >&2
  exit 2
fi
for tool in clang clang++; do
  if ! command -v "$tool" >/dev/null; then
    echo "fuzz.sh: $tool not found: install clang and libclang-rt-14-dev (scripts/deps.sh)" >&2
    exit 3
  fi
done
# libFuzzer's runtime is a separate package (libclang-rt-14-dev): link a trivial target.
probe="$(mktemp -d)"
trap 'rm -rf "$probe"' EXIT
echo 'extern "C" int LLVMFuzzerTestOneInput(const unsigned char*, unsigned long) { return 0; }' \
  >"$probe/probe.cc"
if ! clang++ -fsanitize=fuzzer,address,undefined "$probe/probe.cc" -o "$probe/probe" 2>"$probe/err"; then
  echo "fuzz.sh: clang++ cannot link a libFuzzer target (install libclang-rt-14-dev): $(head -n 1 "$probe/err")" >&2
  exit 3
fi

build="build-fuzz"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_C_COMPILER=clang \
  -DCMAKE_CXX_COMPILER=clang++ -DDYNLIFT_FUZZ=ON >/dev/null
cmake --build "$build" -j"$(nproc)"

export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
targets=(scenario verify)
# Per-input time limit [s] (a slower input is a hang) and extra flags, per target.
declare -A timeout=([scenario]=1 [verify]=5)
declare -A flags=([scenario]="-dict=tests/fuzz/scenario.dict" [verify]="")
# The targets run side by side, one per core; each summary line follows when both are done.
declare -A pid
for target in "${targets[@]}"; do
  corpus="$build/corpus/$target" artifacts="$build/artifacts/$target" log="$build/fuzz_$target.log"
  mkdir -p "$corpus" "$artifacts"
  cp -R "tests/fuzz/corpus/$target/." "$corpus/"
  touch "$log.start"
  # shellcheck disable=SC2086 # flags[] holds whole words
  "$build/tests/fuzz/fuzz_$target" "$corpus" -max_total_time="$seconds" -timeout="${timeout[$target]}" \
    -rss_limit_mb=2048 -max_len=4096 -print_final_stats=1 -artifact_prefix="$artifacts/" \
    ${flags[$target]} >"$log" 2>&1 &
  pid[$target]=$!
done
failed=0
for target in "${targets[@]}"; do
  rc=0
  wait "${pid[$target]}" || rc=$?
  log="$build/fuzz_$target.log"
  execs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)"
  crashes="$(find "$build/artifacts/$target" -type f \( -name 'crash-*' -o -name 'timeout-*' \
    -o -name 'oom-*' -o -name 'leak-*' \) -newer "$log.start" | wc -l)"
  echo "fuzz_$target: ${execs:-?} executions, $crashes crashes (${seconds} s, log $log)"
  if [ "$rc" -ne 0 ] || [ "$crashes" -ne 0 ]; then
    failed=1
    grep -m 1 -E 'contract violated|ERROR: (AddressSanitizer|LeakSanitizer|libFuzzer)|runtime error:' "$log" \
      | sed "s/^/fuzz_$target: /" >&2 || true
    grep -m 1 'Test unit written to' "$log" | sed "s/^/fuzz_$target: /" >&2 || true
  fi
done
exit "$failed"
