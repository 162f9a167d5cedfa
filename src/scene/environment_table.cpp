#include "scene/environment_table.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <thread>
#include <vector>

#include "scene/alias_table.hpp"
#include "spectrum/spectrum.hpp"
#include "spectrum/uplift_table.hpp"

namespace huygens {
namespace {

// Each texel's spectrum's RGB (what the camera sees of it directly): ~100 sigmoids a
// texel, so the map is split among the cores.
void setSeenRgb(std::vector<gpu::GpuEnvironmentTexel>& texels) {
    const std::size_t workers = std::clamp<std::size_t>(std::thread::hardware_concurrency(), 1, 16);
    const std::size_t chunk = (texels.size() + workers - 1) / workers;
    std::vector<std::thread> threads;
    for (std::size_t first = 0; first < texels.size(); first += chunk)
        threads.emplace_back([&texels, first, last = std::min(first + chunk, texels.size())] {
            for (std::size_t i = first; i < last; ++i) texels[i].rgb = spectrum::emissionRgb(texels[i].emission);
        });
    for (std::thread& t : threads) t.join();
}

}  // namespace

PackedEnvironment packEnvironment(const Environment* environment) {
    PackedEnvironment packed;
    if (!environment) {
        packed.texels.resize(1);
        return packed;
    }
    const Environment& env = *environment;
    env.validate();
    const std::size_t count = env.radiance.size();
    const std::span<const float> table = spectrum::embeddedUpliftTable();
    std::vector<double> weights(count);
    double total = 0.0;
    packed.texels.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
        // As lib/emission.glsl surfaceEmission uplifts a texel: scale 2·max, the shape
        // of rgb / scale from the uplift table.
        const glm::vec3 rgb = env.radiance[i] * env.intensity;
        const float scale = 2.0f * std::max({rgb.r, rgb.g, rgb.b});
        gpu::GpuEnvironmentTexel& texel = packed.texels[i];
        texel.emission = scale > 0.0f ? glm::vec4(spectrum::lookupUplift(table, rgb / scale), scale) : glm::vec4(0.0f);
        const double v = (double(i / std::size_t(env.width)) + 0.5) / double(env.height);
        weights[i] = spectrum::rgbLuminance(glm::dvec3(rgb)) * std::sin(std::numbers::pi * v);
        total += weights[i];
    }
    setSeenRgb(packed.texels);
    if (!(total > 0.0)) return packed;  // black: texelCount 0, nothing to sample or see
    const std::vector<AliasSlot> alias = buildAliasTable(weights, total);
    for (std::size_t i = 0; i < count; ++i) {
        packed.texels[i].probability = alias[i].probability;
        packed.texels[i].alias = alias[i].alias;
        packed.texels[i].pdf = float(weights[i] / total);
    }
    packed.info.width = std::uint32_t(env.width);
    packed.info.height = std::uint32_t(env.height);
    packed.info.texelCount = std::uint32_t(count);
    packed.info.rotation_rad = env.rotation_deg * (std::numbers::pi_v<float> / 180.0f);
    packed.info.pdfScale = float(double(count) / (2.0 * std::numbers::pi * std::numbers::pi));
    return packed;
}

}  // namespace huygens
