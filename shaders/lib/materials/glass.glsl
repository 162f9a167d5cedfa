// Glass (KHR_materials_transmission): its index, the media on either side, and the rough
// interface (docs/physics.md "Rough glass"). A rough glass surface splits like the other
// rough interfaces: a coherent part (the mirror and the refraction, delta lobes) and an
// incoherent part scattered by GGX microfacets into a glossy reflection and a glossy
// transmission (Walter et al. 2007, "Microfacet Models for Refraction through Rough
// Surfaces"), each with the Fresnel Mueller matrix at its microfacet normal. Partly
// transmissive glass (t < 1) has the diffuse base under its front for the rest.
#ifndef HUYGENS_MATERIALS_GLASS_GLSL
#define HUYGENS_MATERIALS_GLASS_GLSL
#extension GL_EXT_control_flow_attributes : require
#include "lib/beam.glsl"
#include "lib/fresnel.glsl"
#include "lib/microfacet.glsl"
#include "lib/sampling.glsl"
#include "lib/materials/diffuse.glsl"
#include "lib/materials/interface.glsl"
#include "lib/materials/lobe.glsl"
#include "lib/materials/material.glsl"

// Glass's index at λ. KHR_materials_dispersion: Cauchy's n(λ) = A + B/λ² through
// n_d = ior at 587.6 nm with the Abbe number V = 20/dispersion, i.e.
// n(λ) = max(n_d + (n_d − 1)/V · (523655 nm²/λ² − 1.5168), 1) (docs/physics/optics.md).
float glassIor(PltMaterial m, float lambda_nm) {
    if (m.dispersion <= 0.0) return m.ior;
    return max(m.ior + (m.ior - 1.0) * (m.dispersion / 20.0) * (523655.0 / (lambda_nm * lambda_nm) - 1.5168), 1.0);
}

// Refractive indices on the viewer's side and on the far side of a glass surface at λ:
// the geometric front face looks into air.
vec2 glassMedia(PltMaterial m, bool viewerInFront, float lambda_nm) {
    float n = glassIor(m, lambda_nm);
    return viewerInFront ? vec2(1.0, n) : vec2(n, 1.0);
}

// How often a surface that can refract picks reflection at the hero: its Fresnel
// reflectance kept away from 0 and 1, and 1 under total internal reflection (R = 1).
float reflectProbability(float reflectance) { return reflectance >= 1.0 ? 1.0 : clamp(reflectance, 0.02, 0.98); }

// The coherent fraction exp(−(Δ σ k)²) of a wave whose two paths across a height step σ
// differ by Δ·σ in optical length: reflection on the viewer's side Δ = n_v (cos θ_i +
// cos θ_o), as for the other interfaces; transmission Δ = |n_v cos θ_v − n_f cos θ_f|,
// smaller, so rough glass stays clearer in transmission than in reflection.
float glassCoherence(PltMaterial m, float pathDifference, float lambda_nm) {
    if (m.alpha <= 0.0) return 1.0;
    float phase = pathDifference * m.heightRms_nm * (2.0 * kPi / lambda_nm);
    return exp(-phase * phase);
}
float glassReflectionCoherence(PltMaterial m, vec2 media, float cosIn, float cosOut, float lambda_nm) {
    return glassCoherence(m, media.x * (abs(cosIn) + abs(cosOut)), lambda_nm);
}
float glassTransmissionCoherence(PltMaterial m, vec2 media, float cosViewer, float cosFar, float lambda_nm) {
    return glassCoherence(m, abs(media.x * abs(cosViewer) - media.y * abs(cosFar)), lambda_nm);
}

// The cosine on the far side of the smooth refraction of a viewer at cosView (0 under
// total internal reflection).
float glassRefractedCosine(vec2 media, float cosView) {
    float eta = media.x / media.y;
    float sin2 = eta * eta * max(0.0, 1.0 - cosView * cosView);
    return sin2 >= 1.0 ? 0.0 : sqrt(1.0 - sin2);
}

