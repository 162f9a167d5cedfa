// The resampling passes (issue #4, docs/resampling.md), full-frame after the PLT solve:
//   temporal (shaders/passes/temporal.comp): merges this frame's candidates with history;
//   spatial  (shaders/passes/spatial.comp):  merges k neighbours into the spatial buffer;
//   final    (shaders/passes/final.comp):    the chosen beams through x1 to the detector.
// Reservoirs are reached through the device addresses in ResampleConstants.
#pragma once
#include "passes/pass_context.hpp"
#include "shared/dispatch.h"
#include "shared/plt_layout.h"

namespace huygens::passes {

struct ResampleBindings {
    const vk::Buffer* frame;  // FrameConstants
    const vk::Buffer* gbuffer;
    const vk::Buffer* constants;  // ResampleConstants
    const vk::Buffer* stats;
};

// One full-frame resampling pass: the shared four bindings, the pass's `extra` ones and
// the scene's from `sceneBinding` (shared/resample_layout.h names them).
class ResamplePass {
public:
    ResamplePass(vk::Context& context, const char* shader, const ResampleBindings& bindings,
                 std::vector<vk::Binding> extra, std::uint32_t sceneBinding, const GpuScene& scene,
                 std::vector<vk::SpecializationConstant> specialization = {});
    void record(const RecordContext& rc, const gpu::TileDispatch& dispatch, const gpu::TilePush& push) const;
    // One workgroup per tile that an earlier pass counted into `groups` (a
    // VkDispatchIndirectCommand at offset 0).
    void recordIndirect(const RecordContext& rc, const vk::Buffer& groups, const gpu::TilePush& push) const;

private:
    const char* name_;
    vk::ComputePipeline pipeline_;
};

}  // namespace huygens::passes
