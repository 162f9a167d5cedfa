// G-buffer pass (shaders/passes/gbuffer.comp): the visible point x1 of every pixel.
#pragma once
#include "passes/pass_context.hpp"
#include "shared/frame_layout.h"
#include "vk/buffer.hpp"
#include "vk/pipeline.hpp"

namespace huygens {
class GpuScene;
}

namespace huygens::passes {

class GBufferPass {
public:
    struct Inputs {
        const vk::Buffer* frame;  // FrameConstants
        const GpuScene* scene;
    };
    struct Outputs {
        const vk::Buffer* gbuffer;  // GBufferTexel per pixel
        const vk::Buffer* albedo;   // vec4 per pixel
        const vk::Buffer* stats;    // FrameStats
    };
    GBufferPass(vk::Context& context, const Inputs& in, const Outputs& out);
    void record(const RecordContext& rc, const gpu::TileDispatch& dispatch, const gpu::SamplePush& push) const;

private:
    vk::ComputePipeline pipeline_;
};

}  // namespace huygens::passes
