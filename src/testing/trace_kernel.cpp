#include "testing/trace_kernel.hpp"

#include <algorithm>
#include <chrono>

#include "vk/buffer.hpp"
#include "vk/commands.hpp"
#include "vk/timer.hpp"

namespace huygens {

TraceKernel::TraceKernel(vk::Context& context, const GpuScene& scene, std::uint32_t workgroupSize)
    : context_(context),
      scene_(scene),
      workgroupSize_(workgroupSize),
      pipeline_(
          context,
          {"bvh_trace", layout(scene), sizeof(gpu::TracePush), {{gpu::kTraceWorkgroupSizeConstantId, workgroupSize}}}) {
}

// Rays and results are bound per trace; the scene's bindings from kTraceSceneBinding.
std::vector<vk::Binding> TraceKernel::layout(const GpuScene& scene) {
    std::vector<vk::Binding> bindings{{gpu::kTraceRaysBinding}, {gpu::kTraceResultsBinding}};
    for (const vk::Binding& b : scene.bindings(gpu::kTraceSceneBinding)) bindings.push_back(b);
    return bindings;
}

TraceKernel::Run TraceKernel::trace(std::span<const gpu::TraceRay> rays, int repeats) {
    const auto count = static_cast<std::uint32_t>(rays.size());
    Run run;
    if (count == 0) return run;
    vk::Buffer rayBuffer(context_, "trace rays", rays.size_bytes());
    vk::Buffer resultBuffer(context_, "trace results", count * sizeof(gpu::TraceResult));
    rayBuffer.upload(rays.data(), rays.size_bytes());
    std::vector<vk::Binding> bindings = layout(scene_);
    bindings[0].buffer = &rayBuffer;
    bindings[1].buffer = &resultBuffer;
    pipeline_.bind(bindings);

    vk::CommandSequence sequence(context_);
    vk::PassTimer timer(context_);
    const gpu::TracePush push{count, 0, 0, 0};
    run.bestMilliseconds = 1e30;
    for (int r = 0; r < std::max(1, repeats); ++r) {
        VkCommandBuffer commands = sequence.begin();
        timer.reset(commands);
        timer.clearTotals();
        timer.begin(commands, "trace");
        pipeline_.dispatch(commands, (count + workgroupSize_ - 1) / workgroupSize_, 1, 1, &push);
        timer.end(commands);
        vk::computeBarrier(commands);
        const auto start = std::chrono::steady_clock::now();
        sequence.submitAndWait();
        const double wallMs =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        timer.collect();
        run.bestMilliseconds =
            std::min(run.bestMilliseconds, timer.enabled() ? timer.totals().front().milliseconds : wallMs);
    }
    run.results.resize(count);
    resultBuffer.download(run.results.data(), count * sizeof(gpu::TraceResult));
    return run;
}

}  // namespace huygens
