// Analytic checks of lib/spectrum.glsl, lib/sampling.glsl and lib/microfacet.glsl
// (docs/physics/spectrum.md; check 6 of docs/physics.md "Checks"), run on the GLSL through
// shaders/tests/spectrum_probe.comp and compared with independent double-precision
// evaluations written here (namespace ref), not with src/spectrum.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "shared/scene_layout.h"
#include "shared/spectral_constants.h"
#include "shared/spectrum_probe.h"
#include "spectrum/spectrum.hpp"
#include "spectrum/uplift_table.hpp"
#include "support/ggx_reference.hpp"
#include "support/gpu_test.hpp"
#include "support/probe_runner.hpp"
#include "vk/buffer.hpp"
#include "vk/pipeline.hpp"

namespace huygens {
namespace {

using glm::dvec3;
using Row = gpu::SpectrumProbeRow;
using Result = gpu::SpectrumProbeResult;
constexpr double kPi = std::numbers::pi;

// ---- independent references ----------------------------------------------------------
namespace ref {

// The hero density, written from the closed form: p ∝ sech²(a (λ − c)), CDF ∝ tanh.
constexpr double kHeroA = 0.0072, kHeroC = 538.0;
double heroT(double lambda) { return std::tanh(kHeroA * (lambda - kHeroC)); }
double heroPdf(double lambda) {
    const double c = std::cosh(kHeroA * (lambda - kHeroC));
    return kHeroA / ((heroT(720.0) - heroT(380.0)) * c * c);
}
double heroWavelength(double u) {
    return kHeroC + std::atanh(heroT(380.0) + u * (heroT(720.0) - heroT(380.0))) / kHeroA;
}

constexpr double kLambdaMin_nm = 380.0;
constexpr double kLambdaMax_nm = 720.0;
constexpr double kRange_nm = kLambdaMax_nm - kLambdaMin_nm;

// Wyman, Sloan & Shirley 2013, multi-lobe fit: amplitude, μ, σ left, σ right.
struct Lobe {
    double amplitude, mu, left, right;
};
constexpr Lobe kXLobes[] = {{1.056, 599.8, 37.9, 31.0}, {0.362, 442.0, 16.0, 26.7}, {-0.065, 501.1, 20.4, 26.2}};
constexpr Lobe kYLobes[] = {{0.821, 568.8, 46.9, 40.5}, {0.286, 530.9, 16.3, 31.1}};
constexpr Lobe kZLobes[] = {{1.217, 437.0, 11.8, 36.0}, {0.681, 459.0, 26.0, 13.8}};

template <std::size_t N>
double sumLobes(const Lobe (&lobes)[N], double l) {
    double sum = 0;
    for (const Lobe& lobe : lobes) {
        const double sigma = l < lobe.mu ? lobe.left : lobe.right;
        sum += lobe.amplitude * std::exp(-0.5 * std::pow((l - lobe.mu) / sigma, 2));
    }
    return sum;
}
dvec3 cmf(double l) { return {sumLobes(kXLobes, l), sumLobes(kYLobes, l), sumLobes(kZLobes, l)}; }

// CIE D65, 380–720 nm in 10 nm steps.
constexpr double kD65[] = {49.9755, 54.6482, 82.7549, 91.486,  93.4318, 86.6823, 104.865, 117.008, 117.812,
                           114.861, 115.923, 108.811, 109.354, 107.802, 104.79,  107.689, 104.405, 104.046,
                           100.0,   96.3342, 95.788,  88.6856, 90.0062, 89.5991, 87.6987, 83.2886, 83.6992,
                           80.0268, 80.2146, 82.2778, 78.2842, 69.7213, 71.6091, 74.349,  61.604};
double d65Relative(double l) {
    const double x = std::clamp((l - kLambdaMin_nm) / 10.0, 0.0, 34.0);
    const int i = std::min(int(std::floor(x)), 33);
    return kD65[i] * (i + 1 - x) + kD65[i + 1] * (x - i);
}

// Trapezoid at 0.01 nm (a different rule from src/spectrum's Simpson).
template <typename F>
dvec3 integrate(F&& f) {
    constexpr int kSteps = 34000;
    const double h = kRange_nm / kSteps;
    dvec3 sum = 0.5 * (f(kLambdaMin_nm) + f(kLambdaMax_nm));
    for (int k = 1; k < kSteps; ++k) sum += f(kLambdaMin_nm + k * h);
    return sum * h;
}

struct Colour {
    double luminanceE = 0;  // ∫ ȳ dλ
    double d65Scale = 0;    // D65 → luminance of E
    dvec3 white{0.0};
    glm::dmat3 xyzToRgb{1.0};
};
// XYZ → RGB from the BT.709 primaries and the measured D65 white (RP 177 derivation,
// solved here by Cramer's rule instead of glm::inverse).
const Colour& colour() {
    static const Colour c = [] {
        Colour out;
        out.luminanceE = integrate([](double l) { return dvec3(cmf(l).y); }).x;
        const dvec3 d65 = integrate([](double l) { return cmf(l) * d65Relative(l); });
        out.d65Scale = out.luminanceE / d65.y;
        out.white = d65 / d65.y;
        const double xy[3][2] = {{0.64, 0.33}, {0.30, 0.60}, {0.15, 0.06}};
        glm::dmat3 p;
        for (int i = 0; i < 3; ++i) p[i] = dvec3(xy[i][0] / xy[i][1], 1.0, (1 - xy[i][0] - xy[i][1]) / xy[i][1]);
        const double det = glm::dot(p[0], glm::cross(p[1], p[2]));
        const dvec3 s(glm::dot(out.white, glm::cross(p[1], p[2])) / det,
                      glm::dot(p[0], glm::cross(out.white, p[2])) / det,
                      glm::dot(p[0], glm::cross(p[1], out.white)) / det);
        glm::dmat3 rgbToXyz;
        for (int i = 0; i < 3; ++i) rgbToXyz[i] = p[i] * s[i];
        out.xyzToRgb = glm::inverse(rgbToXyz);
        return out;
    }();
    return c;
}
double d65(double l) { return colour().d65Scale * d65Relative(l); }
dvec3 rgbWeight(double l) { return colour().xyzToRgb * cmf(l) / colour().luminanceE; }

using testing::ggxD;
using testing::ggxG1;
using testing::ggxG2;
using testing::ggxLambda;

double ggxReflectionPdf(const dvec3& wo, const dvec3& wi, double a) {
    const dvec3 h = glm::normalize(wo + wi);
    return ggxG1(wo, a) * ggxD(h, a) / (4.0 * wo.z);
}
double ggxBrdf(const dvec3& wo, const dvec3& wi, double a) {
    if (wo.z <= 0 || wi.z <= 0) return 0;
    return ggxD(glm::normalize(wo + wi), a) * ggxG2(wo, wi, a) / (4 * wo.z * wi.z);
}
// ∫ f cos θi dωi, in the half-vector domain with h drawn ∝ D(h) cos θh
// (tan²θh = α² ξ/(1 − ξ)): albedo = ∫∫ G2 (wo·h) / (cos θo cos θh) dξ dη, midpoint rule.
double ggxAlbedo(const dvec3& wo, double a) {
    constexpr int kN = 1024;
    double sum = 0;
    for (int i = 0; i < kN; ++i) {
        const double xi = (i + 0.5) / kN;
        const double tanTheta = a * std::sqrt(xi / (1 - xi));
        const double cosTheta = 1.0 / std::sqrt(1 + tanTheta * tanTheta), sinTheta = tanTheta * cosTheta;
        for (int j = 0; j < kN; ++j) {
            const double phi = 2 * kPi * (j + 0.5) / kN;
            const dvec3 h(sinTheta * std::cos(phi), sinTheta * std::sin(phi), cosTheta);
            const double woh = glm::dot(wo, h);
            if (woh <= 0) continue;
            const dvec3 wi = 2 * woh * h - wo;
            sum += ggxG2(wo, wi, a) * woh / (wo.z * cosTheta);
        }
    }
    return sum / (double(kN) * kN);
}

// Vose alias table, written independently of src/scene.
std::vector<gpu::GpuEmissiveTriangle> aliasTable(const std::vector<double>& weights) {
    const std::size_t n = weights.size();
    double total = 0;
    for (double w : weights) total += w;
    std::vector<gpu::GpuEmissiveTriangle> table(n);
    std::vector<double> scaled(n);
    std::vector<std::size_t> below, above;
    for (std::size_t i = 0; i < n; ++i) {
        scaled[i] = weights[i] * n / total;
        table[i] = {std::uint32_t(100 + i), 1.0f, std::uint32_t(i), float(weights[i] / total)};
        (scaled[i] < 1 ? below : above).push_back(i);
    }
    while (!below.empty() && !above.empty()) {
        const std::size_t small = below.back(), large = above.back();
        below.pop_back();
        table[small].probability = float(scaled[small]);
        table[small].alias = std::uint32_t(large);
        scaled[large] -= 1 - scaled[small];
        if (scaled[large] < 1) {
            above.pop_back();
            below.push_back(large);
        }
    }
    return table;
}

}  // namespace ref

// ---- statistics helpers ----------------------------------------------------------------

// Pearson χ² over bins with expected counts; bins expected below 5 are pooled.
struct ChiSquare {
    double statistic = 0;
    int dof = 0;
};
ChiSquare chiSquare(const std::vector<double>& observed, const std::vector<double>& expected) {
    ChiSquare c;
    double pooledObserved = 0, pooledExpected = 0;
    int bins = 0;
    for (std::size_t i = 0; i < observed.size(); ++i) {
        if (expected[i] < 5) {
            pooledObserved += observed[i];
            pooledExpected += expected[i];
            continue;
        }
        c.statistic += std::pow(observed[i] - expected[i], 2) / expected[i];
        ++bins;
    }
    if (pooledExpected >= 5) {
        c.statistic += std::pow(pooledObserved - pooledExpected, 2) / pooledExpected;
        ++bins;
    }
    c.dof = bins - 1;
    return c;
}
// Far in the tail (≈ 6σ of χ²): a correct sampler never fails it, a wrong one does.
double chiSquareBound(int dof) { return dof + 6.0 * std::sqrt(2.0 * dof); }

void expectNear(double actual, double expected, double rel, double abs, const std::string& what) {
    EXPECT_LE(std::abs(actual - expected), abs + rel * std::abs(expected))
        << what << ": " << actual << " vs " << expected;
}

dvec3 xyz(const glm::vec4& v) { return {v.x, v.y, v.z}; }

// ---- fixture ---------------------------------------------------------------------------

class SpectrumTest : public testing::GpuTest {
protected:
    static Row row(std::uint32_t function, glm::vec4 a, glm::vec4 b = glm::vec4(0.0f)) {
        return Row{function, 0, 0, 0, a, b};
    }

