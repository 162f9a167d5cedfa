#include "spectrum/spectrum.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace huygens::spectrum {
namespace {

// g(λ; μ, σ1, σ2) = exp(−½ ((λ − μ)/σ)²), σ = σ1 left of μ, σ2 right of it.
double piecewiseGaussian(double lambda_nm, double mu_nm, double sigmaLeft_nm, double sigmaRight_nm) {
    const double t = (lambda_nm - mu_nm) / (lambda_nm < mu_nm ? sigmaLeft_nm : sigmaRight_nm);
    return std::exp(-0.5 * t * t);
}

// Wyman, Sloan & Shirley 2013, "Simple Analytic Approximations to the CIE XYZ Color
// Matching Functions", JCGT 2(2), eq. 2 (the multi-lobe fit): x̄, ȳ, z̄ are sums of these.
struct ColourMatchingLobe {
    int component;  // 0: x̄, 1: ȳ, 2: z̄
    double amplitude, mu_nm, sigmaLeft_nm, sigmaRight_nm;
};
constexpr ColourMatchingLobe kColourMatchingLobes[] = {{0, 1.056, 599.8, 37.9, 31.0},  {0, 0.362, 442.0, 16.0, 26.7},
                                                       {0, -0.065, 501.1, 20.4, 26.2}, {1, 0.821, 568.8, 46.9, 40.5},
                                                       {1, 0.286, 530.9, 16.3, 31.1},  {2, 1.217, 437.0, 11.8, 36.0},
                                                       {2, 0.681, 459.0, 26.0, 13.8}};

// CIE D65 relative spectral power, 380–720 nm every 10 nm (CIE 15:2004, table T.1).
constexpr std::array<double, 35> kD65 = {
    49.9755, 54.6482, 82.7549, 91.4860, 93.4318, 86.6823, 104.865, 117.008, 117.812, 114.861, 115.923, 108.811,
    109.354, 107.802, 104.790, 107.689, 104.405, 104.046, 100.000, 96.3342, 95.7880, 88.6856, 90.0062, 89.5991,
    87.6987, 83.2886, 83.6992, 80.0268, 80.2146, 82.2778, 78.2842, 69.7213, 71.6091, 74.3490, 61.6040};
constexpr double kD65Step_nm = 10.0;

// Composite Simpson over the range with `intervals` (even) steps; f returns a dvec3.
template <typename F>
glm::dvec3 simpson(F&& f, int intervals) {
    const double h = kLambdaRange_nm / intervals;
    glm::dvec3 sum(0.0);
    for (int k = 0; k <= intervals; ++k) {
        const double weight = (k == 0 || k == intervals) ? 1.0 : (k % 2 == 1 ? 4.0 : 2.0);
        sum += weight * f(kLambdaMin_nm + k * h);
    }
    return sum * (h / 3.0);
}
constexpr int kFineIntervals = 680;  // 0.5 nm; D65's kinks (every 10 nm) are panel ends

// Rec.709 / sRGB primaries (ITU-R BT.709), chromaticity x, y.
constexpr double kPrimaries[3][2] = {{0.64, 0.33}, {0.30, 0.60}, {0.15, 0.06}};

glm::dvec3 chromaticityToXyz(double x, double y) { return {x / y, 1.0, (1.0 - x - y) / y}; }

ColourConstants deriveColourConstants() {
    ColourConstants c;
    c.luminanceNorm_nm = simpson([](double l) { return glm::dvec3(cieXyzFit(l).y); }, kFineIntervals).x;
    const glm::dvec3 d65Xyz = simpson([](double l) { return cieXyzFit(l) * illuminantD65Relative(l); }, kFineIntervals);
    c.d65Scale = c.luminanceNorm_nm / d65Xyz.y;
    c.whiteXyz = d65Xyz / d65Xyz.y;
    // RGB → XYZ: columns are the primaries' XYZ, scaled so that RGB (1,1,1) is the white
    // (the derivation of SMPTE RP 177).
    glm::dmat3 primaries;
    for (int i = 0; i < 3; ++i) primaries[i] = chromaticityToXyz(kPrimaries[i][0], kPrimaries[i][1]);
    const glm::dvec3 scale = glm::inverse(primaries) * c.whiteXyz;
    for (int i = 0; i < 3; ++i) c.rgbToXyz[i] = primaries[i] * scale[i];
    c.xyzToRgb = glm::inverse(c.rgbToXyz);
    return c;
}

// Quadrature nodes of the uplift solver: RGB(ρ) = Σ_k w_k ρ(λ_k), with the white
// illuminant and the measurement folded into w_k (Simpson at 1 nm).
struct UpliftQuadrature {
    static constexpr int kIntervals = 340;
    std::array<double, kIntervals + 1> t{};
    std::array<glm::dvec3, kIntervals + 1> weight{};
};

const UpliftQuadrature& upliftQuadrature() {
    static const UpliftQuadrature q = [] {
        UpliftQuadrature out;
        const double h = kLambdaRange_nm / UpliftQuadrature::kIntervals;
        for (int k = 0; k <= UpliftQuadrature::kIntervals; ++k) {
            const double lambda_nm = kLambdaMin_nm + k * h;
            const double simpsonWeight = (k == 0 || k == UpliftQuadrature::kIntervals) ? 1.0 : (k % 2 == 1 ? 4.0 : 2.0);
            out.t[k] = (lambda_nm - kLambdaMin_nm) / kLambdaRange_nm;
            out.weight[k] = (h / 3.0) * simpsonWeight * illuminantD65(lambda_nm) * wavelengthToRgbWeight(lambda_nm);
        }
        return out;
    }();
    return q;
}

// Beyond this |x| the sigmoid is 1 or 0 in float; also keeps x² finite in the shader.
constexpr double kSigmoidArgumentCap = 1.0e4;

struct UpliftEvaluation {
    glm::dvec3 rgb{0.0};
    glm::dmat3 jacobian{0.0};  // column j: ∂RGB/∂c_j
};

UpliftEvaluation evaluateUplift(const glm::dvec3& c) {
    const UpliftQuadrature& q = upliftQuadrature();
    UpliftEvaluation e;
    for (std::size_t k = 0; k < q.t.size(); ++k) {
        const double t = q.t[k];
        const double x = (c[0] * t + c[1]) * t + c[2];
        // S'(x) = ½ (1 + x²)^(−3/2)
        const double slope = 0.5 / std::pow(1.0 + x * x, 1.5);
        e.rgb += q.weight[k] * sigmoid(x);
        e.jacobian[0] += q.weight[k] * (slope * t * t);
        e.jacobian[1] += q.weight[k] * (slope * t);
        e.jacobian[2] += q.weight[k] * slope;
    }
    return e;
}

double maxAbs(const glm::dvec3& v) { return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)}); }

