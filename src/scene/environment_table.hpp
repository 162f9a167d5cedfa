// The environment light as the GPU reads it (shared/scene_layout.h GpuEnvironmentInfo and
// GpuEnvironmentTexel): each texel's radiance uplifted to an emission spectrum, and the
// alias table that samples texels by luminance x sin θ (their share of the sphere).
#pragma once
#include <vector>

#include "huygens/scene.hpp"
#include "shared/scene_layout.h"

namespace huygens {

struct PackedEnvironment {
    gpu::GpuEnvironmentInfo info{};  // texelCount 0: no environment
    std::vector<gpu::GpuEnvironmentTexel> texels;
};

// nullptr: no environment (info.texelCount 0, one black texel so the buffer exists).
PackedEnvironment packEnvironment(const Environment* environment);

}  // namespace huygens
