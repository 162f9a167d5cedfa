// Image-quality metrics of a render against a reference (definitions: docs/metrics.md).
// All use the first layer's R, G, B channels, linear as rendered. Both images must have
// the same size and only finite values; otherwise they throw InputError.
#pragma once
#include "huygens/export.hpp"
#include "huygens/image.hpp"

namespace huygens::metrics {

// The scale s both images are divided by before PSNR and SSIM: the 99.5th percentile
// (nearest rank) of the reference's per-pixel max(R, G, B); its maximum if that is 0;
// 1 if the reference is black.
HUYGENS_API double normalizationScale(const Image& reference);

// dB on min(max(x / s, 0), 1); +infinity when the normalized images are equal.
HUYGENS_API double psnr(const Image& image, const Image& reference);

// Wang et al. 2004 (11x11 Gaussian, sigma 1.5, K1 = 0.01, K2 = 0.03, L = 1) on the same
// normalized images, mean over pixels and channels. 1 for equal images.
HUYGENS_API double ssim(const Image& image, const Image& reference);

// sum |x - ref| / sum |ref| over all pixels and channels, unnormalized. Throws
// InputError when the reference is all zero.
HUYGENS_API double rmae(const Image& image, const Image& reference);

// sum x / sum ref over all pixels and channels: 1 when the image is right on average;
// below 1 it is too dark. Bias shows here while noise averages out. Throws like rmae.
HUYGENS_API double meanRatio(const Image& image, const Image& reference);

struct Scores {
    double psnr;
    double ssim;
    double rmae;
    double meanRatio;
};

// All three, validating and normalizing once.
HUYGENS_API Scores compare(const Image& image, const Image& reference);

}  // namespace huygens::metrics
