// The Vulkan device the renderer runs on.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "huygens/export.hpp"

namespace huygens {

enum class DeviceType { Other, IntegratedGpu, DiscreteGpu, VirtualGpu, Cpu };
HUYGENS_API const char* deviceTypeName(DeviceType type);

struct DeviceInfo {
    int index = 0;  // the number --device takes
    std::string name;
    DeviceType type = DeviceType::Other;
    std::string apiVersion;  // "1.3.230"
    std::string driver;      // driver name and info
    std::uint64_t maxStorageBufferRange = 0;
    std::uint64_t deviceMemoryBytes = 0;  // largest device-local heap
    std::string unsupported;              // "" when usable, else the first missing feature
};

// When validation is on, every message of VK_LAYER_KHRONOS_validation is kept (and
// printed to stderr unless quiet), so callers and tests can fail on any of them.
enum class Validation { Off, On };

struct HUYGENS_API EngineOptions {
    int device = -1;  // index from listDevices(); -1: discrete, then integrated, then CPU
    Validation validation = Validation::Off;
    bool printValidationMessages = true;
    // Specialized kernels reach the driver with the code their specialization constants
    // turn off removed (a scene's absent features: docs/performance.md "Start-up"), kept
    // in a cache of pruned modules; false hands the driver the whole module to specialize.
    bool pruneShaders = true;
    // Reads HUYGENS_VALIDATION (0/off, 1/on) and HUYGENS_DEVICE from the environment.
    static EngineOptions fromEnvironment();
};

// Every Vulkan device on this machine, in --device order. Throws DeviceError when there
// is no Vulkan driver at all.
HUYGENS_API std::vector<DeviceInfo> listDevices();

class HUYGENS_API Engine {
public:
    explicit Engine(const EngineOptions& options = EngineOptions::fromEnvironment());
    ~Engine();
    Engine(const Engine&) = delete;
    Engine& operator=(const Engine&) = delete;

    const DeviceInfo& device() const;
    // Validation messages seen so far (empty when validation is off).
    std::vector<std::string> validationMessages() const;

    // The library's own state (the Vulkan context): opaque outside the library.
    struct Impl;
    Impl& impl() { return *impl_; }

private:
    std::unique_ptr<Impl> impl_;
};

// "huygens 0.1.0"
HUYGENS_API std::string versionString();

}  // namespace huygens
