// Multi-layer EXR output and input with OpenEXR's C++ API.
#include <algorithm>
#include <cstddef>
#include <exception>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <ImfChannelList.h>
#include <ImfFloatAttribute.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfIntAttribute.h>
#include <ImfMatrixAttribute.h>
#include <ImfOutputFile.h>
#include <ImfStringAttribute.h>
#include <half.h>

#include "huygens/error.hpp"
#include "huygens/image.hpp"
#include "io/atomic_output.hpp"

namespace huygens {

namespace {

// Header attribute names (the names pbrt-v4 uses, and OpenEXR's standard matrices).
constexpr const char* kSoftware = "software";
constexpr const char* kScene = "scene";
constexpr const char* kSeed = "seed";
constexpr const char* kSamplesPerPixel = "samplesPerPixel";
constexpr const char* kRenderTime = "renderTimeSeconds";
constexpr const char* kWorldToCamera = "worldToCamera";
constexpr const char* kWorldToNDC = "worldToNDC";

bool isOwnAttribute(const std::string& name) {
    static const std::set<std::string> own{kSoftware,   kScene,         kSeed,      kSamplesPerPixel,
                                           kRenderTime, kWorldToCamera, kWorldToNDC};
    return own.count(name) != 0;
}

// Matrix convention. glm stores column vectors column by column: m[column][row], a
// point transforms as M * p and the translation sits in m[3][0..2]. Imath::M44f uses
// row vectors: m[row][column], a point transforms as p * M and the translation sits in
// m[3][0..2]. The Imath matrix of a transform is the transpose of the column-vector
// matrix, so copying m[i][j] element by element (no transpose) stores the conventional
// OpenEXR (row-vector) worldToCamera / worldToNDC. The matrices are stored as the
// caller gives them; note that OpenEXR documents its camera space as +Z forward.
Imath::M44f toImath(const glm::mat4& m) {
    Imath::M44f result;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) result[i][j] = m[i][j];
    return result;
}

glm::mat4 fromImath(const Imath::M44f& m) {
    glm::mat4 result{1.0f};
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) result[i][j] = m[i][j];
    return result;
}

// Rejects images OpenEXR would write wrongly or not at all, before any file exists.
void validateForOutput(const std::filesystem::path& path, const Image& image, const ImageMetadata& metadata) {
    if (image.width <= 0 || image.height <= 0)
        detail::throwOutputError(
            path, "image size " + std::to_string(image.width) + "x" + std::to_string(image.height) + " is empty");
    if (image.layers.empty()) detail::throwOutputError(path, "image has no layers");
    const std::size_t pixelCount = std::size_t(image.width) * std::size_t(image.height);
    std::set<std::string> seen;
    for (std::size_t i = 0; i < image.layers.size(); ++i) {
        const ImageLayer& layer = image.layers[i];
        const std::string which = "layer " + std::to_string(i);
        if (layer.channelNames.empty()) detail::throwOutputError(path, which + " has no channels");
        for (const std::string& name : layer.channelNames) {
            if (name.empty()) detail::throwOutputError(path, which + " has an empty channel name");
            if (!seen.insert(name).second) detail::throwOutputError(path, "channel name '" + name + "' appears twice");
        }
        const std::size_t expected = pixelCount * layer.channelNames.size();
        if (layer.pixels.size() != expected)
            detail::throwOutputError(
                path, which + " ('" + layer.channelNames.front() + "') has " + std::to_string(layer.pixels.size()) +
                          " floats, expected " + std::to_string(expected) + " (" + std::to_string(image.width) + "x" +
                          std::to_string(image.height) + "x" + std::to_string(layer.channelNames.size()) + ")");
    }
    for (const auto& [key, value] : metadata.extra) {
        if (key.empty()) detail::throwOutputError(path, "metadata attribute with empty name");
        if (isOwnAttribute(key))
            detail::throwOutputError(path, "extra metadata '" + key + "' would overwrite a built-in attribute");
    }
}

