// The planes of grating triangles the solve pass's grating connection aims at
// (shaders/lib/grating_connection.glsl).
#pragma once
#include <vector>

#include "shared/grating_layout.h"
#include "shared/scene_layout.h"

namespace huygens {

// Groups the grating triangles (material profile not none) by material and oriented plane,
// in triangle order; at most kMaxGratingPlanes planes, the triangles of any further plane
// are left out (they render, but only BSDF sampling finds light through them).
std::vector<gpu::GpuGratingPlane> findGratingPlanes(const std::vector<gpu::GpuTriangle>& triangles,
                                                    const std::vector<gpu::GpuGrating>& materialGratings);

}  // namespace huygens
