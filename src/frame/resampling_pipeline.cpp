#include "frame/resampling_pipeline.hpp"

#include <algorithm>
#include <cstddef>
#include <string>

#include "frame/plt_stage.hpp"
#include "passes/resample_passes.hpp"
#include "scene/gpu_scene.hpp"
#include "shared/resample_layout.h"
#include "shared/scene_features.h"
#include "vk/workgroups.hpp"

namespace huygens::frame {
namespace {

std::uint32_t biasConstant(Bias bias) {
    switch (bias) {
        case Bias::Biased:
            return gpu::kBiasBiased;
        case Bias::Unbiased:
            return gpu::kBiasUnbiased;
        case Bias::Pairwise:
            return gpu::kBiasPairwise;
    }
    return gpu::kBiasUnbiased;
}

std::uint32_t beamStorageConstant(BeamStorage storage) {
    return storage == BeamStorage::Full ? gpu::kBeamStorageFull : gpu::kBeamStorageCompact;
}

// Bytes of one buffer pair's two parts (shared/resample_layout.h, lib/reservoir_storage.glsl).
struct PairBytes {
    std::size_t headers, beams;
};
PairBytes pairBytes(BeamStorage storage, std::size_t pixels, std::size_t K) {
    if (storage == BeamStorage::Full)
        return {pixels * gpu::kReservoirLayers * sizeof(gpu::ReservoirHeader),
                pixels * (K + 1) * sizeof(gpu::StoredBeam)};
    // One receiver per pixel, a header per layer, K beams (light samples' beams are rebuilt).
    return {pixels * (sizeof(gpu::CompactReceiver) + gpu::kReservoirLayers * sizeof(gpu::CompactHeader)),
            pixels * K * sizeof(gpu::CompactBeam)};
}

// The mirror tiles' buffer (shared/resample_layout.h MirrorTilesHeader): header, a mark
// and a list entry per 8×8 tile.
std::size_t mirrorTileBytes(const RenderOptions& o) {
    const std::size_t tiles = vk::tileDispatch(std::uint32_t(o.width), std::uint32_t(o.height)).tileCount;
    return sizeof(gpu::MirrorTilesHeader) + 2 * tiles * sizeof(std::uint32_t);
}

// Mirror receivers can appear: the option is on and the scene has a smooth mirror.
bool mirrorPixelsPossible(const FrameInputs& in) {
    return in.options.resampling.mirrorReceivers && (in.scene.features() & gpu::kSceneFeatureMirrors) != 0;
}

class ResamplingPipeline final : public FramePipeline {
public:
    explicit ResamplingPipeline(const FrameInputs& in)
        : options_(in.options),
          spatial_(in.options.mode == Mode::Spatiotemporal),
          pixelCount_(in.pixelCount),
          radiance_(in.context, "plt radiance", in.pixelCount * sizeof(glm::vec4)),
          mirrors_(in.context, "mirror receivers", in.pixelCount * sizeof(gpu::MirrorTexel)),
          mirrorTiles_(in.context, "mirror tiles", mirrorTileBytes(in.options), vk::MemoryUse::Device,
                       VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT),
          mirrorPixels_(mirrorPixelsPossible(in)),
          constants_(in.context, "resample constants", sizeof(gpu::ResampleConstants), vk::MemoryUse::Upload),
          plt_(in, radiance_, constants_, beamStorageConstant(in.options.resampling.beamStorage)) {
        // Two buffer pairs, current and history, whose roles swap; both layers
        // (shared/resample_layout.h): direct (one beam) and indirect (K beams).
        const PairBytes bytes =
            pairBytes(options_.resampling.beamStorage, in.pixelCount, std::size_t(options_.resampling.beamsPerPixel));
        for (int i = 0; i < 2; ++i) {
            const std::string name = "reservoirs " + std::string(i == 0 ? "A" : "B");
            headers_[i] = vk::Buffer(in.context, name + " headers", bytes.headers);
            beams_[i] = vk::Buffer(in.context, name + " beams", bytes.beams);
        }
        const vk::SpecializationConstant storage{gpu::kBeamStorageConstantId,
                                                 beamStorageConstant(options_.resampling.beamStorage)};
        const passes::ResampleBindings shared{&in.frame, &in.gbuffer, &constants_, &in.stats};
        // Temporal and spatial reuse: a pipeline per layer, the layer compiled in
        // (shared/resample_layout.h kReservoirLayerConstantId).
        // Spatial reuse resolves what it chooses (all but the mirror pixels), and stores its
        // output where a later pass reads it.
        const std::uint32_t stores = options_.resampling.history == History::Spatial
                                         ? gpu::kSpatialStoresEveryPixel
                                         : gpu::kSpatialStoresMirrorPixels;
        for (std::uint32_t layer = 0; layer < gpu::kReservoirLayers; ++layer) {
            const vk::SpecializationConstant layerConstant{gpu::kReservoirLayerConstantId, layer};
            temporal_[layer] = std::make_unique<passes::ResamplePass>(
                in.context, "temporal", shared, std::vector<vk::Binding>{}, gpu::kTemporalSceneBinding, in.scene,
                std::vector<vk::SpecializationConstant>{storage, layerConstant});
            if (spatial_)
                spatialPass_[layer] = std::make_unique<passes::ResamplePass>(
                    in.context, "spatial", shared, std::vector<vk::Binding>{{gpu::kResolvedRadianceBinding, &radiance_}},
                    gpu::kSpatialSceneBinding, in.scene,
                    std::vector<vk::SpecializationConstant>{
                        {gpu::kSpatialBiasConstantId, biasConstant(options_.resampling.bias)},
                        storage,
                        layerConstant,
                        {gpu::kSpatialStoresConstantId, stores},
                        passes::detectorSpecialization(in.options.polarizer.has_value())});
        }
        // The final pass: mirror pixels, where the scene can have them, in a pipeline of
        // their own over the tiles that hold them; in temporal mode every other pixel too
        // (in spatiotemporal mode the spatial pass resolves those).
        for (std::uint32_t pixels : {gpu::kFinalPlainPixels, gpu::kFinalMirrorPixels}) {
            if (pixels == gpu::kFinalMirrorPixels ? !mirrorPixels_ : spatial_) continue;
            final_[pixels] = std::make_unique<passes::ResamplePass>(
                in.context, "final", shared, std::vector<vk::Binding>{{gpu::kResolvedRadianceBinding, &radiance_}},
                gpu::kFinalSceneBinding, in.scene,
                std::vector<vk::SpecializationConstant>{
                    storage,
                    {gpu::kFinalPixelsConstantId, pixels},
                    passes::detectorSpecialization(in.options.polarizer.has_value())});
        }
    }

