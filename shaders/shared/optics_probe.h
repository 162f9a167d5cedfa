// Layouts of shaders/tests/optics_probe.comp: one invocation evaluates one table row, a
// call of the optics GLSL library chosen by `function` (tests/physics/optics_test.cpp).
#ifndef HUYGENS_OPTICS_PROBE_H
#define HUYGENS_OPTICS_PROBE_H
#include "host_device.h"

HD_BEGIN_NAMESPACE

// What a row calls, and where its results go (unused outputs stay zero).
HD_CONST(uint, kProbeComplex, 0u);                  // params (z, w): a0 = (z·w, z*), a1 = (z/w, √z),
                                                    //   scalars = (|z|², |z|, e^{i angle_rad})
HD_CONST(uint, kProbeStokesFromJones, 1u);          // params (ex, ey) → stokes
HD_CONST(uint, kProbeMuellerFromAmplitudes, 2u);    // params (as, ap) → mueller, stokes = M·stokesIn
HD_CONST(uint, kProbeRotator, 3u);                  // angle_rad → mueller, stokes = M·stokesIn
HD_CONST(uint, kProbePolarizer, 4u);                // angle_rad, strength → mueller, stokes = M·stokesIn
HD_CONST(uint, kProbeStokesUtilities, 5u);          // stokesIn → scalars.x = DoP, stokes = depolarize
HD_CONST(uint, kProbeFresnelAmplitudes, 6u);        // cosTheta, n0, n2 → a0 = (rs, rp), a1 = (ts, tp),
                                                    //   scalars = (Runpolarized, brewster(n0, n2.x), ηs, ηp)
HD_CONST(uint, kProbeFresnelReflection, 7u);        // → mueller, stokes = M·stokesIn
HD_CONST(uint, kProbeFresnelTransmission, 8u);      // → mueller, stokes = M·stokesIn
HD_CONST(uint, kProbeMetalIndex, 9u);               // metal, lambda_nm → a0.xy = n + iκ
HD_CONST(uint, kProbeBaseColor, 10u);               // params.rgb, lambda_nm → a0.xy = index, scalars.x = R(λ),
                                                    //   scalars.y = conductorNormalReflectance(index)
HD_CONST(uint, kProbeConductorFromReflectance, 11u);  // params.x = R → a0.xy = index
HD_CONST(uint, kProbeThinFilmAmplitudes, 12u);      // cosTheta, n0, filmIndex, n2, thickness, lambda → a0, a1
HD_CONST(uint, kProbeThinFilmReflection, 13u);      // … + mu → mueller, stokes = M·stokesIn
HD_CONST(uint, kProbeThinFilmTransmission, 14u);    // … + mu → mueller, stokes = M·stokesIn
HD_CONST(uint, kProbeFresnelFrame, 15u);            // params.xyz = normal, direction.xyz = k_in, params2.xyz = k_out
                                                    //   → a0.xyz = s, a1.xyz = p_in, stokes.xyz = p_out

struct OpticsProbeInput {
    uint function;       // kProbe…
    uint metal;          // kMetal… (shared/materials_constants.h)
    float cosTheta;      // cos of the incidence angle, incident side
    float n0;            // real index of the incident medium
    vec2 n2;             // complex index of the second medium / substrate
    float filmIndex;     // real index of a thin film
    float thickness_nm;  // film thickness
    float lambda_nm;     // vacuum wavelength
    float mu;            // mutual coherence across the film, [0, 1]
    float angle_rad;     // rotator / polarizer angle
    float strength;      // polarizer strength, [0, 1]
    vec4 stokesIn;       // Stokes vector the Mueller matrix is applied to
    vec4 params;         // function-specific (complex pairs, a colour, a vector)
    vec4 params2;        // function-specific (a second vector)
    vec4 direction;      // a propagation direction (xyz)
};
HD_CHECK_SIZE(OpticsProbeInput, 112);
HD_CHECK_OFFSET(OpticsProbeInput, stokesIn, 48);

struct OpticsProbeOutput {
    mat4 mueller;   // column major, as GLSL
    vec4 a0;        // two complex numbers
    vec4 a1;        // two complex numbers
    vec4 stokes;
    vec4 scalars;
};
HD_CHECK_SIZE(OpticsProbeOutput, 128);

struct OpticsProbePush {
    uint rowCount;
    uint pad0;
    uint pad1;
    uint pad2;
};
HD_CHECK_SIZE(OpticsProbePush, 16);

HD_END_NAMESPACE
#endif
