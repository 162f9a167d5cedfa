// Image metrics through OpenCV; the definitions and their reasons are in docs/metrics.md.
#include "huygens/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "huygens/error.hpp"

namespace huygens::metrics {

namespace {

constexpr std::size_t kScalePermille = 995;  // 99.5th percentile
constexpr int kSsimWindow = 11;
constexpr double kSsimSigma = 1.5;
constexpr double kSsimC1 = 0.01 * 0.01;  // (K1 L)^2 with L = 1
constexpr double kSsimC2 = 0.03 * 0.03;  // (K2 L)^2

std::string sizeText(const Image& image) { return std::to_string(image.width) + "x" + std::to_string(image.height); }

// Index of channel "R" (or "<layer>.R") in the layer, -1 if absent.
int channelIndex(const ImageLayer& layer, const std::string& suffix) {
    for (std::size_t i = 0; i < layer.channelNames.size(); ++i) {
        const std::string& name = layer.channelNames[i];
        const std::size_t dot = name.rfind('.');
        if ((dot == std::string::npos ? name : name.substr(dot + 1)) == suffix) return int(i);
    }
    return -1;
}

// The first layer's R, G, B as CV_64FC3, after checking shape and finiteness.
cv::Mat rgbOf(const Image& image, const std::string& which) {
    if (image.width <= 0 || image.height <= 0 || image.layers.empty())
        throw InputError(which + " is empty (" + sizeText(image) + ", " + std::to_string(image.layers.size()) +
                         " layers)");
    const ImageLayer& layer = image.layers.front();
    const std::size_t stride = layer.channelNames.size();
    const std::size_t expected = std::size_t(image.width) * std::size_t(image.height) * stride;
    if (layer.pixels.size() != expected)
        throw InputError(which + " first layer has " + std::to_string(layer.pixels.size()) + " floats, expected " +
                         std::to_string(expected));
    const char* names[3] = {"R", "G", "B"};
    int index[3];
    for (int c = 0; c < 3; ++c)
        if ((index[c] = channelIndex(layer, names[c])) < 0)
            throw InputError(which + " first layer has no " + names[c] + " channel");

    cv::Mat rgb(image.height, image.width, CV_64FC3);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const float* pixel = layer.pixels.data() + (std::size_t(y) * image.width + x) * stride;
            for (int c = 0; c < 3; ++c) {
                const float v = pixel[index[c]];
                if (!std::isfinite(v))
                    throw InputError(which + " has " + (std::isnan(v) ? "NaN" : "Inf") + " at pixel (" +
                                     std::to_string(x) + ", " + std::to_string(y) + ") channel " + names[c]);
                rgb.at<cv::Vec3d>(y, x)[c] = v;
            }
        }
    return rgb;
}

struct Pair {
    cv::Mat image, reference;  // raw linear RGB
};

Pair load(const Image& image, const Image& reference) {
    Pair pair{rgbOf(image, "image"), rgbOf(reference, "reference")};
    if (image.width != reference.width || image.height != reference.height)
        throw InputError("image is " + sizeText(image) + " but reference is " + sizeText(reference));
    return pair;
}

double scaleOf(const cv::Mat& reference) {
    std::vector<double> peaks;
    peaks.reserve(reference.total());
    for (auto it = reference.begin<cv::Vec3d>(); it != reference.end<cv::Vec3d>(); ++it)
        peaks.push_back(std::max({(*it)[0], (*it)[1], (*it)[2]}));
    // Nearest rank: the smallest value with at least 99.5% of the pixels at or below it.
    // Integer rank ceil(0.995 N): a floating product can land just above an integer.
    const std::size_t rank = (peaks.size() * kScalePermille + 999) / 1000;
    const auto nth = peaks.begin() + std::ptrdiff_t(rank - 1);
    std::nth_element(peaks.begin(), nth, peaks.end());
    if (*nth > 0.0) return *nth;
    const double peak = *std::max_element(peaks.begin(), peaks.end());
    return peak > 0.0 ? peak : 1.0;
}

// x / s clamped to [0, 1]: the range PSNR's peak and SSIM's L = 1 refer to.
cv::Mat normalized(const cv::Mat& rgb, double scale) {
    cv::Mat out = rgb * (1.0 / scale);
    cv::Mat flat = out.reshape(1);  // scalar min/max apply to every channel only when flat
    cv::max(flat, 0.0, flat);
    cv::min(flat, 1.0, flat);
    return out;
}

double psnrOf(const cv::Mat& a, const cv::Mat& b) {
    // cv::PSNR adds DBL_EPSILON to the RMS error; equal images are exactly +inf instead.
    if (cv::norm(a, b, cv::NORM_INF) == 0.0) return std::numeric_limits<double>::infinity();
    return cv::PSNR(a, b, 1.0);
}

cv::Mat blur(const cv::Mat& m) {
    cv::Mat out;
    cv::GaussianBlur(m, out, cv::Size(kSsimWindow, kSsimWindow), kSsimSigma, kSsimSigma, cv::BORDER_REFLECT_101);
    return out;
}

// One channel; single-channel Mats because Mat + double only adds to channel 0.
double ssimChannel(const cv::Mat& x, const cv::Mat& y) {
    const cv::Mat muX = blur(x), muY = blur(y);
    const cv::Mat muXX = muX.mul(muX), muYY = muY.mul(muY), muXY = muX.mul(muY);
    const cv::Mat varX = blur(x.mul(x)) - muXX;
    const cv::Mat varY = blur(y.mul(y)) - muYY;
    const cv::Mat covXY = blur(x.mul(y)) - muXY;
    const cv::Mat numerator = (2.0 * muXY + kSsimC1).mul(2.0 * covXY + kSsimC2);
    const cv::Mat denominator = (muXX + muYY + kSsimC1).mul(varX + varY + kSsimC2);
    cv::Mat map;
    cv::divide(numerator, denominator, map);
    return cv::mean(map)[0];
}

// Every channel has the same pixel count, so the mean of channel means is the mean over
// pixels and channels.
double ssimOf(const cv::Mat& x, const cv::Mat& y) {
    std::vector<cv::Mat> xs, ys;
    cv::split(x, xs);
    cv::split(y, ys);
    double sum = 0.0;
    for (int c = 0; c < 3; ++c) sum += ssimChannel(xs[c], ys[c]);
    return sum / 3.0;
}

double rmaeOf(const cv::Mat& image, const cv::Mat& reference) {
    const double total = cv::norm(reference, cv::NORM_L1);
    if (total == 0.0) throw InputError("reference is all zero: RMAE (divided by sum |reference|) is undefined");
    return cv::norm(image, reference, cv::NORM_L1) / total;
}

double meanRatioOf(const cv::Mat& image, const cv::Mat& reference) {
    const double total = cv::sum(reference.reshape(1))[0];
    if (total == 0.0) throw InputError("reference sums to zero: the mean ratio is undefined");
    return cv::sum(image.reshape(1))[0] / total;
}

}  // namespace

double normalizationScale(const Image& reference) { return scaleOf(rgbOf(reference, "reference")); }

double psnr(const Image& image, const Image& reference) {
    const Pair p = load(image, reference);
    const double s = scaleOf(p.reference);
    return psnrOf(normalized(p.image, s), normalized(p.reference, s));
}

double ssim(const Image& image, const Image& reference) {
    const Pair p = load(image, reference);
    const double s = scaleOf(p.reference);
    return ssimOf(normalized(p.image, s), normalized(p.reference, s));
}

double rmae(const Image& image, const Image& reference) {
    const Pair p = load(image, reference);
    return rmaeOf(p.image, p.reference);
}

double meanRatio(const Image& image, const Image& reference) {
    const Pair p = load(image, reference);
    return meanRatioOf(p.image, p.reference);
}

Scores compare(const Image& image, const Image& reference) {
    const Pair p = load(image, reference);
    const double s = scaleOf(p.reference);
    const cv::Mat a = normalized(p.image, s), b = normalized(p.reference, s);
    return {psnrOf(a, b), ssimOf(a, b), rmaeOf(p.image, p.reference), meanRatioOf(p.image, p.reference)};
}

}  // namespace huygens::metrics
