// EXR and PNG output: round trips, layer grouping, metadata, and the temp+rename rule.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfMatrixAttribute.h>
#include <stb_image.h>
#include <glm/gtc/matrix_transform.hpp>

#include "huygens/error.hpp"
#include "huygens/image.hpp"

namespace fs = std::filesystem;
using huygens::Image;
using huygens::ImageLayer;
using huygens::ImageMetadata;

namespace {

// A fresh empty directory per test, removed afterwards.
class OutputDirectory : public ::testing::Test {
protected:
    void SetUp() override {
        static int counter = 0;
        directory = fs::temp_directory_path() /
                    ("huygens-io-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
        fs::remove_all(directory);
        fs::create_directories(directory);
    }
    void TearDown() override { fs::remove_all(directory); }

    std::vector<std::string> filesInDirectory() const {
        std::vector<std::string> names;
        for (const auto& entry : fs::directory_iterator(directory)) names.push_back(entry.path().filename().string());
        std::sort(names.begin(), names.end());
        return names;
    }

    fs::path directory;
};

ImageLayer makeLayer(std::vector<std::string> names, int width, int height, float offset) {
    ImageLayer layer;
    layer.channelNames = std::move(names);
    const std::size_t count = std::size_t(width) * height * layer.channelNames.size();
    for (std::size_t i = 0; i < count; ++i)
        layer.pixels.push_back(offset + 0.37f * float(i) - 1.5f);  // negative values too
    return layer;
}

// Beauty plus AOVs, given in an order EXR does not keep (it sorts channels by name).
Image makeImage(int width = 5, int height = 3) {
    Image image;
    image.width = width;
    image.height = height;
    image.layers.push_back(makeLayer({"R", "G", "B", "A"}, width, height, 0.0f));
    image.layers.push_back(makeLayer({"normal.X", "normal.Y", "normal.Z"}, width, height, 10.0f));
    image.layers.push_back(makeLayer({"albedo.R", "albedo.G", "albedo.B"}, width, height, 20.0f));
    image.layers.push_back(makeLayer({"depth.Z"}, width, height, 30.0f));
    return image;
}

// The value of one named channel at pixel p, wherever the channel sits.
float channelValue(const Image& image, const std::string& channel, std::size_t pixel) {
    for (const ImageLayer& layer : image.layers) {
        const auto it = std::find(layer.channelNames.begin(), layer.channelNames.end(), channel);
        if (it == layer.channelNames.end()) continue;
        const std::size_t c = std::size_t(it - layer.channelNames.begin());
        return layer.pixels[pixel * layer.channelNames.size() + c];
    }
    ADD_FAILURE() << "no channel " << channel;
    return NAN;
}

void expectSameChannels(const Image& expected, const Image& actual, float relativeTolerance) {
    ASSERT_EQ(actual.width, expected.width);
    ASSERT_EQ(actual.height, expected.height);
    const std::size_t pixels = std::size_t(expected.width) * expected.height;
    for (const ImageLayer& layer : expected.layers)
        for (const std::string& channel : layer.channelNames)
            for (std::size_t p = 0; p < pixels; ++p) {
                const float want = channelValue(expected, channel, p);
                const float got = channelValue(actual, channel, p);
                if (relativeTolerance == 0.0f)
                    EXPECT_EQ(got, want) << channel << " pixel " << p;
                else
                    EXPECT_NEAR(got, want, relativeTolerance * std::max(1.0f, std::abs(want)))
                        << channel << " pixel " << p;
            }
}

template <class Error, class F>
std::string errorMessage(F&& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    } catch (const std::exception& e) {
        ADD_FAILURE() << "wrong exception type: " << e.what();
        return {};
    }
    ADD_FAILURE() << "no exception";
    return {};
}

void expectOneLineMentioning(const std::string& message, const std::string& part) {
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_NE(message.find(part), std::string::npos) << message;
}

}  // namespace

