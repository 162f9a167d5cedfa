#!/usr/bin/env bash
# One command from a fresh Debian 12 machine to a green test suite: install, build, run
# every CTest test with the Vulkan validation layers on (lavapipe when there is no GPU).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
cd build
ctest --output-on-failure -j "$(nproc)" "$@"
