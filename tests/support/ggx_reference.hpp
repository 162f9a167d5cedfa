// Independent GGX (Trowbridge–Reitz) in the textbook tan θ form, for tests that check
// the shaders' microfacet code (tests/physics/spectrum_test.cpp) and the glossy lobes
// rendered end to end (tests/passes/plt_test.cpp). Local frame: the normal is +z.
#pragma once

#include <cmath>
#include <numbers>

#include <glm/glm.hpp>

namespace huygens::testing {

// Inputs come from float vectors, unit only to ~1e-7:
// normalised here so 1 − cos²θ keeps its precision near the peak.
inline double ggxD(const glm::dvec3& hIn, double a) {
    const glm::dvec3 h = glm::normalize(hIn);
    if (h.z <= 0) return 0;
    const double c2 = h.z * h.z, tan2 = (1 - c2) / c2;
    return 1.0 / (std::numbers::pi * a * a * c2 * c2 * std::pow(1 + tan2 / (a * a), 2));
}
inline double ggxLambda(const glm::dvec3& wIn, double a) {
    const glm::dvec3 w = glm::normalize(wIn);
    const double c2 = w.z * w.z, tan2 = (1 - c2) / c2;
    return 0.5 * (-1.0 + std::sqrt(1.0 + a * a * tan2));
}
inline double ggxG1(const glm::dvec3& w, double a) { return 1.0 / (1.0 + ggxLambda(w, a)); }
inline double ggxG2(const glm::dvec3& wo, const glm::dvec3& wi, double a) {
    if (wo.z <= 0 || wi.z <= 0) return 0;
    return 1.0 / (1.0 + ggxLambda(wo, a) + ggxLambda(wi, a));
}

}  // namespace huygens::testing
