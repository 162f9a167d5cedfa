#!/usr/bin/env bash
# Installs the Debian packages (scripts/install-deps.sh) and builds into ./build.
# Usage: scripts/build.sh [extra cmake arguments]
#   HUYGENS_BUILD_TARGETS: build only these targets (space separated; default: all).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "$@"
targets=()
for target in ${HUYGENS_BUILD_TARGETS:-}; do targets+=(--target "$target"); done
cmake --build build -j "$(nproc)" "${targets[@]}"
