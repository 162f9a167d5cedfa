#!/usr/bin/env bash
# The real-scene gallery (docs/gallery.md): renders every glTF model in MODELS_DIR (one
# per top-level folder, .glb preferred), and our own scenes, in plt and in spatiotemporal,
# under the default lighting and under one environment map of ENVMAPS_DIR, writes the
# PNG previews to docs/images/ (a gallery folder) and docs/gallery.md with the time of each render
# and each model's credit (the first paragraph of its SOURCE.md). Fetches nothing.
#
# Usage: scripts/render-gallery.sh MODELS_DIR [ENVMAPS_DIR]
#   SIZE (512), SPP (plt samples, 16), FRAMES (spatiotemporal frames, 16), ENVMAP (a file
#   name in ENVMAPS_DIR; default the first .hdr/.exr), BUILTINS (our scenes, space
#   separated; default "wave-optics thin-film-sphere"), HUYGENS (the CLI; default
#   build/apps/huygens), POLARIZED (a model folder name: also rendered through a
#   polarizer at 0° and 90°; default the first model).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
models_dir=${1:?usage: scripts/render-gallery.sh MODELS_DIR [ENVMAPS_DIR]}
envmaps_dir=${2:-}
size=${SIZE:-512} spp=${SPP:-16} frames=${FRAMES:-16}
huygens=${HUYGENS:-$root/build/apps/huygens}
builtins=${BUILTINS:-wave-optics thin-film-sphere}
images=$root/docs/images/gallery
doc=$root/docs/gallery.md
[ -x "$huygens" ] || { echo "render-gallery: $huygens not built (scripts/build.sh)" >&2; exit 1; }
[ -d "$models_dir" ] || { echo "render-gallery: $models_dir is not a directory" >&2; exit 1; }
envmap=
if [ -n "$envmaps_dir" ]; then
  if [ -n "${ENVMAP:-}" ]; then envmap=$envmaps_dir/$ENVMAP
  else envmap=$(find "$envmaps_dir" -maxdepth 1 \( -name '*.hdr' -o -name '*.exr' \) | sort | head -n 1); fi
  [ -f "$envmap" ] || { echo "render-gallery: no environment map in $envmaps_dir" >&2; exit 1; }
