#include "vk/workgroups.hpp"

#include <cmath>
#include <initializer_list>
#include <numeric>

namespace huygens::vk {

std::uint32_t interleavingStride(std::uint32_t count) {
    if (count <= 2) return 1;
    const auto target = static_cast<std::uint32_t>(std::lround(count * 0.6180339887));
    for (std::uint32_t delta = 0; delta < count; ++delta) {
        for (std::uint32_t candidate : {target + delta, target - delta})
            if (candidate > 1 && candidate < count && std::gcd(candidate, count) == 1) return candidate;
    }
    return 1;
}

gpu::TileDispatch tileDispatch(std::uint32_t width, std::uint32_t height, bool interleave) {
    gpu::TileDispatch d{};
    d.imageSize = {width, height};
    d.tilesX = (width + gpu::kTileSize - 1) / gpu::kTileSize;
    const std::uint32_t tilesY = (height + gpu::kTileSize - 1) / gpu::kTileSize;
    d.tileCount = d.tilesX * tilesY;
    d.tileStride = interleave ? interleavingStride(d.tileCount) : 1;
    return d;
}

}  // namespace huygens::vk
