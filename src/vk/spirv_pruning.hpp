// A kernel's SPIR-V with its specialization constants frozen and the code they turn off
// removed, before the driver sees it (docs/performance.md "Start-up"). lavapipe
// translates, inlines and optimizes every function of a module at every pipeline
// creation, dead code included, before its shader cache can answer; a module without the
// code of the features a scene lacks is that much less to translate. The shaders write
// each feature test at its call site as a specialization-constant expression
// (lib/scene_features.glsl), so that no inlining is needed to find the dead branches.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <vector>

#include "vk/pipeline.hpp"

namespace huygens::vk {

// The module with each constant's value frozen in (the others at their defaults), dead
// branches, functions and code removed: equivalent to specializing it at pipeline
// creation. Throws huygens::Error when SPIRV-Tools rejects the module.
std::vector<std::uint32_t> prunedSpirv(std::span<const std::uint32_t> words,
                                       std::span<const SpecializationConstant> constants);

// prunedSpirv through an on-disk cache (the optimizer costs a large kernel about half a
// second): `directory`/<hash of words, constants and pass list>.spv, written atomically;
// computed and not kept where the directory cannot be written. A module read is marked
// used; beyond `maxModules` the least recently used go (every build of the shaders
// leaves its own).
constexpr std::size_t kMaxPrunedModules = 256;
std::vector<std::uint32_t> cachedPrunedSpirv(std::span<const std::uint32_t> words,
                                             std::span<const SpecializationConstant> constants,
                                             const std::optional<std::filesystem::path>& directory,
                                             std::size_t maxModules = kMaxPrunedModules);

// Where pruned modules are kept: $HUYGENS_SHADER_CACHE_DIR, else
// $XDG_CACHE_HOME/huygens/spirv, else $HOME/.cache/huygens/spirv; none where none is set.
std::optional<std::filesystem::path> prunedSpirvCacheDirectory();

}  // namespace huygens::vk
