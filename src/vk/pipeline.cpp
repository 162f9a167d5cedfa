#include "vk/pipeline.hpp"

#include <algorithm>

#include "huygens/error.hpp"
#include "vk/buffer.hpp"
#include "vk/check.hpp"
#include "vk/context.hpp"

namespace huygens::vk {

ComputePipeline::ComputePipeline(Context& context, const PipelineDesc& desc)
    : context_(&context), name_(desc.shader), bindings_(desc.bindings), isTexel_(desc.bindings, false),
      pushConstantBytes_(desc.pushConstantBytes) {
    for (std::uint32_t b : desc.texelBuffers) {
        if (b >= bindings_) throw std::logic_error(name_ + ": texel buffer binding out of range");
        isTexel_[b] = true;
    }
    const auto texelCount = static_cast<std::uint32_t>(desc.texelBuffers.size());
    VkDevice device = context.device();
    const auto code = embeddedSpirv(desc.shader);
    VkShaderModuleCreateInfo moduleInfo{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    moduleInfo.codeSize = code.size_bytes();
    moduleInfo.pCode = code.data();
    VkShaderModule module = VK_NULL_HANDLE;
    HUYGENS_VK(vkCreateShaderModule(device, &moduleInfo, nullptr, &module));
    module_ = UniqueShaderModule(device, module);

    std::vector<VkDescriptorSetLayoutBinding> layoutBindings(bindings_);
    for (std::uint32_t i = 0; i < bindings_; ++i)
        layoutBindings[i] = {i, isTexel_[i] ? VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER : VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                             1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr};
    VkDescriptorSetLayoutCreateInfo setInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    setInfo.bindingCount = bindings_;
    setInfo.pBindings = layoutBindings.data();
    VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
    HUYGENS_VK(vkCreateDescriptorSetLayout(device, &setInfo, nullptr, &setLayout));
    setLayout_ = UniqueDescriptorSetLayout(device, setLayout);

    VkPushConstantRange range{VK_SHADER_STAGE_COMPUTE_BIT, 0, pushConstantBytes_};
    VkPipelineLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    layoutInfo.setLayoutCount = 1;
    layoutInfo.pSetLayouts = &setLayout;
    layoutInfo.pushConstantRangeCount = pushConstantBytes_ ? 1 : 0;
    layoutInfo.pPushConstantRanges = &range;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    HUYGENS_VK(vkCreatePipelineLayout(device, &layoutInfo, nullptr, &layout));
    layout_ = UniquePipelineLayout(device, layout);

    std::vector<VkSpecializationMapEntry> entries(desc.specialization.size());
    std::vector<std::uint32_t> values(desc.specialization.size());
    for (std::uint32_t i = 0; i < entries.size(); ++i) {
        entries[i] = {desc.specialization[i].id, static_cast<std::uint32_t>(i * sizeof(std::uint32_t)),
                      sizeof(std::uint32_t)};
        values[i] = desc.specialization[i].value;
    }
    VkSpecializationInfo specInfo{static_cast<std::uint32_t>(entries.size()), entries.data(),
                                  values.size() * sizeof(std::uint32_t), values.data()};
    VkComputePipelineCreateInfo pipelineInfo{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    pipelineInfo.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
    pipelineInfo.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    pipelineInfo.stage.module = module_;
    pipelineInfo.stage.pName = "main";
    pipelineInfo.stage.pSpecializationInfo = entries.empty() ? nullptr : &specInfo;
    pipelineInfo.layout = layout_;
    VkPipeline pipeline = VK_NULL_HANDLE;
    HUYGENS_VK(vkCreateComputePipelines(device, VK_NULL_HANDLE, 1, &pipelineInfo, nullptr, &pipeline));
    pipeline_ = UniquePipeline(device, pipeline);

    if (bindings_ > 0) {
        std::vector<VkDescriptorPoolSize> sizes;
        if (bindings_ > texelCount) sizes.push_back({VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, bindings_ - texelCount});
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
}

void ComputePipeline::bind(std::span<const Buffer* const> buffers) {
    if (buffers.size() != bindings_)
        throw std::logic_error(name_ + ": " + std::to_string(buffers.size()) + " buffers bound, " +
                               std::to_string(bindings_) + " expected");
    constexpr VkDeviceSize kTexelBytes = 16;  // VK_FORMAT_R32G32B32A32_UINT
    const VkDeviceSize maxRange = context_->limits().maxStorageBufferRange;
    const VkDeviceSize maxTexels = context_->limits().maxTexelBufferElements;
    std::vector<VkDescriptorBufferInfo> infos(bindings_);
    std::vector<VkBufferView> viewHandles(bindings_, VK_NULL_HANDLE);
    std::vector<VkWriteDescriptorSet> writes(bindings_);
    views_.clear();
    for (std::uint32_t i = 0; i < bindings_; ++i) {
        const Buffer* buffer = buffers[i];
        if (!buffer || !*buffer) throw std::logic_error(name_ + ": binding " + std::to_string(i) + " has no buffer");
        writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        writes[i].dstSet = set_;
        writes[i].dstBinding = i;
        writes[i].descriptorCount = 1;
        if (isTexel_[i]) {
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
    vkUpdateDescriptorSets(context_->device(), bindings_, writes.data(), 0, nullptr);
}

void ComputePipeline::dispatch(VkCommandBuffer commands, std::uint32_t groupsX, std::uint32_t groupsY,
                               std::uint32_t groupsZ, const void* pushConstants) const {
    const auto& maxCount = context_->limits().maxComputeWorkGroupCount;
    if (groupsX > maxCount[0] || groupsY > maxCount[1] || groupsZ > maxCount[2])
        throw DeviceError(name_ + ": dispatch of " + std::to_string(groupsX) + "x" + std::to_string(groupsY) +
                          " workgroups exceeds the device limit");
    vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_);
    if (set_) vkCmdBindDescriptorSets(commands, VK_PIPELINE_BIND_POINT_COMPUTE, layout_, 0, 1, &set_, 0, nullptr);
    if (pushConstantBytes_) {
        if (!pushConstants) throw std::logic_error(name_ + ": push constants missing");
        vkCmdPushConstants(commands, layout_, VK_SHADER_STAGE_COMPUTE_BIT, 0, pushConstantBytes_, pushConstants);
    }
    vkCmdDispatch(commands, groupsX, groupsY, groupsZ);
}

void computeBarrier(VkCommandBuffer commands) {
    VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    barrier.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT;
    barrier.dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT |
                            VK_ACCESS_TRANSFER_READ_BIT | VK_ACCESS_HOST_READ_BIT;
    vkCmdPipelineBarrier(commands, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                         VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT |
                             VK_PIPELINE_STAGE_HOST_BIT,
                         0, 1, &barrier, 0, nullptr, 0, nullptr);
}

}  // namespace huygens::vk
