#include "vk/context.hpp"

#include "vk/pipeline.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <thread>

#include "huygens/error.hpp"
#include "vk/check.hpp"
#include "vk/pipeline.hpp"

namespace huygens::vk {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

bool layerAvailable(const char* name) {
    std::uint32_t count = 0;
    HUYGENS_VK(vkEnumerateInstanceLayerProperties(&count, nullptr));
    std::vector<VkLayerProperties> layers(count);
    HUYGENS_VK(vkEnumerateInstanceLayerProperties(&count, layers.data()));
    return std::any_of(layers.begin(), layers.end(),
                       [&](const VkLayerProperties& l) { return std::strcmp(l.layerName, name) == 0; });
}

VKAPI_ATTR VkBool32 VKAPI_CALL onValidationMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                   VkDebugUtilsMessageTypeFlagsEXT,
                                                   const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
    // Info and verbose messages are chatter (loader notes), not findings.
    if (severity < VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) return VK_FALSE;
    auto* context = static_cast<Context*>(user);
    context->recordValidationMessage(data && data->pMessage ? data->pMessage : "(no message)");
    return VK_FALSE;
}

int typeRank(VkPhysicalDeviceType type) {
    switch (type) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
            return 0;
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
            return 1;
        case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
            return 2;
        case VK_PHYSICAL_DEVICE_TYPE_CPU:
            return 3;
        default:
            return 4;
    }
}

DeviceType toDeviceType(VkPhysicalDeviceType type) {
    switch (type) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
            return DeviceType::DiscreteGpu;
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
            return DeviceType::IntegratedGpu;
        case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
            return DeviceType::VirtualGpu;
        case VK_PHYSICAL_DEVICE_TYPE_CPU:
            return DeviceType::Cpu;
        default:
            return DeviceType::Other;
    }
}

std::optional<std::uint32_t> computeQueueFamily(VkPhysicalDevice device) {
    std::uint32_t count = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(device, &count, nullptr);
    std::vector<VkQueueFamilyProperties> families(count);
    vkGetPhysicalDeviceQueueFamilyProperties(device, &count, families.data());
    std::optional<std::uint32_t> any;
    for (std::uint32_t i = 0; i < count; ++i) {
        if (!(families[i].queueFlags & VK_QUEUE_COMPUTE_BIT)) continue;
        // A compute-only family is the async compute queue on GPUs: prefer it.
        if (!(families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT)) return i;
        if (!any) any = i;
    }
    return any;
}

std::vector<VkPhysicalDevice> enumerate(VkInstance instance) {
    std::uint32_t count = 0;
    HUYGENS_VK(vkEnumeratePhysicalDevices(instance, &count, nullptr));
    std::vector<VkPhysicalDevice> devices(count);
    HUYGENS_VK(vkEnumeratePhysicalDevices(instance, &count, devices.data()));
    return devices;
}

std::string versionText(std::uint32_t v) {
    return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v)) + "." +
           std::to_string(VK_API_VERSION_PATCH(v));
}

}  // namespace

VkInstance createInstance(bool validation) {
    if (validation && !layerAvailable(kValidationLayer))
        throw DeviceError(std::string("validation requested but ") + kValidationLayer +
                          " is not installed (apt-get install vulkan-validationlayers)");
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "huygens";
    app.pEngineName = "huygens";
    app.apiVersion = VK_API_VERSION_1_2;
    std::vector<const char*> layers, extensions;
    if (validation) {
        layers.push_back(kValidationLayer);
        extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    }
    VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    info.pApplicationInfo = &app;
    info.enabledLayerCount = static_cast<std::uint32_t>(layers.size());
    info.ppEnabledLayerNames = layers.data();
    info.enabledExtensionCount = static_cast<std::uint32_t>(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    VkInstance instance = VK_NULL_HANDLE;
    VkResult result = vkCreateInstance(&info, nullptr, &instance);
    if (result == VK_ERROR_INCOMPATIBLE_DRIVER)
        throw DeviceError("no Vulkan driver found (for the CPU device install mesa-vulkan-drivers)");
    HUYGENS_VK(result);
    return instance;
}

std::string missingRequirement(VkPhysicalDevice device) {
    VkPhysicalDeviceProperties props;
    vkGetPhysicalDeviceProperties(device, &props);
    if (props.apiVersion < VK_API_VERSION_1_2) return "Vulkan 1.2 (device has " + versionText(props.apiVersion) + ")";
    if (!computeQueueFamily(device)) return "a compute queue";
    VkPhysicalDeviceVulkan12Features v12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
    VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &v12};
    vkGetPhysicalDeviceFeatures2(device, &features);
    if (!v12.bufferDeviceAddress) return "the bufferDeviceAddress feature";
    if (!v12.scalarBlockLayout) return "the scalarBlockLayout feature";
    if (!features.features.shaderInt64) return "the shaderInt64 feature";
    return "";
}

