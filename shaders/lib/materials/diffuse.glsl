// The Lambertian base: the whole of a diffuse material, and the layer under a coated
// interface and under partly transmissive glass (seen from its front). Depolarizing:
// its reflectance is the uplifted base colour, and light reaching it from above has
// crossed the interface twice. Applied to a beam by the dispatch (materialApplyScatter),
// once for every kind.
#ifndef HUYGENS_MATERIALS_DIFFUSE_GLSL
#define HUYGENS_MATERIALS_DIFFUSE_GLSL
#include "lib/sampling.glsl"
#include "lib/materials/clearcoat.glsl"
#include "lib/materials/interface.glsl"
#include "lib/materials/material.glsl"

vec4 diffuseReflectance(PltMaterial m, vec4 lambda_nm) { return sigmoidPolynomial4(m.reflectance, lambda_nm); }

// f · cos θ_light of the base per wavelength. Under an interface (and a clear coat) it
// sees light that crossed each twice: (1 − R_in)(1 − R_out), R at the macro-normal.
vec4 diffuseFactor(PltMaterial m, float cosLight, float cosView, vec4 lambda_nm) {
    vec4 factor = diffuseReflectance(m, lambda_nm) * (kInvPi * max(cosLight, 0.0)) *
                  coatTransmittance(m, max(cosView, 1e-4), max(cosLight, 1e-4));
    if (isGlass(m)) factor *= 1.0 - m.transmission;
    if (isCoated(m) || isGlass(m)) {
        // One loop over (wavelength, crossing): the interface is a lot of code, and each
        // unrolled copy costs llvmpipe compile time (docs/performance.md).
        [[dont_unroll]] for (uint k = 0u; k < 8u; ++k) {
            float cosTheta = max(k < 4u ? cosLight : cosView, 1e-4);
            factor[k & 3u] *= 1.0 - interfaceReflectance(m, cosTheta, lambda_nm[k & 3u]);
        }
    }
    return factor;
}

// The base's sampling (cosine-weighted about n, in the frame t, b, n) and its density.
vec3 sampleDiffuse(vec3 n, vec3 t, vec3 b, vec2 u) { return localToWorld(sampleCosineHemisphere(u), t, b, n); }
float diffusePdf(vec3 n, vec3 toLight) { return cosineHemispherePdf(dot(n, toLight)); }
#endif
