#version 460
// Test kernel for lib/spectrum.glsl, lib/sampling.glsl, lib/microfacet.glsl and
// lib/uplift.glsl: one
// invocation per row evaluates the function named by row.function (shared/spectrum_probe.h).
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_scalar_block_layout : require

#include "shared/spectrum_probe.h"
#include "shared/probe_layout.h"
#include "lib/spectrum.glsl"
#include "lib/sampling.glsl"
#include "lib/microfacet.glsl"

layout(local_size_x = kProbeWorkgroupSize) in;

layout(scalar, binding = kProbeRowsBinding) readonly buffer Rows { SpectrumProbeRow rows[]; };
layout(scalar, binding = kProbeResultsBinding) writeonly buffer Results { SpectrumProbeResult results[]; };
layout(scalar, binding = kProbeAliasTableBinding) readonly buffer AliasTable { GpuEmissiveTriangle aliasTable[]; };
layout(scalar, binding = kProbeUpliftTableBinding) readonly buffer UpliftTable { float upliftTable[]; };
layout(push_constant, scalar) uniform Push { SpectrumProbePush push; };

#include "lib/uplift.glsl"

SpectrumProbeResult evaluateSpectrum(uint function, vec4 a, vec4 b) {
    SpectrumProbeResult r;
    r.r0 = vec4(0.0);
    r.r1 = vec4(0.0);
    r.r2 = vec4(0.0);
    if (function == kProbeSampleWavelengths) {
        const WavelengthSample s = sampleWavelengths(a.x);
        r.r0 = s.lambda_nm;
        r.r1 = s.pdf;
    } else if (function == kProbeMisWeights) {
        WavelengthSample s;
        s.lambda_nm = vec4(500.0);
        s.pdf = a;
        for (uint i = 0u; i < 4u; ++i) r.r0[i] = spectralMisWeight(s, i);
        r.r1 = spectralMisWeights(s);
    } else if (function == kProbeCollapseToHero) {
        const WavelengthSample s = collapseToHero(sampleWavelengths(a.x));
        r.r0 = s.lambda_nm;
        r.r1 = s.pdf;
        r.r2 = spectralMisWeights(s);
    } else if (function == kProbeCieXyz) {
        r.r0 = vec4(cieXyzFit(a.x), 0.0);
    } else if (function == kProbeRgbWeight) {
        r.r0 = vec4(wavelengthToRgbWeight(a.x), illuminantD65(a.x));
    } else if (function == kProbeXyzToRgb) {
        r.r0 = vec4(xyzToLinearRec709(a.xyz), rgbLuminance(a.xyz));
    } else if (function == kProbeSpectrumToRgb) {
        WavelengthSample s = sampleWavelengths(a.x);
        if (a.y > 0.5) s = collapseToHero(s);
        r.r0 = vec4(spectrumToRgb(s, b), 0.0);
        r.r1 = s.lambda_nm;
    } else if (function == kProbeReflectance) {
        r.r0 = sigmoidPolynomial4(a.xyz, b);
    } else if (function == kProbeEmission) {
        r.r0 = emissionSpectrum4(a, b);
    }
    return r;
}

