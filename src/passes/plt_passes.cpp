#include "passes/plt_passes.hpp"

#include "scene/gpu_scene.hpp"
#include "shared/resample_layout.h"

namespace huygens::passes {

// Lavapipe ends an invocation after 65,535 loop trips in all: the rays of one PLT
// invocation (each at most kTraversalBudget steps plus as many culled pops) and a
// margin for the path and carry loops must stay below it.
static_assert(gpu::kMaxRaysPerInvocation * 2 * gpu::kTraversalBudget + 8192 < 65535,
              "PLT loop budget exceeds lavapipe's per-invocation loop cap");

std::uint32_t tileWorkgroups(const gpu::TilePush& tile) {
    return ((tile.size.x + gpu::kTileSize - 1) / gpu::kTileSize) *
           ((tile.size.y + gpu::kTileSize - 1) / gpu::kTileSize);
}

SamplePass::SamplePass(vk::Context& context, const vk::Buffer* frame, const vk::Buffer* gbuffer,
                       const PathBuffers& paths, const vk::Buffer* stats, const vk::Buffer* radiance,
                       const GpuScene& scene, bool measuresX1)
    : pipeline_(scenePipeline(context, "sample", sizeof(gpu::TilePush),
                              {{gpu::kSampleFrameBinding, frame},
                               {gpu::kSampleGBufferBinding, gbuffer},
                               {gpu::kSampleVerticesBinding, paths.vertices},
                               {gpu::kSampleCountsBinding, paths.vertexCount},
                               {gpu::kSampleStatsBinding, stats},
                               {gpu::kSampleRadianceBinding, radiance}},
                              gpu::kSampleSceneBinding, scene,
                              {{gpu::kSampleMeasuresX1ConstantId, measuresX1 ? 1u : 0u}})) {}

void SamplePass::record(const RecordContext& rc, const gpu::TilePush& tile) const {
    timed(rc, "sample", [&] { pipeline_.dispatch(rc.commands, tileWorkgroups(tile), 1, 1, &tile); });
}

namespace {
std::vector<vk::SpecializationConstant> solveSpecialization(std::optional<std::uint32_t> beamStorage, bool polarizer) {
    if (!beamStorage) return {{gpu::kSolveResamplingConstantId, 0u}, detectorSpecialization(polarizer)};
    return {{gpu::kSolveResamplingConstantId, 1u},
            {gpu::kBeamStorageConstantId, *beamStorage},
            detectorSpecialization(polarizer)};
}
}  // namespace

SolvePass::SolvePass(vk::Context& context, const vk::Buffer* frame, const vk::Buffer* gbuffer, const PathBuffers& paths,
                     const vk::Buffer* stats, const vk::Buffer* radiance, const vk::Buffer* resampleConstants,
                     const GpuScene& scene, std::optional<std::uint32_t> beamStorage, bool polarizer)
    : pipeline_(scenePipeline(context, "solve", sizeof(gpu::TilePush),
                              {{gpu::kSolveFrameBinding, frame},
                               {gpu::kSolveGBufferBinding, gbuffer},
                               {gpu::kSolveVerticesBinding, paths.vertices},
                               {gpu::kSolveCountsBinding, paths.vertexCount},
                               {gpu::kSolveStatsBinding, stats},
                               {gpu::kSolveRadianceBinding, radiance},
                               {gpu::kSolveResampleBinding, resampleConstants}},
                              gpu::kSolveSceneBinding, scene, solveSpecialization(beamStorage, polarizer))) {}

void SolvePass::record(const RecordContext& rc, const gpu::TilePush& tile) const {
    timed(rc, "solve", [&] { pipeline_.dispatch(rc.commands, tileWorkgroups(tile), 1, 1, &tile); });
}

}  // namespace huygens::passes