DeviceInfo describeDevice(VkPhysicalDevice device, int index) {
    VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
    VkPhysicalDeviceProperties2 props{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &driver};
    vkGetPhysicalDeviceProperties2(device, &props);
    VkPhysicalDeviceMemoryProperties memory;
    vkGetPhysicalDeviceMemoryProperties(device, &memory);
    DeviceInfo info;
    info.index = index;
    info.name = props.properties.deviceName;
    info.type = toDeviceType(props.properties.deviceType);
    info.apiVersion = versionText(props.properties.apiVersion);
    info.driver = std::string(driver.driverName) + " " + driver.driverInfo;
    info.maxStorageBufferRange = props.properties.limits.maxStorageBufferRange;
    for (std::uint32_t h = 0; h < memory.memoryHeapCount; ++h)
        if (memory.memoryHeaps[h].flags & VK_MEMORY_HEAP_DEVICE_LOCAL_BIT)
            info.deviceMemoryBytes = std::max<std::uint64_t>(info.deviceMemoryBytes, memory.memoryHeaps[h].size);
    info.unsupported = missingRequirement(device);
    return info;
}

Context::Context(const EngineOptions& options)
    : printValidation_(options.printValidationMessages),
      pruneShaders_(options.pruneShaders),
      pipelineWorkers_(std::clamp<std::ptrdiff_t>(std::thread::hardware_concurrency(), 1, 256)) {
    const bool validation = options.validation == Validation::On;
    instance_ = createInstance(validation);
    try {
        if (validation) {
            VkDebugUtilsMessengerCreateInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
            info.messageSeverity =
                VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
            info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                               VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                               VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
            info.pfnUserCallback = onValidationMessage;
            info.pUserData = this;
            auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
                vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
            if (!create) throw DeviceError("VK_EXT_debug_utils is not available for validation messages");
            HUYGENS_VK(create(instance_, &info, nullptr, &messenger_));
        }

        const auto devices = enumerate(instance_);
        if (devices.empty())
            throw DeviceError("no Vulkan device found (for the CPU device install mesa-vulkan-drivers)");
        int chosen = options.device;
        if (chosen >= static_cast<int>(devices.size()))
            throw OptionError("EngineOptions", "device",
                              std::to_string(chosen) + ": only " + std::to_string(devices.size()) +
                                  " Vulkan device(s); see `huygens devices`");
        if (chosen < 0) {
            int bestRank = 1000;
            for (int i = 0; i < static_cast<int>(devices.size()); ++i) {
                VkPhysicalDeviceProperties props;
                vkGetPhysicalDeviceProperties(devices[i], &props);
                const int rank = typeRank(props.deviceType);
                if (missingRequirement(devices[i]).empty() && rank < bestRank) bestRank = rank, chosen = i;
            }
            if (chosen < 0)
                throw DeviceError("no usable Vulkan device: " + describeDevice(devices[0], 0).name + " lacks " +
                                  missingRequirement(devices[0]));
        }
        physical_ = devices[chosen];
        info_ = describeDevice(physical_, chosen);
        if (!info_.unsupported.empty())
            throw DeviceError("device " + std::to_string(chosen) + " (" + info_.name + ") lacks " + info_.unsupported);
        vkGetPhysicalDeviceProperties(physical_, &properties_);
        vkGetPhysicalDeviceMemoryProperties(physical_, &memory_);
        {
            VkPhysicalDeviceMaintenance3Properties maintenance3{
                VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_3_PROPERTIES};
            VkPhysicalDeviceProperties2 properties2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &maintenance3};
            vkGetPhysicalDeviceProperties2(physical_, &properties2);
            maxAllocation_ = maintenance3.maxMemoryAllocationSize;
            std::uint32_t count = 0;
            HUYGENS_VK(vkEnumerateDeviceExtensionProperties(physical_, nullptr, &count, nullptr));
            std::vector<VkExtensionProperties> available(count);
            HUYGENS_VK(vkEnumerateDeviceExtensionProperties(physical_, nullptr, &count, available.data()));
            for (const VkExtensionProperties& e : available)
                if (std::strcmp(e.extensionName, VK_EXT_MEMORY_BUDGET_EXTENSION_NAME) == 0) memoryBudget_ = true;
        }

        queueFamily_ = *computeQueueFamily(physical_);
        {
            std::uint32_t count = 0;
            vkGetPhysicalDeviceQueueFamilyProperties(physical_, &count, nullptr);
            std::vector<VkQueueFamilyProperties> families(count);
            vkGetPhysicalDeviceQueueFamilyProperties(physical_, &count, families.data());
            timestampValidBits_ = families[queueFamily_].timestampValidBits;
        }
        const float priority = 1.0f;
        VkDeviceQueueCreateInfo queueInfo{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
        queueInfo.queueFamilyIndex = queueFamily_;
        queueInfo.queueCount = 1;
        queueInfo.pQueuePriorities = &priority;

        VkPhysicalDeviceVulkan12Features v12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
        v12.bufferDeviceAddress = VK_TRUE;
        v12.scalarBlockLayout = VK_TRUE;
        v12.hostQueryReset = VK_FALSE;
        VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &v12};
        features.features.shaderInt64 = VK_TRUE;
        VkDeviceCreateInfo deviceInfo{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &features};
        deviceInfo.queueCreateInfoCount = 1;
        deviceInfo.pQueueCreateInfos = &queueInfo;
        const char* budgetExtension = VK_EXT_MEMORY_BUDGET_EXTENSION_NAME;
        if (memoryBudget_) {
            deviceInfo.enabledExtensionCount = 1;
            deviceInfo.ppEnabledExtensionNames = &budgetExtension;
        }
        HUYGENS_VK(vkCreateDevice(physical_, &deviceInfo, nullptr, &device_));
        vkGetDeviceQueue(device_, queueFamily_, 0, &queue_);

        VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
        poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
        poolInfo.queueFamilyIndex = queueFamily_;
        HUYGENS_VK(vkCreateCommandPool(device_, &poolInfo, nullptr, &commandPool_));
    } catch (...) {
        release();
        throw;
    }
}

