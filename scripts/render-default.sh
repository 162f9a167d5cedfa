#!/usr/bin/env bash
# One command from a fresh Debian 12 machine to an image: install, build, render the
# default scene (the built-in Cornell box) to cornell-box.exr (+ a PNG preview).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
./build/apps/huygens render -o cornell-box.exr --preview cornell-box.png "$@"
