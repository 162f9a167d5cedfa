// Spectral sampling and measurement (docs/physics/spectrum.md "Hero wavelength sampling",
// "Measurement"). Wavelengths in nm; a path carries N = kWavelengthsPerPath
// wavelengths in one vec4, lanes i >= N dead.
#ifndef HUYGENS_SPECTRUM_GLSL
#define HUYGENS_SPECTRUM_GLSL
#extension GL_EXT_control_flow_attributes : require

#include "shared/spectral_constants.h"

// ---- hero wavelength sampling ---------------------------------------------------------

// lambda_nm[i]: the wavelengths, lane 0 the hero. pdf[i]: the pdf product of lane i,
// starting at the wavelength pdf 1/340 nm⁻¹; 0 marks a dead lane (never measured).
struct WavelengthSample {
    vec4 lambda_nm;
    vec4 pdf;
};

// The hero density on [380, 720): p(λ) = a sech²(a (λ − c)) / (tanh(a (720 − c)) − tanh(a (380 − c))).
float heroWavelengthPdf(float lambda_nm) {
    const float a = kHeroSamplingScale_per_nm;
    const float t0 = tanh(a * (kLambdaMin_nm - kHeroSamplingCentre_nm));
    const float t1 = tanh(a * (kLambdaMax_nm - kHeroSamplingCentre_nm));
    const float c = cosh(a * (lambda_nm - kHeroSamplingCentre_nm));
    return a / ((t1 - t0) * c * c);
}

// λ0 by inverting the CDF at u; λi = λ0 + i·340/N wrapped into [380, 720). Lane i's pdf
// is the hero density at λi: with the balance heuristic over the N rotations every lane
// then weighs 1 / Σ_k p(λk) (spectrumToRgb), the hero-wavelength estimator.
WavelengthSample sampleWavelengths(float u) {
    WavelengthSample s;
    const float a = kHeroSamplingScale_per_nm;
    const float t0 = tanh(a * (kLambdaMin_nm - kHeroSamplingCentre_nm));
    const float t1 = tanh(a * (kLambdaMax_nm - kHeroSamplingCentre_nm));
    const float hero_nm = clamp(kHeroSamplingCentre_nm + atanh(mix(t0, t1, clamp(u, 0.0, 1.0))) / a, kLambdaMin_nm,
                                kLambdaMax_nm - 1e-3);
    const float step_nm = kLambdaRange_nm / float(kWavelengthsPerPath);
    for (uint i = 0u; i < 4u; ++i) {
        float lambda_nm = hero_nm + float(i) * step_nm;
        if (lambda_nm >= kLambdaMax_nm) lambda_nm -= kLambdaRange_nm;
        const bool live = i < kWavelengthsPerPath;
        s.lambda_nm[i] = live ? lambda_nm : hero_nm;
        s.pdf[i] = live ? heroWavelengthPdf(lambda_nm) : 0.0;
    }
    return s;
}

bool wavelengthAlive(WavelengthSample s, uint i) { return s.pdf[i] > 0.0; }

// Balance heuristic over the N rotations: w_i = p_i / Σ_j p_j (1/N while all pdfs are
// equal); 0 for a dead lane. The live lanes' weights sum to 1.
float spectralMisWeight(WavelengthSample s, uint i) {
    const float total = s.pdf.x + s.pdf.y + s.pdf.z + s.pdf.w;
    return total > 0.0 ? s.pdf[i] / total : 0.0;
}

vec4 spectralMisWeights(WavelengthSample s) {
    const float total = s.pdf.x + s.pdf.y + s.pdf.z + s.pdf.w;
    return total > 0.0 ? s.pdf / total : vec4(0.0);
}

// After a dispersive delta lobe only the hero keeps its direction: the other lanes die
// and the hero's MIS weight becomes p0/p0 = 1 instead of 1/N. Unbiased because for such
// a path the techniques with another hero have zero density (their delta lobe points
// elsewhere), so the balance heuristic itself gives w0 = 1: the hero alone is the plain
// single-wavelength estimator f(λ0)/p(λ0) with λ0 uniform.
WavelengthSample collapseToHero(WavelengthSample s) {
    s.pdf = vec4(s.pdf.x, 0.0, 0.0, 0.0);
    return s;
}

// ---- measurement: CIE 1931 → XYZ → linear Rec.709 --------------------------------------

