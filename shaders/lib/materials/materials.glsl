// The materials of the PLT passes (docs/physics.md "Materials") and the one dispatch over
// their kinds: what the passes call to sample a lobe at the hero wavelength, to weigh a
// direction (pdf, unpolarized response) and to apply a lobe's Mueller operators to a
// beam. pltMaterial (material.glsl) gives a surface point its kind:
//
//   diffuse    a dielectric whose specular layer is off (KHR_materials_specular factor 0)
//              and that has no film: Lambertian, depolarizing (diffuse.glsl).
//   coated     any other dielectric (metallic < 0.5): a rough dielectric interface
//              (KHR_materials_ior, specularFactor), optionally under a thin film
//              (KHR_materials_iridescence, thin_film_layer.glsl), over the base
//              (coated.glsl, interface.glsl).
//   conductor  metallic >= 0.5: the same rough interface, a conductor's (conductor.glsl),
//              with no base. Coated and conductor kinds may carry a clear coat
//              (KHR_materials_clearcoat, clearcoat.glsl) over everything.
//   glass      KHR_materials_transmission t > 0: a rough dielectric interface that
//              reflects, and refracts t of what it lets through; the other 1 − t goes to
//              the base, seen from the front (glass.glsl).
//   grating    a 1D grating in the extras on any of those interfaces: diffraction orders
//              (grating.glsl).
//
// Each kind's file has the same functions: <kind>Sample (a lobe at the hero: direction,
// pdf, lobe bits, and the weight of delta lobes), <kind>Pdf and <kind>Evaluate (its
// non-delta lobes: solid-angle pdf, and f·cos added to the base's), <kind>ApplyGlossy
// (its glossy lobe on a beam) and <kind>DeltaMueller (its delta lobes' Mueller matrix
// at one wavelength); a kind without non-delta lobes (grating) has no Pdf, Evaluate or
// ApplyGlossy. The base's f·cos, each Mueller matrix's application to the beam and the
// coherence transfer are done here, once for every kind: every inlined copy of the
// material code costs llvmpipe compile time (docs/performance.md "Shader compile time").
#ifndef HUYGENS_MATERIALS_GLSL
#define HUYGENS_MATERIALS_GLSL
#extension GL_EXT_control_flow_attributes : require
#include "lib/beam.glsl"
#include "lib/coherence.glsl"
#include "lib/fresnel.glsl"
#include "lib/materials/coated.glsl"
#include "lib/materials/diffuse.glsl"
#include "lib/materials/glass.glsl"
#include "lib/materials/grating.glsl"
#include "lib/materials/lobe.glsl"
#include "lib/materials/material.glsl"

