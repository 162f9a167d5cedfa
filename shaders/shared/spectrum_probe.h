// Rows of the spectrum test kernel (shaders/tests/spectrum_probe.comp): one invocation
// per row evaluates one library function, chosen by `function`, on `a`/`b`.
#ifndef HUYGENS_SPECTRUM_PROBE_H
#define HUYGENS_SPECTRUM_PROBE_H
#include "host_device.h"

HD_BEGIN_NAMESPACE

// function ids; inputs → outputs
// spectrum.glsl
HD_CONST(uint, kProbeSampleWavelengths, 0u);    // a.x u → r0 λ, r1 pdf
HD_CONST(uint, kProbeMisWeights, 1u);           // a pdf → r0 spectralMisWeight(i), r1 spectralMisWeights
HD_CONST(uint, kProbeCollapseToHero, 2u);       // a.x u → r0 λ, r1 pdf, r2 MIS weights after collapseToHero
HD_CONST(uint, kProbeCieXyz, 3u);               // a.x λ → r0.xyz cieXyzFit
HD_CONST(uint, kProbeRgbWeight, 4u);            // a.x λ → r0.xyz wavelengthToRgbWeight, r0.w illuminantD65
HD_CONST(uint, kProbeXyzToRgb, 5u);             // a.xyz → r0.xyz xyzToLinearRec709, r0.w rgbLuminance(a.xyz)
HD_CONST(uint, kProbeSpectrumToRgb, 6u);        // a.x u, a.y > ½: collapse, b values → r0.xyz RGB, r1 λ
HD_CONST(uint, kProbeReflectance, 7u);          // a.xyz coefficients, b λ(4) → r0 sigmoidPolynomial4
HD_CONST(uint, kProbeEmission, 8u);             // a coefficients+scale, b λ(4) → r0 emissionSpectrum4
// sampling.glsl
HD_CONST(uint, kProbeCosineHemisphere, 9u);     // a.xy u → r0.xyz ω, r0.w pdf
HD_CONST(uint, kProbeCosinePdf, 10u);           // a.x cos θ → r0.x cosineHemispherePdf
HD_CONST(uint, kProbeUniformSphere, 11u);       // a.xy u → r0.xyz ω, r0.w pdf
HD_CONST(uint, kProbeUniformHemisphere, 12u);   // a.xy u → r0.xyz ω, r0.w pdf
HD_CONST(uint, kProbeOrthonormalBasis, 13u);    // a.xyz n → r0.xyz t, r1.xyz b
HD_CONST(uint, kProbeTriangle, 14u);            // a.xy u → r0.xyz barycentrics
HD_CONST(uint, kProbeAliasTable, 15u);          // a.x u → r0.x slot, r0.y chosen, r0.z triangle, r0.w pdf
HD_CONST(uint, kProbePdfConversions, 16u);      // a (pA or pω, d, cos, sinθ) → r0 (A→ω, ω→A, θφ→ω)
// microfacet.glsl
HD_CONST(uint, kProbeGgxD, 17u);                // a.xyz h, a.w α → r0.x ggxD
HD_CONST(uint, kProbeGgxMasking, 18u);          // a.xyz wo, a.w α, b.xyz wi → r0 (Λ(wo), G1(wo), G1(wi), G2)
HD_CONST(uint, kProbeGgxSample, 19u);           // a.xyz wo, a.w α, b.xy u → r0.xyz h, r0.w D_wo(h),
                                                //   r1.xyz wi, r1.w pdf(wi), r2.x sample weight
HD_CONST(uint, kProbeGgxEval, 20u);             // a.xyz wo, a.w α, b.xyz wi → r0 (f, pdf(wi), weight, D_wo(h))
HD_CONST(uint, kProbeCoherentFraction, 21u);    // a (cos θi, cos θo, σ nm, λ nm) → r0.x
HD_CONST(uint, kProbeRoughness, 22u);           // a.x roughness → r0.x α, r0.y σ nm
// uplift.glsl (binding 3: the uplift table)
HD_CONST(uint, kProbeUplift, 23u);              // a.xyz rgb → r0.xyz upliftCoefficients

struct SpectrumProbeRow {
    uint function;
    uint pad0;
    uint pad1;
    uint pad2;
    vec4 a;
    vec4 b;
};
HD_CHECK_SIZE(SpectrumProbeRow, 48);
HD_CHECK_OFFSET(SpectrumProbeRow, a, 16);

struct SpectrumProbeResult {
    vec4 r0;
    vec4 r1;
    vec4 r2;
};
HD_CHECK_SIZE(SpectrumProbeResult, 48);

struct SpectrumProbePush {
    uint rowCount;
    uint aliasCount;  // entries in the alias-table binding
    uint pad0;
    uint pad1;
};
HD_CHECK_SIZE(SpectrumProbePush, 16);

HD_END_NAMESPACE
#endif
