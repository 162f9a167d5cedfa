// Accumulate pass (shaders/passes/accumulate.comp): running means of every output layer.
#pragma once
#include "passes/pass_context.hpp"
#include "shared/frame_layout.h"
#include "vk/buffer.hpp"
#include "vk/pipeline.hpp"

namespace huygens {
class GpuScene;
}

namespace huygens::passes {

class AccumulatePass {
public:
    struct Inputs {
        const vk::Buffer* frame;
        const vk::Buffer* gbuffer;
        const vk::Buffer* albedo;
        const vk::Buffer* radiance;  // PLT beauty of this round (vec4 per pixel)
        const GpuScene* scene;
    };
    AccumulatePass(vk::Context& context, const Inputs& in, const vk::Buffer* accum);
    void record(const RecordContext& rc, const gpu::TileDispatch& dispatch, const gpu::SamplePush& push) const;

private:
    vk::ComputePipeline pipeline_;
};

}  // namespace huygens::passes