void addMetadata(Imf::Header& header, const ImageMetadata& metadata) {
    header.insert(kSoftware, Imf::StringAttribute(metadata.software));
    header.insert(kScene, Imf::StringAttribute(metadata.scene));
    // EXR has no unsigned attribute; the seed's bits are kept in an int.
    header.insert(kSeed, Imf::IntAttribute(static_cast<int>(metadata.seed)));
    header.insert(kSamplesPerPixel, Imf::IntAttribute(metadata.samplesPerPixel));
    header.insert(kRenderTime, Imf::FloatAttribute(static_cast<float>(metadata.renderTimeSeconds)));
    header.insert(kWorldToCamera, Imf::M44fAttribute(toImath(metadata.worldToCamera)));
    header.insert(kWorldToNDC, Imf::M44fAttribute(toImath(metadata.worldToNDC)));
    for (const auto& [key, value] : metadata.extra) header.insert(key, Imf::StringAttribute(value));
}

void writeExrFile(const std::filesystem::path& file, const Image& image, const ImageMetadata& metadata,
                  const ExrOptions& options) {
    const Imf::PixelType pixelType = options.halfFloat ? Imf::HALF : Imf::FLOAT;
    Imf::Header header(image.width, image.height);
    header.compression() = Imf::ZIP_COMPRESSION;
    addMetadata(header, metadata);

    // Half output needs its own buffers in the same interleaved layout; they must live
    // until writePixels has run.
    std::vector<std::vector<half>> halfLayers;
    if (options.halfFloat) {
        halfLayers.reserve(image.layers.size());
        for (const ImageLayer& layer : image.layers) halfLayers.emplace_back(layer.pixels.begin(), layer.pixels.end());
    }

    Imf::FrameBuffer frameBuffer;
    const Imath::Box2i dataWindow = header.dataWindow();
    for (std::size_t l = 0; l < image.layers.size(); ++l) {
        const ImageLayer& layer = image.layers[l];
        const std::size_t channelCount = layer.channelNames.size();
        const std::size_t componentSize = options.halfFloat ? sizeof(half) : sizeof(float);
        const std::size_t xStride = componentSize * channelCount;
        const std::size_t yStride = xStride * std::size_t(image.width);
        // OpenEXR only reads from the slices of an output file; Slice wants non-const.
        const char* base = options.halfFloat ? reinterpret_cast<const char*>(halfLayers[l].data())
                                             : reinterpret_cast<const char*>(layer.pixels.data());
        for (std::size_t c = 0; c < channelCount; ++c) {
            header.channels().insert(layer.channelNames[c], Imf::Channel(pixelType));
            frameBuffer.insert(layer.channelNames[c],
                               Imf::Slice::Make(pixelType, base + c * componentSize, dataWindow, xStride, yStride));
        }
    }

    Imf::OutputFile output(file.c_str(), header);
    output.setFrameBuffer(frameBuffer);
    output.writePixels(image.height);
}

// Sort key within a layer: R, G, B, A first in that order, then the rest by name.
// (EXR stores channels sorted by name, which would give A, B, G, R.)
std::pair<int, std::string> channelOrderKey(const std::string& suffix) {
    static const std::map<std::string, int> colourRank{{"R", 0}, {"G", 1}, {"B", 2}, {"A", 3}};
    const auto it = colourRank.find(suffix);
    return {it != colourRank.end() ? it->second : 4, suffix};
}

std::string layerPrefix(const std::string& channel) {
    const std::size_t dot = channel.rfind('.');
    return dot == std::string::npos ? std::string() : channel.substr(0, dot);
}

std::string layerSuffix(const std::string& channel) {
    const std::size_t dot = channel.rfind('.');
    return dot == std::string::npos ? channel : channel.substr(dot + 1);
}

