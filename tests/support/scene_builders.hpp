// Small hand-built scenes for the end-to-end tests: quads and the plain materials.
#pragma once
#include <cmath>
#include <cstdint>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include "huygens/scene.hpp"

namespace huygens::testing {

// Appends an axis-aligned quad facing `normal` (winding follows the normal).
inline void addQuad(Scene& scene, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d, glm::vec3 normal,
                    std::uint32_t material) {
    const auto base = static_cast<std::uint32_t>(scene.vertices.size());
    for (glm::vec3 p : {a, b, c, d}) scene.vertices.push_back({p, normal, {}});
    const bool ccw = glm::dot(glm::cross(b - a, c - a), normal) > 0.0f;
    if (ccw)
        scene.triangles.insert(scene.triangles.end(), {{base, base + 1, base + 2}, {base, base + 2, base + 3}});
    else
        scene.triangles.insert(scene.triangles.end(), {{base, base + 2, base + 1}, {base, base + 3, base + 2}});
    scene.triangleMaterial.insert(scene.triangleMaterial.end(), {material, material});
}

// Appends a UV sphere (24 rings, 48 segments) with smooth normals.
inline void addSphere(Scene& scene, glm::vec3 centre, float radius, std::uint32_t material) {
    const int rings = 24, segments = 48;
    const auto first = static_cast<std::uint32_t>(scene.vertices.size());
    for (int r = 0; r <= rings; ++r)
        for (int s = 0; s <= segments; ++s) {
            const float theta = glm::pi<float>() * r / rings, phi = glm::two_pi<float>() * s / segments;
            const glm::vec3 n{std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi)};
            scene.vertices.push_back({centre + radius * n, n, {}});
        }
    for (int r = 0; r < rings; ++r)
        for (int s = 0; s < segments; ++s) {
            const std::uint32_t a = first + r * (segments + 1) + s, b = a + 1, c = a + segments + 1, d = c + 1;
            if (r != 0) scene.triangles.push_back({a, c, b}), scene.triangleMaterial.push_back(material);
            if (r != rings - 1) scene.triangles.push_back({b, c, d}), scene.triangleMaterial.push_back(material);
        }
}

// A Lambertian glTF material (rough dielectric, KHR_materials_specular factor 0).
// What the closed-form tests at one viewing angle look through: an orthographic camera
// at +z looking down −z (every pixel sees along the same direction), half-height ymag,
// and a uniform sky of radiance 1. Finalizes the scene.
inline void underUniformSkyFromAbove(Scene& scene, float ymag = 1.0f, float height = 3.0f) {
    Camera camera;
    camera.name = "orthographic";
    camera.projection = Projection::Orthographic;
    camera.ymag = ymag;
    camera.worldFromCamera[3] = glm::vec4(0.0f, 0.0f, height, 1.0f);
    scene.cameras = {camera};
    scene.environment = Environment::constant(glm::vec3(1.0f));
    scene.finalize();
}

inline Material diffuseMaterial(glm::vec3 albedo) {
    Material m;
    m.baseColorFactor = glm::vec4(albedo, 1.0f);
    m.metallicFactor = 0.0f;
    m.roughnessFactor = 1.0f;
    m.specularFactor = 0.0f;
    return m;
}

// A black surface emitting white (D65, luminance 1) times `strength`.
inline Material blackEmitter(float strength = 1.0f) {
    Material m = diffuseMaterial(glm::vec3(0.0f));
    m.emissiveFactor = glm::vec3(1.0f);
    m.emissiveStrength = strength;
    return m;
}

// A silvered, smooth 1.6 µm sinusoidal phase grating (orders up to ±3; in a glTF file,
// docs/physics/coherence_and_gratings.md "glTF extras schema").
inline Material silverGrating() {
    Material m;
    m.name = "grating";
    m.baseColorFactor = glm::vec4(0.95f, 0.95f, 0.95f, 1.0f);
    m.metallicFactor = 1.0f;
    m.roughnessFactor = 0.0f;
    m.grating = Grating{1.6f, GratingProfile::Sinusoidal, 1.84f, 3};
    return m;
}

}  // namespace huygens::testing
