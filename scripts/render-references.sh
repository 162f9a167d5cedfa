#!/bin/bash
# Renders the stored PLT references that are still missing (scenes/references/README.md):
# two seeds of each scene at 128x128, 4096 spp (wave-optics 8192: its references predate
# the grating connections, and its caustic needed more for the noise check), one after
# another. Resumable: each run keeps its samples in SCENE-seedN.partial.exr, and running
# this script again goes on from there. A finished reference is left as it is (extend one
# by hand with `huygens reference ... --resume --spp N`).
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
    resume=()
    if [ -f "$dir/$scene-seed$seed.partial.exr" ]; then resume=(--resume)
    elif [ -f "$out" ]; then continue
    fi
    echo "render-references: $out ${resume[*]:-}"
    [ "$list" = 1 ] && continue
    start=$(date +%s)
    "$huygens" reference "builtin:$scene" --spp "$spp" --seed "$seed" "${resume[@]}" -o "$out"
    echo "render-references: $out took $(( $(date +%s) - start )) s (this run)"
  done
done
