// Diffuse, coated and conductor materials: the layered BSDF of glTF's metallic-roughness
// model, a Lambertian base (lib/materials/diffuse.glsl) under a rough interface
// (lib/materials/interface.glsl), either of which may be absent: diffuse has no
// interface, a conductor no base. Three lobes: the interface's coherent mirror (a delta
// lobe), its incoherent GGX glossy lobe, and the base.
#ifndef HUYGENS_MATERIALS_COATED_GLSL
#define HUYGENS_MATERIALS_COATED_GLSL
#extension GL_EXT_control_flow_attributes : require
#include "lib/beam.glsl"
#include "lib/microfacet.glsl"
#include "lib/sampling.glsl"
#include "lib/materials/diffuse.glsl"
#include "lib/materials/interface.glsl"
#include "lib/materials/lobe.glsl"
#include "lib/materials/material.glsl"

// Probabilities of the mirror, glossy and diffuse lobes (x, y, z; they sum to 1) for a
// viewer at cosView: each lobe's expected share of the reflected energy at the hero
// wavelength, mixed with 10% spread evenly over the lobes that exist at any wavelength,
// so a lobe dark at the hero is still sampled where it is bright at the others.
vec3 lobeProbabilities(PltMaterial m, float cosView, float heroLambda_nm) {
    float specular = hasInterfaceLobes(m) ? interfaceReflectance(m, cosView, heroLambda_nm) : 0.0;
    float mirrorShare = mirrorFraction(m, cosView, cosView, heroLambda_nm);
    float diffuse = hasDiffuseBase(m) ? (1.0 - specular) * sigmoidPolynomial(m.reflectance, heroLambda_nm) : 0.0;
    vec3 energy = vec3(specular * mirrorShare, specular * (1.0 - mirrorShare), diffuse);
    // Which lobes exist: the coherent fraction is largest at long wavelengths.
    vec3 exists = vec3(hasInterfaceLobes(m) && mirrorFraction(m, cosView, cosView, kLambdaMax_nm) > 1e-4 ? 1.0 : 0.0,
                       hasGlossyLobe(m) ? 1.0 : 0.0, hasDiffuseBase(m) ? 1.0 : 0.0);
    float total = dot(energy, vec3(1.0));
    float lobes = dot(exists, vec3(1.0));
    if (lobes == 0.0) return vec3(0.0);
    vec3 even = exists / lobes;
    return total > 1e-8 ? 0.9 * energy / total + 0.1 * even : even;
}

// Solid-angle pdf of the glossy lobe's VNDF sampling of toLight, seen from toViewer.
float glossyLobePdf(PltMaterial m, vec3 n, vec3 toViewer, vec3 toLight) {
    float cosView = dot(n, toViewer);
    vec3 sum = toViewer + toLight;
    if (cosView <= 0.0 || dot(sum, sum) <= 1e-12) return 0.0;
    vec3 h = normalize(sum);
    if (dot(toViewer, h) <= 0.0) return 0.0;
    return ggxG1(ggxLocal(cosView), m.alpha) * ggxD(ggxLocal(dot(n, h)), m.alpha) / (4.0 * cosView);
}

// The glossy lobe's f · cos θ_light without Fresnel: D G2 / (4 cos θ_view).
float glossyFactor(PltMaterial m, vec3 n, vec3 toViewer, vec3 toLight) {
    float cosLight = dot(n, toLight);
    float cosView = dot(n, toViewer);
    if (cosLight <= 0.0 || cosView <= 0.0) return 0.0;
    vec3 h = normalize(toLight + toViewer);
    return ggxD(ggxLocal(dot(n, h)), m.alpha) * ggxG2(ggxLocal(cosView), ggxLocal(cosLight), m.alpha) /
           (4.0 * cosView);
}

// Solid-angle pdf of the non-delta lobes having sampled toLight (what the sample pass
// records for them, and what NEE's MIS compares with). p: lobeProbabilities at the
// viewer's angle.
float coatedPdf(PltMaterial m, vec3 p, vec3 n, vec3 toViewer, vec3 toLight) {
    float pdf = p.z * diffusePdf(n, toLight);
    if (p.y > 0.0) pdf += p.y * glossyLobePdf(m, n, toViewer, toLight);
    return pdf;
}
float coatedPdf(PltMaterial m, vec3 n, vec3 toViewer, vec3 toLight, float heroLambda_nm) {
    return coatedPdf(m, lobeProbabilities(m, max(dot(n, toViewer), 1e-4), heroLambda_nm), n, toViewer, toLight);
}

