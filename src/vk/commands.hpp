// Record-then-submit: a frame's passes are recorded into one command buffer, which is
// submitted once and waited on with a fence.
#pragma once
#include <vulkan/vulkan.h>

#include "vk/handle.hpp"

namespace huygens::vk {

class Context;

class CommandSequence {
public:
    explicit CommandSequence(Context& context);
    ~CommandSequence();
    CommandSequence(const CommandSequence&) = delete;
    CommandSequence& operator=(const CommandSequence&) = delete;

    VkCommandBuffer begin();  // resets and begins recording
    void submitAndWait();     // ends, submits, waits
    VkCommandBuffer commands() const { return commands_; }

private:
    Context& context_;
    VkCommandBuffer commands_ = VK_NULL_HANDLE;
    UniqueFence fence_;
};

}  // namespace huygens::vk
