#!/usr/bin/env bash
# One command from a fresh Debian 12 machine to a green test suite: install, build, run
# every CTest test with the Vulkan validation layers on (lavapipe when there is no GPU),
# then the sanitizer step (scripts/test-sanitized.sh: ASan+UBSan host tests, the scene
# loader fuzzer, a GPU smoke render). HUYGENS_SKIP_SANITIZERS=1 leaves that step out.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
(cd build && ctest --output-on-failure -j "$(nproc)" "$@")
if [ "${HUYGENS_SKIP_SANITIZERS:-0}" != 1 ]; then bash scripts/test-sanitized.sh; fi
