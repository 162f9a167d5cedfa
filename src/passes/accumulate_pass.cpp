#include "passes/accumulate_pass.hpp"

#include "scene/gpu_scene.hpp"

namespace huygens::passes {

AccumulatePass::AccumulatePass(vk::Context& context, const Inputs& in, const vk::Buffer* accum)
    : pipeline_(context, {"accumulate", 10, sizeof(gpu::SamplePush), {}, GpuScene::texelBindings(4)}) {
    std::vector<const vk::Buffer*> bindings = {in.frame, in.gbuffer, in.albedo, accum};
    for (const vk::Buffer* b : in.scene->bindings()) bindings.push_back(b);
    pipeline_.bind(bindings);
}

void AccumulatePass::record(const RecordContext& rc, const gpu::TileDispatch& dispatch,
                            const gpu::SamplePush& push) const {
    timed(rc, "accumulate", [&] { pipeline_.dispatch(rc.commands, dispatch.tileCount, 1, 1, &push); });
}

}  // namespace huygens::passes
