// 1D diffraction grating on a surface (docs/physics/coherence_and_gratings.md).
//
// Geometry: the grating vector ĝ (unit, tangent to the surface) is the surface tangent
// turned by `orientation_rad` about the normal (right-handed: toward n × t). Grooves run
// along n × ĝ. With unit propagation directions, the tangential part of the outgoing
// wave vector is (ni k_in,t + m λ/Λ ĝ) / no, its normal part follows from |k| = 1; an order
// with |k_out,t| > 1 is evanescent (absent). Order m > 0 is deflected toward +ĝ: in the
// plane of incidence sin θm = sin θi + m λ/Λ with sin θ = ω·ĝ for both directions.
//
// Efficiencies (fraction of the power the base reflects that goes into order m; material
// constants, computed on the host into GpuGrating.efficiency):
//   sinusoidal phase φ(x) = φ0 sin(2πx/Λ):  ηm = Jm²(φ0)
//   binary phase (φ on a fraction f of the period):
//       η0 = 1 − 4 f (1 − f) sin²(φ/2),   ηm≠0 = [2 sin(φ/2) sin(π m f) / (π m)]²
// Both are lossless: Σ_all m ηm = 1. The orders we trace (|m| ≤ M, propagating) are
// renormalised to sum to 1, then mixed with the specular order by the beam's coherence
// across one period (gratingCoherenceWeight). Reflection orders only are sampled.
#ifndef HUYGENS_GRATING_GLSL
#define HUYGENS_GRATING_GLSL
#extension GL_EXT_control_flow_attributes : require

#include "shared/grating_layout.h"
#include "lib/coherence.glsl"

const int kGratingMaxOrder = int(kMaxGratingOrder);
const int kGratingSlots = int(kGratingOrderSlots);

// ---- geometry ----------------------------------------------------------------------------

// ĝ: the surface tangent (made ⟂ normal) turned by orientation about the normal, toward
// n × t for positive angles.
vec3 gratingVector(vec3 normal, vec3 tangent, float orientation_rad) {
    vec3 t = transverseTangent(normal, tangent);
    return cos(orientation_rad) * t + sin(orientation_rad) * cross(normal, t);
}

// The incident side's normal n̂ and nIncident k_in,t, which every order shares.
vec3 gratingIncidentNormal(vec3 incident, vec3 normal) { return dot(incident, normal) < 0.0 ? normal : -normal; }
vec3 gratingScaledTangential(vec3 incident, vec3 n, float nIncident) {
    return nIncident * (incident - dot(incident, n) * n);
}
// k_out,t of order m from those (λ/Λ: lambdaOverPitch).
vec3 gratingOrderTangential(vec3 scaledInT, vec3 gHat, int order, float lambdaOverPitch, float nOutgoing) {
    return (scaledInT + float(order) * lambdaOverPitch * gHat) / nOutgoing;
}

// Direction of order m: k_out,t = (nIncident k_in,t + m (λ/Λ) ĝ) / nOutgoing,
// k_out = k_out,t ± √(1 − |k_out,t|²) n̂ (+ on the incident side for reflection, − for
// transmission), n̂ the normal on the incident side (either sign of `normal` works).
// λ is the vacuum wavelength. Returns false (order absent) when |k_out,t| > 1.
bool gratingOrderDirection(vec3 incident, vec3 normal, vec3 gHat, int order, float lambda_nm,
                           float pitch_um, float nIncident, float nOutgoing, bool transmit,
                           out vec3 outgoing) {
    vec3 n = gratingIncidentNormal(incident, normal);
    float lambdaOverPitch = lambda_nm * 1e-3 / pitch_um;
    vec3 kOutT = gratingOrderTangential(gratingScaledTangential(incident, n, nIncident), gHat, order, lambdaOverPitch,
                                        nOutgoing);
    float t2 = dot(kOutT, kOutT);
    if (t2 > 1.0) {
        outgoing = vec3(0.0);
        return false;
    }
    float kN = sqrt(1.0 - t2);
    outgoing = kOutT + (transmit ? -kN : kN) * n;
    return true;
}

// Reflected order m into the incident medium (index nIncident).
bool gratingReflectedOrder(vec3 incident, vec3 normal, vec3 gHat, int order, float lambda_nm,
                           float pitch_um, float nIncident, out vec3 outgoing) {
    return gratingOrderDirection(incident, normal, gHat, order, lambda_nm, pitch_um, nIncident,
                                 nIncident, false, outgoing);
}

// ---- efficiencies --------------------------------------------------------------------------

