// Storage buffers with a device address, device-local where the device has such memory,
// uploaded and read back through a staging buffer when they are not host-visible.
#pragma once
#include <vulkan/vulkan.h>

#include <cstdint>
#include <span>
#include <string>

#include "vk/context.hpp"
#include "vk/handle.hpp"

namespace huygens::vk {

enum class MemoryUse {
    Device,    // GPU working memory (device-local preferred)
    Upload,    // written by the host every frame (host-visible)
    Readback,  // read by the host (host-visible, cached preferred)
};

class Buffer {
public:
    Buffer() = default;
    // `name` is used in error messages and in the bench's byte table.
    Buffer(Context& context, std::string name, VkDeviceSize bytes, MemoryUse use = MemoryUse::Device,
           VkBufferUsageFlags extraUsage = 0);
    Buffer(Buffer&&) noexcept = default;
    Buffer& operator=(Buffer&&) noexcept = default;
    ~Buffer();

    VkBuffer handle() const { return buffer_; }
    VkDeviceSize size() const { return bytes_; }
    VkDeviceAddress address() const { return address_; }
    const std::string& name() const { return name_; }
    bool hostVisible() const { return mapped_ != nullptr; }
    explicit operator bool() const { return bool(buffer_); }

    // Host copies; staged through a temporary buffer when the memory is not mappable.
    void upload(const void* data, VkDeviceSize bytes, VkDeviceSize offset = 0);
    void download(void* data, VkDeviceSize bytes, VkDeviceSize offset = 0) const;
    template <typename T>
    void upload(std::span<const T> values) {
        upload(values.data(), values.size_bytes());
    }
    void fillZero();

private:
    Context* context_ = nullptr;
    std::string name_;
    VkDeviceSize bytes_ = 0;
    DeviceBytes held_;     // what memory_ takes of its heap, for Context::checkAllocationFits
    UniqueMemory memory_;  // declared first so the buffer is destroyed before its memory
    UniqueBuffer buffer_;
    void* mapped_ = nullptr;
    bool coherent_ = true;
    VkDeviceAddress address_ = 0;
};

// Records into a one-time command buffer, submits it and waits (uploads, tests).
template <typename Record>
void submitNow(Context& context, Record&& record);
void submitAndWait(Context& context, VkCommandBuffer commands);
VkCommandBuffer beginOneTime(Context& context);

template <typename Record>
void submitNow(Context& context, Record&& record) {
    VkCommandBuffer commands = beginOneTime(context);
    record(commands);
    submitAndWait(context, commands);
}

}  // namespace huygens::vk