// How often the hero samples the coherent (delta) lobes rather than the glossy ones: the
// coherent share of the smooth split at the viewer's angle, mixed with 10% spread evenly
// over the two parts where both exist (the coherent part is largest at long λ).
float glassCoherentProbability(PltMaterial m, vec2 media, float cosView, float heroLambda_nm) {
    if (m.alpha <= 0.0) return 1.0;
    float cosFar = glassRefractedCosine(media, cosView);
    float reflectance = cosFar > 0.0 ? fresnelReflectanceUnpolarized(cosView, media.x, vec2(media.y, 0.0)) : 1.0;
    float coherentShare = reflectance * glassReflectionCoherence(m, media, cosView, cosView, heroLambda_nm) +
                     (1.0 - reflectance) * glassTransmissionCoherence(m, media, cosView, cosFar, heroLambda_nm);
    bool coherentExists = glassReflectionCoherence(m, media, cosView, cosView, kLambdaMax_nm) > 1e-4 ||
                          glassTransmissionCoherence(m, media, cosView, cosFar, kLambdaMax_nm) > 1e-4;
    return coherentExists ? 0.9 * coherentShare + 0.05 : 0.0;
}

// What glass refracts of the light its interface lets through at λ: the transmission
// share, tinted by the base colour (glTF's specular BTDF × baseColor).
float glassTransmittance(PltMaterial m, float lambda_nm) {
    return m.transmission * sigmoidPolynomial(m.reflectance, lambda_nm);
}

// How often the hero samples glass's diffuse base: the base's share of the energy,
// (1 − R)(1 − t)ρ against R + (1 − R)t for the interface's lobes, mixed with 10% spread
// evenly over the two. 0 without a base (t = 1, or seen from inside).
float glassBaseProbability(PltMaterial m, float cosView, float heroLambda_nm) {
    if (!glassHasBase(m)) return 0.0;
    float reflectance = interfaceReflectance(m, cosView, heroLambda_nm);
    float base = (1.0 - reflectance) * (1.0 - m.transmission) * sigmoidPolynomial(m.reflectance, heroLambda_nm);
    float interfaceShare = reflectance + (1.0 - reflectance) * m.transmission;
    return 0.9 * base / max(base + interfaceShare, 1e-8) + 0.05;
}

// The microfacet normal (on n's side) that sends light from toLight to toViewer:
// toViewer + toLight in reflection (toLight above the surface), n_v toViewer + n_f toLight
// in transmission (below). False where no microfacet can: the viewer must see its front,
// and the light arrive on its front (reflection) or its back (transmission).
bool glassHalfVector(vec3 n, vec3 toViewer, vec3 toLight, vec2 media, out vec3 h, out bool transmits) {
    transmits = dot(n, toLight) < 0.0;
    vec3 sum = transmits ? media.x * toViewer + media.y * toLight : toViewer + toLight;
    h = n;
    if (dot(sum, sum) < 1e-12) return false;
    h = normalize(sum);
    if (dot(h, n) < 0.0) h = -h;
    float lightSide = dot(toLight, h);
    return dot(toViewer, h) > 0.0 && (transmits ? lightSide < 0.0 : lightSide > 0.0);
}

// What the glossy part's factor and pdf share at microfacet normal h: D(h) o·h / cos θ_v
// times the half vector's Jacobian, 1 / (4 o·h) in reflection and |i·h| / (n_v o·h +
// n_f i·h)² in transmission (without the n² of the side it is measured on), i = toLight,
// o = toViewer. 0 for a viewer at or below the horizon.
float glassMicrofacetMeasure(PltMaterial m, vec3 n, vec3 toViewer, vec3 toLight, vec3 h, bool transmits, vec2 media) {
    float cosView = dot(n, toViewer);
    if (cosView <= 0.0) return 0.0;
    float oh = dot(toViewer, h), ih = dot(toLight, h);
    float denominator = media.x * oh + media.y * ih;
    float jacobian = transmits ? abs(ih) / (denominator * denominator) : 1.0 / (4.0 * oh);
    return ggxD(ggxLocal(dot(n, h)), m.alpha) * oh * jacobian / cosView;
}

