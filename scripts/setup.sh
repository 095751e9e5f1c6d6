#!/usr/bin/env bash
# Installs the Debian packages plinth needs (only those missing) and builds it in build/.
# Idempotent: a second run with nothing changed only re-checks and re-links nothing.
# Usage: [PLINTH_BUILD_TARGET=target] scripts/setup.sh [extra cmake args]
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(build-essential cmake pkg-config
          libeigen3-dev coinor-libipopt-dev libnlopt-cxx-dev libcli11-dev nlohmann-json3-dev
          libgtest-dev libgmock-dev googletest libbenchmark-dev)
packages+=(${PLINTH_EXTRA_PACKAGES:-})

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

build_dir=${PLINTH_BUILD_DIR:-build}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
# PLINTH_BUILD_TARGET (e.g. plinth, for scripts/demo.sh) builds that target only; default: all.
cmake --build "$build_dir" -j "$(nproc)" ${PLINTH_BUILD_TARGET:+--target "$PLINTH_BUILD_TARGET"}
