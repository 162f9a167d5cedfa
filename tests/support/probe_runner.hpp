// Runs a GLSL probe kernel (shaders/tests/*_probe.comp): one invocation per row, rows in
// at kProbeRowsBinding, results out at kProbeResultsBinding (shared/probe_layout.h), and
// whatever extra bindings the kernel reads.
#pragma once
#include <string>
#include <vector>

#include "shared/probe_layout.h"
#include "vk/buffer.hpp"
#include "vk/context.hpp"
#include "vk/pipeline.hpp"

namespace huygens::testing {

template <typename Result, typename Row, typename Push>
std::vector<Result> runProbe(vk::Context& context, const std::string& shader, const std::vector<Row>& rows,
                             const Push& push, std::vector<vk::Binding> extra = {}) {
    const VkDeviceSize inBytes = rows.size() * sizeof(Row);
    const VkDeviceSize outBytes = rows.size() * sizeof(Result);
    vk::Buffer input(context, shader + " rows", inBytes, vk::MemoryUse::Upload);
    vk::Buffer output(context, shader + " results", outBytes, vk::MemoryUse::Readback);
    input.upload(rows.data(), inBytes);
    output.fillZero();
    extra.push_back({gpu::kProbeRowsBinding, &input});
    extra.push_back({gpu::kProbeResultsBinding, &output});
    vk::ComputePipeline pipeline(context, {shader, std::move(extra), sizeof(Push), {}});
    const auto groups = std::uint32_t((rows.size() + gpu::kProbeWorkgroupSize - 1) / gpu::kProbeWorkgroupSize);
    vk::submitNow(context, [&](VkCommandBuffer cmd) {
        pipeline.dispatch(cmd, groups, 1, 1, &push);
        vk::computeBarrier(cmd);
    });
    std::vector<Result> results(rows.size());
    output.download(results.data(), outBytes);
    return results;
}

}  // namespace huygens::testing
