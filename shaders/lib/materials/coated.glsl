// Diffuse, coated and conductor materials: the layered BSDF of glTF's metallic-roughness
// model, a Lambertian base (lib/materials/diffuse.glsl) under a rough interface
// (lib/materials/interface.glsl), either of which may be absent: diffuse has no
// interface, a conductor no base; over both may lie a clear coat
// (lib/materials/clearcoat.glsl). Four lobes: the coat's mirror and the interface's
// coherent mirror (delta lobes), the incoherent GGX glossy lobe of either (the same s/p
// frame at the half vector, so one lobe whose share of each is sampled apart), and the
// base.
#ifndef HUYGENS_MATERIALS_COATED_GLSL
#define HUYGENS_MATERIALS_COATED_GLSL
#extension GL_EXT_control_flow_attributes : require
#include "lib/beam.glsl"
#include "lib/microfacet.glsl"
#include "lib/sampling.glsl"
#include "lib/materials/clearcoat.glsl"
#include "lib/materials/diffuse.glsl"
#include "lib/materials/interface.glsl"
#include "lib/materials/lobe.glsl"
#include "lib/materials/material.glsl"

// Selection probabilities of the lobes at the hero wavelength (they sum to 1): each
// lobe's expected share of the reflected energy, mixed with 10% spread evenly over the
// lobes that exist at any wavelength, so a lobe dark at the hero is still sampled where
// it is bright at the others; and the coat's share of the glossy lobe's sampling.
struct LobeChoice {
    float coatMirror;
    float mirror;
    float glossy;
    float diffuse;
    float coatGlossyShare;  // of `glossy`: sample the coat's GGX, else the interface's
    // The interface's reflectance at the viewer's angle and the hero (interfaceReflectance),
    // which the choice weighs and the sampled mirror or grating order is weighted by: one
    // inlined copy of the interface's Fresnel and film code for all of them.
    float viewReflectance;
};

#define hasBaseInterface(m) (isConductor(m) || (isCoated(m) && ((m).specularWeight > 0.0 || (m).filmFactor > 0.0)))

LobeChoice lobeProbabilities(PltMaterial m, vec3 n, vec3 toViewer, float heroLambda_nm) {
    float cosView = max(dot(n, toViewer), 1e-4);
    float cosViewCoat = max(dot(coatNormalFor(m, n), toViewer), 1e-4);
    float coat = coatReflectance(m, cosViewCoat);
    float coatMirrorShare = coatMirrorFraction(m, cosViewCoat, cosViewCoat, heroLambda_nm);
    float below = 1.0 - coat;  // into the base (out again is not known yet)
    float viewReflectance = interfaceReflectance(m, cosView, heroLambda_nm);
    float specular = hasBaseInterface(m) ? viewReflectance : 0.0;
    float mirrorShare = mirrorFraction(m, cosView, cosView, heroLambda_nm);
    float diffuse = hasDiffuseBase(m) ? below * (1.0 - specular) * sigmoidPolynomial(m.reflectance, heroLambda_nm) : 0.0;
    float baseGlossy = below * specular * (1.0 - mirrorShare), coatGlossy = coat * (1.0 - coatMirrorShare);
    vec4 energy = vec4(coat * coatMirrorShare, below * specular * mirrorShare, baseGlossy + coatGlossy, diffuse);
    // Which lobes exist: the coherent fractions are largest at long wavelengths.
    vec4 exists = vec4(hasCoat(m) && coatMirrorFraction(m, cosViewCoat, cosViewCoat, kLambdaMax_nm) > 1e-4 ? 1.0 : 0.0,
                       hasBaseInterface(m) && mirrorFraction(m, cosView, cosView, kLambdaMax_nm) > 1e-4 ? 1.0 : 0.0,
                       hasGlossyLobe(m) ? 1.0 : 0.0, hasDiffuseBase(m) ? 1.0 : 0.0);
    float total = dot(energy, vec4(1.0));
    float lobes = dot(exists, vec4(1.0));
    LobeChoice p;
    vec4 chosen = lobes == 0.0 ? vec4(0.0) : total > 1e-8 ? 0.9 * energy / total + 0.1 * exists / lobes : exists / lobes;
    p.coatMirror = chosen.x;
    p.mirror = chosen.y;
    p.glossy = chosen.z;
    p.diffuse = chosen.w;
    bool baseHasGlossy = m.alpha > 0.0 && hasBaseInterface(m);
    float glossySum = baseGlossy + coatGlossy;
    p.coatGlossyShare = !hasCoatGlossy(m) ? 0.0
                        : !baseHasGlossy  ? 1.0
                        : glossySum > 1e-8 ? 0.9 * coatGlossy / glossySum + 0.05
                                           : 0.5;
    p.viewReflectance = viewReflectance;
    return p;
}

