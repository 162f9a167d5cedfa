#!/usr/bin/env bash
# Renders every built-in scene in every mode with two huygens CLIs (an old build and a
# new one) and reports whether their beauty images are bit-identical (RMAE exactly 0 in
# `huygens compare`). For refactorings that must not change a pixel.
# Usage: tools/compare-builds.sh OLD_HUYGENS NEW_HUYGENS [WORKDIR]
# Small images (16x16). SCENES (space-separated built-in names) limits the scenes; every
# scene's first render of a new build compiles its pipelines (minutes on lavapipe).
set -euo pipefail
old=$1 new=$2 work=${3:-$(mktemp -d)}
mkdir -p "$work"
read -r -a scenes <<<"${SCENES:-wave-optics cornell-box cornell-box-empty thin-film-sphere thin-film-sphere-large-light grating brewster glossy-blocks}"
common=(--width 16 --height 16 --seed 7 -q)
status=0
for scene in "${scenes[@]}"; do
  for mode in preview plt temporal spatiotemporal; do
    case $mode in
      preview | plt) extra=(--spp 2) ;;
      *) extra=(--frames 3) ;;
    esac
    for which in old new; do
      cli=$old; [ "$which" = new ] && cli=$new
      "$cli" render "builtin:$scene" --mode "$mode" "${common[@]}" "${extra[@]}" -o "$work/$scene-$mode-$which.exr"
    done
    rmae=$("$new" compare "$work/$scene-$mode-new.exr" "$work/$scene-$mode-old.exr" --json |
           sed -n 's/.*"rmae": *\([^,}]*\).*/\1/p')
    verdict=identical
    if [ "$rmae" != 0 ] && [ "$rmae" != 0.0 ]; then verdict="DIFFERENT (RMAE $rmae)"; status=1; fi
    printf '%-30s %-15s %s\n' "$scene" "$mode" "$verdict"
  done
done
exit $status