// weight[slot] by selects (0 outside the slots): read at an index that varies across
// lanes, the array would live in lavapipe's scratch memory (docs/performance.md
// "Constant tables on lavapipe").
float orderSlotValue(float weight[kGratingSlots], int slot) {
    float value = 0.0;
    [[unroll]] for (int s = 0; s < kGratingSlots; ++s)
        if (s == slot) value = weight[s];
    return value;
}

// Coherence of the incident beam across one grating period: μ at the transverse
// separation of two surface points Λ apart along ĝ, v = Λ (ĝ − (ĝ·ωi) ωi), expressed in the
// beam frame in which D is given. 1: sharp orders; 0: no orders (all light specular).
float gratingCoherenceWeight(Coherence c, float lambda_nm, float pitch_um, vec3 gHat,
                             BeamFrame incidentFrame) {
    vec3 d = incidentFrame.direction;
    vec3 separation_m = (pitch_um * 1e-6) * (gHat - dot(gHat, d) * d);
    vec2 v = vec2(dot(separation_m, incidentFrame.tangent), dot(separation_m, frameBitangent(incidentFrame)));
    return mutualCoherence(c, lambda_nm, v);
}

// Fraction of the reflected (transmit: transmitted, into nOutgoing) power that leaves in
// each order (slot m + 10); sums to 1.
// 1. profile ηm, zero for |m| > maxOrder and for evanescent orders;
// 2. renormalised over what is left (a lossless grating puts the power of evanescent
//    orders into propagating ones; proportional sharing is the simplest energy-conserving
//    rule; it also absorbs the truncated |m| > M tail); if nothing is left (η0 = 0 and all
//    other orders evanescent) everything goes specular, as for a sub-wavelength grating;
// 3. coherent fraction w: weight_m = w η'_m + (1 − w) δ_m0.
void gratingOrderWeights(GpuGrating g, vec3 incident, vec3 normal, vec3 gHat, float lambda_nm, float nIncident,
                         float nOutgoing, bool transmit, float coherenceWeight, out float weight[kGratingSlots]) {
    weight = g.efficiency;
    int maxOrder = min(int(g.maxOrder), kGratingMaxOrder);
    float total = 0.0;
    // Which orders propagate, |k_out,t| ≤ 1, with what the orders share computed once (the
    // loop is unrolled: each trip is a copy of its body).
    vec3 scaledInT = gratingScaledTangential(incident, gratingIncidentNormal(incident, normal), nIncident);
    float lambdaOverPitch = lambda_nm * 1e-3 / g.pitch_um;
    for (int s = 0; s < kGratingSlots; ++s) {
        int m = s - kGratingMaxOrder;
        vec3 kOutT = gratingOrderTangential(scaledInT, gHat, m, lambdaOverPitch, nOutgoing);
        bool traced = abs(m) <= maxOrder && !(dot(kOutT, kOutT) > 1.0);
        if (!traced) weight[s] = 0.0;
        total += weight[s];
    }
    if (total > 0.0) {
        for (int s = 0; s < kGratingSlots; ++s) weight[s] /= total;
    } else {
        weight[kGratingMaxOrder] = 1.0;
    }
    float w = clamp(coherenceWeight, 0.0, 1.0);
    for (int s = 0; s < kGratingSlots; ++s) weight[s] *= w;
    weight[kGratingMaxOrder] += 1.0 - w;
}

void gratingReflectionWeights(GpuGrating g, vec3 incident, vec3 normal, vec3 gHat, float lambda_nm,
                              float nIncident, float coherenceWeight, out float weight[kGratingSlots]) {
    gratingOrderWeights(g, incident, normal, gHat, lambda_nm, nIncident, nIncident, false, coherenceWeight, weight);
}

// Chooses an order with probability ∝ weight (u uniform in [0, 1)); pmf is the discrete
// probability of the returned order (the lobe itself is a delta in direction).
int sampleGratingOrder(float weight[kGratingSlots], float u, out float pmf) {
    float total = 0.0;
    int last = kGratingMaxOrder;
    [[unroll]] for (int s = 0; s < kGratingSlots; ++s) {
        total += weight[s];
        if (weight[s] > 0.0) last = s;
    }
    float target = u * total;
    float cdf = 0.0;
    int chosen = -1;
    [[unroll]] for (int s = 0; s < kGratingSlots; ++s) {
        cdf += weight[s];
        if (chosen < 0 && weight[s] > 0.0 && target < cdf) chosen = s;
    }
    if (chosen < 0) chosen = last;  // u·total rounding past the last bin
    pmf = total > 0.0 ? orderSlotValue(weight, chosen) / total : 1.0;
    return chosen - kGratingMaxOrder;
}

#endif
