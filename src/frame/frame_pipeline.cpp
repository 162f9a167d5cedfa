#include "frame/frame_pipeline.hpp"

#include "frame/plt_stage.hpp"
#include "frame/resampling_pipeline.hpp"
#include "scene/gpu_scene.hpp"
#include "shared/resample_layout.h"

namespace huygens::frame {

bool transportsLight(Mode mode) { return mode != Mode::Preview; }

namespace {

// No light transport: the accumulate pass shades emission + albedo x headlight from the
// g-buffer. It binds a radiance buffer in every mode; here one texel that it never reads.
class PreviewPipeline final : public FramePipeline {
public:
    explicit PreviewPipeline(const FrameInputs& in) : radiance_(in.context, "plt radiance", sizeof(glm::vec4)) {}
    const vk::Buffer& radiance() const override { return radiance_; }
    bool transportsLight() const override { return false; }
    void record(const passes::RecordContext&, const gpu::TileDispatch&, gpu::TilePush) override {}
    void listBuffers(std::vector<BufferInfo>& list) const override {
        list.push_back({radiance_.name(), radiance_.size()});
    }
    void describe(ImageMetadata&, std::uint32_t) const override {}

private:
    vk::Buffer radiance_;
};

// Physical Light Transport: sample + solve per tile, NEE through grating orders where
// the scene has grating planes (and --no-grating-connections is not given).
class PltPipeline final : public FramePipeline {
public:
    explicit PltPipeline(const FrameInputs& in)
        : options_(in.options),
          gratingPlanes_(in.scene.gratingPlaneCount()),
          radiance_(in.context, "plt radiance", in.pixelCount * sizeof(glm::vec4)),
          // The solve binds ResampleConstants in every variant; the plt one never reads it.
          resampleConstants_(in.context, "resample constants", sizeof(gpu::ResampleConstants), vk::MemoryUse::Upload),
          plt_(in, radiance_, resampleConstants_, std::nullopt) {}
    const vk::Buffer& radiance() const override { return radiance_; }
    bool transportsLight() const override { return true; }
    void record(const passes::RecordContext& rc, const gpu::TileDispatch&, gpu::TilePush tile) override {
        tile.resample = 0;
        tile.gratingPlanes = options_.gratingConnections ? gratingPlanes_ : 0u;
        plt_.record(rc, tile);
    }
    void listBuffers(std::vector<BufferInfo>& list) const override {
        for (const vk::Buffer* b : {&radiance_, &resampleConstants_}) list.push_back({b->name(), b->size()});
        plt_.listBuffers(list);
    }
    void describe(ImageMetadata& m, std::uint32_t) const override { PltStage::describe(options_, m); }

private:
    const RenderOptions& options_;
    std::uint32_t gratingPlanes_;
    vk::Buffer radiance_, resampleConstants_;
    PltStage plt_;
};

}  // namespace

std::unique_ptr<FramePipeline> makeFramePipeline(const FrameInputs& in) {
    switch (in.options.mode) {
        case Mode::Preview:
            return std::make_unique<PreviewPipeline>(in);
        case Mode::Plt:
            return std::make_unique<PltPipeline>(in);
        case Mode::Temporal:
        case Mode::Spatiotemporal:
            return makeResamplingPipeline(in);
    }
    throw std::logic_error("unknown render mode");
}

}  // namespace huygens::frame
