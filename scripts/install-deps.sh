#!/usr/bin/env bash
# Installs every Debian 12 package Huygens needs to build, test and render.
# Runs as root (or through sudo when it is there). Safe to run again.
set -euo pipefail
packages=(
  build-essential cmake pkg-config git python3
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers vulkan-tools
  glslang-tools glslang-dev spirv-tools libspirv-cross-c-shared-dev
  libglm-dev libtinygltf-dev libstb-dev nlohmann-json3-dev
  libopenexr-dev libopencv-dev libopencv-contrib-dev
  libgtest-dev libgmock-dev libcli11-dev
  assimp-testmodels
)
# The sanitizer and fuzzer step (scripts/test-sanitized.sh): Clang and its libFuzzer runtime.
if [ "${HUYGENS_WITH_SANITIZERS:-0}" = 1 ]; then packages+=(clang libclang-rt-14-dev); fi
# Benchmark-only: Embree 3 is compared against in huygens-traversal-bench.
if [ "${HUYGENS_WITH_EMBREE:-1}" = 1 ]; then packages+=(libembree-dev); fi
# Benchmark-only: Blender's Cycles is compared against in scripts/bench-vs-cycles.sh.
if [ "${HUYGENS_WITH_BLENDER:-0}" = 1 ]; then packages+=(blender python3-numpy); fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps: run as root or install sudo" >&2; exit 1; }
  sudo=sudo
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps: done"
