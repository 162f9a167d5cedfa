// KHR_materials_clearcoat: a clear dielectric layer (IOR 1.5) over a coated or conductor
// material (docs/physics.md "Clear coat"). It reflects with its own Fresnel Mueller
// matrix, roughness and normal, scaled by the coat factor c, and what it lets through
// reaches the base and comes back out: the base's lobes are scaled by the coat's
// transmittance (1 − c R(θ_view)) (1 − c R(θ_light)). Its lobes sit beside the base's in
// lib/materials/coated.glsl: a mirror of its own (kLobeCoatReflection, about the coat's
// normal) and a share of the glossy lobe.
#ifndef HUYGENS_MATERIALS_CLEARCOAT_GLSL
#define HUYGENS_MATERIALS_CLEARCOAT_GLSL
#include "lib/fresnel.glsl"
#include "lib/microfacet.glsl"
#include "lib/materials/material.glsl"

const float kClearcoatIor = 1.5;  // fixed by the extension

#define hasCoat(m) (sceneHas(kSceneFeatureClearcoat) && (m).coat > 0.0)
#define hasCoatGlossy(m) (sceneHas(kSceneFeatureGlossy) && hasCoat(m) && (m).coatAlpha > 0.0)

// The coat's normal on the side of n (the base's shading normal turned to the viewer).
vec3 coatNormalFor(PltMaterial m, vec3 n) {
    if (!hasCoat(m)) return n;
    return dot(n, m.coatNormal) < 0.0 ? -m.coatNormal : m.coatNormal;
}

// The coat's reflection at cosTheta (beam in the Fresnel frame), times the factor.
mat4 coatReflection(PltMaterial m, float cosTheta) {
    return fresnelReflectionMueller(cosTheta, 1.0, vec2(kClearcoatIor, 0.0)) * m.coat;
}
float coatReflectance(PltMaterial m, float cosTheta) {
    return hasCoat(m) ? m.coat * fresnelReflectanceUnpolarized(max(cosTheta, 1e-4), 1.0, vec2(kClearcoatIor, 0.0))
                      : 0.0;
}

// What crosses the coat down to the base and back up, unpolarized.
float coatTransmittance(PltMaterial m, float cosView, float cosLight) {
    return hasCoat(m) ? (1.0 - coatReflectance(m, cosView)) * (1.0 - coatReflectance(m, cosLight)) : 1.0;
}

// The share of the coat's reflection that stays coherent (its mirror).
float coatMirrorFraction(PltMaterial m, float cosIn, float cosOut, float lambda_nm) {
    return m.coatAlpha > 0.0 ? coherentFraction(cosIn, cosOut, m.coatHeightRms_nm, lambda_nm) : 1.0;
}
#endif
