// Internal: what an Engine holds (the Vulkan context), for the library's passes, the
// tests and the internal benchmarks. The public engine.hpp keeps it opaque.
#pragma once
#include "huygens/engine.hpp"
#include "vk/context.hpp"

namespace huygens {

struct Engine::Impl {
    explicit Impl(const EngineOptions& options) : context(options) {}
    vk::Context context;
};

inline vk::Context& contextOf(Engine& engine) { return engine.impl().context; }

}  // namespace huygens
