#include "passes/accumulate_pass.hpp"

namespace huygens::passes {

AccumulatePass::AccumulatePass(vk::Context& context, const Inputs& in, const vk::Buffer* accum)
    : pipeline_(scenePipeline(context, "accumulate", sizeof(gpu::SamplePush),
                              {{gpu::kAccumulateFrameBinding, in.frame},
                               {gpu::kAccumulateGBufferBinding, in.gbuffer},
                               {gpu::kAccumulateAlbedoBinding, in.albedo},
                               {gpu::kAccumulateOutputBinding, accum},
                               {gpu::kAccumulateRadianceBinding, in.radiance}},
                              gpu::kAccumulateSceneBinding, *in.scene)) {}

void AccumulatePass::record(const RecordContext& rc, const gpu::TileDispatch& dispatch,
                            const gpu::SamplePush& push) const {
    timed(rc, "accumulate", [&] { pipeline_.dispatch(rc.commands, dispatch.tileCount, 1, 1, &push); });
}

}  // namespace huygens::passes
