// What every pass records against: the device, the frame's command buffer and timer.
#pragma once
#include <vulkan/vulkan.h>

#include <cstdint>
#include <vector>

#include "vk/buffer.hpp"
#include "vk/pipeline.hpp"
#include "vk/timer.hpp"

namespace huygens::passes {

struct RecordContext {
    VkCommandBuffer commands = VK_NULL_HANDLE;
    vk::PassTimer* timer = nullptr;
};

// The detector's specialization of the passes that measure there (solve, final): whether
// RenderOptions::polarizer is set (lib/detector.glsl).
vk::SpecializationConstant detectorSpecialization(bool polarizer);

// Times a dispatch under the pass's name when a timer is given.
template <typename Record>
void timed(const RecordContext& rc, const char* pass, Record&& record) {
    if (rc.timer) rc.timer->begin(rc.commands, pass);
    record();
    if (rc.timer) rc.timer->end(rc.commands);
}

}  // namespace huygens::passes

namespace huygens {
class GpuScene;
}

namespace huygens::passes {

// A pass pipeline over the pass's own bindings (ids from its shared/*_layout.h) and the
// scene's, from `sceneBinding` on (lib/scene_buffers.glsl with SCENE_BINDING the pass's
// k<Pass>SceneBinding); specialization: the shader's own constants (ids below
// gpu::kSceneFeaturesConstantId); the scene's feature mask is added
// (shared/scene_features.h).
vk::ComputePipeline scenePipeline(vk::Context& context, const char* shader, std::uint32_t pushConstantBytes,
                                  std::vector<vk::Binding> own, std::uint32_t sceneBinding, const GpuScene& scene,
                                  std::vector<vk::SpecializationConstant> specialization = {});

}  // namespace huygens::passes
