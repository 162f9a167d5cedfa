// Device listing and choice.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <future>
#include <mutex>
#include <thread>
#include <vector>

#include "huygens/engine.hpp"
#include "huygens/error.hpp"
#include "support/gpu_test.hpp"
#include "vk/context.hpp"
#include "vk/workgroups.hpp"

namespace huygens {
namespace {

class ContextTest : public testing::GpuTest {};

TEST_F(ContextTest, ListsAtLeastOneUsableDevice) {
    const auto devices = listDevices();
    ASSERT_FALSE(devices.empty());
    bool usable = false;
    for (const DeviceInfo& d : devices) usable |= d.unsupported.empty();
    EXPECT_TRUE(usable);
    EXPECT_FALSE(engine().device().name.empty());
    EXPECT_TRUE(engine().device().unsupported.empty());
}

TEST_F(ContextTest, OutOfRangeDeviceIsAClearError) {
    EngineOptions options;
    options.device = 99;
    try {
        Engine other(options);
        FAIL() << "expected an error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("EngineOptions::device 99"), std::string::npos) << e.what();
    }
}

TEST_F(ContextTest, TimestampsAreAvailable) {
    // Per-pass GPU times are part of the product; lavapipe and every desktop GPU have them.
    EXPECT_TRUE(context().timestampsSupported());
}

// Pipelines are made side by side (vk::Context::makeInParallel): never more at once than
// there are cores, and an error in one reaches whoever waits for them.
TEST_F(ContextTest, PipelineWorkRunsAtMostOnePerCoreAndReportsItsError) {
    std::atomic<int> running = 0, most = 0;
    std::vector<std::shared_future<void>> done;
    for (int i = 0; i < 8; ++i)
        done.push_back(context().makeInParallel([&] {
            const int now = ++running;
            for (int seen = most.load(); now > seen && !most.compare_exchange_weak(seen, now);) {
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
            --running;
        }));
    context().finishPipelines();
    for (const auto& d : done) EXPECT_EQ(d.wait_for(std::chrono::seconds(0)), std::future_status::ready);
    EXPECT_GE(most.load(), 1);
    EXPECT_LE(most.load(), int(std::max(1u, std::thread::hardware_concurrency())));

    context().makeInParallel([] { throw DeviceError("pipeline creation failed (test)"); });
    context().makeInParallel([] {});
    EXPECT_THROW(context().finishPipelines(), DeviceError);
    EXPECT_NO_THROW(context().finishPipelines()) << "each error is reported once";
}

// Pipelines start in the order they were asked for: a Renderer asks for its largest
// kernel early so that it does not start last (docs/performance.md "Start-up").
TEST_F(ContextTest, PipelineWorkStartsInTheOrderItWasAskedFor) {
    std::mutex mutex;
    std::vector<int> started;
    for (int i = 0; i < 16; ++i)
        context().makeInParallel([&, i] {
            {
                std::lock_guard lock(mutex);
                started.push_back(i);
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
        });
    context().finishPipelines();
    ASSERT_EQ(started.size(), 16u);
    // Jobs that start together (one per core) may note their start in either order.
    const int together = int(std::max(1u, std::thread::hardware_concurrency()));
    for (int position = 0; position < 16; ++position)
        EXPECT_LT(std::abs(started[position] - position), together) << "job " << started[position];
}

}  // namespace
}  // namespace huygens
