#include "passes/pass_context.hpp"
#include "scene/gpu_scene.hpp"
#include "shared/plt_layout.h"
#include "shared/scene_features.h"

namespace huygens::passes {

vk::SpecializationConstant detectorSpecialization(bool polarizer) {
    return {gpu::kDetectorPolarizerConstantId, polarizer ? 1u : 0u};
}

vk::ComputePipeline scenePipeline(vk::Context& context, const char* shader, std::uint32_t pushConstantBytes,
                                  std::vector<vk::Binding> own, std::uint32_t sceneBinding, const GpuScene& scene,
                                  std::vector<vk::SpecializationConstant> specialization) {
    specialization.push_back({gpu::kSceneFeaturesConstantId, scene.features()});
    for (const vk::Binding& b : scene.bindings(sceneBinding)) own.push_back(b);
    return vk::ComputePipeline(context, {shader, std::move(own), pushConstantBytes, std::move(specialization)});
}

}  // namespace huygens::passes
