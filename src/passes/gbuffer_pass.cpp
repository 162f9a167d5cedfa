#include "passes/gbuffer_pass.hpp"

namespace huygens::passes {

GBufferPass::GBufferPass(vk::Context& context, const Inputs& in, const Outputs& out)
    : pipeline_(scenePipeline(context, "gbuffer", sizeof(gpu::SamplePush),
                              {{gpu::kGBufferFrameBinding, in.frame},
                               {gpu::kGBufferOutputBinding, out.gbuffer},
                               {gpu::kGBufferAlbedoBinding, out.albedo},
                               {gpu::kGBufferStatsBinding, out.stats}},
                              gpu::kGBufferSceneBinding, *in.scene)) {}

void GBufferPass::record(const RecordContext& rc, const gpu::TileDispatch& dispatch,
                         const gpu::SamplePush& push) const {
    timed(rc, "gbuffer", [&] { pipeline_.dispatch(rc.commands, dispatch.tileCount, 1, 1, &push); });
}

}  // namespace huygens::passes