    std::vector<Result> run(const std::vector<Row>& rows, std::vector<gpu::GpuEmissiveTriangle> alias = {}) {
        const auto aliasCount = std::uint32_t(alias.size());
        if (alias.empty()) alias.push_back({0, 1.0f, 0, 1.0f});  // a binding needs bytes
        vk::Buffer aliasBuffer(context(), "spectrum probe alias table", alias.size() * sizeof(alias[0]),
                               vk::MemoryUse::Upload);
        aliasBuffer.upload(alias.data(), alias.size() * sizeof(alias[0]));
        const std::span<const float> uplift = spectrum::embeddedUpliftTable();
        vk::Buffer upliftBuffer(context(), "spectrum probe uplift table", uplift.size_bytes(), vk::MemoryUse::Upload);
        upliftBuffer.upload(uplift.data(), uplift.size_bytes());
        const gpu::SpectrumProbePush push{std::uint32_t(rows.size()), aliasCount, 0, 0};
        return testing::runProbe<Result>(
            context(), "spectrum_probe", rows, push,
            {{gpu::kProbeAliasTableBinding, &aliasBuffer}, {gpu::kProbeUpliftTableBinding, &upliftBuffer}});
    }

    // Stratified wavelengths: one jittered sample per 340/n nm stratum.
    static std::vector<double> stratifiedWavelengths(int n, std::uint32_t seed) {
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> jitter(0.0, 1.0);
        std::vector<double> lambdas(n);
        for (int k = 0; k < n; ++k) lambdas[k] = ref::kLambdaMin_nm + ref::kRange_nm * (k + jitter(rng)) / n;
        return lambdas;
    }

    // GLSL wavelengthToRgbWeight (xyz) and illuminantD65 (w) at each wavelength.
    std::vector<glm::vec4> rgbWeights(const std::vector<double>& lambdas) {
        std::vector<Row> rows;
        for (double l : lambdas) rows.push_back(row(gpu::kProbeRgbWeight, glm::vec4(float(l), 0, 0, 0)));
        std::vector<glm::vec4> out;
        for (const Result& r : run(rows)) out.push_back(r.r0);
        return out;
    }

