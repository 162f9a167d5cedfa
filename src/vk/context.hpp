// Instance, physical device choice, logical device, the compute queue and validation.
#pragma once
#include <vulkan/vulkan.h>

#include <array>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "huygens/engine.hpp"
#include "vk/handle.hpp"

namespace huygens::vk {

struct CompiledPipeline;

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

    // Before each allocation: throws DeviceError, saying how much is needed and how much
    // there is, when `bytes` of memory type `type` cannot fit: more than the device
    // allocates at once (maxMemoryAllocationSize), or more than the heap has left
    // (VK_EXT_memory_budget's budget less its usage where the device has the extension,
    // else the heap's size less what this context holds).
    void checkAllocationFits(std::uint32_t type, VkDeviceSize bytes, const std::string& what) const;
    // What this context holds of each heap (DeviceBytes keeps it).
    void holdDeviceBytes(std::uint32_t type, VkDeviceSize bytes);
    void releaseDeviceBytes(std::uint32_t type, VkDeviceSize bytes);

    // Every pipeline made on this context, in order (ComputePipeline notes each): on a
    // driver that compiles at creation, what a start-up costs.
    struct PipelineCreation {
        std::string shader;
        // Host wall time: pruning, module and vkCreateComputePipelines, on a worker (a reused
        // pipeline: the interface check).
        double milliseconds = 0.0;
        bool reused = false;  // found among the pipelines made before (findPipeline)
    };
    void notePipelineCreation(PipelineCreation creation);
    std::size_t pipelineCreationCount() const;
    std::vector<PipelineCreation> pipelineCreationsSince(std::size_t first) const;

    // Pipelines made on this context, by ComputePipeline's key (shader, layout,
    // specialization): a second Renderer of the same scene and options compiles nothing.
    // Kept until the context goes, or until kKeptPipelines newer ones are kept.
    static constexpr std::size_t kKeptPipelines = 64;
    std::shared_ptr<const CompiledPipeline> findPipeline(const std::string& key) const;
    std::shared_ptr<const CompiledPipeline> keepPipeline(const std::string& key,
                                                         std::shared_ptr<const CompiledPipeline> pipeline);

    // Runs `work` (a pipeline's module and vkCreateComputePipelines) on a worker thread,
    // as many at once as the machine has cores: lavapipe translates each pipeline on one
    // thread, so a Renderer's pipelines are made side by side. They start in the order
    // they were asked for (a larger kernel asked for early is not left to start last, when
    // a core is free for it alone: start-up is the longest one's time). finishPipelines waits for
    // every one begun so far and rethrows the first error; the context waits for them
    // before it goes.
    std::shared_future<void> makeInParallel(std::function<void()> work);
    void finishPipelines();

    std::vector<std::string> validationMessages() const;
    void recordValidationMessage(std::string message);
    bool printValidationMessages() const { return printValidation_; }
    bool pruneShaders() const { return pruneShaders_; }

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
    bool memoryBudget_ = false;  // VK_EXT_memory_budget enabled
    VkDeviceSize maxAllocation_ = 0;
    std::array<std::atomic<VkDeviceSize>, VK_MAX_MEMORY_HEAPS> held_{};
    DeviceInfo info_;
    bool printValidation_ = true;
    bool pruneShaders_ = true;
    mutable std::mutex messagesMutex_;
    std::vector<std::string> messages_;
    mutable std::mutex pipelinesMutex_;
    std::vector<PipelineCreation> pipelines_;
    // makeInParallel's queue: tickets in the order of the calls, started in that order,
    // at most pipelineWorkers_ at once.
    std::mutex workMutex_;
    std::condition_variable workChanged_;
    std::uint64_t nextTicket_ = 0, nextToStart_ = 0;
    std::ptrdiff_t pipelineWorkers_, runningWorkers_ = 0;
    std::mutex pendingMutex_;
    std::vector<std::shared_future<void>> pending_;
    mutable std::mutex keptMutex_;
    std::vector<std::pair<std::string, std::shared_ptr<const CompiledPipeline>>> kept_;  // oldest first
};

// Device memory an allocation holds, released with it; movable like the handles.
class DeviceBytes {
public:
    DeviceBytes() = default;
    DeviceBytes(Context& context, std::uint32_t type, VkDeviceSize bytes)
        : context_(&context), type_(type), bytes_(bytes) {
        context.holdDeviceBytes(type, bytes);
    }
    DeviceBytes(DeviceBytes&& other) noexcept { *this = std::move(other); }
    DeviceBytes& operator=(DeviceBytes&& other) noexcept {
        if (this != &other) {
            release();
            context_ = std::exchange(other.context_, nullptr);
            type_ = other.type_;
            bytes_ = std::exchange(other.bytes_, 0);
        }
        return *this;
    }
    ~DeviceBytes() { release(); }

private:
    void release() {
        if (context_ && bytes_) context_->releaseDeviceBytes(type_, bytes_);
        context_ = nullptr;
        bytes_ = 0;
    }
    Context* context_ = nullptr;
    std::uint32_t type_ = 0;
    VkDeviceSize bytes_ = 0;
};

// Instance creation shared by Context and listDevices().
VkInstance createInstance(bool validation);
// What we need from a device, checked the same way for listing and for choosing:
// "" when usable, else the first missing feature named.
std::string missingRequirement(VkPhysicalDevice device);
DeviceInfo describeDevice(VkPhysicalDevice device, int index);

}  // namespace huygens::vk
