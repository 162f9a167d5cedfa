// The planes of grating triangles the solve pass's grating connections aim at: grouped
// by material and oriented plane, other materials ignored, at most kMaxGratingPlanes.
#include <gtest/gtest.h>

#include "scene/grating_planes.hpp"

namespace huygens {
namespace {

gpu::GpuTriangle triangle(glm::vec3 v0, glm::vec3 v1, glm::vec3 v2, std::uint32_t material) {
    gpu::GpuTriangle t{};
    t.v0 = v0;
    t.edge1 = v1 - v0;
    t.edge2 = v2 - v0;
    t.material = material;
    return t;
}

// Material 0: no grating; materials 1 and 2: gratings.
std::vector<gpu::GpuGrating> materials() {
    std::vector<gpu::GpuGrating> m(3);
    m[1].profile = gpu::kGratingProfileSinusoidal;
    m[2].profile = gpu::kGratingProfileBinary;
    return m;
}

TEST(GratingPlanes, AQuadsTwoTrianglesAreOnePlane) {
    const std::vector<gpu::GpuTriangle> quad = {triangle({0, 1, 0}, {1, 1, 0}, {1, 1, 1}, 1),
                                                triangle({0, 1, 0}, {1, 1, 1}, {0, 1, 1}, 1)};
    const auto planes = findGratingPlanes(quad, materials());
    ASSERT_EQ(planes.size(), 1u);
    EXPECT_EQ(planes[0].material, 1u);
    EXPECT_NEAR(planes[0].normal.y, -1.0f, 1e-6f);  // (1,0,0) x (1,0,1): as wound
    EXPECT_FLOAT_EQ(planes[0].point.y, 1.0f);
}

TEST(GratingPlanes, OrientationOffsetAndMaterialSeparatePlanes) {
    const std::vector<gpu::GpuTriangle> triangles = {
        triangle({0, 0, 0}, {1, 0, 0}, {1, 0, 1}, 1),              // y = 0, facing -y
        triangle({0, 0, 0}, {1, 0, 1}, {1, 0, 0}, 1),              // the same plane facing +y
        triangle({0, 0.01f, 0}, {1, 0.01f, 0}, {1, 0.01f, 1}, 1),  // 1 cm above
        triangle({2, 0, 0}, {3, 0, 0}, {3, 0, 1}, 2),              // coplanar, another grating
        triangle({2, 0, 0}, {3, 0, 0}, {3, 0, 1}, 0),              // no grating: not a plane
        triangle({0, 0, 0}, {1, 0, 0}, {2, 0, 0}, 1),              // degenerate: never hit
    };
    EXPECT_EQ(findGratingPlanes(triangles, materials()).size(), 4u);
}

TEST(GratingPlanes, AtMostTheLimit) {
    std::vector<gpu::GpuTriangle> triangles;
    for (int i = 0; i < 12; ++i) {
        const float y = 0.1f * float(i);
        triangles.push_back(triangle({0, y, 0}, {1, y, 0}, {1, y, 1}, 1));
    }
    const auto planes = findGratingPlanes(triangles, materials());
    ASSERT_EQ(planes.size(), gpu::kMaxGratingPlanes);
    EXPECT_FLOAT_EQ(planes.back().point.y, 0.1f * float(gpu::kMaxGratingPlanes - 1));
}

}  // namespace
}  // namespace huygens
