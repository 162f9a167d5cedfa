// Host-side mirror of shaders/lib/spectrum.glsl: colour matching functions, the D65
// white, the XYZ → linear Rec.709 measurement and the RGB → spectrum uplift
// (Jakob & Hanika 2019 sigmoid polynomials, solved here per colour). The renderer uses
// it to precompute material coefficients; docs/physics/spectrum.md has the formulas.
#pragma once
#include <glm/glm.hpp>

#include <functional>
#include <vector>

namespace huygens::spectrum {

inline constexpr double kLambdaMin_nm = 380.0;
inline constexpr double kLambdaMax_nm = 720.0;
inline constexpr double kLambdaRange_nm = kLambdaMax_nm - kLambdaMin_nm;

// CIE 1931 2° x̄ȳz̄, the multi-lobe piecewise-Gaussian fit of Wyman, Sloan & Shirley 2013.
glm::dvec3 cieXyzFit(double lambda_nm);

// CIE D65 relative spectral power as tabulated (100 at 560 nm), linear between the 10 nm
// entries (the CIE 5 nm table is exactly that interpolation), clamped outside 380–720 nm.
double illuminantD65Relative(double lambda_nm);

// D65 scaled to the luminance of the equal-energy spectrum E(λ) = 1 over the range:
// the spectrum of a unit white emitter. Measured, it gives linear Rec.709 (1, 1, 1).
double illuminantD65(double lambda_nm);

// Constants of the measurement, derived from first principles (primaries, white, CMFs).
struct ColourConstants {
    glm::dmat3 xyzToRgb{1.0};  // linear Rec.709 from XYZ (white Y = 1 → RGB (1,1,1))
    glm::dmat3 rgbToXyz{1.0};
    glm::dvec3 whiteXyz{0.0};     // D65 through the fit over the range, Y = 1
    double luminanceNorm_nm = 0;  // ∫ ȳ dλ over the range: Y of E(λ) = 1
    double d65Scale = 0;          // illuminantD65 = d65Scale · illuminantD65Relative
};
const ColourConstants& colourConstants();

glm::dvec3 xyzToLinearRec709(const glm::dvec3& xyz);
double rgbLuminance(const glm::dvec3& rgb);

// x̄ȳz̄(λ) → linear RGB divided by the luminance norm: ∫ L(λ) w(λ) dλ is the RGB of L.
glm::dvec3 wavelengthToRgbWeight(double lambda_nm);
// Where illuminantD65(λ) · w(λ) is not smooth, ascending from 380 to 720 nm: D65's 10 nm
// steps (linear between them) and the colour-matching lobes' peaks (their width changes
// there). A quadrature's panels end there.
std::vector<double> measurementKinks_nm();

// ∫ L(λ) w(λ) dλ over the range by composite Simpson at 0.5 nm (exact to ~1e-9 here).
glm::dvec3 spectrumToRgb(const std::function<double(double)>& spectrum);

// ---- RGB → spectrum uplift ---------------------------------------------------------
// ρ(λ) = S(c0 t² + c1 t + c2), t = (λ − 380 nm) / 340 nm, S(x) = ½ + x / (2√(1 + x²)).
// S maps onto (0, 1), so every such spectrum is a valid reflectance.
double sigmoid(double x);
double sigmoidPolynomial(const glm::dvec3& coefficients, double lambda_nm);

struct ReflectanceFit {
    glm::vec3 coefficients{0.0f};  // what the shader's sigmoidPolynomial takes
    double error = 0;              // max |RGB(ρ under D65) − target|
    int iterations = 0;
};
// Coefficients whose spectrum reflects `rgb` (linear Rec.709, clamped to [0, 1]) under
// the white illuminant. Greys give a flat spectrum exactly. `start`: the coefficients the
// search begins at (a neighbouring colour's fit converges in a few steps).
ReflectanceFit fitReflectance(const glm::dvec3& rgb, const glm::dvec3& start = glm::dvec3(0.0));

// Emission: L(λ) = scale · S(poly(t)) · illuminantD65(λ), scale = 2·max(rgb) so the fit
// target rgb/scale has its largest component at ½ (well inside the sigmoid's range).
struct EmissionFit {
    glm::vec4 coefficientsScale{0.0f};  // xyz: coefficients, w: scale
    double error = 0;                   // max |RGB(L) − rgb|
};
EmissionFit fitEmission(const glm::dvec3& rgb);
double emissionSpectrum(const glm::vec4& coefficientsScale, double lambda_nm);
// The RGB of such an emission, ∫ L(λ) w(λ) dλ: what the detector measures of it on average
// (spectrumToRgb of emissionSpectrum, by a quadrature cheap enough for every texel of an
// environment map). Seen directly, a source is this, without colour noise.
glm::vec3 emissionRgb(const glm::vec4& coefficientsScale);

}  // namespace huygens::spectrum
