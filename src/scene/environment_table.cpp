#include "scene/environment_table.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "scene/alias_table.hpp"
#include "spectrum/spectrum.hpp"
#include "spectrum/uplift_table.hpp"

namespace huygens {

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
