// A buffer above maxStorageBufferRange (128 MiB on lavapipe), written and verified by a
// shader through its device address, and read back on the host.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace huygens
