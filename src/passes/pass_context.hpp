// What every pass records against: the device, the frame's command buffer and timer.
#pragma once
#include <vulkan/vulkan.h>

#include "vk/pipeline.hpp"
#include "vk/timer.hpp"

namespace huygens::passes {

struct RecordContext {
    VkCommandBuffer commands = VK_NULL_HANDLE;
    vk::PassTimer* timer = nullptr;
};

// Times a dispatch under the pass's name when a timer is given.
template <typename Record>
void timed(const RecordContext& rc, const char* pass, Record&& record) {
    if (rc.timer) rc.timer->begin(rc.commands, pass);
    record();
    if (rc.timer) rc.timer->end(rc.commands);
}

}  // namespace huygens::passes