float cmfLobe(float lambda_nm, float mu_nm, float sigmaLeft_nm, float sigmaRight_nm) {
    const float t = (lambda_nm - mu_nm) / (lambda_nm < mu_nm ? sigmaLeft_nm : sigmaRight_nm);
    return exp(-0.5 * t * t);
}

// CIE 1931 2° x̄ȳz̄: the multi-lobe piecewise-Gaussian fit of Wyman, Sloan & Shirley,
// "Simple Analytic Approximations to the CIE XYZ Color Matching Functions", JCGT 2(2)
// 2013, eq. 2.
vec3 cieXyzFit(float lambda_nm) {
    const float l = lambda_nm;
    const float x = 1.056 * cmfLobe(l, 599.8, 37.9, 31.0) + 0.362 * cmfLobe(l, 442.0, 16.0, 26.7)
                  - 0.065 * cmfLobe(l, 501.1, 20.4, 26.2);
    const float y = 0.821 * cmfLobe(l, 568.8, 46.9, 40.5) + 0.286 * cmfLobe(l, 530.9, 16.3, 31.1);
    const float z = 1.217 * cmfLobe(l, 437.0, 11.8, 36.0) + 0.681 * cmfLobe(l, 459.0, 26.0, 13.8);
    return vec3(x, y, z);
}

// XYZ → linear Rec.709, derived from the BT.709 primaries and the white D65 *as this
// fit measures it over 380–720 nm* (x̄ȳz̄ white (0.950303, 1, 1.088423)), so the
// white emitter reads exactly (1, 1, 1). src/spectrum derives it; the test compares.
const mat3 kXyzToLinearRec709 = mat3(  // columns
    3.2415463109, -0.9691259132, 0.0556679143,
    -1.5376565834, 1.8757396490, -0.2041156856,
    -0.4986994324, 0.0415500102, 1.0576903710);
// Y of linear Rec.709 (the middle row of RGB → XYZ).
const vec3 kRec709Luminance = vec3(0.2126011972, 0.7152555528, 0.0721432500);

vec3 xyzToLinearRec709(vec3 xyz) { return kXyzToLinearRec709 * xyz; }
float rgbLuminance(vec3 rgb) { return dot(kRec709Luminance, rgb); }

// ∫ ȳ dλ over 380–720 nm (nm): the luminance of the equal-energy spectrum E(λ) = 1.
const float kLuminanceNorm_nm = 106.9118679;

// The CMF row as linear RGB over the norm: RGB = ∫ L(λ) w(λ) dλ, estimated by the mean
// of L(λ) w(λ) / p(λ). E(λ) = 1 has luminance 1; the white emitter reads (1, 1, 1).
vec3 wavelengthToRgbWeight(float lambda_nm) {
    return xyzToLinearRec709(cieXyzFit(lambda_nm)) / kLuminanceNorm_nm;
}

// A wavelength sample with the colour-matching weights of its wavelengths evaluated:
// the fit's exponentials are most of a measurement, and a pass that measures many beams
// at the same wavelengths (the solve's light events of a path) evaluates them once.
struct SpectralResponse {
    WavelengthSample wavelengths;
    mat4x3 rgbWeight;  // column i: wavelengthToRgbWeight(λi)
};

SpectralResponse spectralResponse(WavelengthSample s) {
    SpectralResponse r;
    r.wavelengths = s;
    for (uint i = 0u; i < 4u; ++i) r.rgbWeight[i] = wavelengthToRgbWeight(s.lambda_nm[i]);
    return r;
}

// The same wavelengths after a dispersive lobe (collapseToHero).
SpectralResponse heroOnlyResponse(SpectralResponse r) {
    r.wavelengths = collapseToHero(r.wavelengths);
    return r;
}

// RGB of one path sample: value[i] is lane i's contribution divided by every pdf that is
// not in s.pdf[i]. RGB = Σ_live w_i · value_i · w(λi) / p_i = Σ_live value_i w(λi) / Σ_j p_j.
vec3 responseToRgb(SpectralResponse r, vec4 value) {
    WavelengthSample s = r.wavelengths;
    vec3 rgb = vec3(0.0);
    for (uint i = 0u; i < kWavelengthsPerPath; ++i) {
        if (!wavelengthAlive(s, i)) continue;
        rgb += spectralMisWeight(s, i) * value[i] / s.pdf[i] * r.rgbWeight[i];
    }
    return rgb;
}
vec3 spectrumToRgb(WavelengthSample s, vec4 value) { return responseToRgb(spectralResponse(s), value); }

// ---- white illuminant -----------------------------------------------------------------