    std::mt19937 rng_{20240611u};
    float uniform() { return std::uniform_real_distribution<float>(0.0f, 1.0f)(rng_); }
};

constexpr std::uint32_t kN = gpu::kWavelengthsPerPath;

// ---- hero wavelength sampling ------------------------------------------------------------

TEST(HeroDensity, IntegratesToOneAndIsTheCdfsDerivative) {
    double total = 0.0;
    const int n = 34000;
    for (int i = 0; i < n; ++i) total += ref::heroPdf(380.0 + (i + 0.5) * 340.0 / n) * (340.0 / n);
    EXPECT_NEAR(total, 1.0, 1e-6);
    for (double u : {0.1, 0.3, 0.5, 0.9}) {
        const double h = 1e-6, l = ref::heroWavelength(u);
        const double dudl = h / (ref::heroWavelength(u + h) - ref::heroWavelength(u - h)) * 2.0;
        EXPECT_NEAR(dudl, ref::heroPdf(l), 1e-6 * ref::heroPdf(l) + 1e-9) << u;
    }
}

TEST_F(SpectrumTest, HeroWavelengthsAreInRangeEvenlyRotatedWithTheHeroDensity) {
    std::vector<float> us = {0.0f, 1e-7f, 0.25f, 0.5f, 0.75f, 0.999999f, 1.0f};
    for (int i = 0; i < 2000; ++i) us.push_back(uniform());
    std::vector<Row> rows;
    for (float u : us) rows.push_back(row(gpu::kProbeSampleWavelengths, glm::vec4(u, 0, 0, 0)));
    const std::vector<Result> results = run(rows);
    const double step_nm = ref::kRange_nm / kN;
    for (std::size_t r = 0; r < us.size(); ++r) {
        const glm::vec4 lambda = results[r].r0, pdf = results[r].r1;
        const double hero = std::min(ref::heroWavelength(us[r]), ref::kLambdaMax_nm - 1e-3);
        for (std::uint32_t i = 0; i < 4; ++i) {
            if (i >= kN) {
                EXPECT_EQ(pdf[i], 0.0f) << "lane " << i << " beyond N must be dead";
                continue;
            }
            double expected = hero + i * step_nm;
            if (expected >= ref::kLambdaMax_nm) expected -= ref::kRange_nm;
            EXPECT_GE(lambda[i], ref::kLambdaMin_nm);
            EXPECT_LT(lambda[i], ref::kLambdaMax_nm);
            // u = 1 (and rounding at the top) may land on the wrap: compare on the circle.
            const double d = std::remainder(lambda[i] - expected, ref::kRange_nm);
            EXPECT_LT(std::abs(d), 1e-3) << "u " << us[r] << " lane " << i << ": " << lambda[i] << " vs " << expected;
            expectNear(pdf[i], ref::heroPdf(lambda[i]), 1e-4, 0, "pdf");
        }
    }
}

TEST_F(SpectrumTest, MisWeightsAreTheBalanceHeuristicAndSumToOne) {
    std::vector<glm::vec4> pdfs = {glm::vec4(1.0f / 340.0f), {1, 0, 0, 0}, {0.1f, 0, 3, 0}, {0, 0, 0, 2}};
    for (int i = 0; i < 500; ++i) {
        glm::vec4 p;
        for (int k = 0; k < 4; ++k) p[k] = uniform() < 0.2f ? 0.0f : std::exp(8.0f * (uniform() - 0.5f));
        if (p == glm::vec4(0.0f)) p.x = 1;
        pdfs.push_back(p);
    }
    std::vector<Row> rows;
    for (const glm::vec4& p : pdfs) rows.push_back(row(gpu::kProbeMisWeights, p));
    const std::vector<Result> results = run(rows);
    for (std::size_t r = 0; r < pdfs.size(); ++r) {
        const double total = double(pdfs[r].x) + pdfs[r].y + pdfs[r].z + pdfs[r].w;
        double sum = 0;
        for (int i = 0; i < 4; ++i) {
            expectNear(results[r].r0[i], pdfs[r][i] / total, 1e-5, 1e-7, "spectralMisWeight");
            EXPECT_EQ(results[r].r0[i], results[r].r1[i]) << "scalar and vector forms differ";
            if (pdfs[r][i] == 0.0f) EXPECT_EQ(results[r].r0[i], 0.0f) << "dead lane weighted";
            sum += results[r].r0[i];
        }
        expectNear(sum, 1.0, 1e-5, 0, "weights sum");
    }
    EXPECT_NEAR(results[0].r0.x, 0.25, 1e-6) << "equal pdfs: 1/4 each";
}

TEST_F(SpectrumTest, LanesWeighTheirDensityOverTheSumAndCollapseLeavesTheHeroAtWeightOne) {
    std::vector<Row> rows;
    for (int i = 0; i < 256; ++i) {
        const float u = uniform();
        rows.push_back(row(gpu::kProbeSampleWavelengths, glm::vec4(u, 0, 0, 0)));
        rows.push_back(row(gpu::kProbeCollapseToHero, glm::vec4(u, 0, 0, 0)));
    }
    const std::vector<Result> results = run(rows);
    for (std::size_t r = 0; r < rows.size(); r += 2) {
        const Result& sampled = results[r];
        const Result& collapsed = results[r + 1];
        EXPECT_EQ(collapsed.r0.x, sampled.r0.x) << "collapse moved the hero";
        EXPECT_EQ(collapsed.r1.x, sampled.r1.x) << "collapse changed the hero's pdf";
        EXPECT_NEAR(collapsed.r2.x, 1.0, 1e-6) << "hero weight after collapse";
        for (int i = 1; i < 4; ++i) {
            EXPECT_EQ(collapsed.r1[i], 0.0f);
            EXPECT_EQ(collapsed.r2[i], 0.0f);
        }
    }
    // Before the collapse: p(λi) / Σ p(λk) per live lane (the MIS-weight row on the same pdfs).
    std::vector<Row> weightRows;
    for (std::size_t r = 0; r < rows.size(); r += 2) weightRows.push_back(row(gpu::kProbeMisWeights, results[r].r1));
    const std::vector<Result> weights = run(weightRows);
    for (std::size_t k = 0; k < weights.size(); ++k) {
        const glm::vec4 lambda = results[2 * k].r0;
        double total = 0.0;
        for (std::uint32_t i = 0; i < kN; ++i) total += ref::heroPdf(lambda[i]);
        for (std::uint32_t i = 0; i < 4; ++i)
            EXPECT_NEAR(weights[k].r0[i], i < kN ? ref::heroPdf(lambda[i]) / total : 0.0, 1e-4);
    }
}

TEST_F(SpectrumTest, SpectrumToRgbIsTheMisWeightedSumOverLanes) {
    std::vector<Row> rows;
    for (int i = 0; i < 1000; ++i) {
        const glm::vec4 values(uniform() * 3, uniform(), uniform() * 0.5f, uniform() * 2);
        rows.push_back(row(gpu::kProbeSpectrumToRgb, glm::vec4(uniform(), i % 2 ? 1.0f : 0.0f, 0, 0), values));
    }
    const std::vector<Result> results = run(rows);
    for (std::size_t r = 0; r < rows.size(); ++r) {
        const bool collapsed = rows[r].a.y > 0.5f;
        // Σ_live value_i w(λi) / Σ_live p(λk), p the hero density (a collapsed sample: the hero alone).
        dvec3 expected(0.0);
        const std::uint32_t lanes = collapsed ? 1 : kN;
        double pdfSum = 0.0;
        for (std::uint32_t i = 0; i < lanes; ++i) pdfSum += ref::heroPdf(results[r].r1[i]);
        for (std::uint32_t i = 0; i < lanes; ++i)
            expected += double(rows[r].b[i]) / pdfSum * ref::rgbWeight(results[r].r1[i]);
        for (int c = 0; c < 3; ++c) expectNear(results[r].r0[c], expected[c], 1e-4, 1e-6, "spectrumToRgb");
    }
}

// ---- measurement ---------------------------------------------------------------------------

TEST_F(SpectrumTest, CmfFitMatchesIndependentEvaluation) {
    std::vector<Row> rows;
    for (double l = 360.0; l <= 830.0; l += 0.25) rows.push_back(row(gpu::kProbeCieXyz, glm::vec4(float(l), 0, 0, 0)));
    const std::vector<Result> results = run(rows);
    for (std::size_t r = 0; r < rows.size(); ++r) {
        const dvec3 expected = ref::cmf(rows[r].a.x);
        for (int c = 0; c < 3; ++c) expectNear(results[r].r0[c], expected[c], 1e-5, 1e-5, "cmf");
    }
}

TEST_F(SpectrumTest, CmfFitIsTheCie1931ObserverWithinTheFitAccuracy) {
    // CIE 1931 2° tabulated values (CIE 15:2004); the multi-lobe fit stays within 0.015.
    struct Tabulated {
        float lambda_nm;
        dvec3 xyz;
    };
    const Tabulated table[] = {
        {430, {0.2839, 0.0116, 1.3856}},    {450, {0.3362, 0.0380, 1.7721}},  {460, {0.2908, 0.0600, 1.6692}},
        {490, {0.03201, 0.20802, 0.46518}}, {500, {0.0049, 0.3230, 0.2720}},  {520, {0.06327, 0.7100, 0.07825}},
        {550, {0.43345, 0.99495, 0.00875}}, {580, {0.9163, 0.8700, 0.00165}}, {600, {1.0622, 0.6310, 0.0008}},
        {610, {1.0026, 0.5030, 0.00034}},   {640, {0.4479, 0.1750, 0.00002}}, {650, {0.2835, 0.1070, 0.00002}}};
    std::vector<Row> rows;
    for (const Tabulated& t : table) rows.push_back(row(gpu::kProbeCieXyz, glm::vec4(t.lambda_nm, 0, 0, 0)));
    const std::vector<Result> results = run(rows);
    for (std::size_t r = 0; r < rows.size(); ++r)
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(results[r].r0[c], table[r].xyz[c], 0.015) << table[r].lambda_nm << " nm, channel " << c;
}

TEST_F(SpectrumTest, XyzToRgbIsDerivedFromRec709PrimariesAndTheMeasuredWhite) {
    const ref::Colour& colour = ref::colour();
    std::vector<dvec3> inputs = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, colour.white};
    for (int i = 0; i < 200; ++i) inputs.push_back({uniform() * 2, uniform() * 2, uniform() * 2});
    std::vector<Row> rows;
    for (const dvec3& v : inputs) rows.push_back(row(gpu::kProbeXyzToRgb, glm::vec4(glm::vec3(v), 0)));
    const std::vector<Result> results = run(rows);
    for (std::size_t r = 0; r < inputs.size(); ++r) {
        const dvec3 expected = colour.xyzToRgb * dvec3(glm::vec3(inputs[r]));
        for (int c = 0; c < 3; ++c) expectNear(results[r].r0[c], expected[c], 1e-5, 1e-6, "xyzToLinearRec709");
    }
    // The measured white maps to RGB (1, 1, 1), and the white point is D65's (to 1e-3).
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(results[3].r0[c], 1.0, 1e-5);
    EXPECT_NEAR(colour.white.x, 0.95047, 1e-3);
    EXPECT_NEAR(colour.white.z, 1.08883, 1e-3);
    // Rec.709 luminance: rgbLuminance is the Y row of the inverse (tested on RGB inputs).
    const glm::dmat3 rgbToXyz = glm::inverse(colour.xyzToRgb);
    for (std::size_t r = 0; r < inputs.size(); ++r) {
        const dvec3 rgb(glm::vec3(inputs[r]));
        expectNear(results[r].r0.w, (rgbToXyz * rgb).y, 1e-5, 1e-6, "rgbLuminance");
    }
    EXPECT_NEAR(rgbToXyz[0].y, 0.2126, 2e-4);
    EXPECT_NEAR(rgbToXyz[1].y, 0.7152, 2e-4);
    EXPECT_NEAR(rgbToXyz[2].y, 0.0722, 2e-4);
}

TEST_F(SpectrumTest, WeightsAndIlluminantMatchIndependentEvaluation) {
    std::vector<double> lambdas;
    for (double l = 380.0; l < 720.0; l += 0.37) lambdas.push_back(l);
    lambdas.push_back(720.0);
    const std::vector<glm::vec4> glsl = rgbWeights(lambdas);
    for (std::size_t k = 0; k < lambdas.size(); ++k) {
        const dvec3 expected = ref::rgbWeight(float(lambdas[k]));
        for (int c = 0; c < 3; ++c) expectNear(glsl[k][c], expected[c], 1e-4, 1e-7, "wavelengthToRgbWeight");
        expectNear(glsl[k].w, ref::d65(float(lambdas[k])), 1e-5, 0, "illuminantD65");
    }
}

TEST_F(SpectrumTest, UnitWhiteEmitterOnWhiteLambertianWallReadsGrey) {
    // The wall (albedo 1) in a uniform unit white radiance field reflects L(λ) = D65(λ);
    // the detector's estimate is the mean of L w / p over stratified λ, p = 1/340.
    constexpr int kSamples = 4096;
    const std::vector<double> lambdas = stratifiedWavelengths(kSamples, 7u);
    const std::vector<glm::vec4> glsl = rgbWeights(lambdas);
    dvec3 white(0.0), equalEnergy(0.0);
    for (const glm::vec4& g : glsl) {
        const double albedo = 1.0;
        white += double(g.w) * albedo * dvec3(g) * ref::kRange_nm / double(kSamples);
        equalEnergy += dvec3(g) * ref::kRange_nm / double(kSamples);
    }
    const double mean = (white.r + white.g + white.b) / 3;
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(white[c] / mean, 1.0, 0.01) << "channel " << c;
    const glm::dmat3 rgbToXyz = glm::inverse(ref::colour().xyzToRgb);
    EXPECT_NEAR((rgbToXyz * white).y, 1.0, 0.01) << "white luminance";
    // Tighter than the requirement: the constants make it exact up to the quadrature.
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(white[c], 1.0, 1e-3);
    // E(λ) = 1 is not Rec.709 white: luminance 1, chromaticity (1/3, 1/3).
    const dvec3 eXyz = rgbToXyz * equalEnergy;
    EXPECT_NEAR(eXyz.y, 1.0, 1e-3);
    EXPECT_NEAR(eXyz.x / (eXyz.x + eXyz.y + eXyz.z), 1.0 / 3.0, 2e-3);
    EXPECT_NEAR(eXyz.y / (eXyz.x + eXyz.y + eXyz.z), 1.0 / 3.0, 2e-3);
}

TEST_F(SpectrumTest, HeroSampledWhiteThroughSpectrumToRgbReadsGrey) {
    // The full detector path: hero sampling, the rotated lanes, spectral MIS, 4096
    // stratified hero samples of the white emitter (values from the reference D65).
    constexpr int kSamples = 4096;
    std::vector<Row> rows;
    for (int k = 0; k < kSamples; ++k) {
        const float u = (k + uniform()) / kSamples;
        glm::vec4 values;
        for (std::uint32_t i = 0; i < 4; ++i) {
            double l = std::min(ref::heroWavelength(u), ref::kLambdaMax_nm - 1e-3) + i * ref::kRange_nm / kN;
            if (l >= ref::kLambdaMax_nm) l -= ref::kRange_nm;
            values[i] = float(ref::d65(l));
        }
        rows.push_back(row(gpu::kProbeSpectrumToRgb, glm::vec4(u, 0, 0, 0), values));
    }
    dvec3 mean(0.0);
    for (const Result& r : run(rows)) mean += dvec3(xyz(r.r0)) / double(kSamples);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(mean[c], 1.0, 0.01) << "channel " << c;
}

// ---- RGB → spectrum uplift ------------------------------------------------------------------

struct UpliftCase {
    const char* name;
    dvec3 rgb;
};
const UpliftCase kUpliftCases[] = {
    {"black", {0, 0, 0}},
    {"grey 0.18", {0.18, 0.18, 0.18}},
    {"grey 0.5", {0.5, 0.5, 0.5}},
    {"white", {1, 1, 1}},
    {"red 0.8", {0.8, 0, 0}},
    {"green 0.8", {0, 0.8, 0}},
    {"blue 0.8", {0, 0, 0.8}},
    {"cornell white", {0.73, 0.73, 0.73}},
    {"cornell red", {0.63, 0.065, 0.05}},
    {"cornell green", {0.14, 0.45, 0.091}},
    {"yellow", {0.9, 0.8, 0.05}},
    {"cyan", {0.05, 0.7, 0.8}},
    {"magenta", {0.7, 0.05, 0.6}},
    {"red 1", {1, 0, 0}},
    {"green 1", {0, 1, 0}},
    {"blue 1", {0, 0, 1}},
};

// Tolerance of the round trip, absolute in linear RGB (reflectances are ≤ 1). The fit
// itself is exact to 2e-7 over the whole RGB cube; what remains is the quadrature of
// 4096 jittered strata (measured ≤ 4e-5). 2e-4 is 100× tighter than the 2% asked for.
constexpr double kRoundTripTolerance = 2e-4;

TEST_F(SpectrumTest, ReflectanceUpliftRoundTripsAndStaysInZeroOne) {
    constexpr int kSamples = 4096;
    const std::vector<double> lambdas = stratifiedWavelengths(kSamples, 11u);
    const std::vector<glm::vec4> weights = rgbWeights(lambdas);
    std::vector<UpliftCase> cases(std::begin(kUpliftCases), std::end(kUpliftCases));
    std::mt19937 colourRng(3u);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int i = 0; i < 24; ++i) cases.push_back({"random", {unit(colourRng), unit(colourRng), unit(colourRng)}});

