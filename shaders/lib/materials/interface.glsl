// The interface at the top of every material but the diffuse one: a conductor
// (lib/materials/conductor.glsl) or a dielectric, the dielectric optionally under a thin
// film (lib/materials/thin_film_layer.glsl), scaled by KHR_materials_specular except on
// glass. A rough interface (glTF roughness) reflects its coherent fraction
// α_c(λ, θi, θo) as a mirror and the rest as a GGX glossy lobe (lib/microfacet.glsl);
// below kGlossyMinAlpha the whole interface is a mirror.
#ifndef HUYGENS_MATERIALS_INTERFACE_GLSL
#define HUYGENS_MATERIALS_INTERFACE_GLSL
#include "lib/fresnel.glsl"
#include "lib/microfacet.glsl"
#include "lib/materials/conductor.glsl"
#include "lib/materials/material.glsl"
#include "lib/materials/thin_film_layer.glsl"

// The interface's Mueller matrix for reflection at cosTheta (beam in the Fresnel frame).
// mu: the film's mutual coherence (filmCoherence).
// One Fresnel call for both kinds of interface, with the index chosen first: each inlined
// copy of the Fresnel code costs lavapipe translation time at every start.
mat4 interfaceReflection(PltMaterial m, float cosTheta, float lambda_nm, float mu) {
    bool conductor = conductorInterface(m);
    mat4 bare = fresnelReflectionMueller(cosTheta, 1.0, conductor ? conductorIndex(m, lambda_nm) : vec2(m.ior, 0.0));
    if (conductor) return bare;
    bare = filmLayerReflection(m, bare, cosTheta, lambda_nm, mu);
    return isGlass(m) ? bare : bare * m.specularWeight;
}

// Unpolarized reflectance of the interface, with the film taken as incoherent (μ = 0):
// the energy shares behind the diffuse base's transmission, the lobe choice, Russian
// roulette and the response target. A small part of interfaceReflection's code: every
// inlined copy of the Mueller version costs llvmpipe seconds of compile time
// (docs/performance.md "Shader compile time").
float interfaceReflectance(PltMaterial m, float cosTheta, float lambda_nm) {
    bool conductor = conductorInterface(m);
    float bare =
        fresnelReflectanceUnpolarized(cosTheta, 1.0, conductor ? conductorIndex(m, lambda_nm) : vec2(m.ior, 0.0));
    if (conductor) return bare;
    bare = filmLayerReflectance(m, bare, cosTheta, lambda_nm);
    return isGlass(m) ? bare : bare * m.specularWeight;
}

// The share of a rough interface's reflection that stays coherent (the mirror lobe).
float mirrorFraction(PltMaterial m, float cosIn, float cosOut, float lambda_nm) {
    return m.alpha > 0.0 ? coherentFraction(cosIn, cosOut, m.heightRms_nm, lambda_nm) : 1.0;
}

// GGX with isotropic α needs only cosines: the local vector with the given z.
vec3 ggxLocal(float cosTheta) { return vec3(sqrt(max(0.0, 1.0 - cosTheta * cosTheta)), 0.0, cosTheta); }
#endif
