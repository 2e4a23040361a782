#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: install what is missing, build in Release, and write
# the report (out/report/report.html).
set -euo pipefail
cd "$(dirname "$0")/.."
. scripts/deps.sh
dynlift_install_deps
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)"
./build/verify/dynlift report --out out/report
