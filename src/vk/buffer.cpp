#include "vk/buffer.hpp"

#include <cstring>

#include "huygens/error.hpp"
#include "vk/check.hpp"
#include "vk/context.hpp"

namespace huygens::vk {

Buffer::Buffer(Context& context, std::string name, VkDeviceSize bytes, MemoryUse use, VkBufferUsageFlags extraUsage)
    : context_(&context), name_(std::move(name)), bytes_(bytes) {
    // Buffers above maxStorageBufferRange are legal; they just cannot be bound whole as
    // one descriptor, so shaders reach them through the device address instead.
    if (bytes == 0) throw std::logic_error("buffer '" + name_ + "' of zero bytes");
    VkDevice device = context.device();
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = bytes;
    info.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT |
                 VK_BUFFER_USAGE_TRANSFER_DST_BIT | VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT |
                 VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT | extraUsage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    VkBuffer raw = VK_NULL_HANDLE;
    HUYGENS_VK(vkCreateBuffer(device, &info, nullptr, &raw));
    buffer_ = UniqueBuffer(device, raw);

    VkMemoryRequirements requirements;
    vkGetBufferMemoryRequirements(device, buffer_, &requirements);
    VkMemoryPropertyFlags required = 0, preferred = 0;
    switch (use) {
        case MemoryUse::Device:
            preferred = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
            break;
        case MemoryUse::Upload:
            required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT;
            preferred = VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
            break;
        case MemoryUse::Readback:
            required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT;
            preferred = VK_MEMORY_PROPERTY_HOST_CACHED_BIT;
            break;
    }
    const std::uint32_t type = context.findMemoryType(requirements.memoryTypeBits, required, preferred);
    const VkMemoryPropertyFlags flags = context.memoryTypeFlags(type);

    VkMemoryAllocateFlagsInfo flagsInfo{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_FLAGS_INFO};
    flagsInfo.flags = VK_MEMORY_ALLOCATE_DEVICE_ADDRESS_BIT;
    VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO, &flagsInfo};
    alloc.allocationSize = requirements.size;
    alloc.memoryTypeIndex = type;
    context.checkAllocationFits(type, requirements.size, "buffer '" + name_ + "'");
    VkDeviceMemory memory = VK_NULL_HANDLE;
    const VkResult result = vkAllocateMemory(device, &alloc, nullptr, &memory);
    if (result == VK_ERROR_OUT_OF_DEVICE_MEMORY || result == VK_ERROR_OUT_OF_HOST_MEMORY)
        throw DeviceError("not enough device memory for buffer '" + name_ + "' (" + std::to_string(bytes >> 20) +
                          " MiB); lower the resolution or tile size");
    HUYGENS_VK(result);
    memory_ = UniqueMemory(device, memory);
    held_ = DeviceBytes(context, type, requirements.size);
    HUYGENS_VK(vkBindBufferMemory(device, buffer_, memory_, 0));
    if (flags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT) {
        HUYGENS_VK(vkMapMemory(device, memory_, 0, VK_WHOLE_SIZE, 0, &mapped_));
        coherent_ = (flags & VK_MEMORY_PROPERTY_HOST_COHERENT_BIT) != 0;
    }
    VkBufferDeviceAddressInfo addressInfo{VK_STRUCTURE_TYPE_BUFFER_DEVICE_ADDRESS_INFO};
    addressInfo.buffer = buffer_;
    address_ = vkGetBufferDeviceAddress(device, &addressInfo);
}

Buffer::~Buffer() {
    if (mapped_ && memory_) vkUnmapMemory(context_->device(), memory_);
}

void Buffer::upload(const void* data, VkDeviceSize bytes, VkDeviceSize offset) {
    if (bytes == 0) return;
    if (offset + bytes > bytes_) throw std::logic_error("upload past the end of buffer '" + name_ + "'");
    if (mapped_) {
        std::memcpy(static_cast<char*>(mapped_) + offset, data, bytes);
        if (!coherent_) {
            VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE, nullptr, memory_, 0, VK_WHOLE_SIZE};
            HUYGENS_VK(vkFlushMappedMemoryRanges(context_->device(), 1, &range));
        }
        return;
    }
    Buffer staging(*context_, name_ + " staging", bytes, MemoryUse::Upload);
    staging.upload(data, bytes);
    submitNow(*context_, [&](VkCommandBuffer cmd) {
        VkBufferCopy copy{0, offset, bytes};
        vkCmdCopyBuffer(cmd, staging.handle(), buffer_, 1, &copy);
    });
}

void Buffer::download(void* data, VkDeviceSize bytes, VkDeviceSize offset) const {
    if (bytes == 0) return;
    if (offset + bytes > bytes_) throw std::logic_error("download past the end of buffer '" + name_ + "'");
    if (mapped_) {
        if (!coherent_) {
            VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE, nullptr, memory_, 0, VK_WHOLE_SIZE};
            HUYGENS_VK(vkInvalidateMappedMemoryRanges(context_->device(), 1, &range));
        }
        std::memcpy(data, static_cast<const char*>(mapped_) + offset, bytes);
        return;
    }
    Buffer staging(*context_, name_ + " readback", bytes, MemoryUse::Readback);
    submitNow(*context_, [&](VkCommandBuffer cmd) {
        VkBufferCopy copy{offset, 0, bytes};
        vkCmdCopyBuffer(cmd, buffer_, staging.handle(), 1, &copy);
    });
    staging.download(data, bytes);
}

void Buffer::fillZero() {
    submitNow(*context_, [&](VkCommandBuffer cmd) { vkCmdFillBuffer(cmd, buffer_, 0, VK_WHOLE_SIZE, 0); });
}

VkCommandBuffer beginOneTime(Context& context) {
    VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    alloc.commandPool = context.commandPool();
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = 1;
    VkCommandBuffer commands = VK_NULL_HANDLE;
    HUYGENS_VK(vkAllocateCommandBuffers(context.device(), &alloc, &commands));
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    HUYGENS_VK(vkBeginCommandBuffer(commands, &begin));
    return commands;
}

void submitAndWait(Context& context, VkCommandBuffer commands) {
    struct FreeOnExit {
        Context& context;
        VkCommandBuffer commands;
        ~FreeOnExit() { vkFreeCommandBuffers(context.device(), context.commandPool(), 1, &commands); }
    } freeOnExit{context, commands};
    HUYGENS_VK(vkEndCommandBuffer(commands));
    VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VkFence rawFence = VK_NULL_HANDLE;
    HUYGENS_VK(vkCreateFence(context.device(), &fenceInfo, nullptr, &rawFence));
    UniqueFence fence(context.device(), rawFence);
    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &commands;
    HUYGENS_VK(vkQueueSubmit(context.queue(), 1, &submit, fence));
    HUYGENS_VK(vkWaitForFences(context.device(), 1, &rawFence, VK_TRUE, UINT64_MAX));
}

}  // namespace huygens::vk
