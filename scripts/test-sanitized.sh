#!/usr/bin/env bash
# The sanitizer step of CI (docs/architecture.md "Sanitizers and fuzzing"): builds with
# Clang, AddressSanitizer and UndefinedBehaviorSanitizer into ./build-sanitize, then runs
# the host-side tests (scene loading, hostile input, BVH, EXR, metrics, scene building),
# the scene-loader fuzzer for a bounded time, and one small GPU render. Any report fails.
# Usage: scripts/test-sanitized.sh [extra ctest arguments]
set -euo pipefail
cd "$(dirname "$0")/.."
HUYGENS_WITH_SANITIZERS=1 bash scripts/install-deps.sh
CC=clang CXX=clang++ cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DHUYGENS_SANITIZE=address,undefined -DHUYGENS_FUZZ=ON -DHUYGENS_BUILD_BENCHMARKS=OFF
cmake --build build-sanitize -j "$(nproc)" --target huygens_unit_tests metrics_tests huygens_scene_fuzzer \
  huygens_scenegen huygens_cli huygens_cli_tests
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
cd build-sanitize
ctest --output-on-failure -L 'unit|fuzz' -E '^(spirv_val|install)\.' "$@"
# Argument handling of the CLI, and the GPU smoke render: lavapipe and the Vulkan loader
# are not instrumented and keep allocations until exit that LeakSanitizer would report
# as Mesa's, not ours.
ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 ctest --output-on-failure \
  -R 'Cli\.(BadInput|UnknownFlag|AbsurdResampling|BadEnvironments|Compare|HostileScenes)'
ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 HUYGENS_VALIDATION=1 \
  apps/huygens render builtin:cornell-box --width 32 --height 32 --validation -q -o smoke.exr
cat tests/fuzz/stats.txt
echo "test-sanitized: host tests, fuzzer and smoke render clean"
