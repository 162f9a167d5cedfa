// GGX (Trowbridge–Reitz) microfacets and the coherent fraction of a rough surface
// (docs/physics/spectrum.md "GGX microfacets"). Local frame: the macro-normal is +z, wo
// points away from the surface (towards the viewer / source it came from), wi is the
// scattered direction, both unit. Fresnel is not included here.
#ifndef HUYGENS_MICROFACET_GLSL
#define HUYGENS_MICROFACET_GLSL

#include "lib/sampling.glsl"
#include "shared/spectral_constants.h"

// Below this α the caller should treat the lobe as a delta (mirror); α is clamped to it.
const float kGgxMinAlpha = 1.0e-3;

// glTF roughness → GGX α = roughness² (glTF 2.0 spec, appendix B).
float ggxAlphaFromRoughness(float roughness) {
    return max(roughness * roughness, kGgxMinAlpha);
}

// D(h) = α² / (π (cos²θh (α² − 1) + 1)²), written as 1 / (π α² ((x² + y²)/α² + z²)²) for
// a unit h so it keeps float precision near the peak. 0 below the surface.
float ggxD(vec3 h, float alpha) {
    if (h.z <= 0.0) return 0.0;
    const float a2 = alpha * alpha;
    const float t = (h.x * h.x + h.y * h.y) / a2 + h.z * h.z;
    return 1.0 / (kPi * a2 * t * t);
}

// Smith Λ(w) = (√(1 + α² tan²θ) − 1) / 2, as q / (2(√(1 + q) + 1)) with q = α² tan²θ
// (no cancellation at small q). Grazing (w.z = 0): infinite.
float ggxLambda(vec3 w, float alpha) {
    const float z2 = w.z * w.z;
    if (z2 <= 0.0) return 1.0e30;
    const float q = alpha * alpha * (w.x * w.x + w.y * w.y) / z2;
    return q / (2.0 * (sqrt(1.0 + q) + 1.0));
}

// G1(w) = 1 / (1 + Λ(w)): the visible fraction of microfacets seen from w.
float ggxG1(vec3 w, float alpha) { return 1.0 / (1.0 + ggxLambda(w, alpha)); }

// Height-correlated masking–shadowing for reflection (Heitz, "Understanding the Masking-Shadowing
// Function in Microfacet-Based BRDFs", JCGT 3(2) 2014, sec. 6):
// G2 = 1 / (1 + Λ(wo) + Λ(wi)); 0 unless both directions are above the surface.
float ggxG2(vec3 wo, vec3 wi, float alpha) {
    if (wo.z <= 0.0 || wi.z <= 0.0) return 0.0;
    return 1.0 / (1.0 + ggxLambda(wo, alpha) + ggxLambda(wi, alpha));
}

// Visible normals from wo (Heitz, "Sampling the GGX Distribution of Visible Normals",
// JCGT 7(4) 2018, listing 1): stretch wo to the α = 1 configuration, sample the
// projected hemisphere, unstretch. Needs wo.z > 0. Density: ggxVisibleNormalPdf.
vec3 ggxSampleVisibleNormal(vec3 wo, float alpha, vec2 u) {
    const vec3 vh = normalize(vec3(alpha * wo.x, alpha * wo.y, wo.z));
    const float lensq = vh.x * vh.x + vh.y * vh.y;
    vec3 t1 = vec3(1.0, 0.0, 0.0);
    if (lensq > 0.0) t1 = vec3(-vh.y, vh.x, 0.0) * inversesqrt(lensq);
    const vec3 t2 = cross(vh, t1);
    const float r = sqrt(u.x);
    const float phi = 2.0 * kPi * u.y;
    const float p1 = r * cos(phi);
    const float s = 0.5 * (1.0 + vh.z);
    const float p2 = (1.0 - s) * sqrt(max(0.0, 1.0 - p1 * p1)) + s * r * sin(phi);
    const vec3 nh = p1 * t1 + p2 * t2 + sqrt(max(0.0, 1.0 - p1 * p1 - p2 * p2)) * vh;
    return normalize(vec3(alpha * nh.x, alpha * nh.y, max(0.0, nh.z)));
}

// D_wo(h) = G1(wo) max(0, wo·h) D(h) / cos θo, per steradian of h.
float ggxVisibleNormalPdf(vec3 wo, vec3 h, float alpha) {
    if (wo.z <= 0.0) return 0.0;
    return ggxG1(wo, alpha) * max(0.0, dot(wo, h)) * ggxD(h, alpha) / wo.z;
}

// Density of wi = reflect(−wo, h) with h from ggxSampleVisibleNormal, per steradian of
// wi: D_wo(h) / (4 |wo·h|) = G1(wo) D(h) / (4 cos θo), h = normalize(wo + wi). Defined on
// the whole sphere (it integrates to 1 there): directions below the surface are sampled
// too, and the caller discards them (their sample weight is 0).
float ggxReflectionPdf(vec3 wo, vec3 wi, float alpha) {
    const vec3 sum = wo + wi;
    if (wo.z <= 0.0 || dot(sum, sum) <= 0.0) return 0.0;
    const vec3 h = normalize(sum);
    if (dot(wo, h) <= 0.0) return 0.0;
    return ggxG1(wo, alpha) * ggxD(h, alpha) / (4.0 * wo.z);
}

// Specular BRDF without Fresnel: f = D(h) G2(wo, wi) / (4 cos θo cos θi); 0 unless both
// directions are above the surface.
float ggxReflectionBrdf(vec3 wo, vec3 wi, float alpha) {
    if (wo.z <= 0.0 || wi.z <= 0.0) return 0.0;
    const vec3 h = normalize(wo + wi);
    return ggxD(h, alpha) * ggxG2(wo, wi, alpha) / (4.0 * wo.z * wi.z);
}

// f cos θi / pdf for a VNDF-sampled wi = G2(wo, wi) / G1(wo) ∈ [0, 1]: never gains energy.
float ggxReflectionSampleWeight(vec3 wo, vec3 wi, float alpha) {
    if (wo.z <= 0.0 || wi.z <= 0.0) return 0.0;
    return ggxG2(wo, wi, alpha) / ggxG1(wo, alpha);
}

// ---- coherent (specular) part of a rough surface ------------------------------------

// RMS height σ from glTF roughness: a Gaussian surface with correlation length ℓ has RMS
// slope m = 2σ/ℓ; taking GGX α ≈ m (equal peak D(n) = 1/(πα²)) gives σ = α ℓ / 2 with
// α = roughness² unclamped (roughness 0 → σ 0, a perfect mirror).
float roughnessToHeightRms_nm(float roughness) {
    const float alpha = roughness * roughness;
    return 0.5 * alpha * kSurfaceCorrelationLength_um * 1000.0;
}

// Coherent fraction (Beckmann–Kirchhoff / Davies): α_c = exp(−[(|cos θi| + |cos θo|) σ k]²),
// k = 2π/λ. 1 for a smooth surface, → 0 as σ grows past λ; increases with λ.
float coherentFraction(float cosThetaI, float cosThetaO, float sigma_nm, float lambda_nm) {
    const float phase = (abs(cosThetaI) + abs(cosThetaO)) * sigma_nm * (2.0 * kPi / lambda_nm);
    return exp(-phase * phase);
}

#endif
