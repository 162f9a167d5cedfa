// Gaussian-Schell spatial coherence of a beam (docs/physics/coherence_and_gratings.md).
//
// State (shared/beam_coherence.h): symmetric 2×2 diffusivity D = [[D11, D12], [D12, D22]]
// in the beam frame's (t, b) axes (lib/frames.glsl), in m², and the distance r (m)
// travelled from the source. With λ the vacuum wavelength in metres,
//     Θ⁻¹ = D / (λ r)²            (1/m²)
//     μ(v) = exp(−½ vᵀ Θ⁻¹ v)     v: transverse separation in metres.
// The coherence area grows like (λ r)² / A (van Cittert–Zernike).
// Temporal coherence is not modelled here: each wavelength of a beam is monochromatic
// and the spectral Monte Carlo integral over λ washes out long path differences itself.
#ifndef HUYGENS_COHERENCE_GLSL
#define HUYGENS_COHERENCE_GLSL
#include "lib/constants.glsl"

#include "shared/beam_coherence.h"
#include "lib/frames.glsl"

const float kMetresPerNanometre = 1.0e-9;

// ---- sources ---------------------------------------------------------------------------

// An emitter of area A: D = A·I, r = 0 (fully incoherent at the source). A is clamped
// below at kMinSourceArea_m2 so that D stays positive definite.
Coherence coherenceFromAreaSource(float area_m2) {
    float a = max(area_m2, kMinSourceArea_m2);
    Coherence c;
    c.D = vec3(a, 0.0, a);
    c.distance_m = 0.0;
    return c;
}

// A distant light of solid angle Ω: a disc of area Ω R² at the nominal distance
// R = kDistantSourceDistance_m, so Θ⁻¹ = Ω R² / (λ (R + s))² ≈ Ω / λ² for scene
// distances s ≪ R: coherence area ≈ π λ² / Ω, independent of where the beam is.
Coherence coherenceFromDistantSource(float solidAngle_sr) {
    float a = max(solidAngle_sr, kMinSolidAngle_sr) * kDistantSourceDistance_m * kDistantSourceDistance_m;
    Coherence c;
    c.D = vec3(a, 0.0, a);
    c.distance_m = kDistantSourceDistance_m;
    return c;
}

// Point and spot lights: an area source of kPointSourceArea_m2 (1 mm²).
Coherence coherenceFromPointSource() { return coherenceFromAreaSource(kPointSourceArea_m2); }

// ---- transport -------------------------------------------------------------------------

// Free flight adds to r; D is unchanged.
Coherence propagate(Coherence c, float distance_m) {
    c.distance_m += max(distance_m, 0.0);
    return c;
}

// The beam frame turned by ψ (lib/frames.glsl sign convention): D → Rᵀ D R with
// R = [[cos ψ, −sin ψ], [sin ψ, cos ψ]] (the new axes as columns in the old coordinates).
// rotation: (cos ψ, sin ψ), as lib/frames.glsl frameRotation gives them.
Coherence rotateFrameBy(Coherence c, vec2 rotation) {
    float cs = rotation.x;
    float sn = rotation.y;
    float d11 = c.D.x, d12 = c.D.y, d22 = c.D.z;
    c.D = vec3(d11 * cs * cs + 2.0 * d12 * cs * sn + d22 * sn * sn,
               (d22 - d11) * cs * sn + d12 * (cs * cs - sn * sn),
               d11 * sn * sn - 2.0 * d12 * cs * sn + d22 * cs * cs);
    return c;
}
Coherence rotateFrame(Coherence c, float psi_rad) { return rotateFrameBy(c, vec2(cos(psi_rad), sin(psi_rad))); }

// A rough (non-delta) scatter: D → Uᵀ D U, U = diag(√|cos θo|, 1/√|cos θo|), with D in the
// outgoing beam's s/p frame (first axis s ⟂ to the scattering plane, second axis in it).
// det U = 1: D11·|cos θo|, D12 unchanged, D22/|cos θo|. |cos θo| is clamped at 1e-4.
Coherence roughScatter(Coherence c, float cosThetaO) {
    float cosO = max(abs(cosThetaO), 1e-4);
    c.D = vec3(c.D.x * cosO, c.D.y, c.D.z / cosO);
    return c;
}