    for (const UpliftCase& c : cases) {
        const spectrum::ReflectanceFit fit = spectrum::fitReflectance(c.rgb);
        std::vector<Row> rows;
        for (int k = 0; k < kSamples; k += 4)
            rows.push_back(row(gpu::kProbeReflectance, glm::vec4(fit.coefficients, 0),
                               glm::vec4(lambdas[k], lambdas[k + 1], lambdas[k + 2], lambdas[k + 3])));
        const std::vector<Result> results = run(rows);
        dvec3 rgb(0.0);
        double lowest = 1, highest = 0;
        for (int k = 0; k < kSamples; ++k) {
            const double rho = results[k / 4].r0[k % 4];
            lowest = std::min(lowest, rho);
            highest = std::max(highest, rho);
            rgb += rho * double(weights[k].w) * dvec3(weights[k]) * ref::kRange_nm / double(kSamples);
        }
        for (int ch = 0; ch < 3; ++ch)
            EXPECT_NEAR(rgb[ch], c.rgb[ch], kRoundTripTolerance)
                << c.name << " (" << c.rgb.r << ", " << c.rgb.g << ", " << c.rgb.b << ") channel " << ch;
        EXPECT_GE(lowest, 0.0) << c.name;
        EXPECT_LE(highest, 1.0) << c.name;
        if (c.rgb.r == c.rgb.g && c.rgb.g == c.rgb.b) EXPECT_EQ(lowest, highest) << c.name << ": grey is not flat";
    }
}

