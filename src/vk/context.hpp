// Instance, physical device choice, logical device, the compute queue and validation.
#pragma once
#include <vulkan/vulkan.h>

#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "huygens/engine.hpp"
#include "vk/handle.hpp"

namespace huygens::vk {

class Context {
public:
    explicit Context(const EngineOptions& options);
    ~Context();
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;

    VkInstance instance() const { return instance_; }
    VkPhysicalDevice physicalDevice() const { return physical_; }
    VkDevice device() const { return device_; }
    VkQueue queue() const { return queue_; }
    std::uint32_t queueFamily() const { return queueFamily_; }
    VkCommandPool commandPool() const { return commandPool_; }
    const VkPhysicalDeviceProperties& properties() const { return properties_; }
    const VkPhysicalDeviceLimits& limits() const { return properties_.limits; }
    const DeviceInfo& info() const { return info_; }
    bool timestampsSupported() const { return timestampValidBits_ > 0; }
    bool isCpuDevice() const { return info_.type == DeviceType::Cpu; }

    // A memory type with all of `required` (and, if possible, `preferred`) flags.
    std::uint32_t findMemoryType(std::uint32_t typeBits, VkMemoryPropertyFlags required,
                                 VkMemoryPropertyFlags preferred = 0) const;
    VkMemoryPropertyFlags memoryTypeFlags(std::uint32_t type) const;

    std::vector<std::string> validationMessages() const;
    void recordValidationMessage(std::string message);
    bool printValidationMessages() const { return printValidation_; }

private:
    void release();  // destroys what exists; safe on a half-built context

    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    VkPhysicalDevice physical_ = VK_NULL_HANDLE;
    VkDevice device_ = VK_NULL_HANDLE;
    VkQueue queue_ = VK_NULL_HANDLE;
    std::uint32_t queueFamily_ = 0;
    std::uint32_t timestampValidBits_ = 0;
    VkCommandPool commandPool_ = VK_NULL_HANDLE;
    VkPhysicalDeviceProperties properties_{};
    VkPhysicalDeviceMemoryProperties memory_{};
    DeviceInfo info_;
    bool printValidation_ = true;
    mutable std::mutex messagesMutex_;
    std::vector<std::string> messages_;
};

// Instance creation shared by Context and listDevices().
VkInstance createInstance(bool validation);
// What we need from a device, checked the same way for listing and for choosing:
// "" when usable, else the first missing feature named.
std::string missingRequirement(VkPhysicalDevice device);
DeviceInfo describeDevice(VkPhysicalDevice device, int index);

}  // namespace huygens::vk