// `base` (the diffuse base's f · cos) plus the glossy lobe's, per wavelength, for
// unpolarized light with the film taken as incoherent.
vec4 coatedEvaluate(PltMaterial m, vec3 n, vec3 toViewer, vec3 toLight, vec4 lambda_nm, vec4 base) {
    float cosLight = dot(n, toLight);
    float cosView = dot(n, toViewer);
    vec4 value = base;
    if (hasGlossyLobe(m) && cosLight > 0.0) {
        float cosH = max(dot(toLight, normalize(toLight + toViewer)), 1e-4);
        float lobe = glossyFactor(m, n, toViewer, toLight);
        [[dont_unroll]] for (uint i = 0u; i < 4u; ++i)
            value[i] += lobe * interfaceReflectance(m, cosH, lambda_nm[i]) *
                        (1.0 - mirrorFraction(m, cosLight, cosView, lambda_nm[i]));
    }
    return value;
}

// A lobe by u.z (mirror, glossy, base), its direction from u.xy. The mirror's weight is
// set here; the non-delta lobes' weight by the dispatch (materialSample).
LobeSample coatedSample(PltMaterial m, vec3 n, vec3 toViewer, float heroLambda_nm, vec3 u) {
    LobeSample s;
    float cosView = max(dot(n, toViewer), 1e-4);
    vec3 p = lobeProbabilities(m, cosView, heroLambda_nm);
    if (u.z < p.x) {
        s.direction = reflect(-toViewer, n);
        s.pdf = p.x;
        s.lobe = kLobeSpecularReflection | kVertexDelta;
        s.weight = interfaceReflectance(m, cosView, heroLambda_nm) *
                   mirrorFraction(m, cosView, cosView, heroLambda_nm) / p.x;
        return s;
    }
    vec3 t, b;
    orthonormalBasis(n, t, b);
    vec2 uv = u.xy;
    if (u.z < p.x + p.y) {
        vec3 local = vec3(dot(toViewer, t), dot(toViewer, b), cosView);
        vec3 h = localToWorld(ggxSampleVisibleNormal(normalize(local), m.alpha, uv), t, b, n);
        s.direction = reflect(-toViewer, h);
        s.lobe = kLobeGlossyReflection;
    } else {
        s.direction = sampleDiffuse(n, t, b, uv);
        s.lobe = kLobeDiffuse;
    }
    s.pdf = coatedPdf(m, p, n, toViewer, s.direction);  // this p, not computed again
    s.weight = 0.0;
    return s;
}

// The glossy lobe on a beam arriving along beam.frame.direction, toward toViewer: each
// microfacet reflects with the interface's Mueller matrix at the half vector, in the s/p
// frame of the plane through both directions, scaled by D G2 / (4 cos θ_view) and the
// incoherent share 1 − α_c. The beam is left in the outgoing direction with tangent
// `outTangent`; its coherence is the caller's.
void coatedApplyGlossy(inout Beam beam, PltMaterial m, vec3 n, vec3 toViewer, vec4 lambda_nm, float scale,
                       vec3 outTangent) {
    vec3 incoming = beam.frame.direction;
    vec3 toLight = -incoming;
    float lobe = glossyFactor(m, n, toViewer, toLight) * scale;
    vec3 h = normalize(toLight + toViewer);
    float cosH = max(dot(toLight, h), 1e-4);
    float cosLight = dot(n, toLight);
    float cosView = dot(n, toViewer);
    vec3 s = fresnelSDirection(h, incoming);
    beamRotateTo(beam, fresnelPDirection(s, incoming));
    mat4 mm[4];
    [[dont_unroll]] for (uint i = 0u; i < 4u; ++i) {
        float mu = filmCoherence(m, beam, cosH, lambda_nm[i]);
        mm[i] = interfaceReflection(m, cosH, lambda_nm[i], mu) *
                (lobe * (1.0 - mirrorFraction(m, cosLight, cosView, lambda_nm[i])));
    }
    beamApply(beam, mm[0], mm[1], mm[2], mm[3]);
    beam.frame = BeamFrame(toViewer, fresnelPDirection(s, toViewer));
    beamRotateTo(beam, outTangent);
}

// The mirror's Mueller matrix at λ for a beam arriving at cosIn, times `weight`.
mat4 coatedDeltaMueller(PltMaterial m, Beam beam, float cosIn, float lambda_nm, float weight) {
    float mu = filmCoherence(m, beam, cosIn, lambda_nm);
    return interfaceReflection(m, cosIn, lambda_nm, mu) * (weight * mirrorFraction(m, cosIn, cosIn, lambda_nm));
}
#endif
