#include "engine_impl.hpp"

#include <cstdlib>
#include <string>

#include "huygens/error.hpp"
#include "vk/check.hpp"
#include "vk/context.hpp"

namespace huygens {

const char* deviceTypeName(DeviceType type) {
    switch (type) {
        case DeviceType::DiscreteGpu:
            return "discrete GPU";
        case DeviceType::IntegratedGpu:
            return "integrated GPU";
        case DeviceType::VirtualGpu:
            return "virtual GPU";
        case DeviceType::Cpu:
            return "CPU";
        default:
            return "other";
    }
}

EngineOptions EngineOptions::fromEnvironment() {
    EngineOptions options;
    if (const char* v = std::getenv("HUYGENS_VALIDATION")) {
        const std::string value = v;
        if (value == "1" || value == "on" || value == "ON" || value == "true")
            options.validation = Validation::On;
        else if (value == "0" || value == "off" || value == "OFF" || value == "false" || value.empty())
            options.validation = Validation::Off;
        else
            throw InputError("HUYGENS_VALIDATION='" + value + "': expected 0/off or 1/on");
    }
    if (const char* d = std::getenv("HUYGENS_DEVICE")) {
        try {
            options.device = std::stoi(d);
        } catch (const std::exception&) {
            throw InputError(std::string("HUYGENS_DEVICE='") + d + "': expected a device index");
        }
    }
    return options;
}

std::vector<DeviceInfo> listDevices() {
    VkInstance instance = vk::createInstance(false);
    std::vector<DeviceInfo> result;
    try {
        std::uint32_t count = 0;
        HUYGENS_VK(vkEnumeratePhysicalDevices(instance, &count, nullptr));
        std::vector<VkPhysicalDevice> devices(count);
        HUYGENS_VK(vkEnumeratePhysicalDevices(instance, &count, devices.data()));
        for (std::uint32_t i = 0; i < count; ++i) result.push_back(vk::describeDevice(devices[i], static_cast<int>(i)));
    } catch (...) {
        vkDestroyInstance(instance, nullptr);
        throw;
    }
    vkDestroyInstance(instance, nullptr);
    return result;
}

Engine::Engine(const EngineOptions& options) : impl_(std::make_unique<Impl>(options)) {}
Engine::~Engine() = default;
const DeviceInfo& Engine::device() const { return impl_->context.info(); }
std::vector<std::string> Engine::validationMessages() const { return impl_->context.validationMessages(); }

}  // namespace huygens
