#include "passes/plt_passes.hpp"

#include "scene/gpu_scene.hpp"

namespace huygens::passes {

std::uint32_t tileWorkgroups(const gpu::TilePush& tile) {
    return ((tile.size.x + gpu::kTileSize - 1) / gpu::kTileSize) * ((tile.size.y + gpu::kTileSize - 1) / gpu::kTileSize);
}

SamplePass::SamplePass(vk::Context& context, const vk::Buffer* frame, const vk::Buffer* gbuffer,
                       const PathBuffers& paths, const vk::Buffer* stats, const GpuScene& scene)
    : pipeline_(scenePipeline(context, "sample", sizeof(gpu::TilePush),
                              {frame, gbuffer, paths.vertices, paths.vertexCount, stats}, scene)) {}

void SamplePass::record(const RecordContext& rc, const gpu::TilePush& tile) const {
    timed(rc, "sample", [&] { pipeline_.dispatch(rc.commands, tileWorkgroups(tile), 1, 1, &tile); });
}

SolvePass::SolvePass(vk::Context& context, const vk::Buffer* frame, const vk::Buffer* gbuffer,
                     const PathBuffers& paths, const vk::Buffer* stats, const vk::Buffer* radiance,
                     const GpuScene& scene)
    : pipeline_(scenePipeline(context, "solve", sizeof(gpu::TilePush),
                              {frame, gbuffer, paths.vertices, paths.vertexCount, stats, radiance,
                               scene.emissiveBuffer(), scene.lightBuffer()},
                              scene)) {}

void SolvePass::record(const RecordContext& rc, const gpu::TilePush& tile) const {
    timed(rc, "solve", [&] { pipeline_.dispatch(rc.commands, tileWorkgroups(tile), 1, 1, &tile); });
}

}  // namespace huygens::passes
