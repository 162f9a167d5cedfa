// Spectral constants shared by C++ and GLSL (docs/physics/spectrum.md).
#ifndef HUYGENS_SPECTRAL_CONSTANTS_H
#define HUYGENS_SPECTRAL_CONSTANTS_H
#include "host_device.h"

// Wavelengths carried per path. A compile-time choice: define HUYGENS_WAVELENGTHS (1..4)
// before including this header, in C++ and in every shader alike, to change it. Storage
// is always a vec4 per path; lanes i >= N are dead (pdf 0) and never measured.
#ifndef HUYGENS_WAVELENGTHS
#define HUYGENS_WAVELENGTHS 4
#endif
#if HUYGENS_WAVELENGTHS < 1 || HUYGENS_WAVELENGTHS > 4
#error "HUYGENS_WAVELENGTHS must be 1, 2, 3 or 4 (one vec4 per path)"
#endif

HD_BEGIN_NAMESPACE

HD_CONST(uint, kWavelengthsPerPath, HUYGENS_WAVELENGTHS);

// Hero wavelengths are drawn ∝ sech²(a (λ − c)) on the range (the shape of pbrt-v4's
// visible-wavelength sampling, after Radziszewski et al. 2009): close to the CMFs' sum,
// so the colour noise of a 1-spp image is much lower than with λ uniform.
HD_CONST(float, kHeroSamplingCentre_nm, 538.0f);
HD_CONST(float, kHeroSamplingScale_per_nm, 0.0072f);

// Sampled (and measured) wavelength range, nm.
HD_CONST(float, kLambdaMin_nm, 380.0f);
HD_CONST(float, kLambdaMax_nm, 720.0f);
HD_CONST(float, kLambdaRange_nm, 340.0f);

// Correlation length ℓ of the random rough surface behind glTF roughness: with Gaussian
// heights (RMS σ) and a Gaussian autocorrelation of length ℓ the RMS slope is m = 2σ/ℓ,
// and GGX α ≈ m, so σ = α ℓ / 2 (microfacet.glsl, roughnessToHeightRms_nm).
HD_CONST(float, kSurfaceCorrelationLength_um, 10.0f);

HD_END_NAMESPACE

#endif
