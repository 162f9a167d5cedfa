// What a compute kernel's SPIR-V declares (read with SPIRV-Cross): its set-0 bindings,
// push-constant block and workgroup size. ComputePipeline checks the host's layout
// against it, so a binding the host and the kernel disagree on fails at pipeline
// creation instead of giving a wrong image.
#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace huygens::vk {

enum class DescriptorKind {
    StorageBuffer,
    TexelBuffer,  // uniform texel buffer of RGBA32UI texels (GLSL usamplerBuffer)
    Other,        // anything else (images, uniform buffers, ...): no pass uses one
};
const char* describe(DescriptorKind kind);

struct DeclaredBinding {
    std::uint32_t set = 0;
    std::uint32_t binding = 0;
    DescriptorKind kind = DescriptorKind::StorageBuffer;
    std::string name;  // the block or variable name in the GLSL
};

struct ShaderInterface {
    std::vector<DeclaredBinding> bindings;  // sorted by (set, binding)
    std::uint32_t pushConstantBytes = 0;    // 0: no push-constant block
    std::uint32_t localSize[3] = {1, 1, 1};
    bool localSizeIsSpecialized = false;  // local_size_*_id: set by a specialization constant
};

// Throws std::logic_error when the words are not a compute kernel SPIRV-Cross can read.
ShaderInterface reflectShader(const std::string& shader, std::span<const std::uint32_t> spirv);

}  // namespace huygens::vk
