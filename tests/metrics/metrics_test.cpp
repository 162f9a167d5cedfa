// huygens::metrics against hand-computed values and an independent SSIM loop.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "huygens/error.hpp"
#include "huygens/metrics.hpp"

namespace {

using huygens::Image;
using huygens::InputError;
namespace metrics = huygens::metrics;

// RGB values row by row (3 per pixel) into an RGBA beauty layer with A = alpha.
Image rgbImage(int width, int height, const std::vector<float>& rgb, float alpha = 1.0f) {
    Image image;
    image.width = width;
    image.height = height;
    huygens::ImageLayer layer{{"R", "G", "B", "A"}, {}};
    for (std::size_t i = 0; i < rgb.size(); i += 3)
        layer.pixels.insert(layer.pixels.end(), {rgb[i], rgb[i + 1], rgb[i + 2], alpha});
    image.layers.push_back(layer);
    return image;
}

Image constant(int width, int height, float value) {
    return rgbImage(width, height, std::vector<float>(std::size_t(width) * height * 3, value));
}

// Deterministic values in [0, 1] with an exact 1.0 first, so the normalization scale
// (the maximum, for fewer than 200 pixels) is 1 and the images go in unchanged.
std::vector<float> pattern(int count, unsigned seed) {
    std::vector<float> v(count);
    unsigned state = seed;
    for (float& x : v) {
        state = state * 1664525u + 1013904223u;
        x = float(state >> 8) / float(1u << 24);
    }
    v[0] = 1.0f;
    return v;
}

// OpenCV's BORDER_REFLECT_101: ...2 1 | 0 1 2 ... n-1 | n-2 ...
int reflect101(int p, int n) {
    if (n == 1) return 0;
    while (p < 0 || p >= n) p = p < 0 ? -p : 2 * (n - 1) - p;
    return p;
}

// Straight Wang et al. 2004 on values already in [0, 1]: 11x11 Gaussian window,
// sigma 1.5, C1 = 0.01^2, C2 = 0.03^2, mean of the map over pixels and channels.
double ssimLoop(int w, int h, const std::vector<float>& a, const std::vector<float>& b) {
    double weight[11][11], total = 0.0;
    for (int i = 0; i < 11; ++i)
        for (int j = 0; j < 11; ++j) total += weight[i][j] = std::exp(-((i - 5) * (i - 5) + (j - 5) * (j - 5)) / 4.5);
    double sum = 0.0;
    for (int c = 0; c < 3; ++c)
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                double mx = 0, my = 0, mxx = 0, myy = 0, mxy = 0;
                for (int i = 0; i < 11; ++i)
                    for (int j = 0; j < 11; ++j) {
                        const int k = (reflect101(y + i - 5, h) * w + reflect101(x + j - 5, w)) * 3 + c;
                        const double g = weight[i][j] / total, u = a[k], v = b[k];
                        mx += g * u, my += g * v, mxx += g * u * u, myy += g * v * v, mxy += g * u * v;
                    }
                const double c1 = 1e-4, c2 = 9e-4;
                const double vx = mxx - mx * mx, vy = myy - my * my, cxy = mxy - mx * my;
                sum += (2 * mx * my + c1) * (2 * cxy + c2) / ((mx * mx + my * my + c1) * (vx + vy + c2));
            }
    return sum / (3.0 * w * h);
}

template <typename F>
std::string inputErrorOf(F&& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no InputError)";
}

TEST(Metrics, IdenticalImages) {
    const Image a = rgbImage(4, 4, pattern(48, 1));
    const metrics::Scores s = metrics::compare(a, a);
    EXPECT_EQ(s.psnr, std::numeric_limits<double>::infinity());
    EXPECT_NEAR(s.ssim, 1.0, 1e-12);
    EXPECT_EQ(s.rmae, 0.0);
}

TEST(Metrics, PsnrOfConstantOffset) {
    // Reference peaks at 0.8, so s = 0.8; an offset of 0.08 is 0.1 after normalization:
    // MSE = 0.01, PSNR = 10 log10(1 / 0.01) = 20 dB.
    const std::vector<float> ref{0.2f, 0.4f, 0.6f, 0.8f, 0.2f, 0.4f, 0.6f, 0.8f, 0.2f, 0.4f, 0.6f, 0.8f};
    std::vector<float> img = ref;
    for (float& v : img) v -= 0.08f;
    EXPECT_NEAR(metrics::normalizationScale(rgbImage(2, 2, ref)), 0.8, 1e-7);
    EXPECT_NEAR(metrics::psnr(rgbImage(2, 2, img), rgbImage(2, 2, ref)), 20.0, 1e-5);
    // Scaling both images by the same exposure changes nothing.
    for (float& v : img) v *= 10.0f;
    std::vector<float> ref10 = ref;
    for (float& v : ref10) v *= 10.0f;
    EXPECT_NEAR(metrics::psnr(rgbImage(2, 2, img), rgbImage(2, 2, ref10)), 20.0, 1e-5);
}

TEST(Metrics, ValuesAboveTheScaleClampButRmaeSeesThem) {
    const Image ref = constant(2, 2, 1.0f), img = constant(2, 2, 3.0f);
    EXPECT_EQ(metrics::psnr(img, ref), std::numeric_limits<double>::infinity());
    EXPECT_NEAR(metrics::ssim(img, ref), 1.0, 1e-12);
    EXPECT_DOUBLE_EQ(metrics::rmae(img, ref), 2.0);  // sum |3 - 1| / sum |1|
}

