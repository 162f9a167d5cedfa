// A buffer above maxStorageBufferRange (128 MiB on lavapipe), written and verified by a
// shader through its device address, and read back on the host.
#include <gtest/gtest.h>

#include "huygens/error.hpp"
#include "shared/test_layout.h"
#include "support/gpu_test.hpp"
#include "vk/buffer.hpp"
#include "vk/pipeline.hpp"

namespace huygens {
namespace {

class BigBufferTest : public testing::GpuTest {};

TEST_F(BigBufferTest, DeviceAddressReachesPastTheBindingLimit) {
    const VkDeviceSize limit = context().limits().maxStorageBufferRange;
    const VkDeviceSize bytes = std::max<VkDeviceSize>(160ull << 20, limit + (32ull << 20));
    ASSERT_LT(bytes / 4, VkDeviceSize(UINT32_MAX));
    vk::Buffer big(context(), "big", bytes);
    ASSERT_GT(big.size(), limit);
    vk::Buffer mismatches(context(), "mismatches", sizeof(std::uint32_t));
    mismatches.fillZero();
    vk::ComputePipeline pipeline(
        context(), {"big_buffer", {{gpu::kBigBufferMismatchesBinding, &mismatches}}, sizeof(gpu::BigBufferPush)});

    const auto words = static_cast<std::uint32_t>(bytes / 4);
    const std::uint32_t groups =
        (words / gpu::kBigBufferWordsPerInvocation + gpu::kBigBufferWorkgroupSize - 1) / gpu::kBigBufferWorkgroupSize;
    const std::uint32_t pattern = 0x5a5a1234u;
    for (std::uint32_t mode : {0u, 1u}) {
        const gpu::BigBufferPush push{big.address(), words, mode, pattern, 0};
        vk::submitNow(context(), [&](VkCommandBuffer cmd) {
            pipeline.dispatch(cmd, groups, 1, 1, &push);
            vk::computeBarrier(cmd);
        });
    }
    std::uint32_t mismatchCount = 1;
    mismatches.download(&mismatchCount, sizeof(mismatchCount));
    EXPECT_EQ(mismatchCount, 0u);

    // The host sees the words beyond the binding limit too: check a spread of them.
    for (VkDeviceSize word : {VkDeviceSize(0), limit / 4 - 1, limit / 4, limit / 4 + 12345, VkDeviceSize(words - 1)}) {
        std::uint32_t value = 0;
        big.download(&value, sizeof(value), word * 4);
        EXPECT_EQ(value, std::uint32_t(word) ^ pattern) << "word " << word;
    }
}

TEST_F(BigBufferTest, BindingAboveTheLimitIsRefused) {
    const VkDeviceSize limit = context().limits().maxStorageBufferRange;
    vk::Buffer big(context(), "too big to bind", limit + 4096);
    vk::ComputePipeline pipeline(context(),
                                 {"big_buffer", {{gpu::kBigBufferMismatchesBinding}}, sizeof(gpu::BigBufferPush)});
    EXPECT_THROW(pipeline.bind({{gpu::kBigBufferMismatchesBinding, &big}}), std::logic_error);
}

// Memory is checked before it is allocated: a buffer past what the device allocates at
// once, or past what its heap has left, is a DeviceError saying how much is needed and
// how much there is (lavapipe: 2048 MiB at once; its heap is the host's memory).
TEST_F(BigBufferTest, AllocationsPastTheDevicesMemoryAreRefusedBeforehand) {
    const VkDeviceSize tooLarge = VkDeviceSize(3) << 30;  // 3 GiB: past lavapipe's 2 GiB at once
    try {
        vk::Buffer huge(context(), "huge", tooLarge);
        GTEST_SKIP() << "this device allocated 3 GiB at once";
    } catch (const DeviceError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("buffer 'huge' needs 3072 MiB"), std::string::npos) << message;
        EXPECT_NE(message.find(" at most "), std::string::npos) << message;
    }
}

}  // namespace
}  // namespace huygens
