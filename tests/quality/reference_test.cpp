// The stored PLT references (scenes/references/, see its README): their own noise is
// small, and plt renders converge to them.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "huygens/image.hpp"
#include "huygens/renderer.hpp"
#include "support/gpu_test.hpp"
#include "support/image_metrics.hpp"

namespace huygens {
namespace {

namespace fs = std::filesystem;

class ReferenceTest : public testing::GpuTest, public ::testing::WithParamInterface<const char*> {
protected:
    RenderOptions options(int spp, std::uint32_t seed, const ImageMetadata& like) {
        RenderOptions options = pltOptions(128, spp, seed);
        const auto depth = like.extra.find("maxDepth");
        if (depth != like.extra.end()) options.maxDepth = std::stoi(depth->second);
        return options;
    }
    Image render(const std::string& scene, int spp, std::uint32_t seed, const ImageMetadata& like) {
        Renderer renderer(engine(), Scene::builtin(scene), options(spp, seed, like));
        renderer.renderFrame();
        EXPECT_EQ(renderer.statistics().invalidBeams, 0u);
        return renderer.image();
    }
    // Mean RMAE against `reference` over independent frames (each draws new numbers).
    double meanError(const std::string& scene, int spp, std::uint32_t seed, const ImageMetadata& like,
                     const ImageLayer& reference) {
        constexpr int kRealizations = 4;
        Renderer renderer(engine(), Scene::builtin(scene), options(spp, seed, like));
        double sum = 0.0;
        for (int i = 0; i < kRealizations; ++i) {
            renderer.renderFrame();
            EXPECT_EQ(renderer.statistics().invalidBeams, 0u);
            sum += testing::rmae(renderer.image().layers[0], reference);
        }
        return sum / kRealizations;
    }
};

TEST_P(ReferenceTest, NoiseIsSmallAndPltConverges) {
    const std::string scene = GetParam();
    const fs::path dir = fs::path(HUYGENS_SCENES_DIR) / "references";
    ImageMetadata meta;
    const Image first = readExr(dir / (scene + "-seed1.exr"), &meta);
    const Image second = readExr(dir / (scene + "-seed2.exr"));
    ASSERT_EQ(first.width, 128);
    ASSERT_GE(meta.samplesPerPixel, 4096);
    EXPECT_NE(meta.seed, 0u);
    const ImageLayer& reference = first.layers[0];

    const Image oneSpp = render(scene, 1, 1001, meta);
    const double noise = testing::rmae(second.layers[0], reference);
    const double oneSppError = testing::rmae(oneSpp.layers[0], reference);
    RecordProperty("reference_noise_rmae", std::to_string(noise));
    RecordProperty("one_spp_rmae", std::to_string(oneSppError));
    EXPECT_LT(noise, 0.1 * oneSppError) << "references differ by " << noise << ", a 1-spp image by " << oneSppError;

    // Unbiased: 4x the samples, about half the error, against the stored reference. Each
    // error is a mean over independent frames: the few pixels on a small light's edge
    // (coverage noise of the jittered rays) dominate one frame's RMAE, so one frame's
    // ratio strays by more than the tolerance (0.38 .. 0.68 over three seeds measured).
    const double e4 = meanError(scene, 4, 1002, meta, reference);
    const double e16 = meanError(scene, 16, 1003, meta, reference);
    RecordProperty("rmae_4_16_spp", std::to_string(e4) + " " + std::to_string(e16));
    EXPECT_NEAR(e16 / e4, 0.5, 0.15) << e4 << " -> " << e16;
}

INSTANTIATE_TEST_SUITE_P(Scenes, ReferenceTest,
                         ::testing::Values("brewster", "cornell-box", "thin-film-sphere",
                                           "thin-film-sphere-large-light", "wave-optics", "grating"));

}  // namespace
}  // namespace huygens
