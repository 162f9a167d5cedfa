// The two PLT passes (issue #3), run tile by tile after the g-buffer:
//   sample (shaders/passes/sample.comp): backward path from each visible point x1 at the
//          hero wavelength, recording PathVertex records; in plt also x1's direct light
//          (its emission and NEE), this round's RGB so far;
//   solve  (shaders/passes/solve.comp): forward beams from the lights along those
//          records to the detector (NEE at every vertex + emitter hits, MIS), adding
//          them to this round's RGB per pixel.
#pragma once
#include <optional>

#include "passes/pass_context.hpp"
#include "shared/frame_layout.h"
#include "shared/plt_layout.h"
#include "vk/buffer.hpp"
#include "vk/pipeline.hpp"

namespace huygens {
class GpuScene;
}

namespace huygens::passes {

// Buffers both passes share: the tile's path records.
struct PathBuffers {
    const vk::Buffer* vertices;     // PathVertex, (kMaxPathVertices + 1) per tile pixel
    const vk::Buffer* vertexCount;  // uint per tile pixel
};

class SamplePass {
public:
    // measuresX1 (plt): the pass also writes x1's direct light (its emission and NEE) into
    // `radiance`, which the solve adds its paths to; `radiance` is bound either way.
    SamplePass(vk::Context& context, const vk::Buffer* frame, const vk::Buffer* gbuffer, const PathBuffers& paths,
               const vk::Buffer* stats, const vk::Buffer* radiance, const GpuScene& scene, bool measuresX1);
    void record(const RecordContext& rc, const gpu::TilePush& tile) const;

private:
    vk::ComputePipeline pipeline_;
};

class SolvePass {
public:
    // resampleConstants: ResampleConstants (where the candidate reservoirs go when
    // TilePush.resample is set; bound in every mode). beamStorage: the reservoirs' layout
    // (kBeamStorageFull or kBeamStorageCompact); none builds the plt-only variant:
    // lavapipe runs both sides of every branch, so leaving the reservoir code out makes
    // the pass faster (docs/performance.md "Branches on lavapipe"). polarizer: whether one
    // is in front of the detector (detectorSpecialization).
    SolvePass(vk::Context& context, const vk::Buffer* frame, const vk::Buffer* gbuffer, const PathBuffers& paths,
              const vk::Buffer* stats, const vk::Buffer* radiance, const vk::Buffer* resampleConstants,
              const GpuScene& scene, std::optional<std::uint32_t> beamStorage, bool polarizer);
    void record(const RecordContext& rc, const gpu::TilePush& tile) const;

private:
    vk::ComputePipeline pipeline_;
};

// Workgroups of one tile (8x8 pixels each).
std::uint32_t tileWorkgroups(const gpu::TilePush& tile);

}  // namespace huygens::passes
