#include "frame/plt_stage.hpp"

#include <algorithm>

namespace huygens::frame {

namespace {
// Path buffers hold one tile: the image's pixels when it is smaller than a tile.
std::size_t tilePixels(const FrameInputs& in) {
    const std::size_t side = std::size_t(in.options.tileSize);
    return std::min(side * side, in.pixelCount);
}
}  // namespace

PltStage::PltStage(const FrameInputs& in, const vk::Buffer& radiance, const vk::Buffer& resampleConstants,
                   std::optional<std::uint32_t> beamStorage)
    : options_(in.options),
      vertices_(in.context, "plt path vertices", tilePixels(in) * gpu::kPathSlots * sizeof(gpu::PathVertex)),
      counts_(in.context, "plt path vertex counts", tilePixels(in) * sizeof(std::uint32_t)),
      // plt: the sample pass measures x1's direct light, the solve adds the paths to it.
      sample_(in.context, &in.frame, &in.gbuffer, {&vertices_, &counts_}, &in.stats, &radiance, in.scene,
              !beamStorage.has_value()),
      solve_(in.context, &in.frame, &in.gbuffer, {&vertices_, &counts_}, &in.stats, &radiance, &resampleConstants,
             in.scene, beamStorage, in.options.polarizer.has_value()) {}

void PltStage::record(const passes::RecordContext& rc, gpu::TilePush tile) const {
    const auto side = std::uint32_t(options_.tileSize);
    const auto width = std::uint32_t(options_.width), height = std::uint32_t(options_.height);
    for (std::uint32_t y = 0; y < height; y += side)
        for (std::uint32_t x = 0; x < width; x += side) {
            // Tiles reuse the path buffers: the barrier orders them.
            tile.origin = {x, y};
            tile.size = {std::min(side, width - x), std::min(side, height - y)};
            sample_.record(rc, tile);
            vk::computeBarrier(rc.commands);
            solve_.record(rc, tile);
            vk::computeBarrier(rc.commands);
        }
}

void PltStage::listBuffers(std::vector<BufferInfo>& list) const {
    for (const vk::Buffer* b : {&vertices_, &counts_}) list.push_back({b->name(), b->size()});
}

void PltStage::describe(const RenderOptions& options, ImageMetadata& m) {
    m.extra["maxDepth"] = std::to_string(options.maxDepth);
    if (!options.gratingConnections) m.extra["gratingConnections"] = "off";
    if (options.polarizer) m.extra["polarizer"] = huygens::describe(*options.polarizer);
}

}  // namespace huygens::frame
