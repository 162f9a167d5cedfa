// Lavapipe silently ends a shader invocation after 65,535 loop trips in total. These
// tests measure the device's cap and check that our per-invocation loop budgets stay
// below it, so work is never cut short without a trace.
#include <gtest/gtest.h>

#include "shared/scene_layout.h"
#include "shared/test_layout.h"
#include "support/gpu_test.hpp"
#include "vk/buffer.hpp"
#include "vk/pipeline.hpp"

namespace huygens {
namespace {

class LoopCapTest : public testing::GpuTest {
protected:
    struct Outcome {
        std::uint32_t trips;
        std::uint32_t finished;
    };
    Outcome run(std::uint32_t iterations) {
        vk::Buffer counter(context(), "loop counter", 2 * sizeof(std::uint32_t), vk::MemoryUse::Readback);
        counter.fillZero();
        vk::ComputePipeline pipeline(context(),
                                     {"loop_counter", {{gpu::kLoopCounterBinding, &counter}}, sizeof(gpu::LoopPush)});
        const gpu::LoopPush push{iterations, 0, 0, 0};
        vk::submitNow(context(), [&](VkCommandBuffer cmd) {
            pipeline.dispatch(cmd, 1, 1, 1, &push);
            vk::computeBarrier(cmd);
        });
        Outcome outcome{};
        counter.download(&outcome, sizeof(outcome));
        return outcome;
    }
};

TEST_F(LoopCapTest, LoopsWithinOurBudgetRunToTheEnd) {
    // The most loop trips one invocation of ours may take: one ray's traversal budget
    // (the g-buffer traces one ray per invocation).
    const std::uint32_t budget = gpu::kTraversalBudget;
    const Outcome outcome = run(budget);
    EXPECT_EQ(outcome.trips, budget);
    EXPECT_EQ(outcome.finished, 1u);
}

TEST_F(LoopCapTest, DeviceCapIsDetectedAndAboveOurBudget) {
    // Far past lavapipe's cap: a device without a cap runs all trips; one with a cap
    // stops early, and that cap must leave room for our budget.
    constexpr std::uint32_t kTrips = 100000;
    const Outcome outcome = run(kTrips);
    if (outcome.trips < kTrips) {
        RecordProperty("loop_cap", std::to_string(outcome.trips));
        EXPECT_GE(outcome.trips, 65535u) << "cap lower than the documented 65,535";
        EXPECT_LT(gpu::kTraversalBudget, outcome.trips);
    } else {
        EXPECT_EQ(outcome.finished, 1u);
    }
    if (context().info().driver.find("llvmpipe") != std::string::npos)
        EXPECT_LT(outcome.trips, kTrips) << "lavapipe no longer caps loops: update docs/architecture.md";
}

}  // namespace
}  // namespace huygens
