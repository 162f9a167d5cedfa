#include "vk/pipeline.hpp"

#include <algorithm>
#include <chrono>

#include "huygens/error.hpp"
#include "vk/buffer.hpp"
#include "vk/check.hpp"
#include "vk/context.hpp"
#include "vk/spirv_pruning.hpp"

namespace huygens::vk {

namespace {

std::vector<std::span<const EmbeddedShader>>& registeredShaders() {
    static std::vector<std::span<const EmbeddedShader>> tables;
    return tables;
}

}  // namespace

void registerEmbeddedShaders(std::span<const EmbeddedShader> shaders) { registeredShaders().push_back(shaders); }

std::span<const std::uint32_t> embeddedSpirv(const std::string& name) {
    for (const EmbeddedShader& shader : libraryShaders())
        if (name == shader.name) return shader.words;
    for (std::span<const EmbeddedShader> table : registeredShaders())
        for (const EmbeddedShader& shader : table)
            if (name == shader.name) return shader.words;
    throw std::logic_error("no embedded shader named " + name);
}

namespace {

VkDescriptorType descriptorType(DescriptorKind kind) {
    return kind == DescriptorKind::TexelBuffer ? VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER
                                               : VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
}

// The host's layout against the kernel's: the same ids, each of the same kind, and the
// same push-constant size. Every mismatch is a programming error, named in full.
void checkInterface(const std::string& shader, const std::vector<Binding>& host, std::uint32_t pushConstantBytes,
                    const ShaderInterface& kernel) {
    std::string problems;
    auto problem = [&](const std::string& text) { problems += (problems.empty() ? "" : "; ") + text; };
    for (const DeclaredBinding& d : kernel.bindings) {
        const std::string what = "binding " + std::to_string(d.binding) + " (" + d.name + ")";
        if (d.set != 0) {
            problem(what + " is in set " + std::to_string(d.set) + ", the host binds set 0 only");
            continue;
        }
        const auto it = std::find_if(host.begin(), host.end(), [&](const Binding& b) { return b.id == d.binding; });
        if (it == host.end())
            problem(what + " is declared by the kernel but not by the host");
        else if (it->kind != d.kind)
            problem(what + " is " + describe(d.kind) + " in the kernel, " + describe(it->kind) + " on the host");
    }
    for (const Binding& b : host) {
        const bool declared = std::any_of(kernel.bindings.begin(), kernel.bindings.end(),
                                          [&](const DeclaredBinding& d) { return d.set == 0 && d.binding == b.id; });
        if (!declared)
            problem("binding " + std::to_string(b.id) + " is laid out by the host but not declared by the kernel");
    }
    if (kernel.pushConstantBytes != pushConstantBytes)
        problem("push constants are " + std::to_string(kernel.pushConstantBytes) + " bytes in the kernel, " +
                std::to_string(pushConstantBytes) + " on the host");
    if (!problems.empty()) throw std::logic_error(shader + ": host and kernel interfaces differ: " + problems);
}

// Everything that makes two pipelines the same: shader, bindings (ids and kinds), push
// constants, specialization.
std::string pipelineKey(const std::string& shader, const std::vector<Binding>& sortedBindings,
                        std::uint32_t pushConstantBytes, const std::vector<SpecializationConstant>& specialization) {
    std::string key = shader;
    key += "|push ";
    key += std::to_string(pushConstantBytes);
    key += "|bindings";
    for (const Binding& b : sortedBindings) {
        key += ' ';
        key += std::to_string(b.id);
        key += b.kind == DescriptorKind::TexelBuffer ? 't' : 's';
    }
    key += "|specialization";
    for (const SpecializationConstant& c : specialization) {
        key += ' ';
        key += std::to_string(c.id);
        key += '=';
        key += std::to_string(c.value);
    }
    return key;
}

// The module (pruned where the context prunes) and the pipeline, into `made`.
void makePipeline(Context& context, CompiledPipeline& made, std::span<const std::uint32_t> code,
                  const std::vector<SpecializationConstant>& specialization) {
    VkDevice device = context.device();
    // Pruned, the module has its constants frozen in and needs no specialization info.
    const bool pruned = context.pruneShaders() && !specialization.empty();
    std::vector<std::uint32_t> prunedCode;
    if (pruned) {
        prunedCode = cachedPrunedSpirv(code, specialization, prunedSpirvCacheDirectory());
        code = prunedCode;
    }
    VkShaderModuleCreateInfo moduleInfo{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    moduleInfo.codeSize = code.size_bytes();
    moduleInfo.pCode = code.data();
    VkShaderModule module = VK_NULL_HANDLE;
    HUYGENS_VK(vkCreateShaderModule(device, &moduleInfo, nullptr, &module));
    made.module = UniqueShaderModule(device, module);

    std::vector<VkSpecializationMapEntry> entries(specialization.size());
    std::vector<std::uint32_t> values(specialization.size());
    for (std::uint32_t i = 0; i < entries.size(); ++i) {
        entries[i] = {specialization[i].id, static_cast<std::uint32_t>(i * sizeof(std::uint32_t)),
                      sizeof(std::uint32_t)};
        values[i] = specialization[i].value;
    }
    VkSpecializationInfo specInfo{static_cast<std::uint32_t>(entries.size()), entries.data(),
                                  values.size() * sizeof(std::uint32_t), values.data()};
    VkComputePipelineCreateInfo pipelineInfo{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    pipelineInfo.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
    pipelineInfo.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    pipelineInfo.stage.module = made.module;
    pipelineInfo.stage.pName = "main";
    pipelineInfo.stage.pSpecializationInfo = entries.empty() || pruned ? nullptr : &specInfo;
    pipelineInfo.layout = made.layout;
    VkPipeline pipeline = VK_NULL_HANDLE;
    HUYGENS_VK(vkCreateComputePipelines(device, VK_NULL_HANDLE, 1, &pipelineInfo, nullptr, &pipeline));
    made.pipeline = UniquePipeline(device, pipeline);
}

// The layouts now, the module and pipeline on a worker: it notes the creation, with the
// time it took, when it is done.
std::shared_ptr<const CompiledPipeline> compile(Context& context, const std::string& name,
                                                std::span<const std::uint32_t> code,
                                                const std::vector<Binding>& bindings, std::uint32_t pushConstantBytes,
                                                const std::vector<SpecializationConstant>& specialization) {
    auto made = std::make_shared<CompiledPipeline>();
    VkDevice device = context.device();
    const auto bindingCount = static_cast<std::uint32_t>(bindings.size());
    std::vector<VkDescriptorSetLayoutBinding> layoutBindings(bindingCount);
    for (std::uint32_t i = 0; i < bindingCount; ++i)
        layoutBindings[i] = {bindings[i].id, descriptorType(bindings[i].kind), 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr};
    VkDescriptorSetLayoutCreateInfo setInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    setInfo.bindingCount = bindingCount;
    setInfo.pBindings = layoutBindings.data();
    VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
    HUYGENS_VK(vkCreateDescriptorSetLayout(device, &setInfo, nullptr, &setLayout));
    made->setLayout = UniqueDescriptorSetLayout(device, setLayout);

    VkPushConstantRange range{VK_SHADER_STAGE_COMPUTE_BIT, 0, pushConstantBytes};
    VkPipelineLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    layoutInfo.setLayoutCount = 1;
    layoutInfo.pSetLayouts = &setLayout;
    layoutInfo.pushConstantRangeCount = pushConstantBytes ? 1 : 0;
    layoutInfo.pPushConstantRanges = &range;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    HUYGENS_VK(vkCreatePipelineLayout(device, &layoutInfo, nullptr, &layout));
    made->layout = UniquePipelineLayout(device, layout);

    CompiledPipeline* target = made.get();  // outlives the work: ~CompiledPipeline waits for it
    made->made = context.makeInParallel([&context, target, name, code, specialization] {
        const auto start = std::chrono::steady_clock::now();
        makePipeline(context, *target, code, specialization);
        context.notePipelineCreation(
            {name, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count(), false});
    });
    return made;
}

}  // namespace

ComputePipeline::ComputePipeline(Context& context, const PipelineDesc& desc)
    : context_(&context),
      name_(desc.shader),
      layoutBindings_(desc.bindings),
      pushConstantBytes_(desc.pushConstantBytes) {
    const auto start = std::chrono::steady_clock::now();
    std::sort(layoutBindings_.begin(), layoutBindings_.end(),
              [](const Binding& a, const Binding& b) { return a.id < b.id; });
    for (std::size_t i = 1; i < layoutBindings_.size(); ++i)
        if (layoutBindings_[i].id == layoutBindings_[i - 1].id)
            throw std::logic_error(name_ + ": binding " + std::to_string(layoutBindings_[i].id) + " laid out twice");
    const auto code = embeddedSpirv(desc.shader);
    checkInterface(name_, layoutBindings_, pushConstantBytes_, reflectShader(name_, code));

    const auto bindingCount = static_cast<std::uint32_t>(layoutBindings_.size());
    std::uint32_t texelCount = 0;
    for (const Binding& b : layoutBindings_)
        if (b.kind == DescriptorKind::TexelBuffer) ++texelCount;
    const std::string key = pipelineKey(name_, layoutBindings_, pushConstantBytes_, desc.specialization);
    compiled_ = context.findPipeline(key);
    const bool reused = compiled_ != nullptr;
    if (!reused)
        compiled_ = context.keepPipeline(
            key, compile(context, name_, code, layoutBindings_, pushConstantBytes_, desc.specialization));
    else
        context.notePipelineCreation(
            {name_, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count(), true});

    VkDevice device = context.device();
    VkDescriptorSetLayout setLayout = compiled_->setLayout;
    if (bindingCount > 0) {
        std::vector<VkDescriptorPoolSize> sizes;
        if (bindingCount > texelCount) sizes.push_back({VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, bindingCount - texelCount});
        if (texelCount > 0) sizes.push_back({VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, texelCount});
        VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
        poolInfo.maxSets = 1;
        poolInfo.poolSizeCount = static_cast<std::uint32_t>(sizes.size());
        poolInfo.pPoolSizes = sizes.data();
        VkDescriptorPool pool = VK_NULL_HANDLE;
        HUYGENS_VK(vkCreateDescriptorPool(device, &poolInfo, nullptr, &pool));
        pool_ = UniqueDescriptorPool(device, pool);
        VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
        alloc.descriptorPool = pool_;
        alloc.descriptorSetCount = 1;
        alloc.pSetLayouts = &setLayout;
        HUYGENS_VK(vkAllocateDescriptorSets(device, &alloc, &set_));
    }
    const bool complete =
        std::all_of(desc.bindings.begin(), desc.bindings.end(), [](const Binding& b) { return b.buffer != nullptr; });
    if (complete && !desc.bindings.empty()) bind(desc.bindings);
}

void ComputePipeline::bind(std::span<const Binding> bindings) {
    if (bindings.size() != layoutBindings_.size())
        throw std::logic_error(name_ + ": " + std::to_string(bindings.size()) + " buffers bound, " +
                               std::to_string(layoutBindings_.size()) + " expected");
    constexpr VkDeviceSize kTexelBytes = 16;  // VK_FORMAT_R32G32B32A32_UINT
    const VkDeviceSize maxRange = context_->limits().maxStorageBufferRange;
    const VkDeviceSize maxTexels = context_->limits().maxTexelBufferElements;
    const std::size_t count = bindings.size();
    std::vector<VkDescriptorBufferInfo> infos(count);
    std::vector<VkBufferView> viewHandles(count, VK_NULL_HANDLE);
    std::vector<VkWriteDescriptorSet> writes(count);
    std::vector<bool> seen(count, false);
    views_.clear();
    for (std::size_t i = 0; i < count; ++i) {
        const Binding& binding = bindings[i];
        const std::string what = name_ + ": binding " + std::to_string(binding.id);
        const auto slot = std::find_if(layoutBindings_.begin(), layoutBindings_.end(),
                                       [&](const Binding& b) { return b.id == binding.id; });
        if (slot == layoutBindings_.end()) throw std::logic_error(what + " is not in the pipeline's layout");
        const std::size_t index = std::size_t(slot - layoutBindings_.begin());
        if (seen[index]) throw std::logic_error(what + " bound twice");
        seen[index] = true;
        if (binding.kind != slot->kind)
            throw std::logic_error(what + " bound as " + describe(binding.kind) + ", laid out as " +
                                   describe(slot->kind));
        const Buffer* buffer = binding.buffer;
        if (!buffer || !*buffer) throw std::logic_error(what + " has no buffer");
        writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        writes[i].dstSet = set_;
        writes[i].dstBinding = binding.id;
        writes[i].descriptorCount = 1;
        if (binding.kind == DescriptorKind::TexelBuffer) {
            const VkDeviceSize texels = buffer->size() / kTexelBytes;
            if (texels > maxTexels)
                throw DeviceError("buffer '" + buffer->name() + "' has " + std::to_string(texels) +
                                  " texels, more than this device's maxTexelBufferElements (" +
                                  std::to_string(maxTexels) + "): the scene is too large");
            VkBufferViewCreateInfo viewInfo{VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO};
            viewInfo.buffer = buffer->handle();
            viewInfo.format = VK_FORMAT_R32G32B32A32_UINT;
            viewInfo.range = texels * kTexelBytes;
            VkBufferView view = VK_NULL_HANDLE;
            HUYGENS_VK(vkCreateBufferView(context_->device(), &viewInfo, nullptr, &view));
            views_.emplace_back(context_->device(), view);
            viewHandles[i] = view;
            writes[i].descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER;
            writes[i].pTexelBufferView = &viewHandles[i];
            continue;
        }
        if (buffer->size() > maxRange)
            throw std::logic_error(name_ + ": buffer '" + buffer->name() +
                                   "' exceeds maxStorageBufferRange; reach it by device address");
        infos[i] = {buffer->handle(), 0, VK_WHOLE_SIZE};
        writes[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
        writes[i].pBufferInfo = &infos[i];
    }
    vkUpdateDescriptorSets(context_->device(), static_cast<std::uint32_t>(count), writes.data(), 0, nullptr);
}

void ComputePipeline::dispatch(VkCommandBuffer commands, std::uint32_t groupsX, std::uint32_t groupsY,
                               std::uint32_t groupsZ, const void* pushConstants) const {
    const auto& maxCount = context_->limits().maxComputeWorkGroupCount;
    if (groupsX > maxCount[0] || groupsY > maxCount[1] || groupsZ > maxCount[2])
        throw DeviceError(name_ + ": dispatch of " + std::to_string(groupsX) + "x" + std::to_string(groupsY) +
                          " workgroups exceeds the device limit");
    bindForDispatch(commands, pushConstants);
    vkCmdDispatch(commands, groupsX, groupsY, groupsZ);
}

void ComputePipeline::dispatchIndirect(VkCommandBuffer commands, VkBuffer groups, VkDeviceSize offset,
                                       const void* pushConstants) const {
    bindForDispatch(commands, pushConstants);
    vkCmdDispatchIndirect(commands, groups, offset);
}

void ComputePipeline::bindForDispatch(VkCommandBuffer commands, const void* pushConstants) const {
    vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_COMPUTE, compiled_->handle());
    if (set_)
        vkCmdBindDescriptorSets(commands, VK_PIPELINE_BIND_POINT_COMPUTE, compiled_->layout, 0, 1, &set_, 0, nullptr);
    if (pushConstantBytes_) {
        if (!pushConstants) throw std::logic_error(name_ + ": push constants missing");
        vkCmdPushConstants(commands, compiled_->layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, pushConstantBytes_,
                           pushConstants);
    }
}

void computeBarrier(VkCommandBuffer commands) {
    VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    barrier.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT;
    barrier.dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_READ_BIT |
                            VK_ACCESS_HOST_READ_BIT | VK_ACCESS_INDIRECT_COMMAND_READ_BIT;
    vkCmdPipelineBarrier(commands, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                         VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT |
                             VK_PIPELINE_STAGE_HOST_BIT | VK_PIPELINE_STAGE_DRAW_INDIRECT_BIT,
                         0, 1, &barrier, 0, nullptr, 0, nullptr);
}

}  // namespace huygens::vk