// Solid-angle pdf of VNDF sampling of toLight for GGX α about n, seen from toViewer.
float glossyLobePdf(float alpha, vec3 n, vec3 toViewer, vec3 toLight) {
    float cosView = dot(n, toViewer);
    vec3 sum = toViewer + toLight;
    if (cosView <= 0.0 || dot(sum, sum) <= 1e-12) return 0.0;
    vec3 h = normalize(sum);
    if (dot(toViewer, h) <= 0.0) return 0.0;
    return ggxG1(ggxLocal(cosView), alpha) * ggxD(ggxLocal(dot(n, h)), alpha) / (4.0 * cosView);
}

// A GGX lobe's f · cos θ_light without Fresnel: D G2 / (4 cos θ_view).
float glossyFactor(float alpha, vec3 n, vec3 toViewer, vec3 toLight) {
    float cosLight = dot(n, toLight);
    float cosView = dot(n, toViewer);
    if (cosLight <= 0.0 || cosView <= 0.0) return 0.0;
    vec3 h = normalize(toLight + toViewer);
    return ggxD(ggxLocal(dot(n, h)), alpha) * ggxG2(ggxLocal(cosView), ggxLocal(cosLight), alpha) / (4.0 * cosView);
}

// The glossy lobe's pdf: the coat's and the interface's VNDF sampling, mixed.
float glossyMixturePdf(PltMaterial m, LobeChoice p, vec3 n, vec3 toViewer, vec3 toLight) {
    float pdf = p.coatGlossyShare > 0.0 ? p.coatGlossyShare * glossyLobePdf(m.coatAlpha, coatNormalFor(m, n), toViewer, toLight)
                                        : 0.0;
    if (p.coatGlossyShare < 1.0) pdf += (1.0 - p.coatGlossyShare) * glossyLobePdf(m.alpha, n, toViewer, toLight);
    return pdf;
}

// Solid-angle pdf of the non-delta lobes having sampled toLight (what the sample pass
// records for them, and what NEE's MIS compares with).
float coatedPdf(PltMaterial m, LobeChoice p, vec3 n, vec3 toViewer, vec3 toLight) {
    float pdf = p.diffuse * diffusePdf(n, toLight);
    // Without the feature every α is 0 and p.glossy is 0 exactly.
    if (sceneHas(kSceneFeatureGlossy) && p.glossy > 0.0) pdf += p.glossy * glossyMixturePdf(m, p, n, toViewer, toLight);
    return pdf;
}

// The glossy lobe's two parts without Fresnel and coherent share: the interface's (x,
// under the coat's transmittance) and the coat's (y), for toLight seen from toViewer.
vec2 glossyParts(PltMaterial m, vec3 n, vec3 toViewer, vec3 toLight) {
    float cosLight = dot(n, toLight), cosView = dot(n, toViewer);
    float base = sceneHas(kSceneFeatureGlossy) && m.alpha > 0.0 && hasBaseInterface(m)
                     ? glossyFactor(m.alpha, n, toViewer, toLight) * coatTransmittance(m, cosView, cosLight)
                     : 0.0;
    float coat = hasCoatGlossy(m) ? glossyFactor(m.coatAlpha, coatNormalFor(m, n), toViewer, toLight) : 0.0;
    return vec2(base, coat);
}

// `base` (the diffuse base's f · cos) plus the glossy lobe's, per wavelength, for
// unpolarized light with the film taken as incoherent.
vec4 coatedEvaluate(PltMaterial m, vec3 n, vec3 toViewer, vec3 toLight, vec4 lambda_nm, vec4 base) {
    float cosLight = dot(n, toLight);
    float cosView = dot(n, toViewer);
    vec4 value = base;
    if (hasGlossyLobe(m) && cosLight > 0.0) {
        float cosH = max(dot(toLight, normalize(toLight + toViewer)), 1e-4);
        vec2 lobe = glossyParts(m, n, toViewer, toLight);
        vec3 nc = coatNormalFor(m, n);
        float coatCosLight = dot(nc, toLight), coatCosView = dot(nc, toViewer);
        float coat = lobe.y * coatReflectance(m, cosH);
        [[dont_unroll]] for (uint i = 0u; i < 4u; ++i)
            value[i] += lobe.x * interfaceReflectance(m, cosH, lambda_nm[i]) *
                            (1.0 - mirrorFraction(m, cosLight, cosView, lambda_nm[i])) +
                        coat * (1.0 - coatMirrorFraction(m, coatCosLight, coatCosView, lambda_nm[i]));
    }
    return value;
}