// The glossy part's f · |cos θ_light| without Fresnel and coherent fraction:
// reflection D G2 / (4 cos θ_v); transmission (Walter's radiance BTDF)
// n_v² D G2 |i·h| |o·h| / (cos θ_v (n_v o·h + n_f i·h)²).
// G2 is the height-correlated 1/(1 + Λ(o) + Λ(i)) on both sides, as pbrt uses it.
float glassGlossyFactor(PltMaterial m, vec3 n, vec3 toViewer, vec3 toLight, vec3 h, bool transmits, vec2 media) {
    float g2 = 1.0 / (1.0 + ggxLambda(ggxLocal(dot(n, toViewer)), m.alpha) +
                      ggxLambda(ggxLocal(abs(dot(n, toLight))), m.alpha));
    return glassMicrofacetMeasure(m, n, toViewer, toLight, h, transmits, media) * g2 *
           (transmits ? media.x * media.x : 1.0);
}

// Solid-angle density of the glossy sampling (visible normal, then reflect with the
// hero's Fresnel reflectance F(o·h), else refract) having produced toLight.
float glassGlossyPdf(PltMaterial m, vec3 n, vec3 toViewer, vec3 toLight, vec2 media) {
    vec3 h;
    bool transmits;
    float cosView = dot(n, toViewer);
    if (cosView <= 0.0 || !glassHalfVector(n, toViewer, toLight, media, h, transmits)) return 0.0;
    float reflectance = fresnelReflectanceUnpolarized(dot(toViewer, h), media.x, vec2(media.y, 0.0));
    float visibleShare = ggxG1(ggxLocal(cosView), m.alpha) *
                         glassMicrofacetMeasure(m, n, toViewer, toLight, h, transmits, media);
    return transmits ? (1.0 - reflectance) * visibleShare * media.y * media.y : reflectance * visibleShare;
}

// Solid-angle density of glass's non-delta sampling having produced toLight: the base's
// cosine hemisphere with probability pBase, the glossy part with (1 − pBase)(1 − pCoherent).
float glassNonDeltaPdf(PltMaterial m, vec3 n, vec3 toViewer, vec3 toLight, vec2 media, float pBase, float pCoherent) {
    float pdf = pBase * diffusePdf(n, toLight);
    if (hasGlassGlossy(m)) pdf += (1.0 - pBase) * (1.0 - pCoherent) * glassGlossyPdf(m, n, toViewer, toLight, media);
    return pdf;
}

// What a glossy microfacet event keeps at λ besides glassGlossyFactor and its Fresnel
// term: the incoherent share 1 − α_c, and in transmission the tinted transmittance.
float glassGlossyShare(PltMaterial m, vec2 media, bool transmits, float cosView, float cosLight, float lambda_nm) {
    if (transmits)
        return glassTransmittance(m, lambda_nm) *
               (1.0 - glassTransmissionCoherence(m, media, cosView, cosLight, lambda_nm));
    return 1.0 - glassReflectionCoherence(m, media, cosLight, cosView, lambda_nm);
}

// The glossy sampling: a visible normal from u.xy, then reflection with probability F
// (u.z), else refraction. False when the refraction is impossible at that normal and F
// was not 1 (cannot happen: F = 1 under total internal reflection), or for a grazing view.
bool sampleGlassGlossy(PltMaterial m, vec3 n, vec3 toViewer, vec2 media, vec3 u, out vec3 direction, out uint lobe) {
    vec3 t, b;
    orthonormalBasis(n, t, b);
    float cosView = dot(n, toViewer);
    direction = vec3(0.0);
    lobe = kLobeGlossyReflection;
    if (cosView <= 0.0) return false;
    vec3 local = vec3(dot(toViewer, t), dot(toViewer, b), cosView);
    vec3 h = localToWorld(ggxSampleVisibleNormal(normalize(local), m.alpha, u.xy), t, b, n);
    float oh = dot(toViewer, h);
    float reflectance = fresnelReflectanceUnpolarized(oh, media.x, vec2(media.y, 0.0));
    if (u.z < reflectance) {
        direction = reflect(-toViewer, h);
        return true;
    }
    direction = refract(-toViewer, h, media.x / media.y);
    lobe = kLobeGlossyTransmission;
    return dot(direction, direction) > 0.0;
}

