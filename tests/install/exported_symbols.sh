#!/bin/sh
# The shared library exports the public API only (HUYGENS_API, -fvisibility=hidden):
# fails, listing them, when a symbol of an internal namespace is exported, when a public
# entry point is missing, or when a test kernel is embedded in it.
# Usage: exported_symbols.sh LIBRARY
set -eu
symbols=$(nm -DC --defined-only "$1")
internal=$(printf '%s\n' "$symbols" | grep -E ' huygens::(vk|detail|passes|frame|gpu|spectrum|testing)::' || true)
if [ -n "$internal" ]; then
  echo "internal symbols exported from $1:" >&2
  printf '%s\n' "$internal" | head -20 >&2
  exit 1
fi
for api in 'huygens::Renderer::renderFrame' 'huygens::Scene::load' 'huygens::Engine::Engine' 'huygens::writeExr' \
           'huygens::metrics::compare(' 'typeinfo for huygens::InputError'; do
  printf '%s\n' "$symbols" | grep -qF "$api" || { echo "$1 does not export $api" >&2; exit 1; }
done
for kernel in bvh_trace loop_counter big_buffer optics_probe spectrum_probe coherence_probe; do
  if strings "$1" | grep -q "$kernel"; then echo "$1 embeds the test kernel $kernel" >&2; exit 1; fi
done
echo "$(printf '%s\n' "$symbols" | grep -c ' huygens::') huygens symbols exported, none internal"
