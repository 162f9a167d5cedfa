// A compute pipeline over embedded SPIR-V: buffer bindings in set 0 named by id (the
// constants of shaders/shared/*_layout.h), push constants, specialization constants
// (32-bit, by constant_id). At creation the host's layout is checked against what the
// kernel's SPIR-V declares (vk/shader_interface.hpp).
#pragma once
#include <vulkan/vulkan.h>

#include <cstdint>
#include <future>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "vk/handle.hpp"
#include "vk/shader_interface.hpp"

namespace huygens::vk {

class Context;
class Buffer;

// The SPIR-V words of shaders/<...>/<name>.comp, embedded at build time
// (cmake/HuygensShaders.cmake): the library's own kernels, then any registered ones.
// Throws std::logic_error for an unknown name.
std::span<const std::uint32_t> embeddedSpirv(const std::string& name);

struct EmbeddedShader {
    const char* name;
    std::span<const std::uint32_t> words;
};
// The library's kernels (generated).
std::span<const EmbeddedShader> libraryShaders();
// Kernels compiled outside the library (the test kernels, for tests and internal
// benchmarks) add themselves when they are linked in.
void registerEmbeddedShaders(std::span<const EmbeddedShader> shaders);

struct SpecializationConstant {
    std::uint32_t id;  // the shader's constant_id
    std::uint32_t value;
};

// One binding of set 0: its id, what kind of descriptor, and the buffer behind it (null
// in a PipelineDesc that is bound later). A texel buffer gets a view of the whole buffer:
// on lavapipe a texel fetch is one vector gather, a storage-buffer load a per-lane loop.
struct Binding {
    std::uint32_t id = 0;
    const Buffer* buffer = nullptr;
    DescriptorKind kind = DescriptorKind::StorageBuffer;
};

struct PipelineDesc {
    std::string shader;             // embedded shader name (file stem)
    std::vector<Binding> bindings;  // every binding the kernel declares, by id
    std::uint32_t pushConstantBytes = 0;
    std::vector<SpecializationConstant> specialization;
};

// What vkCreateComputePipelines made for one shader, layout and specialization: shared
// by every ComputePipeline of the same key (Context::findPipeline), each with its own
// descriptor set. The layouts are made at once; the module and the pipeline — seconds on
// lavapipe — on a worker (Context::makeInParallel), so that a Renderer's pipelines are
// made side by side; handle() waits for it and rethrows what it threw.
struct CompiledPipeline {
    UniqueDescriptorSetLayout setLayout;
    UniquePipelineLayout layout;
    UniqueShaderModule module;
    UniquePipeline pipeline;
    std::shared_future<void> made;
    VkPipeline handle() const {
        made.get();
        return pipeline;
    }
    CompiledPipeline() = default;
    CompiledPipeline(const CompiledPipeline&) = delete;
    CompiledPipeline& operator=(const CompiledPipeline&) = delete;
    ~CompiledPipeline() {
        if (made.valid()) made.wait();  // the worker writes into this
    }
};

class ComputePipeline {
public:
    ComputePipeline() = default;
    // Throws std::logic_error naming the binding when desc and the kernel's SPIR-V differ
    // in a binding's id or kind, in the number of bindings, or in the push-constant size.
    // Binds desc's buffers when it names every one. A pipeline of the same shader, layout
    // and specialization made earlier on the context is reused, not compiled again.
    ComputePipeline(Context& context, const PipelineDesc& desc);

    // Points each binding id at its buffer (whole buffer). Every binding of the layout
    // once, each with the kind it was declared with; call again when buffers change.
    void bind(std::span<const Binding> bindings);
    void bind(std::initializer_list<Binding> bindings) {
        bind(std::span<const Binding>(bindings.begin(), bindings.size()));
    }
    // Binds the pipeline and set, pushes constants, dispatches.
    void dispatch(VkCommandBuffer commands, std::uint32_t groupsX, std::uint32_t groupsY = 1, std::uint32_t groupsZ = 1,
                  const void* pushConstants = nullptr) const;
    // The same, with the workgroup counts read from `groups` at `offset` (a
    // VkDispatchIndirectCommand written by an earlier pass).
    void dispatchIndirect(VkCommandBuffer commands, VkBuffer groups, VkDeviceSize offset,
                          const void* pushConstants = nullptr) const;
    const std::string& name() const { return name_; }

private:
    void bindForDispatch(VkCommandBuffer commands, const void* pushConstants) const;

    Context* context_ = nullptr;
    std::string name_;
    std::vector<Binding> layoutBindings_;  // ids and kinds, sorted by id
    std::vector<UniqueBufferView> views_;
    std::uint32_t pushConstantBytes_ = 0;
    std::shared_ptr<const CompiledPipeline> compiled_;
    UniqueDescriptorPool pool_;
    VkDescriptorSet set_ = VK_NULL_HANDLE;
};

// A full compute→compute (and compute→host, compute→indirect command) memory barrier:
// passes state theirs once, just before the dispatch that reads what the previous one
// wrote.
void computeBarrier(VkCommandBuffer commands);

}  // namespace huygens::vk
