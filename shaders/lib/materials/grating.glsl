// A 1D grating (the material's "huygens" extras) ruled on the interface of a conductor,
// of a dielectric, or of glass: a layer of dispersive delta lobes, the diffraction
// orders (lib/grating.glsl, the optics). A grating on glass reflects orders inside the
// medium its viewer is in and transmits orders into the other. Smooth: no glossy lobe
// and no base, so it has no non-delta pdf or evaluation.
#ifndef HUYGENS_MATERIALS_GRATING_GLSL
#define HUYGENS_MATERIALS_GRATING_GLSL
#include "lib/beam.glsl"
#include "lib/fresnel.glsl"
#include "lib/grating.glsl"
#include "lib/materials/coated.glsl"
#include "lib/materials/glass.glsl"
#include "lib/materials/interface.glsl"
#include "lib/materials/lobe.glsl"
#include "lib/materials/material.glsl"

// The material's grating, read where it is used: a copy in every PltMaterial would be 27
// more values in each of the solve's path vertices.
GpuGrating gratingOf(PltMaterial m) { return materialGratings[m.gratingMaterial]; }

// The indices the incident and outgoing beams of a grating order travel in at λ: air on
// both sides, except that a grating on glass reflects inside the medium its viewer is in
// and transmits into the other (media = glassMedia: viewer side, far side).
vec2 gratingOrderMedia(PltMaterial m, vec2 media, bool transmit) {
    if (!m.gratingTransmits) return vec2(1.0);
    return transmit ? media : media.xx;
}

// On glass: reflected or transmitted orders, in proportion to the Fresnel split at the
// hero (u.x); then an order by the profile's efficiencies (u.z). The beam's coherence is
// unknown here: the solve pass weights the order with it (gratingOrderWeight). p: the
// vertex's lobe choice (its reflectance at the viewer's angle).
LobeSample gratingSample(PltMaterial m, LobeChoice p, vec3 n, vec3 toViewer, float heroLambda_nm, vec3 u) {
    LobeSample s;
    float cosView = max(dot(n, toViewer), 1e-4);
    vec2 media = glassMedia(m, m.viewerInFront, heroLambda_nm);
    float reflectance = m.gratingTransmits ? fresnelReflectanceUnpolarized(cosView, media.x, vec2(media.y, 0.0))
                                           : p.viewReflectance;
    float pReflect = m.gratingTransmits ? reflectProbability(reflectance) : 1.0;
    bool transmit = u.x >= pReflect;
    vec2 indices = gratingOrderMedia(m, media, transmit);
    float weights[kGratingSlots];
    gratingOrderWeights(gratingOf(m), -toViewer, n, m.gratingVector, heroLambda_nm, indices.x, indices.y, transmit, 1.0,
                        weights);
    float pmf;
    int order = sampleGratingOrder(weights, u.z, pmf);
    vec3 outgoing;
    if (!gratingOrderDirection(-toViewer, n, m.gratingVector, order, heroLambda_nm, gratingOf(m).pitch_um, indices.x,
                               indices.y, transmit, outgoing)) {
        // Every order evanescent: the light stays in the specular order, which a
        // transmission cannot have here (it would be totally reflected).
        outgoing = reflect(-toViewer, n);
        if (transmit) pmf = 0.0;
    }
    s.direction = outgoing;
    s.pdf = (transmit ? 1.0 - pReflect : pReflect) * pmf;
    bool dispersive = order != 0 || (transmit && m.dispersion > 0.0);
    s.lobe = packLobe(transmit ? kLobeGratingTransmission : kLobeGratingOrder, order,
                      kVertexDelta | (dispersive ? kVertexDispersive : 0u));
    s.weight = transmit ? (1.0 - reflectance) / (1.0 - pReflect) : reflectance / pReflect;
    return s;
}

// The probability that gratingSample picks `order` at a reflective grating for a ray
// arriving along `incident` (n on the ray's side): the same weights, at full coherence.
float gratingOrderSamplePmf(PltMaterial m, vec3 n, vec3 incident, int order, float heroLambda_nm) {
    float weights[kGratingSlots];
    gratingOrderWeights(gratingOf(m), incident, n, m.gratingVector, heroLambda_nm, 1.0, 1.0, false, 1.0, weights);
    return orderSlotValue(weights, order + kGratingMaxOrder);
}

// The share of a beam arriving along `incoming` (in the Fresnel frame inFrame, n on the
// outgoing side) that order `order` carries at λ: w·η_m (+ (1 − w) for m = 0), w the
// beam's coherence across one period (lib/grating.glsl). It scales the interface's
// delta Mueller matrix. Forward, a transmitted order goes from the far side into the
// viewer's; media: glassMedia at λ.
float gratingOrderWeight(PltMaterial m, Coherence coherence, BeamFrame inFrame, vec3 n, vec2 media, bool transmits,
                         int order, float lambda_nm) {
    float w = gratingCoherenceWeight(coherence, lambda_nm, gratingOf(m).pitch_um, m.gratingVector, inFrame);
    vec2 indices = gratingOrderMedia(m, media, transmits);
    float weights[kGratingSlots];
    gratingOrderWeights(gratingOf(m), inFrame.direction, n, m.gratingVector, lambda_nm, transmits ? indices.y : indices.x,
                        indices.x, transmits, w, weights);
    return orderSlotValue(weights, order + kGratingMaxOrder);
}
#endif