// CIE D65 relative spectral power (100 at 560 nm), 380–720 nm every 10 nm (CIE 15:2004).
// Linear interpolation between entries reproduces the CIE 5 nm table exactly.
const float kD65Relative[35] = float[35](
    49.9755, 54.6482, 82.7549, 91.4860, 93.4318, 86.6823, 104.865, 117.008, 117.812,
    114.861, 115.923, 108.811, 109.354, 107.802, 104.790, 107.689, 104.405, 104.046,
    100.000, 96.3342, 95.7880, 88.6856, 90.0062, 89.5991, 87.6987, 83.2886, 83.6992,
    80.0268, 80.2146, 82.2778, 78.2842, 69.7213, 71.6091, 74.3490, 61.6040);
// Scales D65 to the luminance of E(λ) = 1 over the range (fit ȳ): ∫ȳ E dλ / ∫ȳ D65 dλ.
const float kD65Scale = 0.01011588749;

// The spectrum of a unit white emitter: D65, scaled to luminance 1 under our measurement.
// Entries i and i + 1 are picked by one select per entry, not by indexing the array with
// i: lavapipe copies a constant array into scratch memory wherever it is indexed by a
// varying value, which made this lookup 70 % of a plt solve pass (docs/performance.md
// "Constant tables on lavapipe").
// Four wavelengths at once: vec4 arithmetic is one instruction to lavapipe's optimizer
// where four scalar calls are four copies (each inlined copy costs translation time).
vec4 illuminantD65(vec4 lambda_nm) {
    const vec4 position = clamp((lambda_nm - kLambdaMin_nm) / 10.0, 0.0, 34.0);
    const ivec4 i = min(ivec4(position), ivec4(33));
    const vec4 f = position - vec4(i);
    vec4 below = vec4(kD65Relative[0]), above = vec4(kD65Relative[1]);
    [[unroll]] for (int entry = 1; entry < 34; ++entry) {
        bvec4 here = equal(i, ivec4(entry));
        below = mix(below, vec4(kD65Relative[entry]), here);
        above = mix(above, vec4(kD65Relative[entry + 1]), here);
    }
    return kD65Scale * mix(below, above, f);
}
float illuminantD65(float lambda_nm) { return illuminantD65(vec4(lambda_nm)).x; }

// ---- RGB → spectrum uplift (Jakob & Hanika 2019, coefficients solved on the host) -----

// S(x) = ½ + x / (2√(1 + x²)) maps R onto (0, 1). For x < 0 it is written as
// 1 / (2r(r − x)), r = √(1 + x²), which has no cancellation; beyond x = 4096, 1 − S is
// below float resolution and S is exactly 1 (so white is exactly flat 1).
vec4 upliftSigmoid(vec4 x) {
    const vec4 xc = max(x, vec4(-1.0e18));  // keeps r(r − x) finite
    const vec4 r = sqrt(1.0 + xc * xc);
    const vec4 s = mix(0.5 / (r * (r - xc)), 0.5 + 0.5 * xc / r, greaterThanEqual(xc, vec4(0.0)));
    return mix(clamp(s, 0.0, 1.0), vec4(1.0), greaterThanEqual(x, vec4(4096.0)));
}

// Reflectance ρ(λ) = S(c0 t² + c1 t + c2), t = (λ − 380 nm)/340 nm ∈ [0, 1]. Always in
// [0, 1]; coefficients from huygens::spectrum::fitReflectance (src/spectrum).
vec4 sigmoidPolynomial4(vec3 coefficients, vec4 lambda_nm) {
    const vec4 t = (lambda_nm - kLambdaMin_nm) / kLambdaRange_nm;
    return upliftSigmoid((coefficients.x * t + coefficients.y) * t + coefficients.z);
}
float sigmoidPolynomial(vec3 coefficients, float lambda_nm) { return sigmoidPolynomial4(coefficients, vec4(lambda_nm)).x; }

// Emission L(λ) = scale · S(poly(t)) · D65(λ): xyz coefficients, w scale
// (huygens::spectrum::fitEmission). RGB (1,1,1) gives exactly illuminantD65.
vec4 emissionSpectrum4(vec4 coefficientsScale, vec4 lambda_nm) {
    return coefficientsScale.w * sigmoidPolynomial4(coefficientsScale.xyz, lambda_nm) * illuminantD65(lambda_nm);
}
float emissionSpectrum(vec4 coefficientsScale, float lambda_nm) {
    return emissionSpectrum4(coefficientsScale, vec4(lambda_nm)).x;
}

#endif