// A delta event (mirror, refraction, grating order) maps the incident beam's cross-section
// onto the outgoing one through the surface: a transverse offset v of the incident beam
// hits the surface at x = v − (v·n)/(ωi·n) ωi, which the outgoing beam sees at
// v' = M v = (x·t', x·b'). Then μ'(v') = μ(M⁻¹ v'), so D' = M⁻ᵀ D M⁻¹. Mirror reflection
// in s/p frames gives M = diag(1, −1) (D12 flips sign); refraction diag(1, cos θt/cos θi).
// D is in incidentFrame; the result in outgoingFrame. |det M| is clamped at 1e-4 (grazing).
Coherence transferCoherence(Coherence c, BeamFrame incidentFrame, BeamFrame outgoingFrame, vec3 normal) {
    vec3 wi = incidentFrame.direction;
    float cosI = dot(wi, normal);
    cosI = abs(cosI) < 1e-4 ? (cosI < 0.0 ? -1e-4 : 1e-4) : cosI;
    vec3 axisIn[2] = vec3[2](incidentFrame.tangent, frameBitangent(incidentFrame));
    vec3 axisOut[2] = vec3[2](outgoingFrame.tangent, frameBitangent(outgoingFrame));
    mat2 m;  // m[column][row]: column j is the image of incident axis j
    for (int j = 0; j < 2; ++j) {
        vec3 x = axisIn[j] - (dot(axisIn[j], normal) / cosI) * wi;
        m[j] = vec2(dot(x, axisOut[0]), dot(x, axisOut[1]));
    }
    float det = determinant(m);
    det = abs(det) < 1e-4 ? (det < 0.0 ? -1e-4 : 1e-4) : det;
    mat2 inv = mat2(m[1][1], -m[0][1], -m[1][0], m[0][0]) / det;
    mat2 d = mat2(c.D.x, c.D.y, c.D.y, c.D.z);
    mat2 dOut = transpose(inv) * d * inv;
    c.D = vec3(dOut[0][0], 0.5 * (dOut[1][0] + dOut[0][1]), dOut[1][1]);
    return c;
}

// ---- evaluation ------------------------------------------------------------------------

// vᵀ D v for the packed symmetric D.
float coherenceQuadraticForm(vec3 D, vec2 v) {
    return D.x * v.x * v.x + 2.0 * D.y * v.x * v.y + D.z * v.y * v.y;
}

// μ(v) = exp(−½ vᵀ D v / (λ r)²). μ(0) = 1 always; at r = 0 (on the source) μ(v ≠ 0) = 0:
// the limit of r → 0, a beam is fully incoherent at its source.
float mutualCoherence(Coherence c, float lambda_nm, vec2 v_m) {
    float q = max(coherenceQuadraticForm(c.D, v_m), 0.0);
    if (q == 0.0) return 1.0;
    float lambdaR_m2 = lambda_nm * kMetresPerNanometre * c.distance_m;
    if (lambdaR_m2 <= 0.0) return 0.0;
    float x = sqrt(q) / lambdaR_m2;  // |v| in units of the coherence length along v
    return exp(-0.5 * x * x);
}

// Area of the ellipse vᵀ Θ⁻¹ v ≤ 1 where μ ≥ e^{−1/2}: π / √det Θ⁻¹ = π (λ r)² / √det D.
// For D = A·I: π (λ r)² / A. 0 at r = 0; +∞ for a degenerate D.
float coherenceArea_m2(Coherence c, float lambda_nm) {
    float det = c.D.x * c.D.z - c.D.y * c.D.y;
    if (det <= 0.0) return uintBitsToFloat(0x7f800000u);
    float lambdaR_m2 = lambda_nm * kMetresPerNanometre * c.distance_m;
    return kPi * lambdaR_m2 * (lambdaR_m2 / sqrt(det));
}

// Coherence between the wave reflected at a film's top and the one reflected at its
// bottom. The second enters at a point s = 2 d tan θ1 away along the plane of incidence
// (n0 sin θ0 = n1 sin θ1), i.e. s cos θ0 away across the incident beam. D must be in the
// incident s/p frame (interfaceIncidentFrame): first axis s ⟂ to the plane of incidence,
// second axis p in it, so μ = mutualCoherence(c, λ, (0, s cos θ0)).
// Total reflection at the top (n0 sin θ0 ≥ n1) leaves no second wave to shear: 1.
float thinFilmMutualCoherence(Coherence c, float lambda_nm, float cosTheta0, float n0, float n1,
                              float thickness_nm) {
    float cos0 = min(abs(cosTheta0), 1.0);
    float sin1 = n0 * sqrt(max(1.0 - cos0 * cos0, 0.0)) / n1;
    if (sin1 >= 1.0) return 1.0;
    float cos1 = sqrt(1.0 - sin1 * sin1);
    float shear_m = 2.0 * abs(thickness_nm) * kMetresPerNanometre * sin1 / cos1;
    return mutualCoherence(c, lambda_nm, vec2(0.0, shear_m * cos0));
}

#endif