// S(x) = g for a flat spectrum: x = y / √(1 − y²), y = 2g − 1.
double flatSigmoidArgument(double g) {
    const double y = 2.0 * g - 1.0;
    if (std::abs(y) >= 1.0) return std::copysign(kSigmoidArgumentCap, y);
    return std::clamp(y / std::sqrt(1.0 - y * y), -kSigmoidArgumentCap, kSigmoidArgumentCap);
}

}  // namespace

glm::dvec3 cieXyzFit(double lambda_nm) {
    glm::dvec3 xyz(0.0);
    for (const ColourMatchingLobe& lobe : kColourMatchingLobes)
        xyz[lobe.component] +=
            lobe.amplitude * piecewiseGaussian(lambda_nm, lobe.mu_nm, lobe.sigmaLeft_nm, lobe.sigmaRight_nm);
    return xyz;
}

double illuminantD65Relative(double lambda_nm) {
    const double position = std::clamp((lambda_nm - kLambdaMin_nm) / kD65Step_nm, 0.0, double(kD65.size() - 1));
    const std::size_t i = std::min(std::size_t(position), kD65.size() - 2);
    const double f = position - double(i);
    return kD65[i] + f * (kD65[i + 1] - kD65[i]);
}

const ColourConstants& colourConstants() {
    static const ColourConstants constants = deriveColourConstants();
    return constants;
}

double illuminantD65(double lambda_nm) { return colourConstants().d65Scale * illuminantD65Relative(lambda_nm); }

glm::dvec3 xyzToLinearRec709(const glm::dvec3& xyz) { return colourConstants().xyzToRgb * xyz; }

double rgbLuminance(const glm::dvec3& rgb) {
    const glm::dmat3& m = colourConstants().rgbToXyz;
    return m[0].y * rgb.r + m[1].y * rgb.g + m[2].y * rgb.b;  // the Y row of RGB → XYZ
}