Context::~Context() { release(); }

void Context::release() {
    try {
        finishPipelines();
    } catch (...) {  // a pipeline that failed is nobody's any more
    }
    if (device_) {
        vkDeviceWaitIdle(device_);
        if (commandPool_) vkDestroyCommandPool(device_, commandPool_, nullptr);
        kept_.clear();  // the pipelines no Renderer holds any more
        vkDestroyDevice(device_, nullptr);
        device_ = VK_NULL_HANDLE;
        commandPool_ = VK_NULL_HANDLE;
    }
    if (messenger_) {
        auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
        if (destroy) destroy(instance_, messenger_, nullptr);
        messenger_ = VK_NULL_HANDLE;
    }
    if (instance_) vkDestroyInstance(instance_, nullptr);
    instance_ = VK_NULL_HANDLE;
}

std::uint32_t Context::findMemoryType(std::uint32_t typeBits, VkMemoryPropertyFlags required,
                                      VkMemoryPropertyFlags preferred) const {
    std::optional<std::uint32_t> fallback;
    for (std::uint32_t i = 0; i < memory_.memoryTypeCount; ++i) {
        if (!(typeBits & (1u << i))) continue;
        const auto flags = memory_.memoryTypes[i].propertyFlags;
        if ((flags & required) != required) continue;
        if ((flags & preferred) == preferred) return i;
        if (!fallback) fallback = i;
    }
    if (!fallback) throw DeviceError("no Vulkan memory type with the required properties");
    return *fallback;
}

VkMemoryPropertyFlags Context::memoryTypeFlags(std::uint32_t type) const {
    return memory_.memoryTypes[type].propertyFlags;
}

namespace {
// The host's available memory (MemAvailable: free memory and what the kernel can reclaim).
VkDeviceSize hostAvailableBytes() {
    std::FILE* meminfo = std::fopen("/proc/meminfo", "r");
    unsigned long long kib = 0;
    if (meminfo) {
        char line[256];
        while (std::fgets(line, sizeof line, meminfo))
            if (std::sscanf(line, "MemAvailable: %llu kB", &kib) == 1) break;
        std::fclose(meminfo);
    }
    if (kib > 0) return VkDeviceSize(kib) * 1024;
    const long pages = sysconf(_SC_AVPHYS_PAGES), pageSize = sysconf(_SC_PAGESIZE);
    return pages > 0 && pageSize > 0 ? VkDeviceSize(pages) * VkDeviceSize(pageSize) : 0;
}
}  // namespace