// The glossy part on a beam arriving along beam.frame.direction, toward toViewer, each
// wavelength at its own index (and so its own microfacet normal; all lie in the plane of
// the two directions, whose s/p frame the Mueller matrices share): the Fresnel
// reflection or transmission Mueller matrix at h × glassGlossyFactor × glassGlossyShare
// × scale. The beam is left along toViewer with tangent `outTangent`.
void glassApplyGlossy(inout Beam beam, PltMaterial m, vec3 n, vec3 toViewer, vec4 lambda_nm, float scale,
                       vec3 outTangent) {
    vec3 incoming = beam.frame.direction;
    vec3 toLight = -incoming;
    float cosView = dot(n, toViewer), cosLight = dot(n, toLight);
    vec3 s = fresnelSDirection(toViewer, incoming);
    beamRotateTo(beam, fresnelPDirection(s, incoming));
    mat4 mm[4];
    [[dont_unroll]] for (uint i = 0u; i < 4u; ++i) {
        vec2 media = glassMedia(m, m.viewerInFront, lambda_nm[i]);
        vec3 h;
        bool transmits;
        mat4 value = mat4(0.0);
        if (glassHalfVector(n, toViewer, toLight, media, h, transmits)) {
            float cosH = abs(dot(toLight, h));  // on the light's side
            float factor = glassGlossyFactor(m, n, toViewer, toLight, h, transmits, media) * scale *
                           glassGlossyShare(m, media, transmits, cosView, cosLight, lambda_nm[i]);
            value = (transmits ? fresnelTransmissionMueller(cosH, media.y, vec2(media.x, 0.0))
                               : fresnelReflectionMueller(cosH, media.x, vec2(media.y, 0.0))) *
                    factor;
        }
        setWavelengthMueller(mm, i, value);
    }
    beamApply(beam, mm[0], mm[1], mm[2], mm[3]);
    beam.frame = BeamFrame(toViewer, fresnelPDirection(s, toViewer));
    beamRotateTo(beam, outTangent);
}

// glassGlossyFactor × Fresnel × glassGlossyShare per wavelength for unpolarized light.
vec4 glassGlossyResponse(PltMaterial m, vec3 n, vec3 toViewer, vec3 toLight, vec4 lambda_nm) {
    vec4 value = vec4(0.0);
    float cosView = dot(n, toViewer), cosLight = dot(n, toLight);
    [[dont_unroll]] for (uint i = 0u; i < 4u; ++i) {
        vec2 media = glassMedia(m, m.viewerInFront, lambda_nm[i]);
        vec3 h;
        bool transmits;
        if (!glassHalfVector(n, toViewer, toLight, media, h, transmits)) continue;
        float reflectance = fresnelReflectanceUnpolarized(dot(toViewer, h), media.x, vec2(media.y, 0.0));
        value[i] = glassGlossyFactor(m, n, toViewer, toLight, h, transmits, media) *
                   (transmits ? 1.0 - reflectance : reflectance) *
                   glassGlossyShare(m, media, transmits, cosView, cosLight, lambda_nm[i]);
    }
    return value;
}

// The hero's choice among glass's lobes at the viewer's angle: the base's probability,
// and the coherent share of the rest.
struct GlassLobeChoice {
    float base;
    float coherentShare;
};
GlassLobeChoice glassLobeChoice(PltMaterial m, vec3 n, vec3 toViewer, float heroLambda_nm) {
    vec2 media = glassMedia(m, m.viewerInFront, heroLambda_nm);
    float cosView = max(dot(n, toViewer), 1e-4);
    return GlassLobeChoice(glassBaseProbability(m, cosView, heroLambda_nm),
                           glassCoherentProbability(m, media, cosView, heroLambda_nm));
}

// Solid-angle pdf of glass's non-delta lobes (base and glossy) having sampled toLight.
float glassPdf(PltMaterial m, GlassLobeChoice p, vec3 n, vec3 toViewer, vec3 toLight, float heroLambda_nm) {
    vec2 media = glassMedia(m, m.viewerInFront, heroLambda_nm);
    return glassNonDeltaPdf(m, n, toViewer, toLight, media, p.base, p.coherentShare);
}

// `base` (the diffuse base's f · cos) plus the glossy part's, per wavelength.
vec4 glassEvaluate(PltMaterial m, vec3 n, vec3 toViewer, vec3 toLight, vec4 lambda_nm, vec4 base) {
    return hasGlassGlossy(m) ? base + glassGlossyResponse(m, n, toViewer, toLight, lambda_nm) : base;
}

