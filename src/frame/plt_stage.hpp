// The PLT sample and solve passes over every tile of the image, with their tile-sized
// path buffers: all of a plt frame, and the candidate generation of a resampling frame.
#pragma once
#include <vector>

#include "frame/frame_pipeline.hpp"
#include "passes/plt_passes.hpp"

namespace huygens::frame {

class PltStage {
public:
    // beamStorage (resampling modes: the reservoirs' layout constant): the solve stores
    // candidate reservoirs (ResampleConstants in `resampleConstants`) instead of
    // finishing x1's scatter; `resampleConstants` is bound either way.
    PltStage(const FrameInputs& in, const vk::Buffer& radiance, const vk::Buffer& resampleConstants,
             std::optional<std::uint32_t> beamStorage);
    // One round of sample + solve over every tile.
    void record(const passes::RecordContext& rc, gpu::TilePush tile) const;
    void listBuffers(std::vector<BufferInfo>& list) const;
    // What every light-transporting mode writes in the EXR header.
    static void describe(const RenderOptions& options, ImageMetadata& metadata);

private:
    const RenderOptions& options_;
    vk::Buffer vertices_, counts_;
    passes::SamplePass sample_;
    passes::SolvePass solve_;
};

}  // namespace huygens::frame
