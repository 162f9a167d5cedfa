// GPU BVH traversal (shaders/lib/bvh.glsl) against a CPU brute-force intersector.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "huygens/scene.hpp"
#include "scene/gpu_scene.hpp"
#include "shared/test_layout.h"
#include "support/gpu_test.hpp"
#include "testing/trace_kernel.hpp"

namespace huygens {
namespace {

struct CpuHit {
    double t = std::numeric_limits<double>::infinity();
    std::uint32_t triangle = gpu::kInvalidIndex;  // index in Scene::triangles
    double edgeDistance = 1.0;                    // smallest barycentric of the hit
};

// Independent of the GLSL: double precision Möller–Trumbore over every triangle.
CpuHit bruteForce(const Scene& scene, glm::dvec3 origin, glm::dvec3 direction, double tMax) {
    CpuHit best;
    best.t = tMax;
    for (std::uint32_t i = 0; i < scene.triangles.size(); ++i) {
        const glm::uvec3 tri = scene.triangles[i];
        const glm::dvec3 v0 = scene.vertices[tri.x].position, v1 = scene.vertices[tri.y].position,
                         v2 = scene.vertices[tri.z].position;
        const glm::dvec3 e1 = v1 - v0, e2 = v2 - v0, p = glm::cross(direction, e2);
        const double det = glm::dot(e1, p);
        if (std::abs(det) < 1e-30) continue;
        const glm::dvec3 s = origin - v0;
        const double u = glm::dot(s, p) / det;
        const glm::dvec3 q = glm::cross(s, e1);
        const double v = glm::dot(direction, q) / det;
        const double t = glm::dot(e2, q) / det;
        if (u < 0 || v < 0 || u + v > 1 || t <= 0 || t >= best.t) continue;
        best = {t, i, std::min({u, v, 1.0 - u - v})};
    }
    if (best.triangle == gpu::kInvalidIndex) best.t = std::numeric_limits<double>::infinity();
    return best;
}

Scene randomTriangleScene(int count, std::mt19937& rng) {
    std::uniform_real_distribution<float> position(-1.0f, 1.0f), size(0.02f, 0.25f);
    Scene scene;
    scene.name = "random triangles";
    scene.materials.push_back(Material{});
    for (int i = 0; i < count; ++i) {
        const glm::vec3 center{position(rng), position(rng), position(rng)};
        const float s = size(rng);
        const auto base = static_cast<std::uint32_t>(scene.vertices.size());
        for (int k = 0; k < 3; ++k)
            scene.vertices.push_back(
                {center + s * glm::vec3(position(rng), position(rng), position(rng)), {0, 0, 1}, {}});
        scene.triangles.push_back({base, base + 1, base + 2});
        scene.triangleMaterial.push_back(0);
    }
    scene.finalize();
    return scene;
}

class BvhTraversalTest : public testing::GpuTest {};

TEST_F(BvhTraversalTest, MatchesBruteForceOnRandomRays) {
    std::mt19937 rng(1234);
    const Scene scene = randomTriangleScene(3000, rng);
    const GpuScene gpuScene(context(), scene);
    const PackedScene packed = packScene(scene);  // same build: maps GPU slots to source triangles

    constexpr int kRays = 12000;
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    std::vector<gpu::TraceRay> rays(kRays);
    for (int i = 0; i < kRays; ++i) {
        // Half from outside the cloud towards it, half from inside in any direction.
        glm::vec3 origin = i % 2 ? 3.0f * glm::normalize(glm::vec3(unit(rng), unit(rng), unit(rng)))
                                 : glm::vec3(unit(rng), unit(rng), unit(rng));
        glm::vec3 target{0.5f * unit(rng), 0.5f * unit(rng), 0.5f * unit(rng)};
        glm::vec3 direction = i % 2 ? target - origin : glm::vec3(unit(rng), unit(rng), unit(rng));
        const float tMax = i % 5 == 0 ? 0.5f : 1e30f;                                    // some bounded segments too
        rays[i] = {origin, tMax, glm::normalize(direction), std::uint32_t(i % 7 == 0)};  // every 7th: any-hit
    }
    // Two workgroup sizes through the specialization constant: same answers.
    const std::vector<gpu::TraceResult> results = TraceKernel(context(), gpuScene, 64).trace(rays).results;
    const std::vector<gpu::TraceResult> results32 = TraceKernel(context(), gpuScene, 32).trace(rays).results;
    ASSERT_EQ(results.size(), results32.size());
    for (std::size_t i = 0; i < results.size(); ++i) {
        ASSERT_EQ(results[i].triangle, results32[i].triangle) << i;
        ASSERT_EQ(results[i].t, results32[i].t) << i;
    }

    int hits = 0, compared = 0, edgeAmbiguous = 0;
    for (int i = 0; i < kRays; ++i) {
        const gpu::TraceResult& gpuResult = results[i];
        ASSERT_EQ(gpuResult.truncated, 0u) << "ray " << i << " ran out of the traversal budget";
        const CpuHit cpu = bruteForce(scene, rays[i].origin, rays[i].direction, rays[i].tMax);
        const bool cpuHit = cpu.triangle != gpu::kInvalidIndex;
        const bool gpuHit = gpuResult.triangle != gpu::kInvalidIndex;
        // A hit within float rounding of an edge may go either way in float vs double.
        if (cpuHit && cpu.edgeDistance < 1e-5) {
            ++edgeAmbiguous;
            continue;
        }
        ++compared;
        ASSERT_EQ(gpuHit, cpuHit) << "ray " << i << (rays[i].anyHit ? " (any hit)" : " (closest)");
        if (!cpuHit || rays[i].anyHit) continue;
        ++hits;
        EXPECT_EQ(packed.triangles[gpuResult.triangle].sourceIndex, cpu.triangle) << "ray " << i;
        EXPECT_NEAR(gpuResult.t, cpu.t, 1e-4 * cpu.t) << "ray " << i;
    }
    EXPECT_GE(compared, 10000);
    EXPECT_GT(hits, 2000) << "too few hits for the comparison to mean much";
    EXPECT_LT(edgeAmbiguous, 20);
}

TEST_F(BvhTraversalTest, SingleTriangleSceneHasLeafRoot) {
    Scene scene;
    scene.name = "one triangle";
    scene.materials.push_back(Material{});
    scene.vertices = {{{0, 0, 0}, {0, 0, 1}, {}}, {{1, 0, 0}, {0, 0, 1}, {}}, {{0, 1, 0}, {0, 0, 1}, {}}};
    scene.triangles = {{0, 1, 2}};
    scene.triangleMaterial = {0};
    scene.finalize();
    const GpuScene gpuScene(context(), scene);
    EXPECT_EQ(gpuScene.nodeCount(), 1u);
    std::vector<gpu::TraceRay> rays = {{{0.2f, 0.2f, 1.0f}, 1e30f, {0, 0, -1}, 0u},
                                       {{2.0f, 2.0f, 1.0f}, 1e30f, {0, 0, -1}, 0u}};
    const std::vector<gpu::TraceResult> results = TraceKernel(context(), gpuScene).trace(rays).results;
    EXPECT_EQ(results[0].triangle, 0u);
    EXPECT_NEAR(results[0].t, 1.0f, 1e-6f);
    EXPECT_EQ(results[1].triangle, gpu::kInvalidIndex);
}

}  // namespace
}  // namespace huygens
