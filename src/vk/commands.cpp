#include "vk/commands.hpp"

#include "vk/check.hpp"
#include "vk/context.hpp"

namespace huygens::vk {

CommandSequence::CommandSequence(Context& context) : context_(context) {
    VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    alloc.commandPool = context.commandPool();
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = 1;
    HUYGENS_VK(vkAllocateCommandBuffers(context.device(), &alloc, &commands_));
    VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VkFence fence = VK_NULL_HANDLE;
    HUYGENS_VK(vkCreateFence(context.device(), &fenceInfo, nullptr, &fence));
    fence_ = UniqueFence(context.device(), fence);
}

CommandSequence::~CommandSequence() { vkFreeCommandBuffers(context_.device(), context_.commandPool(), 1, &commands_); }

VkCommandBuffer CommandSequence::begin() {
    HUYGENS_VK(vkResetCommandBuffer(commands_, 0));
    VkCommandBufferBeginInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    info.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    HUYGENS_VK(vkBeginCommandBuffer(commands_, &info));
    return commands_;
}

void CommandSequence::submitAndWait() {
    HUYGENS_VK(vkEndCommandBuffer(commands_));
    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &commands_;
    VkFence fence = fence_;
    HUYGENS_VK(vkResetFences(context_.device(), 1, &fence));
    HUYGENS_VK(vkQueueSubmit(context_.queue(), 1, &submit, fence));
    HUYGENS_VK(vkWaitForFences(context_.device(), 1, &fence, VK_TRUE, UINT64_MAX));
}

}  // namespace huygens::vk