void readMetadata(const Imf::Header& header, ImageMetadata& metadata) {
    metadata = ImageMetadata{};
    if (auto* a = header.findTypedAttribute<Imf::StringAttribute>(kSoftware)) metadata.software = a->value();
    if (auto* a = header.findTypedAttribute<Imf::StringAttribute>(kScene)) metadata.scene = a->value();
    if (auto* a = header.findTypedAttribute<Imf::IntAttribute>(kSeed))
        metadata.seed = static_cast<std::uint32_t>(a->value());
    if (auto* a = header.findTypedAttribute<Imf::IntAttribute>(kSamplesPerPixel)) metadata.samplesPerPixel = a->value();
    if (auto* a = header.findTypedAttribute<Imf::FloatAttribute>(kRenderTime)) metadata.renderTimeSeconds = a->value();
    if (auto* a = header.findTypedAttribute<Imf::M44fAttribute>(kWorldToCamera))
        metadata.worldToCamera = fromImath(a->value());
    if (auto* a = header.findTypedAttribute<Imf::M44fAttribute>(kWorldToNDC))
        metadata.worldToNDC = fromImath(a->value());
    // Every other string attribute (ours or another writer's) is an extra.
    for (auto it = header.begin(); it != header.end(); ++it) {
        if (isOwnAttribute(it.name())) continue;
        if (auto* s = dynamic_cast<const Imf::StringAttribute*>(&it.attribute()))
            metadata.extra[it.name()] = s->value();
    }
}

Image readExrFile(const std::filesystem::path& path, ImageMetadata* metadata) {
    Imf::InputFile input(path.c_str());
    const Imf::Header& header = input.header();
    const Imath::Box2i dataWindow = header.dataWindow();
    Image image;
    image.width = dataWindow.max.x - dataWindow.min.x + 1;
    image.height = dataWindow.max.y - dataWindow.min.y + 1;
    if (image.width <= 0 || image.height <= 0) throw std::runtime_error("empty data window");

    // Group channel names into layers; the unprefixed layer (R, G, B, A, ...) first,
    // then the others in the file's (alphabetical) order.
    std::vector<std::string> layerOrder;
    std::map<std::string, std::vector<std::string>> channelsOfLayer;
    for (auto it = header.channels().begin(); it != header.channels().end(); ++it) {
        const std::string name = it.name();
        if (it.channel().xSampling != 1 || it.channel().ySampling != 1)
            throw std::runtime_error("channel '" + name + "' is subsampled (not supported)");
        const std::string prefix = layerPrefix(name);
        if (!channelsOfLayer.count(prefix)) layerOrder.push_back(prefix);
        channelsOfLayer[prefix].push_back(name);
    }
    if (layerOrder.empty()) throw std::runtime_error("file has no channels");
    std::stable_partition(layerOrder.begin(), layerOrder.end(),
                          [](const std::string& prefix) { return prefix.empty(); });

    Imf::FrameBuffer frameBuffer;
    const std::size_t pixelCount = std::size_t(image.width) * std::size_t(image.height);
    image.layers.resize(layerOrder.size());
    for (std::size_t l = 0; l < layerOrder.size(); ++l) {
        ImageLayer& layer = image.layers[l];
        layer.channelNames = channelsOfLayer[layerOrder[l]];
        std::sort(layer.channelNames.begin(), layer.channelNames.end(), [](const std::string& a, const std::string& b) {
            return channelOrderKey(layerSuffix(a)) < channelOrderKey(layerSuffix(b));
        });
        const std::size_t channelCount = layer.channelNames.size();
        layer.pixels.assign(pixelCount * channelCount, 0.0f);
        const std::size_t xStride = sizeof(float) * channelCount;
        const std::size_t yStride = xStride * std::size_t(image.width);
        for (std::size_t c = 0; c < channelCount; ++c)
            frameBuffer.insert(layer.channelNames[c],
                               Imf::Slice::Make(Imf::FLOAT, layer.pixels.data() + c, dataWindow, xStride, yStride));
    }
    input.setFrameBuffer(frameBuffer);
    input.readPixels(dataWindow.min.y, dataWindow.max.y);

    if (metadata) readMetadata(header, *metadata);
    return image;
}

}  // namespace

void writeExr(const std::filesystem::path& path, const Image& image, const ImageMetadata& metadata,
              const ExrOptions& options) {
    validateForOutput(path, image, metadata);
    detail::writeAtomically(
        path, [&](const std::filesystem::path& temporary) { writeExrFile(temporary, image, metadata, options); });
}

Image readExr(const std::filesystem::path& path, ImageMetadata* metadata) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw InputError(detail::oneLine(path.string() + ": file does not exist"));
    try {
        return readExrFile(path, metadata);
    } catch (const std::exception& e) {
        throw InputError(detail::oneLine(path.string() + ": cannot read EXR: " + e.what()));
    }
}

}  // namespace huygens