TEST(Metrics, ScaleIsThe995thPercentileOfPixelPeaks) {
    // 200 pixels: rank ceil(0.995 * 200) = 199, so one firefly does not set the scale.
    std::vector<float> v(200 * 3, 0.25f);
    for (std::size_t i = 1; i < v.size(); i += 3) v[i] = 0.5f;  // G is each pixel's peak
    v[3 * 17 + 2] = 100.0f;
    EXPECT_DOUBLE_EQ(metrics::normalizationScale(rgbImage(20, 10, v)), 0.5);
    // Mostly black: the percentile is 0, so the maximum is used; all black: 1.
    std::vector<float> sparse(200 * 3, 0.0f);
    sparse[5] = 4.0f;
    EXPECT_DOUBLE_EQ(metrics::normalizationScale(rgbImage(20, 10, sparse)), 4.0);
    EXPECT_DOUBLE_EQ(metrics::normalizationScale(constant(3, 3, 0.0f)), 1.0);
}

TEST(Metrics, RmaeOfKnownPair) {
    // sum |ref| = 6 + 15 + 3 + 6 = 30; pixel 0 differs by (1, 0, 1), pixel 3 by (2, 2, 2).
    const std::vector<float> ref{1, 2, 3, 4, 5, 6, 1, 1, 1, 2, 2, 2};
    const std::vector<float> img{2, 2, 2, 4, 5, 6, 1, 1, 1, 0, 0, 0};
    EXPECT_NEAR(metrics::rmae(rgbImage(2, 2, img), rgbImage(2, 2, ref)), 8.0 / 30.0, 1e-15);
}

TEST(Metrics, MeanRatioOfKnownPair) {
    // sum ref = 30, sum img = 6 + 15 + 3 + 0 = 24.
    const std::vector<float> ref{1, 2, 3, 4, 5, 6, 1, 1, 1, 2, 2, 2};
    const std::vector<float> img{2, 2, 2, 4, 5, 6, 1, 1, 1, 0, 0, 0};
    EXPECT_NEAR(metrics::meanRatio(rgbImage(2, 2, img), rgbImage(2, 2, ref)), 24.0 / 30.0, 1e-15);
}

TEST(Metrics, SsimOfConstantImagesByHand) {
    // No variance: SSIM = (2 a b + C1) / (a^2 + b^2 + C1) with a = 0.5, b = 1.
    EXPECT_NEAR(metrics::ssim(constant(4, 4, 0.5f), constant(4, 4, 1.0f)), 1.0001 / 1.2501, 1e-12);
}

TEST(Metrics, SsimMatchesAnIndependentLoop) {
    for (const auto& [w, h] : {std::pair{4, 4}, std::pair{2, 2}, std::pair{7, 5}, std::pair{14, 13}}) {
        const std::vector<float> ref = pattern(w * h * 3, 7), img = pattern(w * h * 3, 11);
        const double expected = ssimLoop(w, h, img, ref);
        EXPECT_NEAR(metrics::ssim(rgbImage(w, h, img), rgbImage(w, h, ref)), expected, 1e-9) << w << "x" << h;
        EXPECT_LT(expected, 0.9) << "the pair should be far from identical";
    }
}

TEST(Metrics, CompareEqualsTheSingleMetricsAndIgnoresAlpha) {
    const Image ref = rgbImage(5, 3, pattern(45, 3)), img = rgbImage(5, 3, pattern(45, 4), 0.0f);
    const metrics::Scores s = metrics::compare(img, ref);
    EXPECT_DOUBLE_EQ(s.psnr, metrics::psnr(img, ref));
    EXPECT_DOUBLE_EQ(s.ssim, metrics::ssim(img, ref));
    EXPECT_DOUBLE_EQ(s.rmae, metrics::rmae(img, ref));
    EXPECT_DOUBLE_EQ(s.meanRatio, metrics::meanRatio(img, ref));
    EXPECT_TRUE(std::isfinite(s.psnr));
}

TEST(Metrics, BadInputThrowsInputError) {
    const Image a = constant(4, 4, 0.5f), b = constant(2, 4, 0.5f);
    EXPECT_EQ(inputErrorOf([&] { metrics::compare(a, b); }), "image is 4x4 but reference is 2x4");
    EXPECT_EQ(inputErrorOf([&] { metrics::psnr(b, a); }), "image is 2x4 but reference is 4x4");

    Image nan = a;
    nan.layers[0].pixels[4 * (4 * 1 + 2) + 1] = std::numeric_limits<float>::quiet_NaN();
    EXPECT_EQ(inputErrorOf([&] { metrics::ssim(nan, a); }), "image has NaN at pixel (2, 1) channel G");
    Image inf = a;
    inf.layers[0].pixels[0] = -std::numeric_limits<float>::infinity();
    EXPECT_EQ(inputErrorOf([&] { metrics::rmae(a, inf); }), "reference has Inf at pixel (0, 0) channel R");

    EXPECT_NE(inputErrorOf([&] { metrics::rmae(a, constant(4, 4, 0.0f)); }).find("reference is all zero"),
              std::string::npos);
    Image noBlue = a;
    noBlue.layers[0].channelNames = {"R", "G", "Y", "A"};
    EXPECT_EQ(inputErrorOf([&] { metrics::compare(a, noBlue); }), "reference first layer has no B channel");
    EXPECT_NE(inputErrorOf([&] { metrics::compare(Image{}, a); }).find("image is empty"), std::string::npos);
}

}  // namespace
