// Scenes made elsewhere (found in HUYGENS_SHARED_SCENES_DIR when present, and Debian's
// glTF sample models) render every AOV in PLT mode, and a few frames in each resampling
// mode, lit, without validation messages, NaNs or lost work.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "huygens/renderer.hpp"
#include "support/gpu_test.hpp"

namespace huygens {
namespace {

class RealScenesTest : public testing::GpuTest, public ::testing::WithParamInterface<const char*> {};

std::filesystem::path resolve(const std::string& spec) {
    const std::string shared = "shared:";
    if (spec.rfind(shared, 0) == 0)
        return std::filesystem::path(HUYGENS_SHARED_SCENES_DIR) / spec.substr(shared.size());
    return spec;
}

// Mean luminance of the pixels an object covers (depth > 0 in the depth AOV).
double objectLuminance(const Image& image) {
    const ImageLayer* depth = image.find("depth.Z");
    EXPECT_NE(depth, nullptr);
    if (!depth) return 0.0;
    double sum = 0.0;
    int count = 0;
    for (std::size_t p = 0; p < depth->pixels.size(); ++p) {
        if (!(depth->pixels[p] > 0.0f)) continue;
        const float* rgb = &image.layers[0].pixels[4 * p];
        sum += 0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2];
        ++count;
    }
    EXPECT_GT(count, 0) << "no pixel sees the object";
    return count > 0 ? sum / count : 0.0;
}

// Every pipeline here has every feature (RenderOptions::specializeShaders = false): one
// compile serves all the files, where pipelines specialized per file would each compile
// anew from a cold cache (minutes apiece on lavapipe). Specialization itself is checked
// against the every-feature image by RendererTest.
RenderOptions realSceneOptions(Mode mode) {
    RenderOptions options;
    options.width = 64;
    options.height = 64;
    options.mode = mode;
    options.specializeShaders = false;
    return options;
}

// Lit as their authors meant (their own lights, or the default studio, beside punctual
// lights where a file has only those): the objects' mean luminance at least kLitFloor.
// Measured in plt at 64x64, 2 spp: CornellBox_bevy 0.71, IridescenceMetallicSpheres 0.24,
// IridescenceSuzanne 0.31 (its punctual light and the studio), ClearCoatTest 0.18, ToyCar
// 0.12, GlamVelvetSofa 0.052 (dark velvet; 0.014 under its own rim light alone),
// BoxTextured 0.29, 2CylinderEngine 0.45; a black or unlit render reads 0.
constexpr double kLitFloor = 0.03;

TEST_P(RealScenesTest, RendersAllAovsCleanlyAndLit) {
    const std::filesystem::path path = resolve(GetParam());
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not present (../shared or assimp-testmodels missing)";
    const Scene scene = Scene::load(path);
    RenderOptions options = realSceneOptions(Mode::Plt);
    options.samplesPerPixel = 2;
    options.aovs = {Aov::Albedo, Aov::Normal, Aov::Depth, Aov::Position, Aov::Motion};
    Renderer renderer(engine(), scene, options);
    renderer.renderFrame();
    EXPECT_EQ(renderer.statistics().truncatedRays, 0u);
    EXPECT_EQ(renderer.statistics().invalidBeams, 0u);
    const Image image = renderer.image();
    for (const ImageLayer& layer : image.layers)
        for (float v : layer.pixels) ASSERT_TRUE(std::isfinite(v)) << path;
    const double lit = objectLuminance(image);
    RecordProperty("object_luminance", std::to_string(lit));
    EXPECT_GE(lit, kLitFloor) << "the object is dark: " << path;
}

TEST_P(RealScenesTest, RendersInTheResamplingModesCleanlyAndLit) {
    const std::filesystem::path path = resolve(GetParam());
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not present (../shared or assimp-testmodels missing)";
    const Scene scene = Scene::load(path);
    for (Mode mode : {Mode::Temporal, Mode::Spatiotemporal}) {
        RenderOptions options = realSceneOptions(mode);
        options.frames = 3;
        options.orbitDegreesPerFrame = 1.0f;  // reprojection too
        options.aovs = {Aov::Depth};
        Renderer renderer(engine(), scene, options);
        for (int f = 0; f < options.frames; ++f) {
            renderer.renderFrame();
            EXPECT_EQ(renderer.statistics().truncatedRays, 0u);
            EXPECT_EQ(renderer.statistics().invalidBeams, 0u) << modeName(mode) << " frame " << f;
        }
        // The image must outlive the loop: a range over renderer.image().layers[0].pixels
        // would read a destroyed temporary.
        const Image image = renderer.image();
        for (float v : image.layers[0].pixels) ASSERT_TRUE(std::isfinite(v)) << path << " " << modeName(mode);
        const double lit = objectLuminance(image);
        RecordProperty(std::string(modeName(mode)) + "_object_luminance", std::to_string(lit));
        EXPECT_GE(lit, kLitFloor) << "the object is dark in " << modeName(mode) << ": " << path;
    }
}

// The mean of the image after 16 frames of temporal and spatiotemporal reuse is plt's
// (static camera, pixel-centre rays), on a Cornell box made elsewhere whose walls are
// glossy: their samples may only stay at their receiver, which 1/Z once undercounted
// (+9 %, docs/resampling.md "Known problems").
class RealSceneMeanTest : public testing::GpuTest {};

TEST_F(RealSceneMeanTest, ResamplingKeepsTheMeanOnAGlossyCornellBox) {
    const std::filesystem::path path = resolve("shared:CornellBox_bevy/CornellBox.glb");
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not present (../shared missing)";
    const Scene scene = Scene::load(path);
    auto meanOf = [&](Mode mode, int spp, int frames) {
        RenderOptions options;
        options.width = options.height = 64;
        options.mode = mode;
        options.samplesPerPixel = spp;
        options.frames = frames;
        options.seed = 21;
        options.jitter = RenderOptions::Jitter::Off;
        Renderer renderer(engine(), scene, options);
        for (int f = 0; f < frames; ++f) renderer.renderFrame();
        const Image image = renderer.image();
        double sum = 0.0;
        const std::vector<float>& rgba = image.layers[0].pixels;
        for (std::size_t i = 0; i + 3 < rgba.size(); i += 4) sum += double(rgba[i]) + rgba[i + 1] + rgba[i + 2];
        return sum;
    };
    const double plt = meanOf(Mode::Plt, 16, 1);
    ASSERT_GT(plt, 0.0);
    for (Mode mode : {Mode::Temporal, Mode::Spatiotemporal}) {
        const double ratio = meanOf(mode, 1, 16) / plt;
        RecordProperty(std::string(modeName(mode)) + "_mean_ratio", std::to_string(ratio));
        EXPECT_NEAR(ratio, 1.0, 0.03) << modeName(mode);
    }
}

INSTANTIATE_TEST_SUITE_P(
    Files, RealScenesTest,
    ::testing::Values("shared:CornellBox_bevy/CornellBox.glb",
                      "shared:IridescenceMetallicSpheres/glTF/IridescenceMetallicSpheres.gltf",
                      "shared:IridescenceSuzanne/glTF-Binary/IridescenceSuzanne.glb",
                      "shared:ClearCoatTest/glTF/ClearCoatTest.gltf", "shared:ToyCar/glTF/ToyCar.gltf",
                      "shared:GlamVelvetSofa/glTF/GlamVelvetSofa.gltf",
                      "/usr/share/assimp/models/glTF2/BoxTextured-glTF/BoxTextured.gltf",
                      "/usr/share/assimp/models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb"));

}  // namespace
}  // namespace huygens
