#include "traversal_scene.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/constants.hpp>

namespace huygens::bench {

Scene makeTraversalScene(int targetTriangles) {
    Scene scene;
    scene.name = "bench-terrain-spheres";
    scene.materials.push_back(Material{});
    scene.materials[0].metallicFactor = 0.0f;
    auto addTriangle = [&](glm::vec3 a, glm::vec3 b, glm::vec3 c) {
        const auto base = static_cast<std::uint32_t>(scene.vertices.size());
        const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
        for (glm::vec3 p : {a, b, c}) scene.vertices.push_back({p, n, glm::vec2(0.0f)});
        scene.triangles.push_back({base, base + 1, base + 2});
        scene.triangleMaterial.push_back(0);
    };
    // Terrain: half of the budget.
    const int side = int(std::sqrt(targetTriangles / 4.0));
    auto height = [](float x, float z) {
        return 0.3f * std::sin(3.1f * x) * std::cos(2.3f * z) + 0.1f * std::sin(17.0f * x * z);
    };
    for (int j = 0; j < side; ++j)
        for (int i = 0; i < side; ++i) {
            const float x0 = -5.0f + 10.0f * i / side, x1 = -5.0f + 10.0f * (i + 1) / side;
            const float z0 = -5.0f + 10.0f * j / side, z1 = -5.0f + 10.0f * (j + 1) / side;
            const glm::vec3 a{x0, height(x0, z0), z0}, b{x1, height(x1, z0), z0};
            const glm::vec3 c{x1, height(x1, z1), z1}, d{x0, height(x0, z1), z1};
            addTriangle(a, d, c);
            addTriangle(a, c, b);
        }
    // Spheres: UV spheres of 32x16 quads, on a grid above the terrain.
    const int spheres = std::max(1, (targetTriangles - int(scene.triangles.size())) / (32 * 16 * 2));
    const int grid = int(std::ceil(std::sqrt(double(spheres))));
    for (int s = 0; s < spheres; ++s) {
        const glm::vec3 center{-4.0f + 8.0f * (s % grid + 0.5f) / grid, 0.8f, -4.0f + 8.0f * (s / grid + 0.5f) / grid};
        const float radius = 3.0f / grid;
        auto point = [&](int u, int v) {
            const float phi = glm::two_pi<float>() * u / 32, theta = glm::pi<float>() * v / 16;
            return center + radius * glm::vec3(std::sin(theta) * std::cos(phi), std::cos(theta),
                                               std::sin(theta) * std::sin(phi));
        };
        for (int v = 0; v < 16; ++v)
            for (int u = 0; u < 32; ++u) {
                addTriangle(point(u, v), point(u + 1, v), point(u + 1, v + 1));
                addTriangle(point(u, v), point(u + 1, v + 1), point(u, v + 1));
            }
    }
    scene.finalize();
    return scene;
}

}  // namespace huygens::bench
