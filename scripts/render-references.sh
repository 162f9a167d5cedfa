#!/bin/bash
# Renders the stored PLT references that are still missing (scenes/references/README.md):
# two seeds of each scene at 128x128, 4096 spp (wave-optics 8192 and grating 16384: their
# grating caustics need more for the noise check), one after another. Resumable: each run
# keeps its samples in SCENE-seedN.partial.exr, and running this script again goes on
# from there; a finished reference of those two with fewer samples is extended.
# Usage: scripts/render-references.sh [--list] [DIR] (default scenes/references; --list
# only prints what it would render).
set -eu
cd "$(dirname "$0")/.."
list=0
if [ "${1:-}" = --list ]; then list=1; shift; fi
dir=${1:-scenes/references}
huygens=build/apps/huygens
[ "$list" = 1 ] || [ -x "$huygens" ] || { echo "render-references: build first (scripts/build.sh)" >&2; exit 1; }
for scene in brewster cornell-box thin-film-sphere thin-film-sphere-large-light wave-optics grating; do
  for seed in 1 2; do
    out="$dir/$scene-seed$seed.exr"
    spp=4096
    [ "$scene" = wave-optics ] && spp=8192
    [ "$scene" = grating ] && spp=16384
    resume=()
    if [ -f "$out" ]; then
      # References from before --resume cannot be extended; only those two need to be.
      [ "$spp" = 4096 ] && continue
      resume=(--resume)
    fi
    [ -f "$dir/$scene-seed$seed.partial.exr" ] && resume=(--resume)
    echo "render-references: $out ${resume[*]:-}"
    [ "$list" = 1 ] && continue
    start=$(date +%s)
    "$huygens" reference "builtin:$scene" --spp "$spp" --seed "$seed" "${resume[@]}" -o "$out"
    echo "render-references: $out took $(( $(date +%s) - start )) s (this run)"
  done
done