// Texture colours go through the table of fitted coefficients (lib/uplift.glsl): the
// GLSL lookup must be the host's (spectrum::lookupUplift), and the interpolated
// coefficients must still reflect the colour. Measured here at N = 32 (recorded as test
// properties): mean error 0.00084, worst 0.0039 (linear RGB, reflectances ≤ 1).
TEST_F(SpectrumTest, TextureUpliftTableLookupMatchesTheHostAndReflectsTheColour) {
    std::vector<glm::vec3> colours;
    for (const UpliftCase& c : kUpliftCases) colours.push_back(glm::vec3(c.rgb));
    for (float g : {0.0f, 0.001f, 0.18f, 0.5f, 1.0f}) colours.push_back(glm::vec3(g));
    colours.insert(colours.end(), {{1, 1, 0}, {0, 1, 1}, {1, 0, 1}, {0.02f, 0.01f, 0.0f}, {2.0f, -1.0f, 0.5f}});
    std::mt19937 rng(5u);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    for (int i = 0; i < 400; ++i) colours.push_back({unit(rng), unit(rng), unit(rng)});
    std::vector<Row> rows;
    for (const glm::vec3& c : colours) rows.push_back(row(gpu::kProbeUplift, glm::vec4(c, 0.0f)));
    const std::vector<Result> results = run(rows);
    const std::span<const float> table = spectrum::embeddedUpliftTable();
    double worst = 0.0, sum = 0.0;
    for (std::size_t i = 0; i < colours.size(); ++i) {
        const glm::vec3 host = spectrum::lookupUplift(table, colours[i]);
        for (int j = 0; j < 3; ++j)
            EXPECT_NEAR(results[i].r0[j], host[j], 1e-4 * std::max(1.0f, std::abs(host[j])))
                << "colour " << i << " coefficient " << j;
        const dvec3 c(results[i].r0);
        const dvec3 rgb = spectrum::spectrumToRgb(
            [&](double l) { return spectrum::sigmoidPolynomial(c, l) * spectrum::illuminantD65(l); });
        const dvec3 difference = glm::abs(rgb - glm::clamp(dvec3(colours[i]), 0.0, 1.0));
        const double error = std::max({difference.r, difference.g, difference.b});
        worst = std::max(worst, error);
        sum += error;
    }
    RecordProperty("worst_colour_error", std::to_string(worst));
    RecordProperty("mean_colour_error", std::to_string(sum / double(colours.size())));
    EXPECT_LT(worst, 0.01) << "the table's worst colour error";
    EXPECT_LT(sum / double(colours.size()), 0.002) << "the table's mean colour error";
}

TEST_F(SpectrumTest, WhiteReflectanceIsFlatOneAndWhiteEmissionIsD65) {
    const spectrum::ReflectanceFit white = spectrum::fitReflectance({1, 1, 1});
    const spectrum::EmissionFit emitter = spectrum::fitEmission({1, 1, 1});
    std::vector<Row> rows;
    for (double l = 380.0; l < 720.0; l += 4 * 1.7) {
        const glm::vec4 lambdas(l, l + 1.7, l + 3.4, l + 5.1);
        rows.push_back(row(gpu::kProbeReflectance, glm::vec4(white.coefficients, 0), lambdas));
        rows.push_back(row(gpu::kProbeEmission, emitter.coefficientsScale, lambdas));
    }
    const std::vector<Result> results = run(rows);
    for (std::size_t r = 0; r < rows.size(); r += 2)
        for (int i = 0; i < 4; ++i) {
            EXPECT_EQ(results[r].r0[i], 1.0f) << "white reflectance at " << rows[r].b[i];
            expectNear(results[r + 1].r0[i], ref::d65(rows[r + 1].b[i]), 1e-5, 0, "white emission");
        }
}

TEST_F(SpectrumTest, EmissionUpliftRoundTripsBrightColours) {
    constexpr int kSamples = 4096;
    const std::vector<double> lambdas = stratifiedWavelengths(kSamples, 13u);
    const std::vector<glm::vec4> weights = rgbWeights(lambdas);
    const dvec3 colours[] = {{1, 1, 1}, {17, 12, 4}, {5, 2, 0.5}, {0.2, 0.4, 3}, {0, 0, 0}, {0.63, 0.065, 0.05}};
    for (const dvec3& colour : colours) {
        const spectrum::EmissionFit fit = spectrum::fitEmission(colour);
        std::vector<Row> rows;
        for (int k = 0; k < kSamples; k += 4)
            rows.push_back(row(gpu::kProbeEmission, fit.coefficientsScale,
                               glm::vec4(lambdas[k], lambdas[k + 1], lambdas[k + 2], lambdas[k + 3])));
        const std::vector<Result> results = run(rows);
        dvec3 rgb(0.0);
        for (int k = 0; k < kSamples; ++k)
            rgb += double(results[k / 4].r0[k % 4]) * dvec3(weights[k]) * ref::kRange_nm / double(kSamples);
        const double peak = std::max({colour.r, colour.g, colour.b, 1.0});
        for (int ch = 0; ch < 3; ++ch)
            EXPECT_NEAR(rgb[ch], colour[ch], kRoundTripTolerance * peak)
                << colour.r << ", " << colour.g << ", " << colour.b << " channel " << ch;
    }
}

// The exact RGB that directly seen sources are measured as: the quadrature against the
// fine Simpson rule of spectrumToRgb, for fitted and for arbitrary steep coefficients.
TEST(EmissionRgb, IsTheRgbOfTheEmissionSpectrum) {
    std::vector<glm::vec4> emissions;
    for (const dvec3 colour : {dvec3(1, 1, 1), dvec3(17, 12, 4), dvec3(0.2, 0.4, 3), dvec3(0.63, 0.065, 0.05)})
        emissions.push_back(spectrum::fitEmission(colour).coefficientsScale);
    emissions.push_back(glm::vec4(-40.0f, 35.0f, -3.0f, 2.0f));  // a narrow band
    emissions.push_back(glm::vec4(60.0f, -80.0f, 20.0f, 0.5f));
    for (const glm::vec4& e : emissions) {
        const dvec3 expected = spectrum::spectrumToRgb([&](double l) { return spectrum::emissionSpectrum(e, l); });
        const dvec3 rgb(spectrum::emissionRgb(e));
        const double peak = std::max({std::abs(expected.r), std::abs(expected.g), std::abs(expected.b)});
        ASSERT_GT(peak, 0.0);
        for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(rgb[ch], expected[ch], 1e-5 * peak) << "channel " << ch;
    }
    EXPECT_EQ(spectrum::emissionRgb(glm::vec4(1.0f, 2.0f, 3.0f, 0.0f)), glm::vec3(0.0f));
}

// ---- sampling ------------------------------------------------------------------------------

TEST_F(SpectrumTest, HemispherePdfsIntegrateToOne) {
    constexpr int kNodes = 4096;
    std::vector<Row> rows;
    for (int k = 0; k < kNodes; ++k)
        rows.push_back(row(gpu::kProbeCosinePdf, glm::vec4(float((k + 0.5) / kNodes), 0, 0, 0)));
    rows.push_back(row(gpu::kProbeCosinePdf, glm::vec4(-0.5f, 0, 0, 0)));
    rows.push_back(row(gpu::kProbeUniformSphere, glm::vec4(0.3f, 0.3f, 0, 0)));
    rows.push_back(row(gpu::kProbeUniformHemisphere, glm::vec4(0.3f, 0.3f, 0, 0)));
    const std::vector<Result> results = run(rows);
    // ∫ p dω = 2π ∫₀¹ p(μ) dμ (isotropic), midpoint in μ = cos θ.
    double integral = 0;
    for (int k = 0; k < kNodes; ++k) {
        const double mu = (k + 0.5) / kNodes;
        expectNear(results[k].r0.x, mu / kPi, 1e-6, 1e-7, "cosineHemispherePdf");
        integral += 2 * kPi * results[k].r0.x / kNodes;
    }
    EXPECT_NEAR(integral, 1.0, 1e-5);
    EXPECT_EQ(results[kNodes].r0.x, 0.0f) << "below the surface";
    EXPECT_NEAR(results[kNodes + 1].r0.w * 4 * kPi, 1.0, 1e-6);
    EXPECT_NEAR(results[kNodes + 2].r0.w * 2 * kPi, 1.0, 1e-6);
}

// Samples of a direction sampler binned in (z, φ): χ² against p(z) dz dφ/2π.
template <typename ExpectedZ>
void expectDirectionsFollow(const std::vector<Result>& results, int zBins, double zMin, ExpectedZ&& zMass,
                            const char* what) {
    constexpr int kPhiBins = 16;
    std::vector<double> observed(zBins * kPhiBins, 0.0), expected(zBins * kPhiBins, 0.0);
    for (const Result& r : results) {
        const dvec3 w = xyz(r.r0);
        EXPECT_NEAR(glm::length(w), 1.0, 1e-5) << what;
        const double phi = std::atan2(w.y, w.x) + kPi;
        const int zi = std::clamp(int((w.z - zMin) / (1 - zMin) * zBins), 0, zBins - 1);
        const int pi = std::clamp(int(phi / (2 * kPi) * kPhiBins), 0, kPhiBins - 1);
        observed[zi * kPhiBins + pi] += 1;
    }
    for (int zi = 0; zi < zBins; ++zi) {
        const double z0 = zMin + (1 - zMin) * zi / zBins, z1 = zMin + (1 - zMin) * (zi + 1) / zBins;
        for (int pi = 0; pi < kPhiBins; ++pi) expected[zi * kPhiBins + pi] = results.size() * zMass(z0, z1) / kPhiBins;
    }
    const ChiSquare c = chiSquare(observed, expected);
    EXPECT_LT(c.statistic, chiSquareBound(c.dof)) << what << ": χ² " << c.statistic << " with " << c.dof << " dof";
}

