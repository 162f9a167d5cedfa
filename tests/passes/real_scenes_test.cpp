// Scenes made elsewhere (found in HUYGENS_SHARED_SCENES_DIR when present, and Debian's
// glTF sample models) render every AOV in PLT mode, and a few frames in each resampling
// mode, without validation messages, NaNs or lost work.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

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

TEST_P(RealScenesTest, RendersAllAovsCleanly) {
    const std::filesystem::path path = resolve(GetParam());
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not present (../shared or assimp-testmodels missing)";
    const Scene scene = Scene::load(path);
    RenderOptions options;
    options.width = 48;
    options.height = 32;
    options.samplesPerPixel = 2;
    options.aovs = {Aov::Albedo, Aov::Normal, Aov::Depth, Aov::Position, Aov::Motion};
    Renderer renderer(engine(), scene, options);
    renderer.renderFrame();
    EXPECT_EQ(renderer.statistics().truncatedRays, 0u);
    EXPECT_EQ(renderer.statistics().invalidBeams, 0u);
    const Image image = renderer.image();
    double coverage = 0.0;
    for (const ImageLayer& layer : image.layers)
        for (float v : layer.pixels) ASSERT_TRUE(std::isfinite(v)) << path;
    for (std::size_t i = 3; i < image.layers[0].pixels.size(); i += 4) coverage += image.layers[0].pixels[i];
    EXPECT_GT(coverage, 0.0) << "the framed scene is empty: " << path;
    double rgb = 0.0;
    for (std::size_t i = 0; i < image.layers[0].pixels.size(); ++i)
        if (i % 4 != 3) rgb += image.layers[0].pixels[i];
    EXPECT_GT(rgb, 0.0) << "black image (scenes without lights get the default key light): " << path;
}

TEST_P(RealScenesTest, RendersInTheResamplingModesCleanly) {
    const std::filesystem::path path = resolve(GetParam());
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not present (../shared or assimp-testmodels missing)";
    const Scene scene = Scene::load(path);
    for (Mode mode : {Mode::Temporal, Mode::Spatiotemporal}) {
        RenderOptions options;
        options.width = 48;
        options.height = 32;
        options.mode = mode;
        options.frames = 3;
        options.orbitDegreesPerFrame = 1.0f;  // reprojection too
        Renderer renderer(engine(), scene, options);
        double sum = 0.0;
        for (int f = 0; f < options.frames; ++f) {
            renderer.renderFrame();
            EXPECT_EQ(renderer.statistics().truncatedRays, 0u);
            EXPECT_EQ(renderer.statistics().invalidBeams, 0u) << modeName(mode) << " frame " << f;
        }
        // The image must outlive the loop: a range over renderer.image().layers[0].pixels
        // would read a destroyed temporary.
        const Image image = renderer.image();
        const std::vector<float>& rgba = image.layers[0].pixels;
        for (std::size_t i = 0; i < rgba.size(); ++i) {
            ASSERT_TRUE(std::isfinite(rgba[i])) << path << " " << modeName(mode);
            if (i % 4 != 3) sum += rgba[i];
        }
        EXPECT_GT(sum, 0.0) << "black image in " << modeName(mode) << ": " << path;
    }
}

INSTANTIATE_TEST_SUITE_P(
    Files, RealScenesTest,
    ::testing::Values("shared:CornellBox_bevy/CornellBox.glb",
                      "shared:IridescenceMetallicSpheres/glTF/IridescenceMetallicSpheres.gltf",
                      "/usr/share/assimp/models/glTF2/BoxTextured-glTF/BoxTextured.gltf",
                      "/usr/share/assimp/models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb"));

}  // namespace
}  // namespace huygens
