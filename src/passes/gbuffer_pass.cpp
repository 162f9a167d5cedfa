#include "passes/gbuffer_pass.hpp"

#include "scene/gpu_scene.hpp"

namespace huygens::passes {

GBufferPass::GBufferPass(vk::Context& context, const Inputs& in, const Outputs& out)
    : pipeline_(context, {"gbuffer", 10, sizeof(gpu::SamplePush), {}, GpuScene::texelBindings(4)}) {
    std::vector<const vk::Buffer*> bindings = {in.frame, out.gbuffer, out.albedo, out.stats};
    for (const vk::Buffer* b : in.scene->bindings()) bindings.push_back(b);
    pipeline_.bind(bindings);
}

void GBufferPass::record(const RecordContext& rc, const gpu::TileDispatch& dispatch,
                         const gpu::SamplePush& push) const {
    timed(rc, "gbuffer", [&] { pipeline_.dispatch(rc.commands, dispatch.tileCount, 1, 1, &push); });
}

}  // namespace huygens::passes