glm::dvec3 wavelengthToRgbWeight(double lambda_nm) {
    const ColourConstants& c = colourConstants();
    return c.xyzToRgb * cieXyzFit(lambda_nm) / c.luminanceNorm_nm;
}

glm::dvec3 spectrumToRgb(const std::function<double(double)>& spectrum) {
    return simpson([&](double l) { return spectrum(l) * wavelengthToRgbWeight(l); }, kFineIntervals);
}

double sigmoid(double x) {
    if (std::isinf(x)) return x > 0 ? 1.0 : 0.0;
    return 0.5 + 0.5 * x / std::sqrt(1.0 + x * x);
}

double sigmoidPolynomial(const glm::dvec3& c, double lambda_nm) {
    const double t = (lambda_nm - kLambdaMin_nm) / kLambdaRange_nm;
    return sigmoid((c[0] * t + c[1]) * t + c[2]);
}

ReflectanceFit fitReflectance(const glm::dvec3& rgbIn, const glm::dvec3& start) {
    const glm::dvec3 target = glm::clamp(rgbIn, 0.0, 1.0);
    ReflectanceFit fit;
    if (target.r == target.g && target.g == target.b) {
        fit.coefficients = glm::vec3(0.0f, 0.0f, float(flatSigmoidArgument(target.r)));
        fit.error = maxAbs(evaluateUplift(glm::dvec3(fit.coefficients)).rgb - target);
        return fit;
    }
    // Levenberg–Marquardt on the RGB residual, from `start` (default: the flat ½ spectrum).
    glm::dvec3 c = start;
    UpliftEvaluation e = evaluateUplift(c);
    double cost = glm::dot(e.rgb - target, e.rgb - target);
    double damping = 1e-3;
    constexpr int kMaxIterations = 300;
    for (fit.iterations = 0; fit.iterations < kMaxIterations; ++fit.iterations) {
        const glm::dvec3 residual = e.rgb - target;
        if (maxAbs(residual) < 1e-10) break;
        const glm::dmat3 jt = glm::transpose(e.jacobian);
        glm::dmat3 normal = jt * e.jacobian;
        for (int i = 0; i < 3; ++i) normal[i][i] += damping * normal[i][i] + 1e-30;
        const glm::dvec3 trial = c - glm::inverse(normal) * (jt * residual);
        const UpliftEvaluation trialEval = evaluateUplift(trial);
        const double trialCost = glm::dot(trialEval.rgb - target, trialEval.rgb - target);
        if (std::isfinite(trialCost) && trialCost < cost && maxAbs(trial) < kSigmoidArgumentCap) {
            c = trial;
            e = trialEval;
            cost = trialCost;
            damping = std::max(damping / 3.0, 1e-12);
        } else {
            damping *= 4.0;
            if (damping > 1e12) break;  // no descent left: the colour is out of reach
        }
    }
    fit.coefficients = glm::vec3(c);
    fit.error = maxAbs(evaluateUplift(glm::dvec3(fit.coefficients)).rgb - target);
    return fit;
}

EmissionFit fitEmission(const glm::dvec3& rgbIn) {
    const glm::dvec3 rgb = glm::max(rgbIn, 0.0);
    const double scale = 2.0 * std::max({rgb.r, rgb.g, rgb.b});
    EmissionFit fit;
    if (!(scale > 0.0)) return fit;  // black: scale 0
    const ReflectanceFit shape = fitReflectance(rgb / scale);
    fit.coefficientsScale = glm::vec4(shape.coefficients, float(scale));
    fit.error = shape.error * scale;
    return fit;
}

double emissionSpectrum(const glm::vec4& cs, double lambda_nm) {
    return double(cs.w) * sigmoidPolynomial(glm::dvec3(cs), lambda_nm) * illuminantD65(lambda_nm);
}

std::vector<double> measurementKinks_nm() {
    std::vector<double> kinks;
    for (std::size_t i = 0; i < kD65.size(); ++i) kinks.push_back(kLambdaMin_nm + double(i) * kD65Step_nm);
    for (const ColourMatchingLobe& lobe : kColourMatchingLobes) kinks.push_back(lobe.mu_nm);
    std::sort(kinks.begin(), kinks.end());
    return kinks;
}

}  // namespace huygens::spectrum
