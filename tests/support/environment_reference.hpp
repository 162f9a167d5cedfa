// An independent integral over an environment map, for the end-to-end checks of the
// environment light: the radiance a white Lambertian surface reflects.
#pragma once
#include <cmath>
#include <numbers>

#include <glm/glm.hpp>

#include "huygens/scene.hpp"

namespace huygens::testing {

// (1/π) ∫ L(ω) max(n·ω, 0) dω over the map (texel directions as include/huygens/scene.hpp
// defines them, rotation included), by a kSub x kSub quadrature inside every texel.
inline glm::dvec3 lambertianRadiance(const Environment& env, glm::dvec3 normal) {
    constexpr int kSub = 6;
    const double dTheta = std::numbers::pi / env.height / kSub, dPhi = 2.0 * std::numbers::pi / env.width / kSub;
    const double rotation = env.rotation_deg * std::numbers::pi / 180.0;
    glm::dvec3 sum(0.0);
    for (int v = 0; v < env.height; ++v)
        for (int u = 0; u < env.width; ++u) {
            const glm::dvec3 radiance =
                glm::dvec3(env.radiance[std::size_t(v) * env.width + u]) * double(env.intensity);
            for (int i = 0; i < kSub; ++i)
                for (int j = 0; j < kSub; ++j) {
                    const double theta = (v + (i + 0.5) / kSub) * std::numbers::pi / env.height;
                    const double phi = 2.0 * std::numbers::pi * ((u + (j + 0.5) / kSub) / env.width - 0.5) + rotation;
                    const glm::dvec3 d{std::sin(theta) * std::sin(phi), std::cos(theta),
                                       -std::sin(theta) * std::cos(phi)};
                    const double cosine = glm::dot(d, normal);
                    if (cosine > 0.0) sum += radiance * cosine * std::sin(theta) * dTheta * dPhi;
                }
        }
    return sum / std::numbers::pi;
}

}  // namespace huygens::testing
