#include "passes/pass_context.hpp"
#include "scene/gpu_scene.hpp"
#include "shared/scene_features.h"

namespace huygens::passes {

vk::ComputePipeline scenePipeline(vk::Context& context, const char* shader, std::uint32_t pushConstantBytes,
                                  std::vector<const vk::Buffer*> own, const GpuScene& scene,
                                  std::vector<vk::SpecializationConstant> specialization) {
    const auto sceneBinding = static_cast<std::uint32_t>(own.size());
    specialization.push_back({gpu::kSceneFeaturesConstantId, scene.features()});
    for (const vk::Buffer* b : scene.bindings()) own.push_back(b);
    vk::ComputePipeline pipeline(context, {shader, static_cast<std::uint32_t>(own.size()), pushConstantBytes,
                                           std::move(specialization), GpuScene::texelBindings(sceneBinding)});
    pipeline.bind(own);
    return pipeline;
}

}  // namespace huygens::passes
