#include "vk/shader_interface.hpp"

#include <spirv_cross/spirv_cross_c.h>

#include <algorithm>
#include <memory>
#include <stdexcept>

namespace huygens::vk {

const char* describe(DescriptorKind kind) {
    switch (kind) {
        case DescriptorKind::StorageBuffer:
            return "a storage buffer";
        case DescriptorKind::TexelBuffer:
            return "a uniform texel buffer";
        case DescriptorKind::Other:
            return "another descriptor type";
    }
    return "?";
}

namespace {

struct ContextDeleter {
    void operator()(spvc_context_s* context) const { spvc_context_destroy(context); }
};

void check(spvc_result result, spvc_context context, const std::string& shader, const char* step) {
    if (result == SPVC_SUCCESS) return;
    throw std::logic_error(shader + ": SPIR-V reflection failed at " + step + ": " +
                           spvc_context_get_last_error_string(context));
}

DeclaredBinding declared(spvc_compiler compiler, const spvc_reflected_resource& resource, DescriptorKind kind) {
    DeclaredBinding b;
    b.set = spvc_compiler_get_decoration(compiler, resource.id, SpvDecorationDescriptorSet);
    b.binding = spvc_compiler_get_decoration(compiler, resource.id, SpvDecorationBinding);
    b.kind = kind;
    b.name = resource.name ? resource.name : "";
    return b;
}

}  // namespace

ShaderInterface reflectShader(const std::string& shader, std::span<const std::uint32_t> spirv) {
    spvc_context raw = nullptr;
    if (spvc_context_create(&raw) != SPVC_SUCCESS) throw std::logic_error(shader + ": no SPIRV-Cross context");
    const std::unique_ptr<spvc_context_s, ContextDeleter> owner(raw);
    spvc_parsed_ir ir = nullptr;
    check(spvc_context_parse_spirv(raw, spirv.data(), spirv.size(), &ir), raw, shader, "parsing");
    spvc_compiler compiler = nullptr;
    check(spvc_context_create_compiler(raw, SPVC_BACKEND_NONE, ir, SPVC_CAPTURE_MODE_TAKE_OWNERSHIP, &compiler), raw,
          shader, "compiler creation");
    spvc_resources resources = nullptr;
    check(spvc_compiler_create_shader_resources(compiler, &resources), raw, shader, "resource listing");

    ShaderInterface result;
    auto forEach = [&](spvc_resource_type type, auto&& visit) {
        const spvc_reflected_resource* list = nullptr;
        std::size_t count = 0;
        check(spvc_resources_get_resource_list_for_type(resources, type, &list, &count), raw, shader, "resources");
        for (std::size_t i = 0; i < count; ++i) visit(list[i]);
    };
    forEach(SPVC_RESOURCE_TYPE_STORAGE_BUFFER, [&](const spvc_reflected_resource& r) {
        result.bindings.push_back(declared(compiler, r, DescriptorKind::StorageBuffer));
    });
    forEach(SPVC_RESOURCE_TYPE_SAMPLED_IMAGE, [&](const spvc_reflected_resource& r) {
        const spvc_type type = spvc_compiler_get_type_handle(compiler, r.type_id);
        const bool texel = spvc_type_get_image_dimension(type) == SpvDimBuffer;
        result.bindings.push_back(declared(compiler, r, texel ? DescriptorKind::TexelBuffer : DescriptorKind::Other));
    });
    for (spvc_resource_type other :
         {SPVC_RESOURCE_TYPE_UNIFORM_BUFFER, SPVC_RESOURCE_TYPE_STORAGE_IMAGE, SPVC_RESOURCE_TYPE_SEPARATE_IMAGE,
          SPVC_RESOURCE_TYPE_SEPARATE_SAMPLERS, SPVC_RESOURCE_TYPE_ACCELERATION_STRUCTURE})
        forEach(other, [&](const spvc_reflected_resource& r) {
            result.bindings.push_back(declared(compiler, r, DescriptorKind::Other));
        });
    std::sort(result.bindings.begin(), result.bindings.end(), [](const DeclaredBinding& a, const DeclaredBinding& b) {
        return a.set != b.set ? a.set < b.set : a.binding < b.binding;
    });

    forEach(SPVC_RESOURCE_TYPE_PUSH_CONSTANT, [&](const spvc_reflected_resource& r) {
        std::size_t bytes = 0;
        check(spvc_compiler_get_declared_struct_size(compiler, spvc_compiler_get_type_handle(compiler, r.base_type_id),
                                                     &bytes),
              raw, shader, "push-constant size");
        result.pushConstantBytes = static_cast<std::uint32_t>(bytes);
    });

    spvc_specialization_constant x{}, y{}, z{};
    spvc_compiler_get_work_group_size_specialization_constants(compiler, &x, &y, &z);
    result.localSizeIsSpecialized = x.id != 0 || y.id != 0 || z.id != 0;
    for (unsigned i = 0; i < 3; ++i)
        result.localSize[i] =
            spvc_compiler_get_execution_mode_argument_by_index(compiler, SpvExecutionModeLocalSize, i);
    return result;
}

}  // namespace huygens::vk
