// Stokes vectors (vec4 = S0, S1, S2, S3) and Mueller matrices (mat4).
//
// Frame: a beam carries its propagation direction k and a unit transverse tangent x; the
// second transverse axis is y = k × x, so (x, y, k) is right-handed. With the Jones
// vector (Ex, Ey) of the field along (x, y) and fields ∝ exp(i(k·r − ωt)):
//   S0 = |Ex|² + |Ey|²
//   S1 = |Ex|² − |Ey|²          +S1: linearly polarized along the tangent x
//   S2 = 2 Re(Ex Ey*)           +S2: linear at +45° (from x toward y)
//   S3 = 2 Im(Ex Ey*)           +S3: right-handed circular in the optics convention
//                               (Born & Wolf): seen by an observer facing the oncoming
//                               beam, E turns clockwise, i.e. negatively about k.
// Mueller matrices act on column Stokes vectors: S_out = M * S_in. GLSL's mat4 is column
// major, so every matrix here is built from its rows with muellerFromRows.
#ifndef HUYGENS_STOKES_GLSL
#define HUYGENS_STOKES_GLSL

#include "lib/complex.glsl"

// Builds the matrix whose i-th row is ri (GLSL constructors take columns).
mat4 muellerFromRows(vec4 r0, vec4 r1, vec4 r2, vec4 r3) { return transpose(mat4(r0, r1, r2, r3)); }

// Row i of M (M[j] is column j).
vec4 muellerRow(mat4 m, int i) { return vec4(m[0][i], m[1][i], m[2][i], m[3][i]); }

vec4 stokesUnpolarized(float intensity) { return vec4(intensity, 0.0, 0.0, 0.0); }

// Stokes vector of a fully polarized field with Jones vector (ex, ey) in the beam frame.
vec4 stokesFromJones(vec2 ex, vec2 ey) {
    vec2 exy = cmul(ex, cconj(ey));
    return vec4(cabs2(ex) + cabs2(ey), cabs2(ex) - cabs2(ey), 2.0 * exy.x, 2.0 * exy.y);
}

// Mueller matrix of the diagonal Jones matrix diag(ap, as) in the frame x = p, y = s
// (Fresnel events, thin films; see fresnel.glsl for the p/s frame):
//   [[A, B, 0, 0], [B, A, 0, 0], [0, 0, C, S], [0, 0, −S, C]]
//   A = (|as|² + |ap|²)/2, B = (|ap|² − |as|²)/2, C = Re(as ap*), S = Im(as ap*).
// It follows from the Stokes definitions above with Ex' = ap Ex, Ey' = as Ey.
mat4 muellerFromAmplitudes(vec2 as, vec2 ap) {
    float A = 0.5 * (cabs2(as) + cabs2(ap));
    float B = 0.5 * (cabs2(ap) - cabs2(as));
    vec2 c = cmul(as, cconj(ap));
    return muellerFromRows(vec4(A, B, 0.0, 0.0), vec4(B, A, 0.0, 0.0), vec4(0.0, 0.0, c.x, c.y),
                           vec4(0.0, 0.0, -c.y, c.x));
}

// Re-expresses a Stokes vector in the frame whose tangent is the old one turned by psi
// about k (positive: from x toward y = k × x). A field linear at angle α from x is at
// α − psi in the new frame, so (S1, S2) turn by −2 psi:
//   S1' = cos2ψ S1 + sin2ψ S2,  S2' = −sin2ψ S1 + cos2ψ S2,  S0, S3 unchanged.
// R(a) R(b) = R(a + b); R(π) = I. The angle between two frames' tangents comes from
// frameRotationAngle in lib/frames.glsl (same sign).
// rotation: (cos ψ, sin ψ), as lib/frames.glsl frameRotation gives them.
mat4 muellerRotatorOf(vec2 rotation) {
    float c = rotation.x * rotation.x - rotation.y * rotation.y;  // cos 2ψ
    float s = 2.0 * rotation.x * rotation.y;                      // sin 2ψ
    return muellerFromRows(vec4(1.0, 0.0, 0.0, 0.0), vec4(0.0, c, s, 0.0), vec4(0.0, -s, c, 0.0),
                           vec4(0.0, 0.0, 0.0, 1.0));
}
mat4 muellerRotator(float psi_rad) { return muellerRotatorOf(vec2(cos(psi_rad), sin(psi_rad))); }

// Ideal linear polarizer with its transmission axis at axis_rad from the frame tangent
// (positive toward y):  ½ [[1, c, s, 0], [c, c², cs, 0], [s, cs, s², 0], [0, 0, 0, 0]],
// c = cos 2θ, s = sin 2θ. Unpolarized I0 → I0/2; then a second one at Δθ → (I0/2) cos²Δθ.
mat4 muellerIdealPolarizer(float axis_rad) {
    float c = cos(2.0 * axis_rad);
    float s = sin(2.0 * axis_rad);
    return 0.5 * muellerFromRows(vec4(1.0, c, s, 0.0), vec4(c, c * c, c * s, 0.0), vec4(s, c * s, s * s, 0.0),
                                 vec4(0.0));
}

// Partial polarizer of the detector (docs/physics.md "The detector"): M = (1 − strength) I
// + strength Mpol(θ), strength in [0, 1] (0: no filter, 1: ideal polarizer).
mat4 muellerLinearPolarizer(float axis_rad, float strength) {
    return (1.0 - strength) * mat4(1.0) + strength * muellerIdealPolarizer(axis_rad);
}

// √(S1² + S2² + S3²) / S0, 0 for a dark beam.
float degreeOfPolarization(vec4 s) { return s.x > 0.0 ? length(s.yzw) / s.x : 0.0; }

// Keeps the intensity, drops all polarization (diffuse scattering).
vec4 depolarize(vec4 s) { return vec4(s.x, 0.0, 0.0, 0.0); }

#endif
