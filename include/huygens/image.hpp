// Float images in memory and their EXR / PNG output.
#pragma once
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include "huygens/export.hpp"

namespace huygens {

// One layer of an image: `channels` floats per pixel, interleaved, row 0 at the top.
// Channel names follow OpenEXR: {"R","G","B","A"} for the beauty layer, and
// layer-style names such as {"albedo.R","albedo.G","albedo.B"} or {"depth.Z"} for AOVs.
struct ImageLayer {
    std::vector<std::string> channelNames;
    std::vector<float> pixels;  // width*height*channelNames.size()
};

struct HUYGENS_API Image {
    int width = 0;
    int height = 0;
    std::vector<ImageLayer> layers;  // layers[0] is what a viewer shows first

    const ImageLayer* find(const std::string& firstChannel) const;
};

// Header attributes written into the EXR (pbrt-v4 style names where pbrt has one).
struct ImageMetadata {
    std::string software;  // "huygens 0.1.0"
    std::string scene;
    std::uint32_t seed = 0;
    int samplesPerPixel = 0;
    double renderTimeSeconds = 0.0;
    glm::mat4 worldToCamera{1.0f};
    glm::mat4 worldToNDC{1.0f};
    std::map<std::string, std::string> extra;  // further string attributes
};

struct ExrOptions {
    bool halfFloat = false;  // store channels as 16-bit half instead of 32-bit float
};

// Writes all layers to one EXR. The file is written under a temporary name beside the
// target and renamed into place, so a failure never leaves a half-written EXR.
// Throws OutputError naming the path and the reason.
HUYGENS_API void writeExr(const std::filesystem::path& path, const Image& image, const ImageMetadata& metadata,
                          const ExrOptions& options = {});

// Reads an EXR back (all channels, as float), for tests and tools. Throws InputError.
HUYGENS_API Image readExr(const std::filesystem::path& path, ImageMetadata* metadata = nullptr);

// The pixels of the rectangle at (x, y) (from the top left) of width x height, every
// layer: to score one region of an image. Throws InputError where it is not inside.
HUYGENS_API Image cropImage(const Image& image, int x, int y, int width, int height);

// Tone-mapped 8-bit PNG of the first three channels of `layer` (exposure in stops,
// then a filmic-free simple Reinhard on luminance, then sRGB). Same temp+rename rule.
HUYGENS_API void writePngPreview(const std::filesystem::path& path, const Image& image, std::size_t layer = 0,
                                 float exposureStops = 0.0f);

}  // namespace huygens