TEST_F(SpectrumTest, DirectionSamplesFollowTheirPdfs) {
    constexpr int kSamples = 65536;
    const std::uint32_t functions[] = {gpu::kProbeCosineHemisphere, gpu::kProbeUniformSphere,
                                       gpu::kProbeUniformHemisphere};
    for (std::uint32_t function : functions) {
        std::vector<Row> rows;
        for (int i = 0; i < kSamples; ++i) rows.push_back(row(function, glm::vec4(uniform(), uniform(), 0, 0)));
        const std::vector<Result> results = run(rows);
        if (function == gpu::kProbeCosineHemisphere) {
            // P(z0 < z < z1) = z1² − z0² for p = cos θ / π.
            expectDirectionsFollow(
                results, 16, 0.0, [](double z0, double z1) { return z1 * z1 - z0 * z0; }, "cosine");
            double meanCos = 0;
            for (const Result& r : results) {
                // The Lambertian white furnace: f cos / pdf with f = 1/π is 1 per sample.
                EXPECT_NEAR((1.0 / kPi) * r.r0.z / r.r0.w, 1.0, 1e-5) << "cosine sample weight";
                meanCos += r.r0.z / kSamples;
            }
            // E[cos θ] = 2/3, standard deviation of the mean √(1/2 − 4/9)/√n.
            EXPECT_NEAR(meanCos, 2.0 / 3.0, 5 * std::sqrt(1.0 / 18.0 / kSamples));
        } else if (function == gpu::kProbeUniformSphere) {
            expectDirectionsFollow(
                results, 16, -1.0, [](double z0, double z1) { return (z1 - z0) / 2; }, "sphere");
        } else {
            expectDirectionsFollow(
                results, 16, 0.0, [](double z0, double z1) { return z1 - z0; }, "hemisphere");
        }
    }
}

TEST_F(SpectrumTest, OrthonormalBasisIsRightHandedAndOrthonormal) {
    std::vector<glm::vec3> normals = {{0, 0, 1},
                                      {0, 0, -1},
                                      {1, 0, 0},
                                      {0, 1, 0},
                                      {-1, 0, 0},
                                      glm::normalize(glm::vec3(1e-4f, 0, -1)),
                                      glm::normalize(glm::vec3(0, 1e-4f, 1)),
                                      glm::normalize(glm::vec3(1, 1, 1e-6f)),
                                      glm::normalize(glm::vec3(1, 1, -1e-6f))};
    std::normal_distribution<float> gauss(0.0f, 1.0f);
    for (int i = 0; i < 2000; ++i) normals.push_back(glm::normalize(glm::vec3(gauss(rng_), gauss(rng_), gauss(rng_))));
    std::vector<Row> rows;
    for (const glm::vec3& n : normals)
        rows.push_back(row(gpu::kProbeOrthonormalBasis, glm::vec4(n, 0), glm::vec4(0.3f, -0.5f, 0.8f, 0)));
    const std::vector<Result> results = run(rows);
    for (std::size_t r = 0; r < normals.size(); ++r) {
        const dvec3 n(normals[r]), t = xyz(results[r].r0), b = xyz(results[r].r1);
        EXPECT_NEAR(glm::length(t), 1.0, 1e-5);
        EXPECT_NEAR(glm::length(b), 1.0, 1e-5);
        EXPECT_NEAR(glm::dot(t, b), 0.0, 1e-5);
        EXPECT_NEAR(glm::dot(t, n), 0.0, 1e-5);
        EXPECT_NEAR(glm::dot(b, n), 0.0, 1e-5);
        EXPECT_NEAR(glm::length(glm::cross(t, b) - n), 0.0, 2e-5)
            << "not right-handed for n " << n.x << " " << n.y << " " << n.z;
        EXPECT_NEAR(glm::length(xyz(results[r].r2) - dvec3(0.3, -0.5, 0.8)), 0.0, 1e-5) << "local/world round trip";
    }
}

TEST_F(SpectrumTest, TriangleBarycentricsAreAreaUniform) {
    // (b1, b2) uniform over the unit right triangle; a 16×16 grid of the square: cells
    // inside get twice the mass of the cells the diagonal halves, cells beyond get none.
    constexpr int kSamples = 65536, kGrid = 16;
    std::vector<Row> rows;
    for (int i = 0; i < kSamples; ++i) rows.push_back(row(gpu::kProbeTriangle, glm::vec4(uniform(), uniform(), 0, 0)));
    const std::vector<Result> results = run(rows);
    std::vector<double> observed(kGrid * kGrid, 0.0), expected(kGrid * kGrid, 0.0);
    double meanB0 = 0;
    for (const Result& r : results) {
        const dvec3 b = xyz(r.r0);
        EXPECT_GE(b.x, -1e-6);
        EXPECT_GE(b.y, -1e-6);
        EXPECT_GE(b.z, -1e-6);
        EXPECT_NEAR(b.x + b.y + b.z, 1.0, 1e-6);
        meanB0 += b.x / kSamples;
        const int i = std::min(int(b.y * kGrid), kGrid - 1), j = std::min(int(b.z * kGrid), kGrid - 1);
        observed[i * kGrid + j] += 1;
    }
    for (int i = 0; i < kGrid; ++i)
        for (int j = 0; j < kGrid; ++j) {
            const double cell = 2.0 / (kGrid * kGrid);  // triangle area ½
            expected[i * kGrid + j] = kSamples * (i + j < kGrid - 1 ? cell : i + j == kGrid - 1 ? cell / 2 : 0);
            if (i + j >= kGrid) EXPECT_EQ(observed[i * kGrid + j], 0) << "sample outside the triangle";
        }
    const ChiSquare c = chiSquare(observed, expected);
    EXPECT_LT(c.statistic, chiSquareBound(c.dof)) << "χ² " << c.statistic << " with " << c.dof << " dof";
    EXPECT_NEAR(meanB0, 1.0 / 3.0, 5 * std::sqrt(1.0 / 18.0 / kSamples));  // Var b0 = 1/18
}

TEST_F(SpectrumTest, AliasTablePicksTrianglesInProportionToPower) {
    const std::vector<double> weights = {1, 2, 3, 4, 0, 10, 0.5, 7, 7, 0.25, 3, 0, 1, 1, 6, 2};
    const auto table = ref::aliasTable(weights);
    constexpr int kSamples = 65536;
    std::vector<Row> rows;
    for (int i = 0; i < kSamples; ++i) rows.push_back(row(gpu::kProbeAliasTable, glm::vec4(uniform(), 0, 0, 0)));
    const std::vector<Result> results = run(rows, table);
    double total = 0;
    for (double w : weights) total += w;
    std::vector<double> observed(weights.size(), 0.0), expected(weights.size());
    for (const Result& r : results) {
        const auto chosen = std::size_t(r.r0.y);
        ASSERT_LT(chosen, weights.size());
        EXPECT_EQ(std::uint32_t(r.r0.z), 100 + chosen) << "triangle of the chosen entry";
        EXPECT_NEAR(r.r0.w, weights[chosen] / total, 1e-7) << "pdf of the chosen entry";
        EXPECT_GT(weights[chosen], 0) << "a zero-power triangle was chosen";
        observed[chosen] += 1;
    }
    for (std::size_t i = 0; i < weights.size(); ++i) expected[i] = kSamples * weights[i] / total;
    const ChiSquare c = chiSquare(observed, expected);
    EXPECT_LT(c.statistic, chiSquareBound(c.dof)) << "χ² " << c.statistic << " with " << c.dof << " dof";
}

