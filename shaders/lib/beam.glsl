// A PLT beam (docs/physics.md "The beam"): per wavelength a Stokes vector, one polarization
// frame and one Gaussian-Schell coherence state shared by its wavelengths. Beams are
// never merged on their way; the detector adds a path's beams (lib/detector.glsl).
//
// Frame conventions meet here: Stokes vectors and Fresnel Mueller matrices use the beam
// tangent (S1 > 0 along it; at an interface the tangent is p = s × k, lib/fresnel.glsl),
// and lib/coherence.glsl's interface functions want D in an s-first frame. Turning the
// (p, s) frame by +π/2 gives (s, −p), which is their (s, p) frame turned by π — and a
// turn by π leaves D unchanged — so sFirstCoherence below is all the glue needed.
#ifndef HUYGENS_BEAM_GLSL
#define HUYGENS_BEAM_GLSL
#include "lib/coherence.glsl"
#include "lib/frames.glsl"
#include "lib/stokes.glsl"

struct Beam {
    mat4 stokes;          // column i: (S0, S1, S2, S3) of wavelength i
    BeamFrame frame;      // direction of travel and Stokes tangent
    Coherence coherence;  // D in the frame's (tangent, bitangent) axes
};

// An unpolarized beam leaving a source along `direction` with S0 = value[i].
Beam sourceBeam(vec4 value, vec3 direction, Coherence coherence) {
    Beam b;
    b.stokes = mat4(vec4(value.x, 0, 0, 0), vec4(value.y, 0, 0, 0), vec4(value.z, 0, 0, 0), vec4(value.w, 0, 0, 0));
    b.frame = beamFrame(direction);
    b.coherence = coherence;
    return b;
}

void beamPropagate(inout Beam b, float distance_m) { b.coherence = propagate(b.coherence, distance_m); }

// Re-expresses the beam with a new tangent (same direction): Stokes (S1, S2) and D turn.
void beamRotateTo(inout Beam b, vec3 tangent) {
    vec3 t = transverseTangent(b.frame.direction, tangent);
    vec2 rotation = frameRotation(b.frame.direction, b.frame.tangent, t);
    b.stokes = muellerRotatorOf(rotation) * b.stokes;
    b.coherence = rotateFrameBy(b.coherence, rotation);
    b.frame.tangent = t;
}

// Sets wavelength i's Mueller matrix of a scatter's mm[4] by selects: written at a loop
// index, lavapipe would keep the array in scratch memory (docs/performance.md "Constant
// tables on lavapipe").
void setWavelengthMueller(inout mat4 mm[4], uint i, mat4 value) {
    [[unroll]] for (uint j = 0u; j < 4u; ++j)
        if (j == i) mm[j] = value;
}

// Applies one Mueller matrix per wavelength (the beam must be in the matrices' frame).
void beamApply(inout Beam b, mat4 m0, mat4 m1, mat4 m2, mat4 m3) {
    b.stokes[0] = m0 * b.stokes[0];
    b.stokes[1] = m1 * b.stokes[1];
    b.stokes[2] = m2 * b.stokes[2];
    b.stokes[3] = m3 * b.stokes[3];
}

void beamScale(inout Beam b, vec4 factor) {
    b.stokes[0] *= factor.x;
    b.stokes[1] *= factor.y;
    b.stokes[2] *= factor.z;
    b.stokes[3] *= factor.w;
}

vec4 beamIntensity(Beam b) { return vec4(b.stokes[0].x, b.stokes[1].x, b.stokes[2].x, b.stokes[3].x); }

// The beam's coherence in the s-first interface frame lib/coherence.glsl expects, when
// the beam is in the Fresnel (p-tangent) frame.
Coherence sFirstCoherence(Beam b) { return rotateFrame(b.coherence, 0.5 * kPi); }
#endif
