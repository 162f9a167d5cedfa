// Host side of shared/dispatch.h: tile counts and the interleaving stride.
#pragma once
#include <cstdint>

#include "shared/dispatch.h"

namespace huygens::vk {

// interleave=false gives scan order (stride 1), for measuring what interleaving buys.
gpu::TileDispatch tileDispatch(std::uint32_t width, std::uint32_t height, bool interleave = true);
// The stride coprime with count nearest to count / golden ratio (1 for count <= 2).
std::uint32_t interleavingStride(std::uint32_t count);

}  // namespace huygens::vk