TEST_F(SpectrumTest, PdfMeasureConversions) {
    std::vector<Row> rows;
    for (int i = 0; i < 500; ++i)
        rows.push_back(row(gpu::kProbePdfConversions,
                           glm::vec4(uniform() * 5, 0.1f + uniform() * 10, 2 * uniform() - 1, uniform())));
    rows.push_back(row(gpu::kProbePdfConversions, glm::vec4(1, 1, 0, 0)));
    const std::vector<Result> results = run(rows);
    for (std::size_t r = 0; r + 1 < rows.size(); ++r) {
        const glm::vec4 a = rows[r].a;
        const double d2 = double(a.y) * a.y, c = std::abs(double(a.z));
        expectNear(results[r].r0.x, a.x * d2 / c, 1e-5, 1e-6, "areaToSolidAnglePdf");
        expectNear(results[r].r0.y, a.x * c / d2, 1e-5, 1e-6, "solidAngleToAreaPdf");
        expectNear(results[r].r0.z, a.x / a.w, 1e-5, 1e-6, "sphericalToSolidAnglePdf");
        // The two directions are inverses.
        if (results[r].r0.x > 0) expectNear(results[r].r0.x * c / d2, a.x, 1e-5, 1e-6, "round trip");
    }
    EXPECT_EQ(results.back().r0.x, 0.0f) << "edge-on light";
    EXPECT_EQ(results.back().r0.z, 0.0f) << "sin θ = 0";
}

// ---- GGX ------------------------------------------------------------------------------------

dvec3 direction(double theta, double phi) {
    return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}
glm::vec4 directionAlpha(const dvec3& w, double alpha) { return glm::vec4(glm::vec3(w), float(alpha)); }

TEST_F(SpectrumTest, GgxDMatchesFormulaAndProjectsToUnitArea) {
    constexpr int kNodes = 16384;
    const double alphas[] = {0.02, 0.05, 0.1, 0.3, 0.6, 1.0};
    for (double alpha : alphas) {
        std::vector<Row> rows;
        for (int k = 0; k < kNodes; ++k) {
            const double theta = (k + 0.5) / kNodes * kPi / 2;
            rows.push_back(row(gpu::kProbeGgxD, directionAlpha(direction(theta, 2 * kPi * uniform()), alpha)));
        }
        const std::vector<Result> results = run(rows);
        double integral = 0;
        for (int k = 0; k < kNodes; ++k) {
            const double theta = (k + 0.5) / kNodes * kPi / 2;
            const dvec3 h = xyz(rows[k].a);
            expectNear(results[k].r0.x, ref::ggxD(h, float(alpha)), 2e-4, 1e-6, "ggxD");
            // ∫ D cos θh dω = 2π ∫ D cos θ sin θ dθ
            integral += 2 * kPi * results[k].r0.x * std::cos(theta) * std::sin(theta) * (kPi / 2) / kNodes;
        }
        EXPECT_NEAR(integral, 1.0, 1e-3) << "α " << alpha;
    }
}

TEST_F(SpectrumTest, GgxMaskingMatchesSmithAndNormalisesVisibleNormals) {
    std::vector<Row> rows;
    for (int i = 0; i < 2000; ++i) {
        const double alpha = 0.01 + uniform();
        const dvec3 wo = direction(std::acos(std::max(1e-3f, uniform())), 2 * kPi * uniform());
        const dvec3 wi = direction(std::acos(std::max(1e-3f, uniform())), 2 * kPi * uniform());
        rows.push_back(row(gpu::kProbeGgxMasking, directionAlpha(wo, alpha), glm::vec4(glm::vec3(wi), 0)));
    }
    const std::vector<Result> results = run(rows);
    for (std::size_t r = 0; r < rows.size(); ++r) {
        const dvec3 wo = xyz(rows[r].a), wi = xyz(rows[r].b);
        const double alpha = rows[r].a.w;
        expectNear(results[r].r0.x, ref::ggxLambda(wo, alpha), 2e-4, 1e-6, "Λ");
        expectNear(results[r].r0.y, ref::ggxG1(wo, alpha), 2e-4, 1e-6, "G1(wo)");
        expectNear(results[r].r0.z, ref::ggxG1(wi, alpha), 2e-4, 1e-6, "G1(wi)");
        expectNear(results[r].r0.w, ref::ggxG2(wo, wi, alpha), 2e-4, 1e-6, "G2");
        EXPECT_LE(results[r].r0.w, std::min(results[r].r0.y, results[r].r0.z) + 1e-6) << "G2 ≤ min(G1)";
    }

    // ∫ G1(wo) max(0, wo·h) D(h) / cos θo dω_h = 1 (Smith's G1 normalises the visible
    // normals), with the GLSL D on a θ grid and the φ integral in closed form:
    // ∫₀^2π max(0, A cos φ + B) dφ, A = sin θo sin θ, B = cos θo cos θ.
    auto phiIntegral = [](double a, double b) {
        if (b >= a) return 2 * kPi * b;
        if (b <= -a) return 0.0;
        const double phi0 = std::acos(-b / a);
        return 2 * (b * phi0 + a * std::sin(phi0));
    };
    constexpr int kNodes = 16384;
    for (double alpha : {0.1, 0.4, 1.0})
        for (double thetaO : {0.0, 0.6, 1.2, 1.5}) {
            const dvec3 wo = direction(thetaO, 0.0);
            std::vector<Row> dRows;
            for (int k = 0; k < kNodes; ++k)
                dRows.push_back(
                    row(gpu::kProbeGgxD, directionAlpha(direction((k + 0.5) / kNodes * kPi / 2, 0), alpha)));
            dRows.push_back(row(gpu::kProbeGgxMasking, directionAlpha(wo, alpha), glm::vec4(0, 0, 1, 0)));
            const std::vector<Result> d = run(dRows);
            const double g1 = d.back().r0.y;
            double integral = 0;
            for (int k = 0; k < kNodes; ++k) {
                const double theta = (k + 0.5) / kNodes * kPi / 2;
                integral += d[k].r0.x * std::sin(theta) * (kPi / 2 / kNodes) *
                            phiIntegral(std::sin(thetaO) * std::sin(theta), std::cos(thetaO) * std::cos(theta));
            }
            EXPECT_NEAR(g1 * integral / std::cos(thetaO), 1.0, 2e-3) << "α " << alpha << " θo " << thetaO;
        }
}

struct GgxConfig {
    double alpha, thetaO;
};
const GgxConfig kGgxConfigs[] = {{0.3, 0.5}, {0.3, 1.3}, {0.8, 0.5}, {0.8, 1.3}, {1.0, 0.1}};

TEST_F(SpectrumTest, GgxReflectionPdfIntegratesToOneOverTheSphere) {
    // Every VNDF sample is some wi on the sphere (those below are discarded by the caller),
    // so the GLSL pdf integrates to 1 over the whole sphere.
    constexpr int kMu = 256, kPhi = 256;
    for (const GgxConfig& config : kGgxConfigs) {
        const dvec3 wo = direction(config.thetaO, 0.4);
        std::vector<Row> rows;
        for (int i = 0; i < kMu; ++i)
            for (int j = 0; j < kPhi; ++j) {
                const double mu = -1 + 2 * (i + 0.5) / kMu, phi = 2 * kPi * (j + 0.5) / kPhi;
                const dvec3 wi = direction(std::acos(mu), phi);
                rows.push_back(row(gpu::kProbeGgxEval, directionAlpha(wo, config.alpha), glm::vec4(glm::vec3(wi), 0)));
            }
        const std::vector<Result> results = run(rows);
        double integral = 0;
        for (std::size_t r = 0; r < rows.size(); ++r) {
            const dvec3 wi = xyz(rows[r].b);
            integral += results[r].r0.y * (2.0 / kMu) * (2 * kPi / kPhi);
            expectNear(results[r].r0.y, ref::ggxReflectionPdf(xyz(rows[r].a), wi, config.alpha), 2e-4, 1e-6, "pdf");
            expectNear(results[r].r0.x, ref::ggxBrdf(xyz(rows[r].a), wi, config.alpha), 2e-4, 1e-6, "brdf");
        }
        EXPECT_NEAR(integral, 1.0, 2e-3) << "α " << config.alpha << " θo " << config.thetaO;
    }
}

