#!/usr/bin/env bash
# One command from a fresh Debian 12 machine to an image: install, build the CLI (only
# what rendering needs: the library, its shaders and the huygens command; no tests), and
# render the default scene (the built-in wave-optics Cornell box: thin film + grating,
# PLT mode) to wave-optics.exr (+ a PNG preview).
set -euo pipefail
cd "$(dirname "$0")/.."
HUYGENS_BUILD_TARGETS=huygens_cli bash scripts/build.sh
./build/apps/huygens render -o wave-optics.exr --preview wave-optics.png "$@"
