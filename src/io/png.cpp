// Tone-mapped 8-bit PNG previews of float images.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <stb_image_write.h>

#include "huygens/error.hpp"
#include "huygens/image.hpp"
#include "io/atomic_output.hpp"

namespace huygens {
namespace {

// NaN would poison the luminance and infinity would turn the Reinhard ratio into 0*inf;
// a huge finite value tone-maps to white as intended.
double sanitize(float value) {
    if (std::isnan(value)) return 0.0;
    return std::clamp(double(value), 0.0, 1e30);
}

double srgbFromLinear(double linear) {
    linear = std::clamp(linear, 0.0, 1.0);
    return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

std::uint8_t toByte(double encoded) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(encoded, 0.0, 1.0) * 255.0));
}

}  // namespace

void writePngPreview(const std::filesystem::path& path, const Image& image, std::size_t layer, float exposureStops) {
    if (image.width <= 0 || image.height <= 0)
        detail::throwOutputError(
            path, "image size " + std::to_string(image.width) + "x" + std::to_string(image.height) + " is empty");
    if (layer >= image.layers.size())
        detail::throwOutputError(path, "layer " + std::to_string(layer) + " does not exist (" +
                                           std::to_string(image.layers.size()) + " layers)");
    const ImageLayer& source = image.layers[layer];
    const std::size_t channelCount = source.channelNames.size();
    const std::size_t pixelCount = std::size_t(image.width) * std::size_t(image.height);
    if (channelCount == 0) detail::throwOutputError(path, "layer " + std::to_string(layer) + " has no channels");
    if (source.pixels.size() != pixelCount * channelCount)
        detail::throwOutputError(path, "layer " + std::to_string(layer) + " has " +
                                           std::to_string(source.pixels.size()) + " floats, expected " +
                                           std::to_string(pixelCount * channelCount));

    // Fewer than three channels (depth, a mask): shown as grey from the first one.
    const bool grey = channelCount < 3;
    const double exposure = std::exp2(double(exposureStops));
    std::vector<std::uint8_t> rgb(pixelCount * 3);
    for (std::size_t p = 0; p < pixelCount; ++p) {
        const float* in = &source.pixels[p * channelCount];
        double r = sanitize(in[0]) * exposure;
        double g = grey ? r : sanitize(in[1]) * exposure;
        double b = grey ? r : sanitize(in[2]) * exposure;
        // Reinhard on luminance, L -> L/(1+L), applied to the colour through the ratio
        // so that hues are kept (Rec. 709 luminance weights).
        const double luminance = 0.2126 * r + 0.7152 * g + 0.0722 * b;
        const double scale = 1.0 / (1.0 + luminance);
        rgb[p * 3 + 0] = toByte(srgbFromLinear(r * scale));
        rgb[p * 3 + 1] = toByte(srgbFromLinear(g * scale));
        rgb[p * 3 + 2] = toByte(srgbFromLinear(b * scale));
    }

    detail::writeAtomically(path, [&](const std::filesystem::path& temporary) {
        if (!stbi_write_png(temporary.c_str(), image.width, image.height, 3, rgb.data(), image.width * 3))
            throw std::runtime_error("cannot write PNG (stb_image_write failed)");
    });
}

}  // namespace huygens