// The hero's choice among a vertex's lobes: it depends on the viewer's direction alone,
// so a pass that weighs several directions at one vertex computes it once (each inlined
// copy carries the interface's Fresnel and film code: lavapipe translation time).
struct MaterialLobeChoice {
    LobeChoice coated;
    GlassLobeChoice glass;
};
MaterialLobeChoice materialLobeChoice(PltMaterial m, vec3 n, vec3 toViewer, float heroLambda_nm) {
    MaterialLobeChoice p;
    p.coated = LobeChoice(0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
    p.glass = GlassLobeChoice(0.0, 0.0);
    if (isGlass(m)) p.glass = glassLobeChoice(m, n, toViewer, heroLambda_nm);
    else p.coated = lobeProbabilities(m, n, toViewer, heroLambda_nm);
    return p;
}
// What materialPdf reads of a lobe choice — glass: (base, coherent share, 0); otherwise
// (diffuse, glossy, the coat's share of glossy) — as a path vertex records it
// (PathVertex.lobeShares), and the choice rebuilt from it for materialPdf.
vec3 recordedLobeChoice(PltMaterial m, MaterialLobeChoice p) {
    return isGlass(m) ? vec3(p.glass.base, p.glass.coherentShare, 0.0)
                      : vec3(p.coated.diffuse, p.coated.glossy, p.coated.coatGlossyShare);
}
MaterialLobeChoice lobeChoiceFromRecord(vec3 shares) {
    MaterialLobeChoice p;
    p.coated = LobeChoice(0.0, 0.0, shares.y, shares.x, shares.z, 0.0);
    p.glass = GlassLobeChoice(shares.x, shares.y);
    return p;
}

// Solid-angle pdf of the non-delta lobes having sampled toLight (what the sample pass
// records for them, and what NEE's MIS compares with); p: materialLobeChoice's.
float materialPdf(PltMaterial m, MaterialLobeChoice p, vec3 n, vec3 toViewer, vec3 toLight, float heroLambda_nm) {
    if (!hasNonDeltaLobe(m)) return 0.0;
    if (isGlass(m)) return glassPdf(m, p.glass, n, toViewer, toLight, heroLambda_nm);
    return coatedPdf(m, p.coated, n, toViewer, toLight);
}

// The non-delta lobes' f · cos per wavelength for unpolarized light, the film taken as
// incoherent: Russian roulette and the reservoirs' response target.
vec4 materialEvaluate(PltMaterial m, vec3 n, vec3 toViewer, vec3 toLight, vec4 lambda_nm) {
    vec4 base = hasDiffuseBase(m) ? diffuseFactor(m, dot(n, toLight), dot(n, toViewer), lambda_nm) : vec4(0.0);
    if (isGlass(m)) return glassEvaluate(m, n, toViewer, toLight, lambda_nm, base);
    return coatedEvaluate(m, n, toViewer, toLight, lambda_nm, base);
}

// A lobe and its direction at the hero wavelength, by the lobe choice p. n: the shading
// normal on the side `toViewer` is on (m.viewerInFront: that side is the geometric
// front). u: three uniforms.
LobeSample materialSample(PltMaterial m, MaterialLobeChoice p, vec3 n, vec3 toViewer, float heroLambda_nm, vec3 u) {
    if (isGrating(m)) return gratingSample(m, p.coated, n, toViewer, heroLambda_nm, u);
    LobeSample s;
    if (isGlass(m)) s = glassSample(m, p.glass, n, toViewer, heroLambda_nm, u);
    else s = coatedSample(m, p.coated, n, toViewer, heroLambda_nm, u);
    if ((s.lobe & kVertexDelta) == 0u)
        s.weight = s.pdf > 0.0 ? materialEvaluate(m, n, toViewer, s.direction, vec4(heroLambda_nm)).x / s.pdf : 0.0;
    return s;
}

// The non-delta lobes (the base and the glossy interface) applied to a beam arriving
// along beam.frame.direction and leaving along toViewer: f · |cos θ_light| per
// wavelength, divided by `pdf` (the density the path chose this direction with, or the
// light's for NEE). The base's part leaves unpolarized, the glossy part polarized; the
// coherence is deformed by the rough scatter in the s/p frame of the scattering plane
// (lib/coherence.glsl roughScatter). baseIntensity: the base's part of the result's S0
// (materialBasePart splits the result in two).
void materialApplyScatter(inout Beam beam, PltMaterial m, vec3 n, vec3 toViewer, vec4 lambda_nm, float pdf,
                          out vec4 baseIntensity) {
    vec3 toLight = -beam.frame.direction;
    float cosLight = max(dot(n, toLight), 0.0);
    float cosView = max(dot(n, toViewer), 0.0);
    float invPdf = 1.0 / max(pdf, 1e-20);
    vec4 diffuse = hasDiffuseBase(m) ? beamIntensity(beam) * diffuseFactor(m, cosLight, cosView, lambda_nm) * invPdf
                                     : vec4(0.0);
    baseIntensity = diffuse;
    vec3 s = fresnelSDirection(n, toViewer);
    beamRotateTo(beam, s);  // old direction; only D needs the s axis here
    Coherence c = roughScatter(beam.coherence, cosView);
    bool glassGlossy = hasGlassGlossy(m);
    if (glassGlossy || (hasGlossyLobe(m) && cosLight > 0.0)) {
        if (glassGlossy) glassApplyGlossy(beam, m, n, toViewer, lambda_nm, invPdf, s);
        else coatedApplyGlossy(beam, m, n, toViewer, lambda_nm, invPdf, s);
        for (uint i = 0u; i < 4u; ++i) beam.stokes[i].x += diffuse[i];
        beam.coherence = c;
    } else {
        beam = sourceBeam(diffuse, toViewer, c);
        beam.frame.tangent = transverseTangent(toViewer, s);
    }
}

// Splits what materialApplyScatter made of a beam into the base's part (returned:
// unpolarized, in the frame the base alone would leave with) and the interface's (left in
// `beam`), for the resampling solve (docs/resampling.md "Glossy x2").
Beam materialBasePart(inout Beam beam, vec3 n, vec3 toViewer, vec4 baseIntensity) {
    Beam base = sourceBeam(baseIntensity, toViewer, beam.coherence);
    base.frame.tangent = transverseTangent(toViewer, fresnelSDirection(n, toViewer));
    for (uint i = 0u; i < 4u; ++i) beam.stokes[i].x -= baseIntensity[i];
    return base;
}

// A delta lobe (mirror reflection, refraction or grating order) with selection
// probability `probability`. n faces the viewer (the outgoing side); viewerInFront as
// for materialSample. interfaceMirror (a constant at each call): the lobe is the mirror
// of a coated or conductor interface, so refraction and grating orders compile out.
void applyDeltaLobe(inout Beam beam, PltMaterial m, vec3 n, vec3 outgoing, uint lobe, bool viewerInFront,
                    vec4 lambda_nm, float probability, bool interfaceMirror) {
    vec3 incoming = beam.frame.direction;
    // The light arrives from the viewer's side for reflection, from the far side for
    // refraction; the Fresnel normal faces the light.
    bool transmits = !interfaceMirror && lobeTransmits(lobe);
    bool coatMirror = sceneHas(kSceneFeatureClearcoat) && !interfaceMirror && lobeKind(lobe) == kLobeCoatReflection;
    vec3 nLight = transmits ? -n : coatMirror ? coatNormalFor(m, n) : n;
    float cosIn = max(dot(nLight, -incoming), 1e-4);
    vec3 s = fresnelSDirection(nLight, incoming);
    BeamFrame inFrame = BeamFrame(incoming, fresnelPDirection(s, incoming));
    beamRotateTo(beam, inFrame.tangent);
    BeamFrame outFrame = BeamFrame(outgoing, fresnelPDirection(s, outgoing));
    bool gratingOrder = isGratingLobe(lobe) && !interfaceMirror;
    int order = lobeOrder(lobe);
    mat4 mm[4];
    [[dont_unroll]] for (uint i = 0u; i < 4u; ++i) {
        vec2 media = interfaceMirror ? vec2(1.0) : glassMedia(m, viewerInFront, lambda_nm[i]);  // (viewer side, far side)
        float orderWeight = gratingOrder ? gratingOrderWeight(m, beam.coherence, inFrame, n, media, transmits, order,
                                                              lambda_nm[i])
                                         : 1.0;
        mat4 value;
        if (sceneHas(kSceneFeatureTransmission) && !interfaceMirror && (transmits || isGlass(m) || m.gratingTransmits))
            value = glassDeltaMueller(m, media, cosIn, dot(n, outgoing), transmits, lambda_nm[i], orderWeight);
        else value = coatedDeltaMueller(m, beam, cosIn, lambda_nm[i], orderWeight, lobe);
        setWavelengthMueller(mm, i, value);
    }
    beamApply(beam, mm[0], mm[1], mm[2], mm[3]);
    beamScale(beam, vec4(1.0 / max(probability, 1e-20)));
    beam.coherence = transferCoherence(beam.coherence, inFrame, outFrame, nLight);
    beam.frame = outFrame;
}
void materialApplyDelta(inout Beam beam, PltMaterial m, vec3 n, vec3 outgoing, uint lobe, bool viewerInFront,
                        vec4 lambda_nm, float probability) {
    applyDeltaLobe(beam, m, n, outgoing, lobe, viewerInFront, lambda_nm, probability, false);
}
// The mirror of a coated or conductor interface, x1 seen from the front (mirror
// receivers' final pass), with probability 1.
void interfaceMirrorApply(inout Beam beam, PltMaterial m, vec3 n, vec3 outgoing, vec4 lambda_nm) {
    applyDeltaLobe(beam, m, n, outgoing, kLobeSpecularReflection | kVertexDelta, true, lambda_nm, 1.0, true);
}
#endif
