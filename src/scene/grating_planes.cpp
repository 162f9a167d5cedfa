#include "scene/grating_planes.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace huygens {

namespace {

// Coplanarity tolerances: the shader's test at a hit (gratingPlaneOf) is looser, so every
// triangle grouped here passes it.
constexpr float kNormalTolerance = 1e-6f;
constexpr float kOffsetTolerance = 1e-5f;

float scaleOf(const glm::vec3& p) { return 1.0f + std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}); }

bool onPlane(const gpu::GpuGratingPlane& plane, const glm::vec3& p) {
    return std::abs(glm::dot(p - plane.point, plane.normal)) <= kOffsetTolerance * scaleOf(p);
}

}  // namespace

std::vector<gpu::GpuGratingPlane> findGratingPlanes(const std::vector<gpu::GpuTriangle>& triangles,
                                                    const std::vector<gpu::GpuGrating>& materialGratings) {
    std::vector<gpu::GpuGratingPlane> planes;
    for (const gpu::GpuTriangle& t : triangles) {
        if (t.material >= materialGratings.size() || materialGratings[t.material].profile == gpu::kGratingProfileNone)
            continue;
        const glm::vec3 cross = glm::cross(t.edge1, t.edge2);
        const float length = glm::length(cross);
        if (!(length > 0.0f)) continue;  // degenerate: never hit
        const glm::vec3 normal = cross / length;
        const auto same = [&](const gpu::GpuGratingPlane& p) {
            return p.material == t.material && glm::dot(p.normal, normal) >= 1.0f - kNormalTolerance &&
                   onPlane(p, t.v0) && onPlane(p, t.v0 + t.edge1) && onPlane(p, t.v0 + t.edge2);
        };
        if (std::none_of(planes.begin(), planes.end(), same) && planes.size() < gpu::kMaxGratingPlanes)
            planes.push_back({t.v0, t.material, normal, 0u});
    }
    return planes;
}

}  // namespace huygens