TEST_F(SpectrumTest, GgxVisibleNormalSamplesFollowTheirPdfAndNeverGainEnergy) {
    constexpr int kSamples = 65536, kMuBins = 16, kPhiBins = 16, kSub = 24;
    for (const GgxConfig& config : kGgxConfigs) {
        const dvec3 wo = dvec3(glm::vec3(direction(config.thetaO, 0.4)));
        std::vector<Row> rows;
        for (int i = 0; i < kSamples; ++i)
            rows.push_back(
                row(gpu::kProbeGgxSample, directionAlpha(wo, config.alpha), glm::vec4(uniform(), uniform(), 0, 0)));
        const std::vector<Result> results = run(rows);
        std::vector<double> observed(kMuBins * kPhiBins, 0.0), expected(kMuBins * kPhiBins, 0.0);
        double meanWeight = 0;
        for (const Result& r : results) {
            const dvec3 h = xyz(r.r0), wi = xyz(r.r1);
            EXPECT_GE(h.z, -1e-6);
            EXPECT_GE(glm::dot(wo, h), -1e-5) << "a back-facing microfacet was sampled";
            const double dv =
                ref::ggxG1(wo, config.alpha) * std::max(0.0, glm::dot(wo, h)) * ref::ggxD(h, config.alpha) / wo.z;
            expectNear(r.r0.w, dv, 5e-4, 1e-5, "D_wo(h)");
            // pdf(wi) = D_wo(h) / (4 |wo·h|) = G1(wo) D(h) / (4 cos θo)
            expectNear(r.r1.w, ref::ggxReflectionPdf(wo, wi, config.alpha), 5e-4, 1e-5, "pdf(wi)");
            const double weight = r.r2.x;
            EXPECT_LE(weight, 1.0 + 1e-6) << "energy gain";
            EXPECT_GE(weight, 0.0);
            expectNear(weight, wi.z > 0 ? ref::ggxG2(wo, wi, config.alpha) / ref::ggxG1(wo, config.alpha) : 0.0, 5e-4,
                       1e-5, "G2/G1");
            meanWeight += weight / kSamples;
            const double phi = std::atan2(wi.y, wi.x) + kPi;
            const int mi = std::clamp(int((wi.z + 1) / 2 * kMuBins), 0, kMuBins - 1);
            const int pi = std::clamp(int(phi / (2 * kPi) * kPhiBins), 0, kPhiBins - 1);
            observed[mi * kPhiBins + pi] += 1;
        }
        // Expected counts: the reference pdf integrated over each (μ, φ) bin.
        double mass = 0;
        for (int mi = 0; mi < kMuBins; ++mi)
            for (int pi = 0; pi < kPhiBins; ++pi) {
                double binMass = 0;
                for (int a = 0; a < kSub; ++a)
                    for (int b = 0; b < kSub; ++b) {
                        const double mu = -1 + 2 * (mi + (a + 0.5) / kSub) / kMuBins;
                        const double phi = 2 * kPi * (pi + (b + 0.5) / kSub) / kPhiBins - kPi;
                        binMass += ref::ggxReflectionPdf(wo, direction(std::acos(mu), phi), config.alpha);
                    }
                binMass *= (2.0 / kMuBins / kSub) * (2 * kPi / kPhiBins / kSub);
                expected[mi * kPhiBins + pi] = kSamples * binMass;
                mass += binMass;
            }
        EXPECT_NEAR(mass, 1.0, 3e-3) << "reference pdf mass";
        const ChiSquare c = chiSquare(observed, expected);
        EXPECT_LT(c.statistic, chiSquareBound(c.dof))
            << "α " << config.alpha << " θo " << config.thetaO << ": χ² " << c.statistic << " with " << c.dof << " dof";
        // GGX white furnace: the mean weight is the directional albedo ∫ f cos dωi.
        const double albedo = ref::ggxAlbedo(wo, config.alpha);
        EXPECT_NEAR(meanWeight, albedo, 0.01 * albedo) << "α " << config.alpha << " θo " << config.thetaO;
        EXPECT_LE(albedo, 1.0 + 1e-9);
    }
}

// ---- coherent fraction --------------------------------------------------------------------

TEST_F(SpectrumTest, CoherentFractionMatchesFormulaAndLimits) {
    std::vector<Row> rows;
    for (int i = 0; i < 1000; ++i)
        rows.push_back(row(gpu::kProbeCoherentFraction,
                           glm::vec4(2 * uniform() - 1, 2 * uniform() - 1, 200 * uniform(), 380 + 340 * uniform())));
    const std::size_t limits = rows.size();
    rows.push_back(row(gpu::kProbeCoherentFraction, glm::vec4(1, 1, 0, 500)));         // σ = 0
    rows.push_back(row(gpu::kProbeCoherentFraction, glm::vec4(0.7f, -0.2f, 0, 380)));  // σ = 0
    rows.push_back(row(gpu::kProbeCoherentFraction, glm::vec4(1, 1, 1e5f, 720)));      // σ ≫ λ
    rows.push_back(row(gpu::kProbeCoherentFraction, glm::vec4(0, 0, 1e3f, 500)));      // grazing both ways
    const std::size_t sweep = rows.size();
    for (double l = 380; l <= 720; l += 5)
        rows.push_back(row(gpu::kProbeCoherentFraction, glm::vec4(0.9f, 0.6f, 30, float(l))));
    const std::size_t sigmaSweep = rows.size();
    for (double s = 0; s <= 200; s += 5)
        rows.push_back(row(gpu::kProbeCoherentFraction, glm::vec4(0.9f, 0.6f, float(s), 550)));
    const std::vector<Result> results = run(rows);
    for (std::size_t r = 0; r < limits; ++r) {
        const glm::vec4 a = rows[r].a;
        const double phase = (std::abs(double(a.x)) + std::abs(double(a.y))) * a.z * 2 * kPi / a.w;
        expectNear(results[r].r0.x, std::exp(-phase * phase), 1e-4, 1e-6, "coherentFraction");
    }
    EXPECT_EQ(results[limits].r0.x, 1.0f);
    EXPECT_EQ(results[limits + 1].r0.x, 1.0f);
    EXPECT_LT(results[limits + 2].r0.x, 1e-30f);
    EXPECT_EQ(results[limits + 3].r0.x, 1.0f) << "at grazing the phase difference vanishes";
    // Longer wavelengths see a smoother surface: increasing in λ (decreasing in 1/λ).
    for (std::size_t r = sweep + 1; r < sigmaSweep; ++r) EXPECT_GT(results[r].r0.x, results[r - 1].r0.x);
    for (std::size_t r = sigmaSweep + 1; r < rows.size(); ++r) EXPECT_LT(results[r].r0.x, results[r - 1].r0.x);
}

TEST_F(SpectrumTest, RoughnessMapsToAlphaAndHeight) {
    std::vector<Row> rows;
    for (int i = 0; i <= 100; ++i) rows.push_back(row(gpu::kProbeRoughness, glm::vec4(i / 100.0f, 0, 0, 0)));
    const std::vector<Result> results = run(rows);
    for (int i = 0; i <= 100; ++i) {
        const double roughness = rows[i].a.x, alpha = roughness * roughness;
        expectNear(results[i].r0.x, std::max(alpha, 1e-3), 1e-6, 1e-9, "ggxAlphaFromRoughness");
        // σ = α ℓ / 2 with ℓ = 10 µm.
        expectNear(results[i].r0.y, alpha * gpu::kSurfaceCorrelationLength_um * 1000.0 / 2, 1e-6, 1e-6,
                   "roughnessToHeightRms_nm");
    }
    EXPECT_EQ(results[0].r0.y, 0.0f) << "roughness 0 is a mirror";
}

// ---- the host mirror agrees with the GLSL ---------------------------------------------------

TEST_F(SpectrumTest, HostMirrorMatchesTheShader) {
    std::vector<double> lambdas;
    for (double l = 380; l <= 720; l += 1.3) lambdas.push_back(l);
    const std::vector<glm::vec4> glsl = rgbWeights(lambdas);
    for (std::size_t k = 0; k < lambdas.size(); ++k) {
        const double l = float(lambdas[k]);
        const dvec3 host = spectrum::wavelengthToRgbWeight(l);
        for (int c = 0; c < 3; ++c) expectNear(glsl[k][c], host[c], 1e-4, 1e-7, "host wavelengthToRgbWeight");
        expectNear(glsl[k].w, spectrum::illuminantD65(l), 1e-5, 0, "host illuminantD65");
        const dvec3 cmf = spectrum::cieXyzFit(l);
        for (int c = 0; c < 3; ++c) expectNear(cmf[c], ref::cmf(l)[c], 1e-12, 1e-12, "host cieXyzFit");
    }
    const spectrum::ColourConstants& host = spectrum::colourConstants();
    EXPECT_NEAR(host.luminanceNorm_nm, ref::colour().luminanceE, 1e-6);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) EXPECT_NEAR(host.xyzToRgb[i][j], ref::colour().xyzToRgb[i][j], 1e-7);
}

}  // namespace
}  // namespace huygens