    const vk::Buffer& radiance() const override { return radiance_; }
    bool transportsLight() const override { return true; }

    // This round's reservoir roles (docs/resampling.md "Buffers"): the solve writes its
    // candidates into `current`, temporal merges `history` into it in place; spatial
    // writes into `history`'s buffer once temporal has read it. With History::Spatial
    // that output stays the history; otherwise (and in temporal mode) the roles swap, so
    // that the temporal output is the next history.
    void beginRound(std::uint32_t sampleIndex) override {
        const ResamplingOptions& r = options_.resampling;
        gpu::ResampleConstants c{};
        const int current = current_, history = 1 - current_;
        c.currentHeaders = headers_[current].address();
        c.currentBeams = beams_[current].address();
        c.historyHeaders = headers_[history].address();
        c.historyBeams = beams_[history].address();
        c.spatialHeaders = c.historyHeaders;
        c.spatialBeams = c.historyBeams;
        c.beamsPerPixel = std::uint32_t(r.beamsPerPixel);
        c.bias = biasConstant(r.bias);
        c.target = r.target == Target::Response ? gpu::kTargetResponse : gpu::kTargetIncident;
        c.historyValid = historyValid_ ? 1u : 0u;
        c.historyCap = r.historyCap;
        c.maxAge = std::uint32_t(r.maxAge);
        c.neighbours = std::uint32_t(r.neighbours);
        c.directNeighbours = std::uint32_t(r.directNeighbours);
        c.splitGlossyX2 = spatial_ && r.splitGlossyX2 ? 1u : 0u;
        c.mirrorTexels = r.mirrorReceivers ? mirrors_.address() : 0u;
        c.mirrorTiles = r.mirrorReceivers ? mirrorTiles_.address() : 0u;
        c.radius_px = std::max(r.radius * float(options_.height), kMinSpatialRadiusPixels);
        c.normalThreshold = r.normalThreshold;
        c.depthThreshold = r.depthThreshold;
        c.frameIndex = sampleIndex;
        c.pixelCount = std::uint32_t(pixelCount_);
        constants_.upload(&c, sizeof(c));
    }