void Context::checkAllocationFits(std::uint32_t type, VkDeviceSize bytes, const std::string& what) const {
    auto mib = [](VkDeviceSize b) { return std::to_string((b + (1u << 20) - 1) >> 20) + " MiB"; };
    if (maxAllocation_ > 0 && bytes > maxAllocation_)
        throw DeviceError(what + " needs " + mib(bytes) + " in one allocation; " + info_.name + " allocates at most " +
                          mib(maxAllocation_) + " at once: lower the resolution or the scene's size");
    const std::uint32_t heap = memory_.memoryTypes[type].heapIndex;
    const VkDeviceSize size = memory_.memoryHeaps[heap].size;
    VkDeviceSize left = size > held_[heap] ? size - held_[heap] : 0;
    const char* source = "the heap's size less what this render holds";
    if (isCpuDevice()) {  // lavapipe: its heap is the host's memory, and its size a nominal figure
        left = hostAvailableBytes();
        source = "a CPU device: the host's available memory";
    } else if (memoryBudget_) {
        VkPhysicalDeviceMemoryBudgetPropertiesEXT budget{
            VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MEMORY_BUDGET_PROPERTIES_EXT};
        VkPhysicalDeviceMemoryProperties2 properties{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MEMORY_PROPERTIES_2, &budget};
        vkGetPhysicalDeviceMemoryProperties2(physical_, &properties);
        left = budget.heapBudget[heap] > budget.heapUsage[heap] ? budget.heapBudget[heap] - budget.heapUsage[heap] : 0;
        source = "VK_EXT_memory_budget";
    }
    if (bytes > left)
        throw DeviceError(what + " needs " + mib(bytes) + "; " + info_.name + " has " + mib(left) + " left (" + source +
                          ", heap " + mib(size) + "): lower the resolution or the scene's size");
}

void Context::holdDeviceBytes(std::uint32_t type, VkDeviceSize bytes) {
    held_[memory_.memoryTypes[type].heapIndex] += bytes;
}
void Context::releaseDeviceBytes(std::uint32_t type, VkDeviceSize bytes) {
    held_[memory_.memoryTypes[type].heapIndex] -= bytes;
}

void Context::notePipelineCreation(PipelineCreation creation) {
    std::lock_guard lock(pipelinesMutex_);
    pipelines_.push_back(std::move(creation));
}

std::size_t Context::pipelineCreationCount() const {
    std::lock_guard lock(pipelinesMutex_);
    return pipelines_.size();
}

std::vector<Context::PipelineCreation> Context::pipelineCreationsSince(std::size_t first) const {
    std::lock_guard lock(pipelinesMutex_);
    return {pipelines_.begin() + std::ptrdiff_t(std::min(first, pipelines_.size())), pipelines_.end()};
}

std::shared_future<void> Context::makeInParallel(std::function<void()> work) {
    std::uint64_t ticket;
    {
        std::lock_guard lock(workMutex_);
        ticket = nextTicket_++;
    }
    std::shared_future<void> done =
        std::async(std::launch::async, [this, ticket, work = std::move(work)] {
            {
                std::unique_lock lock(workMutex_);
                workChanged_.wait(lock, [&] { return ticket == nextToStart_ && runningWorkers_ < pipelineWorkers_; });
                ++nextToStart_;
                ++runningWorkers_;
            }
            workChanged_.notify_all();  // the next ticket may start too
            struct Release {
                Context& context;
                ~Release() {
                    {
                        std::lock_guard lock(context.workMutex_);
                        --context.runningWorkers_;
                    }
                    context.workChanged_.notify_all();
                }
            } release{*this};
            work();
        }).share();
    std::lock_guard lock(pendingMutex_);
    pending_.push_back(done);
    return done;
}

void Context::finishPipelines() {
    std::vector<std::shared_future<void>> pending;
    {
        std::lock_guard lock(pendingMutex_);
        pending.swap(pending_);
    }
    for (const auto& done : pending) done.wait();
    for (const auto& done : pending) done.get();  // the first error, once all are done
}

std::shared_ptr<const CompiledPipeline> Context::findPipeline(const std::string& key) const {
    std::lock_guard lock(keptMutex_);
    for (const auto& [k, pipeline] : kept_)
        if (k == key) return pipeline;
    return nullptr;
}

std::shared_ptr<const CompiledPipeline> Context::keepPipeline(const std::string& key,
                                                              std::shared_ptr<const CompiledPipeline> pipeline) {
    std::lock_guard lock(keptMutex_);
    for (const auto& [k, existing] : kept_)
        if (k == key) return existing;  // another thread made it first
    if (kept_.size() >= kKeptPipelines) kept_.erase(kept_.begin());
    kept_.emplace_back(key, pipeline);
    return pipeline;
}

std::vector<std::string> Context::validationMessages() const {
    std::lock_guard lock(messagesMutex_);
    return messages_;
}

void Context::recordValidationMessage(std::string message) {
    if (printValidation_) std::fprintf(stderr, "huygens: validation: %s\n", message.c_str());
    std::lock_guard lock(messagesMutex_);
    messages_.push_back(std::move(message));
}

}  // namespace huygens::vk