TEST_F(OutputDirectory, FloatRoundTripIsExact) {
    const Image image = makeImage();
    const fs::path path = directory / "float.exr";
    huygens::writeExr(path, image, {});
    const Image back = huygens::readExr(path);
    expectSameChannels(image, back, 0.0f);
}

TEST_F(OutputDirectory, HalfRoundTripKeepsHalfPrecision) {
    const Image image = makeImage();
    const fs::path path = directory / "half.exr";
    huygens::writeExr(path, image, {}, {.halfFloat = true});
    const Image back = huygens::readExr(path);
    expectSameChannels(image, back, 1.0f / 1024.0f);  // half has an 11-bit significand
    // Half storage really is smaller than float storage of the same data.
    huygens::writeExr(directory / "float.exr", image, {});
    EXPECT_LT(fs::file_size(path), fs::file_size(directory / "float.exr"));
}

TEST_F(OutputDirectory, ChannelsAreGroupedIntoLayersByPrefix) {
    const fs::path path = directory / "layers.exr";
    huygens::writeExr(path, makeImage(), {});
    const Image back = huygens::readExr(path);
    ASSERT_EQ(back.layers.size(), 4u);
    EXPECT_EQ(back.layers[0].channelNames, (std::vector<std::string>{"R", "G", "B", "A"}));
    const ImageLayer* albedo = back.find("albedo.R");
    ASSERT_NE(albedo, nullptr);
    EXPECT_EQ(albedo->channelNames, (std::vector<std::string>{"albedo.R", "albedo.G", "albedo.B"}));
    const ImageLayer* normal = back.find("normal.X");
    ASSERT_NE(normal, nullptr);
    EXPECT_EQ(normal->channelNames, (std::vector<std::string>{"normal.X", "normal.Y", "normal.Z"}));
    const ImageLayer* depth = back.find("depth.Z");
    ASSERT_NE(depth, nullptr);
    EXPECT_EQ(depth->channelNames, std::vector<std::string>{"depth.Z"});
    EXPECT_EQ(depth->pixels.size(), std::size_t(back.width) * back.height);
    EXPECT_EQ(back.find("nothing"), nullptr);
}

TEST_F(OutputDirectory, MetadataRoundTrip) {
    ImageMetadata metadata;
    metadata.software = "huygens 0.1.0";
    metadata.scene = "cornell-box";
    metadata.seed = 0xDEADBEEFu;  // above INT_MAX: stored in an int, must come back
    metadata.samplesPerPixel = 256;
    metadata.renderTimeSeconds = 12.5;
    metadata.worldToCamera = glm::lookAt(glm::vec3(1, 2, 3), glm::vec3(0, 0.5f, 0), glm::vec3(0, 1, 0));
    metadata.worldToNDC = glm::perspective(0.69f, 1.5f, 0.01f, 100.0f) * metadata.worldToCamera;
    metadata.extra = {{"camera", "front"}, {"huygens.mode", "beams"}};

    const fs::path path = directory / "meta.exr";
    huygens::writeExr(path, makeImage(), metadata);
    ImageMetadata back;
    huygens::readExr(path, &back);
    EXPECT_EQ(back.software, metadata.software);
    EXPECT_EQ(back.scene, metadata.scene);
    EXPECT_EQ(back.seed, metadata.seed);
    EXPECT_EQ(back.samplesPerPixel, metadata.samplesPerPixel);
    EXPECT_FLOAT_EQ(float(back.renderTimeSeconds), 12.5f);
    EXPECT_EQ(back.worldToCamera, metadata.worldToCamera);
    EXPECT_EQ(back.worldToNDC, metadata.worldToNDC);
    for (const auto& [key, value] : metadata.extra) {
        ASSERT_TRUE(back.extra.count(key)) << key;
        EXPECT_EQ(back.extra.at(key), value);
    }
    EXPECT_FALSE(back.extra.count("software"));  // ours are not repeated as extras
}