// A lobe by u.z (coat mirror, mirror, glossy, base), its direction from u.xy. The
// mirrors' weight is set here; the non-delta lobes' weight by the dispatch
// (materialSample).
LobeSample coatedSample(PltMaterial m, LobeChoice p, vec3 n, vec3 toViewer, float heroLambda_nm, vec3 u) {
    LobeSample s;
    float cosView = max(dot(n, toViewer), 1e-4);
    vec3 nc = coatNormalFor(m, n);
    if (u.z < p.coatMirror) {
        float cosCoat = max(dot(nc, toViewer), 1e-4);
        s.direction = reflect(-toViewer, nc);
        s.pdf = p.coatMirror;
        s.lobe = kLobeCoatReflection | kVertexDelta;
        s.weight = coatReflectance(m, cosCoat) * coatMirrorFraction(m, cosCoat, cosCoat, heroLambda_nm) / p.coatMirror;
        return s;
    }
    if (u.z < p.coatMirror + p.mirror) {
        s.direction = reflect(-toViewer, n);
        s.pdf = p.mirror;
        s.lobe = kLobeSpecularReflection | kVertexDelta;
        s.weight = p.viewReflectance * mirrorFraction(m, cosView, cosView, heroLambda_nm) *
                   coatTransmittance(m, cosView, cosView) / p.mirror;
        return s;
    }
    vec2 uv = u.xy;
    float glossyEnd = p.coatMirror + p.mirror + p.glossy;
    if (u.z < glossyEnd) {
        // Which GGX: the coat's for the first coatGlossyShare of the lobe's u.z range.
        bool coatLobe = u.z < p.coatMirror + p.mirror + p.glossy * p.coatGlossyShare;
        vec3 lobeNormal = coatLobe ? nc : n;
        float alpha = coatLobe ? m.coatAlpha : m.alpha;
        vec3 t, b;
        orthonormalBasis(lobeNormal, t, b);
        vec3 local = vec3(dot(toViewer, t), dot(toViewer, b), max(dot(lobeNormal, toViewer), 1e-4));
        vec3 h = localToWorld(ggxSampleVisibleNormal(normalize(local), alpha, uv), t, b, lobeNormal);
        s.direction = reflect(-toViewer, h);
        s.lobe = kLobeGlossyReflection;
    } else {
        vec3 t, b;
        orthonormalBasis(n, t, b);
        s.direction = sampleDiffuse(n, t, b, uv);
        s.lobe = kLobeDiffuse;
    }
    s.pdf = coatedPdf(m, p, n, toViewer, s.direction);  // this p, not computed again
    s.weight = 0.0;
    return s;
}

// The glossy lobe on a beam arriving along beam.frame.direction, toward toViewer: each
// microfacet reflects with the interface's (or the coat's) Mueller matrix at the half
// vector, in the s/p frame of the plane through both directions, scaled by
// D G2 / (4 cos θ_view) and the incoherent share 1 − α_c. The beam is left in the
// outgoing direction with tangent `outTangent`; its coherence is the caller's.
void coatedApplyGlossy(inout Beam beam, PltMaterial m, vec3 n, vec3 toViewer, vec4 lambda_nm, float scale,
                       vec3 outTangent) {
    vec3 incoming = beam.frame.direction;
    vec3 toLight = -incoming;
    vec2 lobe = glossyParts(m, n, toViewer, toLight) * scale;
    vec3 h = normalize(toLight + toViewer);
    float cosH = max(dot(toLight, h), 1e-4);
    float cosLight = dot(n, toLight);
    float cosView = dot(n, toViewer);
    vec3 nc = coatNormalFor(m, n);
    float coatCosLight = dot(nc, toLight), coatCosView = dot(nc, toViewer);
    vec3 s = fresnelSDirection(h, incoming);
    beamRotateTo(beam, fresnelPDirection(s, incoming));
    mat4 coat = hasCoatGlossy(m) ? coatReflection(m, cosH) * lobe.y : mat4(0.0);
    mat4 mm[4];
    [[dont_unroll]] for (uint i = 0u; i < 4u; ++i) {
        float mu = filmCoherence(m, beam, cosH, lambda_nm[i]);
        mat4 value = interfaceReflection(m, cosH, lambda_nm[i], mu) *
                         (lobe.x * (1.0 - mirrorFraction(m, cosLight, cosView, lambda_nm[i]))) +
                     coat * (1.0 - coatMirrorFraction(m, coatCosLight, coatCosView, lambda_nm[i]));
        setWavelengthMueller(mm, i, value);
    }
    beamApply(beam, mm[0], mm[1], mm[2], mm[3]);
    beam.frame = BeamFrame(toViewer, fresnelPDirection(s, toViewer));
    beamRotateTo(beam, outTangent);
}

// A mirror's Mueller matrix at λ for a beam arriving at cosIn (about the lobe's own
// normal), times `weight`: the coat's, or the interface's under the coat.
mat4 coatedDeltaMueller(PltMaterial m, Beam beam, float cosIn, float lambda_nm, float weight, uint lobe) {
    if (hasCoat(m) && lobeKind(lobe) == kLobeCoatReflection)
        return coatReflection(m, cosIn) * (weight * coatMirrorFraction(m, cosIn, cosIn, lambda_nm));
    float mu = filmCoherence(m, beam, cosIn, lambda_nm);
    return interfaceReflection(m, cosIn, lambda_nm, mu) *
           (weight * mirrorFraction(m, cosIn, cosIn, lambda_nm) * coatTransmittance(m, cosIn, cosIn));
}
#endif
