#include "passes/resample_passes.hpp"

#include "shared/resample_layout.h"
#include "shared/scene_layout.h"

namespace huygens::passes {

// Each spatial neighbour costs two rays (reuse visibility, the 1/Z check), each up to
// 2 x kTraversalBudget loop trips: they must fit lavapipe's 65,535 per invocation.
static_assert(2 * gpu::kMaxSpatialNeighbours * 2 * gpu::kTraversalBudget + 8192 < 65535,
              "spatial reuse's loop budget exceeds lavapipe's per-invocation loop cap");

ResamplePass::ResamplePass(vk::Context& context, const char* shader, const ResampleBindings& b,
                           std::vector<vk::Binding> extra, std::uint32_t sceneBinding, const GpuScene& scene,
                           std::vector<vk::SpecializationConstant> specialization)
    : name_(shader) {
    std::vector<vk::Binding> own{{gpu::kResampleFrameBinding, b.frame},
                                 {gpu::kResampleGBufferBinding, b.gbuffer},
                                 {gpu::kResampleConstantsBinding, b.constants},
                                 {gpu::kResampleStatsBinding, b.stats}};
    own.insert(own.end(), extra.begin(), extra.end());
    pipeline_ = scenePipeline(context, shader, sizeof(gpu::TilePush), own, sceneBinding, scene, std::move(specialization));
}

void ResamplePass::record(const RecordContext& rc, const gpu::TileDispatch& dispatch, const gpu::TilePush& push) const {
    timed(rc, name_, [&] { pipeline_.dispatch(rc.commands, dispatch.tileCount, 1, 1, &push); });
}

void ResamplePass::recordIndirect(const RecordContext& rc, const vk::Buffer& groups, const gpu::TilePush& push) const {
    timed(rc, name_, [&] { pipeline_.dispatchIndirect(rc.commands, groups.handle(), 0, &push); });
}

}  // namespace huygens::passes
