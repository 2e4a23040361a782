#!/usr/bin/env bash
# Installs the Debian 12 packages dynlift needs, only those that are missing.
# Sourced by setup.sh and test.sh; uses sudo when not root.
set -euo pipefail

DYNLIFT_PACKAGES=(
  cmake g++ make pkg-config
  libsimbody-dev libsundials-dev libeigen3-dev
  libgtest-dev libbenchmark-dev
  libtomlplusplus-dev nlohmann-json3-dev libcli11-dev
  libnlopt-cxx-dev libtbb-dev libopenmpi-dev openmpi-bin
  gnuplot-nox libpng-dev libexpat1-dev
  libcpp-httplib-dev libjs-chart.js
)
# libcpp-httplib-dev is the HTTP server of `dynlift serve`; libjs-chart.js is the plotting
# library its page embeds at build time (nothing is downloaded).
# gnuplot-nox draws the figures of `dynlift figures` / `report`; libpng and expat let the tests
# decode the PNGs and parse the SVGs. Only the test suite needs a browser (it renders
# report.html in headless Chromium), so setup.sh does not install it: test.sh asks for --tests.
# The suite also builds the API reference (doxygen; its formulas are typeset by the local
# libjs-mathjax, so neither LaTeX nor a network is needed) and fails on any doxygen warning.
# clang and its runtimes build the libFuzzer targets of scripts/fuzz.sh. python3 runs the
# browser tests' DevTools client (tests/browser/, the standard library only). ccache lets
# test.sh reuse the objects of an earlier build of the same sources, in any clone.
DYNLIFT_TEST_PACKAGES=(chromium doxygen libjs-mathjax clang libclang-rt-14-dev python3 ccache)

dynlift_install_deps() {
  local wanted=("${DYNLIFT_PACKAGES[@]}")
  [ "${1:-}" = "--tests" ] && wanted+=("${DYNLIFT_TEST_PACKAGES[@]}")
  local missing=()
  for p in "${wanted[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  local sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  echo "dynlift: installing ${missing[*]}" >&2
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get update -qq
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
}