SpectrumProbeResult evaluateSampling(uint function, vec4 a, vec4 b) {
    SpectrumProbeResult r;
    r.r0 = vec4(0.0);
    r.r1 = vec4(0.0);
    r.r2 = vec4(0.0);
    if (function == kProbeCosineHemisphere) {
        const vec3 w = sampleCosineHemisphere(a.xy);
        r.r0 = vec4(w, cosineHemispherePdf(w.z));
    } else if (function == kProbeCosinePdf) {
        r.r0.x = cosineHemispherePdf(a.x);
    } else if (function == kProbeUniformSphere) {
        r.r0 = vec4(sampleUniformSphere(a.xy), uniformSpherePdf());
    } else if (function == kProbeUniformHemisphere) {
        r.r0 = vec4(sampleUniformHemisphere(a.xy), uniformHemispherePdf());
    } else if (function == kProbeOrthonormalBasis) {
        vec3 t;
        vec3 bt;
        orthonormalBasis(a.xyz, t, bt);
        r.r0 = vec4(t, 0.0);
        r.r1 = vec4(bt, 0.0);
        // A round trip through the frame: must give back b.xyz.
        const vec3 local = worldToLocal(b.xyz, t, bt, a.xyz);
        r.r2 = vec4(localToWorld(local, t, bt, a.xyz), 0.0);
    } else if (function == kProbeTriangle) {
        r.r0 = vec4(sampleTriangleBarycentrics(a.xy), 0.0);
    } else if (function == kProbeAliasTable) {
        float uRemapped;
        const uint slot = aliasTableSlot(a.x, push.aliasCount, uRemapped);
        const uint chosen = aliasTableChoose(aliasTable[slot], slot, uRemapped);
        r.r0 = vec4(float(slot), float(chosen), float(aliasTable[chosen].triangle), aliasTable[chosen].pdf);
    } else if (function == kProbePdfConversions) {
        r.r0 = vec4(areaToSolidAnglePdf(a.x, a.y, a.z), solidAngleToAreaPdf(a.x, a.y, a.z),
                    sphericalToSolidAnglePdf(a.x, a.w), 0.0);
    }
    return r;
}

SpectrumProbeResult evaluateMicrofacet(uint function, vec4 a, vec4 b) {
    SpectrumProbeResult r;
    r.r0 = vec4(0.0);
    r.r1 = vec4(0.0);
    r.r2 = vec4(0.0);
    const float alpha = a.w;
    if (function == kProbeGgxD) {
        r.r0.x = ggxD(a.xyz, alpha);
    } else if (function == kProbeGgxMasking) {
        r.r0 = vec4(ggxLambda(a.xyz, alpha), ggxG1(a.xyz, alpha), ggxG1(b.xyz, alpha), ggxG2(a.xyz, b.xyz, alpha));
    } else if (function == kProbeGgxSample) {
        const vec3 wo = a.xyz;
        const vec3 h = ggxSampleVisibleNormal(wo, alpha, b.xy);
        const vec3 wi = reflect(-wo, h);
        r.r0 = vec4(h, ggxVisibleNormalPdf(wo, h, alpha));
        r.r1 = vec4(wi, ggxReflectionPdf(wo, wi, alpha));
        r.r2.x = ggxReflectionSampleWeight(wo, wi, alpha);
    } else if (function == kProbeGgxEval) {
        const vec3 wo = a.xyz;
        const vec3 wi = b.xyz;
        const vec3 h = normalize(wo + wi);
        r.r0 = vec4(ggxReflectionBrdf(wo, wi, alpha), ggxReflectionPdf(wo, wi, alpha),
                    ggxReflectionSampleWeight(wo, wi, alpha), ggxVisibleNormalPdf(wo, h, alpha));
    } else if (function == kProbeCoherentFraction) {
        r.r0.x = coherentFraction(a.x, a.y, a.z, a.w);
    } else if (function == kProbeRoughness) {
        r.r0 = vec4(ggxAlphaFromRoughness(a.x), roughnessToHeightRms_nm(a.x), 0.0, 0.0);
    }
    return r;
}

void main() {
    const uint index = gl_GlobalInvocationID.x;
    if (index >= push.rowCount) return;
    const uint function = rows[index].function;
    const vec4 a = rows[index].a;
    const vec4 b = rows[index].b;
    SpectrumProbeResult r;
    if (function == kProbeUplift) {
        r.r0 = vec4(upliftCoefficients(a.xyz), 0.0);
        r.r1 = vec4(0.0);
        r.r2 = vec4(0.0);
    } else if (function <= kProbeEmission) {
        r = evaluateSpectrum(function, a, b);
    } else if (function <= kProbePdfConversions) {
        r = evaluateSampling(function, a, b);
    } else {
        r = evaluateMicrofacet(function, a, b);
    }
    results[index] = r;
}
