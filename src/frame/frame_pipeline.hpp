// What a render mode adds to every frame between the g-buffer and the accumulation: one
// FramePipeline per mode (preview, plt, temporal/spatiotemporal), chosen once when the
// Renderer is made, owning its buffers and passes. The Renderer keeps what every mode
// shares (frame constants, g-buffer, accumulation) and delegates the rest.
#pragma once
#include <memory>
#include <vector>

#include "huygens/image.hpp"
#include "huygens/renderer.hpp"
#include "passes/pass_context.hpp"
#include "shared/dispatch.h"
#include "shared/plt_layout.h"
#include "vk/buffer.hpp"

namespace huygens {
class GpuScene;
}

namespace huygens::frame {

// The Renderer's shared state that pipelines read.
struct FrameInputs {
    vk::Context& context;
    const RenderOptions& options;
    const GpuScene& scene;
    const vk::Buffer& frame;    // FrameConstants
    const vk::Buffer& gbuffer;  // GBufferTexel per pixel
    const vk::Buffer& stats;    // FrameStats
    std::size_t pixelCount;
};

class FramePipeline {
public:
    virtual ~FramePipeline() = default;
    // This round's beauty per pixel (vec4), which the accumulate pass averages.
    virtual const vk::Buffer& radiance() const = 0;
    // Whether light is transported (false: the accumulate pass shades a preview).
    virtual bool transportsLight() const = 0;
    // Before a round is recorded: per-round constants (`sampleIndex`: TilePush's).
    virtual void beginRound(std::uint32_t /*sampleIndex*/) {}
    // Records the mode's passes of one round; `tile` carries the round's common fields.
    virtual void record(const passes::RecordContext& rc, const gpu::TileDispatch& dispatch, gpu::TilePush tile) = 0;
    // After the round's commands ran.
    virtual void endRound() {}
    // The mode's own buffers (for Renderer::buffers) and EXR metadata.
    virtual void listBuffers(std::vector<BufferInfo>& list) const = 0;
    virtual void describe(ImageMetadata& metadata, std::uint32_t frameIndex) const = 0;
};

std::unique_ptr<FramePipeline> makeFramePipeline(const FrameInputs& inputs);

// Modes that transport light (every mode but preview): they need lights in the scene.
bool transportsLight(Mode mode);

}  // namespace huygens::frame