TEST_F(OutputDirectory, MatricesAreStoredInImathRowVectorConvention) {
    ImageMetadata metadata;
    metadata.worldToCamera = glm::lookAt(glm::vec3(1, 2, 3), glm::vec3(0, 0.5f, 0), glm::vec3(0, 1, 0));
    const fs::path path = directory / "matrix.exr";
    huygens::writeExr(path, makeImage(), metadata);

    Imf::InputFile file(path.c_str());
    const auto* stored = file.header().findTypedAttribute<Imf::M44fAttribute>("worldToCamera");
    ASSERT_NE(stored, nullptr);
    // Imath multiplies row vectors from the left: p * M. That must agree with glm's M * p.
    const glm::vec3 point(0.3f, -0.7f, 2.0f);
    Imath::V3f imathPoint(point.x, point.y, point.z);
    Imath::V3f transformed;
    stored->value().multVecMatrix(imathPoint, transformed);
    const glm::vec4 expected = metadata.worldToCamera * glm::vec4(point, 1.0f);
    EXPECT_NEAR(transformed.x, expected.x, 1e-5f);
    EXPECT_NEAR(transformed.y, expected.y, 1e-5f);
    EXPECT_NEAR(transformed.z, expected.z, 1e-5f);
    // The camera position maps to the origin, as a world-to-camera matrix must.
    Imath::V3f eye;
    stored->value().multVecMatrix(Imath::V3f(1, 2, 3), eye);
    EXPECT_NEAR(eye.length(), 0.0f, 1e-5f);
}

TEST_F(OutputDirectory, MissingDirectoryGivesOneLineErrorAndNoFile) {
    const fs::path path = directory / "no-such-dir" / "out.exr";
    const std::string message = errorMessage<huygens::OutputError>([&] { huygens::writeExr(path, makeImage(), {}); });
    expectOneLineMentioning(message, path.string());
    expectOneLineMentioning(message, "does not exist");
    EXPECT_FALSE(fs::exists(directory / "no-such-dir"));
    EXPECT_TRUE(filesInDirectory().empty());
}

TEST_F(OutputDirectory, WrongLayerSizeLeavesNoFileAndKeepsTheOldOne) {
    const fs::path path = directory / "out.exr";
    Image bad = makeImage();
    bad.layers[2].pixels.pop_back();
    const std::string message = errorMessage<huygens::OutputError>([&] { huygens::writeExr(path, bad, {}); });
    expectOneLineMentioning(message, path.string());
    expectOneLineMentioning(message, "albedo.R");
    EXPECT_TRUE(filesInDirectory().empty());

    // A failed write over an existing file leaves the old file as it was.
    const Image good = makeImage();
    huygens::writeExr(path, good, {});
    EXPECT_THROW(huygens::writeExr(path, bad, {}), huygens::OutputError);
    EXPECT_EQ(filesInDirectory(), std::vector<std::string>{"out.exr"});
    expectSameChannels(good, huygens::readExr(path), 0.0f);
}

TEST_F(OutputDirectory, FailureAfterWritingRemovesTheTemporaryFile) {
    // A directory in the way makes the final rename fail after the data was written.
    const fs::path path = directory / "taken.exr";
    fs::create_directories(path / "inside");
    const std::string message = errorMessage<huygens::OutputError>([&] { huygens::writeExr(path, makeImage(), {}); });
    expectOneLineMentioning(message, path.string());
    EXPECT_EQ(filesInDirectory(), std::vector<std::string>{"taken.exr"});
    EXPECT_TRUE(fs::is_directory(path));
}

