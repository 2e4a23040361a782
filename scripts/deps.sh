#!/usr/bin/env bash
# Installs the Debian 12 packages dynlift needs, only those that are missing.
# Sourced by setup.sh and test.sh; uses sudo when not root.
set -euo pipefail

DYNLIFT_PACKAGES=(
  cmake g++ make pkg-config
  libsimbody-dev libsundials-dev libeigen3-dev
  libgtest-dev libbenchmark-dev
  libtomlplusplus-dev nlohmann-json3-dev libcli11-dev
)

dynlift_install_deps() {
  local missing=()
  for p in "${DYNLIFT_PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  local sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  echo "dynlift: installing ${missing[*]}" >&2
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get update -qq
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
}
