#version 460
// Test kernel for the optics GLSL library: invocation i evaluates row i of a table of
// inputs (shared/optics_probe.h) with the library function its `function` names.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_scalar_block_layout : require
#include "shared/optics_probe.h"
#include "shared/probe_layout.h"
#include "lib/complex.glsl"
#include "lib/stokes.glsl"
#include "lib/fresnel.glsl"
#include "lib/metals.glsl"
#include "lib/thin_film.glsl"

layout(local_size_x = kProbeWorkgroupSize) in;
layout(set = 0, binding = kProbeRowsBinding, scalar) readonly buffer Inputs { OpticsProbeInput rows[]; };
layout(set = 0, binding = kProbeResultsBinding, scalar) writeonly buffer Outputs { OpticsProbeOutput results[]; };
layout(push_constant, scalar) uniform Push { OpticsProbePush push; };

OpticsProbeOutput evaluate(OpticsProbeInput row) {
    OpticsProbeOutput o;
    o.mueller = mat4(0.0);
    o.a0 = vec4(0.0);
    o.a1 = vec4(0.0);
    o.stokes = vec4(0.0);
    o.scalars = vec4(0.0);
    vec2 rs, rp, ts, tp;
    switch (row.function) {
    case kProbeComplex: {
        vec2 z = row.params.xy;
        vec2 w = row.params.zw;
        o.a0 = vec4(cmul(z, w), cconj(z));
        o.a1 = vec4(cdiv(z, w), csqrt(z));
        o.scalars = vec4(cabs2(z), cabs(z), cexpi(row.angle_rad));
        break;
    }
    case kProbeStokesFromJones:
        o.stokes = stokesFromJones(row.params.xy, row.params.zw);
        break;
    case kProbeMuellerFromAmplitudes:
        o.mueller = muellerFromAmplitudes(row.params.xy, row.params.zw);
        break;
    case kProbeRotator:
        o.mueller = muellerRotator(row.angle_rad);
        break;
    case kProbePolarizer:
        o.mueller = muellerLinearPolarizer(row.angle_rad, row.strength);
        break;
    case kProbeStokesUtilities:
        o.scalars.x = degreeOfPolarization(row.stokesIn);
        o.stokes = depolarize(row.stokesIn);
        break;
    case kProbeFresnelAmplitudes:
        fresnelAmplitudes(row.cosTheta, row.n0, row.n2, rs, rp, ts, tp);
        o.a0 = vec4(rs, rp);
        o.a1 = vec4(ts, tp);
        o.scalars = vec4(fresnelReflectanceUnpolarized(row.cosTheta, row.n0, row.n2), brewsterAngle(row.n0, row.n2.x),
                         fresnelTransmissionFactors(row.cosTheta, row.n0, row.n2));
        break;
    case kProbeFresnelReflection:
        o.mueller = fresnelReflectionMueller(row.cosTheta, row.n0, row.n2);
        break;
    case kProbeFresnelTransmission:
        o.mueller = fresnelTransmissionMueller(row.cosTheta, row.n0, row.n2);
        break;
    case kProbeMetalIndex:
        o.a0.xy = metalIndex(row.metal, row.lambda_nm);
        break;
    case kProbeBaseColor:
        o.a0.xy = conductorIndexFromBaseColor(row.params.rgb, row.lambda_nm);
        o.scalars.x = baseColorReflectance(row.params.rgb, row.lambda_nm);
        o.scalars.y = conductorNormalReflectance(o.a0.xy);
        break;
    case kProbeConductorFromReflectance:
        o.a0.xy = conductorIndexFromReflectance(row.params.x);
        break;
    case kProbeThinFilmAmplitudes:
        thinFilmAmplitudes(row.cosTheta, row.n0, row.filmIndex, row.n2, row.thickness_nm, row.lambda_nm, rs, rp, ts,
                           tp);
        o.a0 = vec4(rs, rp);
        o.a1 = vec4(ts, tp);
        break;
    case kProbeThinFilmReflection:
        o.mueller = thinFilmReflectionMueller(row.cosTheta, row.n0, row.filmIndex, row.n2, row.thickness_nm,
                                              row.lambda_nm, row.mu);
        break;
    case kProbeThinFilmTransmission:
        o.mueller = thinFilmTransmissionMueller(row.cosTheta, row.n0, row.filmIndex, row.n2, row.thickness_nm,
                                                row.lambda_nm, row.mu);
        break;
    case kProbeFresnelFrame: {
        vec3 s = fresnelSDirection(row.params.xyz, row.direction.xyz);
        o.a0.xyz = s;
        o.a1.xyz = fresnelPDirection(s, row.direction.xyz);
        o.stokes.xyz = fresnelPDirection(s, row.params2.xyz);
        break;
    }
    default:
        break;
    }
    // Every Mueller row is also applied to the input Stokes vector.
    if (row.function != kProbeStokesFromJones && row.function != kProbeStokesUtilities &&
        row.function != kProbeFresnelFrame)
        o.stokes = o.mueller * row.stokesIn;
    return o;
}

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= push.rowCount) return;
    results[i] = evaluate(rows[i]);
}