    void record(const passes::RecordContext& rc, const gpu::TileDispatch& dispatch, gpu::TilePush tile) override {
        // Resampling frames keep BSDF sampling alone for grating caustics
        // (docs/resampling.md "Grating connections").
        tile.resample = 1;
        tile.gratingPlanes = 0;
        if (mirrorPixels_) {
            // No tile listed yet; the mirror dispatch is (listed, 1, 1) workgroups.
            vkCmdFillBuffer(rc.commands, mirrorTiles_.handle(), 0, VK_WHOLE_SIZE, 0);
            const std::uint32_t unitGroups[2] = {1, 1};
            vkCmdUpdateBuffer(rc.commands, mirrorTiles_.handle(), offsetof(gpu::MirrorTilesHeader, groupsY),
                              sizeof(unitGroups), unitGroups);
            vk::computeBarrier(rc.commands);
        }
        plt_.record(rc, tile);
        // Temporal and spatial reuse work on one layer at a time, every temporal pass
        // first: spatial writes into the history's buffer, whose receivers (compact
        // storage) both layers' temporal passes read.
        for (std::uint32_t layer = 0; layer < gpu::kReservoirLayers; ++layer)
            temporal_[layer]->record(rc, dispatch, tile);
        vk::computeBarrier(rc.commands);
        if (spatial_)
            for (std::uint32_t layer = 0; layer < gpu::kReservoirLayers; ++layer) {
                spatialPass_[layer]->record(rc, dispatch, tile);
                vk::computeBarrier(rc.commands);  // both layers add to the pixel's radiance
            }
        tile.resample = spatial_ ? gpu::kFinalFromSpatial : gpu::kFinalFromCurrent;
        if (!spatial_) final_[gpu::kFinalPlainPixels]->record(rc, dispatch, tile);
        if (mirrorPixels_) final_[gpu::kFinalMirrorPixels]->recordIndirect(rc, mirrorTiles_, tile);
        vk::computeBarrier(rc.commands);
    }

    // After a round: the reservoirs the next temporal pass reads become the history.
    void endRound() override {
        historyValid_ = true;
        if (!spatial_ || options_.resampling.history == History::Temporal) current_ = 1 - current_;
    }

    void listBuffers(std::vector<BufferInfo>& list) const override {
        for (const vk::Buffer* b : {&radiance_, &constants_, &mirrors_, &mirrorTiles_})
            list.push_back({b->name(), b->size()});
        plt_.listBuffers(list);
        for (const vk::Buffer* b : {&headers_[0], &beams_[0], &headers_[1], &beams_[1]})
            list.push_back({b->name(), b->size()});
    }

    void describe(ImageMetadata& m, std::uint32_t frameIndex) const override {
        const ResamplingOptions& r = options_.resampling;
        m.extra["bias"] = biasName(r.bias);
        m.extra["target"] = targetName(r.target);
        if (spatial_) m.extra["history"] = historyName(r.history);
        m.extra["beamsPerPixel"] = std::to_string(r.beamsPerPixel);
        m.extra["beamStorage"] = beamStorageName(r.beamStorage);
        if (spatial_) m.extra["glossyX2"] = r.splitGlossyX2 ? "split" : "whole";
        m.extra["mirrorReceivers"] = r.mirrorReceivers ? "on" : "off";
        m.extra["frame"] = std::to_string(frameIndex);
        PltStage::describe(options_, m);
    }

private:
    const RenderOptions& options_;
    bool spatial_;
    std::size_t pixelCount_;
    vk::Buffer radiance_, mirrors_, mirrorTiles_;
    bool mirrorPixels_;
    vk::Buffer constants_;
    PltStage plt_;
    vk::Buffer headers_[2], beams_[2];
    std::unique_ptr<passes::ResamplePass> temporal_[gpu::kReservoirLayers], spatialPass_[gpu::kReservoirLayers],
        final_[gpu::kFinalPixelKinds];
    int current_ = 0;
    bool historyValid_ = false;
};

}  // namespace

std::unique_ptr<FramePipeline> makeResamplingPipeline(const FrameInputs& in) {
    return std::make_unique<ResamplingPipeline>(in);
}

}  // namespace huygens::frame
