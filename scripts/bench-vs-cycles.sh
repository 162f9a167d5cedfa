#!/usr/bin/env bash
# Huygens (plt) beside Blender Cycles on the same glTF file, the same image size and the
# same cores: error against each one's own high-spp reference, against render time, and
# the equal-time ratio (scripts/bench_vs_cycles.py; docs/performance.md "Huygens beside
# Cycles").
# Usage: scripts/bench-vs-cycles.sh [--install-blender] [SCENE.gltf] [bench_vs_cycles.py options]
#   SCENE defaults to scenes/cornell-box.gltf; e.g. --width 512 --height 512.
#   --install-blender: install Debian's blender first (an optional benchmark dependency,
#   like Embree: scripts/install-deps.sh installs it only with HUYGENS_WITH_BLENDER=1).
#   HUYGENS: the huygens binary (default build/apps/huygens, built when missing).
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${1:-}" = --install-blender ]; then
  shift
  HUYGENS_WITH_BLENDER=1 bash scripts/install-deps.sh
fi
if ! command -v blender >/dev/null; then
  echo "bench-vs-cycles: Blender is not installed; run with --install-blender (Debian's blender package)" >&2
  exit 1
fi
scene=scenes/cornell-box.gltf
if [ $# -gt 0 ] && [ "${1#-}" = "$1" ]; then scene=$1; shift; fi
huygens=${HUYGENS:-build/apps/huygens}
if [ ! -x "$huygens" ]; then HUYGENS_BUILD_TARGETS=huygens_cli bash scripts/build.sh; fi
# Debian's python3, which Blender's own Python shares: another python3 first on PATH (a
# pyenv shim, say) would put its bin folder first for Blender too, whose Python would
# then look there for numpy.
python=/usr/bin/python3
[ -x "$python" ] || python=python3
exec "$python" scripts/bench_vs_cycles.py "$scene" --huygens "$huygens" "$@"
