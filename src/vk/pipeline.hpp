// A compute pipeline over embedded SPIR-V: storage-buffer bindings in set 0, push
// constants, specialization constants (32-bit, by constant_id).
#pragma once
#include <vulkan/vulkan.h>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "vk/handle.hpp"

namespace huygens::vk {

class Context;
class Buffer;

// The SPIR-V words of shaders/<...>/<name>.comp, embedded at build time.
std::span<const std::uint32_t> embeddedSpirv(const std::string& name);

struct SpecializationConstant {
    std::uint32_t id;  // the shader's constant_id
    std::uint32_t value;
};

struct PipelineDesc {
    std::string shader;                       // embedded shader name (file stem)
    std::uint32_t bindings = 0;               // bindings 0..n-1 of set 0 (storage buffers)
    std::uint32_t pushConstantBytes = 0;
    std::vector<SpecializationConstant> specialization;
    // Bindings that are uniform texel buffers of RGBA32UI texels (usamplerBuffer) instead:
    // on lavapipe a texel fetch is one vector gather, a storage-buffer load a per-lane loop.
    std::vector<std::uint32_t> texelBuffers;
};

class ComputePipeline {
public:
    ComputePipeline() = default;
    ComputePipeline(Context& context, const PipelineDesc& desc);

    // Points binding i at buffers[i] (whole buffer; a texel-buffer binding gets a view of
    // it). Call again when buffers change.
    void bind(std::span<const Buffer* const> buffers);
    void bind(std::initializer_list<const Buffer*> buffers) {
        bind(std::span<const Buffer* const>(buffers.begin(), buffers.size()));
    }
    // Binds the pipeline and set, pushes constants, dispatches.
    void dispatch(VkCommandBuffer commands, std::uint32_t groupsX, std::uint32_t groupsY = 1,
                  std::uint32_t groupsZ = 1, const void* pushConstants = nullptr) const;
    const std::string& name() const { return name_; }

private:
    Context* context_ = nullptr;
    std::string name_;
    std::uint32_t bindings_ = 0;
    std::vector<bool> isTexel_;
    std::vector<UniqueBufferView> views_;
    std::uint32_t pushConstantBytes_ = 0;
    UniqueShaderModule module_;
    UniqueDescriptorSetLayout setLayout_;
    UniquePipelineLayout layout_;
    UniquePipeline pipeline_;
    UniqueDescriptorPool pool_;
    VkDescriptorSet set_ = VK_NULL_HANDLE;
};

// A full compute→compute (and compute→host) memory barrier: passes state theirs once,
// just before the dispatch that reads what the previous one wrote.
void computeBarrier(VkCommandBuffer commands);

}  // namespace huygens::vk