// u.z picks the diffuse base, the coherent (delta) part or the rough glossy part, in that
// order along [0, 1); the delta part then reflects or refracts by the Fresnel split at
// the hero. The delta lobes' weight is set here; the non-delta lobes' by the dispatch.
LobeSample glassSample(PltMaterial m, GlassLobeChoice p, vec3 n, vec3 toViewer, float heroLambda_nm, vec3 u) {
    LobeSample s;
    float cosView = max(dot(n, toViewer), 1e-4);
    vec2 media = glassMedia(m, m.viewerInFront, heroLambda_nm);
    float pBase = p.base, pCoherent = p.coherentShare;
    float pDelta = (1.0 - pBase) * pCoherent;
    bool glossy = hasGlassGlossy(m) && u.z >= pBase + pDelta;
    s.weight = 0.0;
    if (u.z < pBase || glossy) {
        s.pdf = 0.0;
        if (glossy) {
            vec3 uGlossy = vec3(u.xy, (u.z - pBase - pDelta) / (1.0 - pBase - pDelta));
            if (!sampleGlassGlossy(m, n, toViewer, media, uGlossy, s.direction, s.lobe)) return s;
        } else {
            vec3 t, b;
            orthonormalBasis(n, t, b);
            s.direction = sampleDiffuse(n, t, b, u.xy);
            s.lobe = kLobeDiffuse;
        }
        s.pdf = glassNonDeltaPdf(m, n, toViewer, s.direction, media, pBase, pCoherent);
        return s;
    }
    float uDelta = (u.z - pBase) / pDelta;
    vec3 refracted = refract(-toViewer, n, media.x / media.y);
    bool totalInternal = dot(refracted, refracted) == 0.0;
    float reflectance = totalInternal ? 1.0 : fresnelReflectanceUnpolarized(cosView, media.x, vec2(media.y, 0.0));
    // Under total internal reflection the mirror is the only lobe (probability 1).
    float pReflect = reflectProbability(reflectance);
    // With dispersion, the refracted direction belongs to the hero alone, and so does a
    // total internal reflection (other wavelengths could refract there).
    uint dispersive = m.dispersion > 0.0 ? kVertexDispersive : 0u;
    if (uDelta < pReflect) {
        s.direction = reflect(-toViewer, n);
        s.pdf = pReflect * pDelta;
        s.lobe = kLobeSpecularReflection | kVertexDelta | (totalInternal ? dispersive : 0u);
        s.weight = reflectance * glassReflectionCoherence(m, media, cosView, cosView, heroLambda_nm) / s.pdf;
    } else {
        s.direction = refracted;
        s.pdf = (1.0 - pReflect) * pDelta;
        s.lobe = kLobeSpecularTransmission | kVertexDelta | dispersive;
        s.weight = (1.0 - reflectance) * glassTransmittance(m, heroLambda_nm) *
                   glassTransmissionCoherence(m, media, cosView, abs(dot(n, refracted)), heroLambda_nm) / s.pdf;
    }
    return s;
}

// The smooth interface's Mueller matrix at λ for a delta lobe of glass (or of a grating
// on glass), times `weight`: the refraction from the far side into the viewer's, whose
// radiance scales by (n_t / n_i)², tinted and kept to its coherent fraction; or the
// reflection on the viewer's side. media: (viewer side, far side) at λ.
mat4 glassDeltaMueller(PltMaterial m, vec2 media, float cosIn, float cosOut, bool transmits, float lambda_nm,
                       float weight) {
    if (transmits) {
        float ratio = media.x / media.y;
        float coherentShare = glassTransmissionCoherence(m, media, cosOut, cosIn, lambda_nm);
        float tint = isGlass(m) ? glassTransmittance(m, lambda_nm) : 1.0;
        return fresnelTransmissionMueller(cosIn, media.y, vec2(media.x, 0.0)) *
               (ratio * ratio * weight * coherentShare * tint);
    }
    return fresnelReflectionMueller(cosIn, media.x, vec2(media.y, 0.0)) *
           (weight * glassReflectionCoherence(m, media, cosIn, cosIn, lambda_nm));
}
#endif
