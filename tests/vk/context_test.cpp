// Device listing and choice.
#include <gtest/gtest.h>

#include "huygens/engine.hpp"
#include "huygens/error.hpp"
#include "support/gpu_test.hpp"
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

}  // namespace
}  // namespace huygens
