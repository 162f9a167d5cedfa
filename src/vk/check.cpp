#include "vk/check.hpp"

#include <string>

#include "huygens/error.hpp"

namespace huygens::vk {

const char* resultName(VkResult result) {
    switch (result) {
#define HUYGENS_RESULT_CASE(r) \
    case r:                    \
        return #r;
        HUYGENS_RESULT_CASE(VK_SUCCESS)
        HUYGENS_RESULT_CASE(VK_NOT_READY)
        HUYGENS_RESULT_CASE(VK_TIMEOUT)
        HUYGENS_RESULT_CASE(VK_INCOMPLETE)
        HUYGENS_RESULT_CASE(VK_ERROR_OUT_OF_HOST_MEMORY)
        HUYGENS_RESULT_CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
        HUYGENS_RESULT_CASE(VK_ERROR_INITIALIZATION_FAILED)
        HUYGENS_RESULT_CASE(VK_ERROR_DEVICE_LOST)
        HUYGENS_RESULT_CASE(VK_ERROR_MEMORY_MAP_FAILED)
        HUYGENS_RESULT_CASE(VK_ERROR_LAYER_NOT_PRESENT)
        HUYGENS_RESULT_CASE(VK_ERROR_EXTENSION_NOT_PRESENT)
        HUYGENS_RESULT_CASE(VK_ERROR_FEATURE_NOT_PRESENT)
        HUYGENS_RESULT_CASE(VK_ERROR_INCOMPATIBLE_DRIVER)
        HUYGENS_RESULT_CASE(VK_ERROR_TOO_MANY_OBJECTS)
        HUYGENS_RESULT_CASE(VK_ERROR_FORMAT_NOT_SUPPORTED)
        HUYGENS_RESULT_CASE(VK_ERROR_FRAGMENTED_POOL)
        HUYGENS_RESULT_CASE(VK_ERROR_OUT_OF_POOL_MEMORY)
        HUYGENS_RESULT_CASE(VK_ERROR_INVALID_SHADER_NV)
#undef HUYGENS_RESULT_CASE
        default:
            return "VK_ERROR_UNKNOWN";
    }
}

void check(VkResult result, const char* call) {
    if (result == VK_SUCCESS) return;
    std::string what = call;
    // Keep only the function name: the arguments are noise in a one-line error.
    if (auto paren = what.find('('); paren != std::string::npos) what.resize(paren);
    std::string message = what + " failed: " + resultName(result);
    if (result == VK_ERROR_OUT_OF_DEVICE_MEMORY || result == VK_ERROR_OUT_OF_HOST_MEMORY)
        message += " (not enough memory for this resolution or scene)";
    throw DeviceError(message);
}

}  // namespace huygens::vk