// A writer killed by SIGKILL leaves "<name>.tmp-<pid>-<n>" behind; the next write of the
// same name removes those of processes that are gone, and only those.
TEST_F(OutputDirectory, StaleTemporariesOfDeadProcessesAreRemoved) {
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) _exit(0);
    ASSERT_EQ(waitpid(child, nullptr, 0), child);  // reaped: its pid names no process now
    const fs::path path = directory / "out.exr";
    const std::string dead = "out.exr.tmp-" + std::to_string(child) + "-0";
    const std::string alive = "out.exr.tmp-" + std::to_string(::getppid()) + "-3";
    for (const std::string& name : {dead, alive, std::string("out.exr.tmp-notes"), std::string("other.exr.tmp-1-0")})
        std::ofstream(directory / name) << "partial";
    huygens::writeExr(path, makeImage(), {});
    std::vector<std::string> expected = {alive, "other.exr.tmp-1-0", "out.exr", "out.exr.tmp-notes"};
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(filesInDirectory(), expected);
}

TEST_F(OutputDirectory, WritingOverAnExistingFileReplacesIt) {
    const fs::path path = directory / "replace.exr";
    huygens::writeExr(path, makeImage(5, 3), {});
    Image second = makeImage(7, 2);
    for (float& v : second.layers[0].pixels) v += 100.0f;
    huygens::writeExr(path, second, {});
    EXPECT_EQ(filesInDirectory(), std::vector<std::string>{"replace.exr"});
    expectSameChannels(second, huygens::readExr(path), 0.0f);
}

TEST_F(OutputDirectory, InvalidImagesAreRejected) {
    const fs::path path = directory / "bad.exr";
    Image empty = makeImage();
    empty.width = 0;
    expectOneLineMentioning(errorMessage<huygens::OutputError>([&] { huygens::writeExr(path, empty, {}); }),
                            path.string());

    Image duplicate = makeImage();
    duplicate.layers[3].channelNames = {"albedo.G"};
    expectOneLineMentioning(errorMessage<huygens::OutputError>([&] { huygens::writeExr(path, duplicate, {}); }),
                            "albedo.G");

    Image unnamed = makeImage();
    unnamed.layers[3].channelNames = {""};
    EXPECT_THROW(huygens::writeExr(path, unnamed, {}), huygens::OutputError);

    Image noLayers = makeImage();
    noLayers.layers.clear();
    EXPECT_THROW(huygens::writeExr(path, noLayers, {}), huygens::OutputError);

    ImageMetadata clash;
    clash.extra["seed"] = "7";
    EXPECT_THROW(huygens::writeExr(path, makeImage(), clash), huygens::OutputError);
    EXPECT_TRUE(filesInDirectory().empty());
}

TEST_F(OutputDirectory, ReadErrorsAreOneLineInputErrors) {
    const fs::path missing = directory / "missing.exr";
    expectOneLineMentioning(errorMessage<huygens::InputError>([&] { huygens::readExr(missing); }), missing.string());

    const fs::path garbage = directory / "garbage.exr";
    std::ofstream(garbage) << "this is not\nan EXR file\n";
    expectOneLineMentioning(errorMessage<huygens::InputError>([&] { huygens::readExr(garbage); }), garbage.string());
}

// ---- PNG preview ---------------------------------------------------------------------

namespace {

struct DecodedPng {
    int width = 0, height = 0, channels = 0;
    std::vector<unsigned char> rgb;
};

DecodedPng decodePng(const fs::path& path) {
    DecodedPng png;
    unsigned char* data = stbi_load(path.c_str(), &png.width, &png.height, &png.channels, 3);
    if (!data) return png;
    png.rgb.assign(data, data + std::size_t(png.width) * png.height * 3);
    stbi_image_free(data);
    return png;
}

Image uniformImage(int width, int height, std::vector<float> value, std::vector<std::string> names) {
    Image image;
    image.width = width;
    image.height = height;
    ImageLayer layer;
    layer.channelNames = std::move(names);
    for (int i = 0; i < width * height; ++i) layer.pixels.insert(layer.pixels.end(), value.begin(), value.end());
    image.layers.push_back(layer);
    return image;
}

}  // namespace

