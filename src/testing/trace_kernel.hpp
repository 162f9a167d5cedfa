// Traces a table of rays through lib/bvh.glsl (shaders/tests/bvh_trace.comp): the BVH
// test against brute force and the traversal benchmark share it.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "scene/gpu_scene.hpp"
#include "shared/test_layout.h"
#include "vk/pipeline.hpp"

namespace huygens {

class TraceKernel {
public:
    // workgroupSize goes in as specialization constant 0 (local_size_x_id).
    TraceKernel(vk::Context& context, const GpuScene& scene, std::uint32_t workgroupSize = 64);

    struct Run {
        std::vector<gpu::TraceResult> results;
        double bestMilliseconds = 0.0;  // GPU timestamps when available, else wall clock
    };
    // Traces every ray `repeats` times and keeps the fastest time.
    Run trace(std::span<const gpu::TraceRay> rays, int repeats = 1);

private:
    static std::vector<vk::Binding> layout(const GpuScene& scene);
    vk::Context& context_;
    const GpuScene& scene_;
    std::uint32_t workgroupSize_;
    vk::ComputePipeline pipeline_;
};

}  // namespace huygens
