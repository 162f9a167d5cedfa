// The Gaussian-Schell coherence state a beam carries (shared by all its wavelengths).
// Model, units and the functions that act on it: shaders/lib/coherence.glsl and
// docs/physics/coherence_and_gratings.md.
#ifndef HUYGENS_BEAM_COHERENCE_H
#define HUYGENS_BEAM_COHERENCE_H
#include "host_device.h"

HD_BEGIN_NAMESPACE

// Θ⁻¹ = D / (λ r)²; μ(v) = exp(−½ vᵀ Θ⁻¹ v), v a transverse separation in the beam frame.
struct Coherence {
    vec3 D;            // symmetric 2×2 diffusivity (D11, D12, D22) in the beam frame, m²
    float distance_m;  // r: distance travelled from the (equivalent) source
};
HD_CHECK_SIZE(Coherence, 16);
HD_CHECK_OFFSET(Coherence, distance_m, 12);

// Point and spot lights have no area; they get this one (1 mm²).
HD_CONST(float, kPointSourceArea_m2, 1.0e-6f);
// Lower clamp of an emitter's area, so that D stays positive definite (10 µm × 10 µm).
HD_CONST(float, kMinSourceArea_m2, 1.0e-10f);
// A distant light of solid angle Ω is modelled as a disc of area Ω·R² at this nominal
// distance R, so D is an area like for every other source: 100 km, far beyond any scene,
// so that the r a beam adds inside the scene changes its coherence area by < 2 % per km.
HD_CONST(float, kDistantSourceDistance_m, 1.0e5f);
// A directional light (KHR_lights_punctual) is the sun: its solid angle, sr.
HD_CONST(float, kSunSolidAngle_sr, 6.8e-5f);
// Lower clamp of a distant light's solid angle (sr), for the same reason.
HD_CONST(float, kMinSolidAngle_sr, 1.0e-12f);

HD_END_NAMESPACE
#endif