fi
mkdir -p "$images"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# One model file per top-level folder of MODELS_DIR: a .glb if there is one.
models=()
for folder in "$models_dir"/*/; do
  file=$(find "$folder" -name '*.glb' | sort | head -n 1)
  [ -n "$file" ] || file=$(find "$folder" -name '*.gltf' | sort | head -n 1)
  [ -n "$file" ] && models+=("$file")
done
# A model's name: its top-level folder in MODELS_DIR (above glTF/ or glTF-Binary/).
model_folder() {
  local folder
  folder=$(basename "$(dirname "$1")")
  if [ "$folder" = glTF ] || [ "$folder" = glTF-Binary ]; then folder=$(basename "$(dirname "$(dirname "$1")")"); fi
  echo "$folder"
}
# A model's credit: the first paragraph of its SOURCE.md after the title; of a bullet
# list, the origin, licence and author items.
credit_of() {
  awk '/^#/ && !started { next } NF == 0 { if (started) exit; next }
       { started = 1 }
       /^- / { if ($0 ~ /^- (Original|License|Licence|Authors)/) { sub(/^- /, ""); printf "%s. ", $0 }; next }
       { printf "%s ", $0 }' "$1"
}
polarized=${POLARIZED:-$(model_folder "${models[0]}")}

rows=()
failures=()
# render NAME SCENE LIGHTING-LABEL MODE [extra options...]: one PNG and one table row.
render() {
  local name=$1 scene=$2 lighting=$3 mode=$4
  shift 4
  local png=$name.png
  local options=(--width "$size" --height "$size" --mode "$mode" -q)
  if [ "$mode" = plt ]; then options+=(--spp "$spp"); else options+=(--frames "$frames"); fi
  local start end
  start=$(date +%s.%N)
  if "$huygens" render "$scene" "${options[@]}" "$@" -o "$work/$name.exr" --preview "$images/$png" \
      2>"$work/$name.log"; then
    end=$(date +%s.%N)
    rows+=("| ![$name](images/gallery/$png) | $(basename "$scene") | $lighting | $mode | $(printf '%.0f' "$(echo "$end - $start" | bc)") s |")
  else
    failures+=("$(basename "$scene") ($lighting, $mode): $(tail -n 1 "$work/$name.log")")
  fi
  echo "render-gallery: $name done" >&2
}

for model in "${models[@]}"; do
  folder=$(model_folder "$model")
  for mode in plt spatiotemporal; do
    render "$folder-default-$mode" "$model" "default" "$mode"
    [ -n "$envmap" ] && render "$folder-env-$mode" "$model" "$(basename "$envmap")" "$mode" --env "$envmap"
  done
  if [ "$folder" = "$polarized" ]; then
    for angle in 0 90; do
      render "$folder-polarizer-$angle" "$model" "default, polarizer $angle°" plt --polarizer "$angle"
    done
  fi
done
for scene in $builtins; do
  render "$scene-plt" "builtin:$scene" "its own" plt
done

credits=()
for model in "${models[@]}"; do
  dir=$(dirname "$model")
  [ -f "$dir/SOURCE.md" ] || dir=$(dirname "$dir")
  name=$(basename "$dir")
  if [ -f "$dir/SOURCE.md" ]; then
    credits+=("- **$name**: $(credit_of "$dir/SOURCE.md")")
  else
    credits+=("- **$name**: no SOURCE.md beside it; see its folder for the author and licence.")
  fi
done

{
  echo "# Gallery"
  echo
  echo "Real glTF models made elsewhere, rendered from the command line with no options but the"
  echo "lighting and the mode, and our own scenes. Written by"
  echo "\`scripts/render-gallery.sh $(basename "$models_dir") ${envmaps_dir:+$(basename "$envmaps_dir")}\` (SIZE=$size SPP=$spp FRAMES=$frames) on"
  echo "$(uname -m), $(date -u +%Y-%m-%d), with $("$huygens" --version) at $(git -C "$root" rev-parse --short HEAD);"
  echo "the device was \`$("$huygens" devices 2>/dev/null | head -n 1)\`."
  echo
  echo "Each image is the PNG preview of the EXR: exposure 0 EV, Reinhard on luminance, sRGB."
  echo "plt: $spp samples per pixel; spatiotemporal: frame $frames of $frames at 1 sample per"
  echo "pixel with reservoir reuse (the camera still). \"default\" is the lighting a file gets"
  echo "without \`--env\`: its own lights, or the studio environment (docs/decisions.md"
  echo "\"Scenes\"). Times are wall-clock seconds of the whole command, shader compiles included."
  echo
  echo "| image | model | lighting | mode | time |"
  echo "| --- | --- | --- | --- | --- |"
  printf '%s\n' "${rows[@]}"
  if [ ${#failures[@]} -gt 0 ]; then
    echo
    echo "Not rendered:"
    echo
    printf -- '- %s\n' "${failures[@]}"
  fi
  echo
  echo "## Credits"
  echo
  printf '%s\n' "${credits[@]}"
  if [ -n "$envmap" ]; then
    # The map's own line of the README beside it, and its licence paragraph.
    map=$(basename "$envmap")
    about=$(grep -m 1 -F -- "- \`$map\`:" "$envmaps_dir/README.md" 2>/dev/null | sed 's/^- //' || true)
    licence=$(awk '/^Licence/ { p = 1 } p && NF == 0 { exit } p { printf "%s ", $0 }' "$envmaps_dir/README.md" 2>/dev/null || true)
    echo "- **$map**: ${about:-see the folder it came from} $licence"
  fi
} >"$doc"
echo "render-gallery: wrote $doc" >&2
