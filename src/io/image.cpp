// Image::find and cropImage: what the library does with an Image in memory.
#include <string>

#include "huygens/error.hpp"
#include "huygens/image.hpp"

namespace huygens {

const ImageLayer* Image::find(const std::string& firstChannel) const {
    for (const ImageLayer& layer : layers)
        if (!layer.channelNames.empty() && layer.channelNames.front() == firstChannel) return &layer;
    return nullptr;
}

Image cropImage(const Image& image, int x, int y, int width, int height) {
    if (width <= 0 || height <= 0 || x < 0 || y < 0 || x > image.width - width || y > image.height - height)
        throw InputError("region " + std::to_string(x) + "," + std::to_string(y) + "," + std::to_string(width) + "," +
                         std::to_string(height) + " is not inside the image's " + std::to_string(image.width) + "x" +
                         std::to_string(image.height) + " pixels");
    Image out;
    out.width = width;
    out.height = height;
    for (const ImageLayer& layer : image.layers) {
        const std::size_t channels = layer.channelNames.size();
        ImageLayer part{layer.channelNames, {}};
        part.pixels.reserve(std::size_t(width) * std::size_t(height) * channels);
        for (int row = y; row < y + height; ++row) {
            const auto begin =
                layer.pixels.begin() +
                std::ptrdiff_t((std::size_t(row) * std::size_t(image.width) + std::size_t(x)) * channels);
            part.pixels.insert(part.pixels.end(), begin, begin + std::ptrdiff_t(std::size_t(width) * channels));
        }
        out.layers.push_back(std::move(part));
    }
    return out;
}

}  // namespace huygens
