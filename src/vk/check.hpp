// VkResult checking: every failing call becomes a DeviceError naming the call.
#pragma once
#include <vulkan/vulkan.h>

#include <string>

namespace huygens::vk {

const char* resultName(VkResult result);

// Throws DeviceError("<call>: <VK_RESULT_NAME>") unless result is VK_SUCCESS.
void check(VkResult result, const char* call);

}  // namespace huygens::vk

// HUYGENS_VK(vkCreateBuffer(...)) checks the result and reports the call's name.
#define HUYGENS_VK(expr) ::huygens::vk::check((expr), #expr)