TEST_F(OutputDirectory, PngPreviewDecodesWithExpectedSizeAndTone) {
    const fs::path path = directory / "preview.png";
    huygens::writePngPreview(path, uniformImage(6, 4, {0.18f, 0.18f, 0.18f, 1.0f}, {"R", "G", "B", "A"}));
    EXPECT_EQ(filesInDirectory(), std::vector<std::string>{"preview.png"});
    const DecodedPng png = decodePng(path);
    ASSERT_FALSE(png.rgb.empty()) << stbi_failure_reason();
    EXPECT_EQ(png.width, 6);
    EXPECT_EQ(png.height, 4);
    EXPECT_EQ(png.channels, 3);
    // Mid grey 0.18: Reinhard gives 0.18 / 1.18 = 0.15254; the sRGB OETF gives
    // 1.055 * 0.15254^(1/2.4) - 0.055 = 0.42695; times 255 is 108.9 -> 109.
    for (unsigned char v : png.rgb) EXPECT_NEAR(int(v), 109, 1);

    // One stop up: 0.36 / 1.36 = 0.26471 -> sRGB 0.55139 -> 140.6 -> 141.
    huygens::writePngPreview(path, uniformImage(2, 2, {0.18f, 0.18f, 0.18f}, {"R", "G", "B"}), 0, 1.0f);
    for (unsigned char v : decodePng(path).rgb) EXPECT_NEAR(int(v), 141, 1);
}

TEST_F(OutputDirectory, PngPreviewKeepsHueAndHandlesExtremes) {
    const fs::path path = directory / "hue.png";
    huygens::writePngPreview(path, uniformImage(1, 1, {4.0f, 0.0f, 0.0f}, {"R", "G", "B"}));
    DecodedPng png = decodePng(path);
    ASSERT_EQ(png.rgb.size(), 3u);
    EXPECT_GT(png.rgb[0], 200);
    EXPECT_EQ(png.rgb[1], 0);
    EXPECT_EQ(png.rgb[2], 0);

    huygens::writePngPreview(path, uniformImage(1, 1, {1e30f, 1e30f, 1e30f}, {"R", "G", "B"}));
    EXPECT_EQ(decodePng(path).rgb, (std::vector<unsigned char>{255, 255, 255}));
    huygens::writePngPreview(path, uniformImage(1, 1, {NAN, -1.0f, 0.0f}, {"R", "G", "B"}));
    EXPECT_EQ(decodePng(path).rgb, (std::vector<unsigned char>{0, 0, 0}));
}

TEST_F(OutputDirectory, PngPreviewOfSingleChannelIsGrey) {
    const fs::path path = directory / "depth.png";
    Image image = makeImage(4, 2);
    huygens::writePngPreview(path, image, 3);  // depth.Z
    const DecodedPng png = decodePng(path);
    ASSERT_EQ(png.width, 4);
    ASSERT_EQ(png.height, 2);
    for (std::size_t p = 0; p < 8; ++p) {
        EXPECT_EQ(png.rgb[p * 3 + 0], png.rgb[p * 3 + 1]);
        EXPECT_EQ(png.rgb[p * 3 + 1], png.rgb[p * 3 + 2]);
    }
}

TEST_F(OutputDirectory, PngPreviewErrors) {
    const fs::path missing = directory / "nowhere" / "p.png";
    expectOneLineMentioning(errorMessage<huygens::OutputError>([&] { huygens::writePngPreview(missing, makeImage()); }),
                            "does not exist");
    const fs::path path = directory / "p.png";
    expectOneLineMentioning(errorMessage<huygens::OutputError>([&] { huygens::writePngPreview(path, makeImage(), 9); }),
                            path.string());
    Image bad = makeImage();
    bad.layers[0].pixels.resize(3);
    EXPECT_THROW(huygens::writePngPreview(path, bad), huygens::OutputError);
    EXPECT_TRUE(filesInDirectory().empty());
}
