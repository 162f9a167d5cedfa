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
    Image render(const std::string& scene, int spp, std::uint32_t seed, const ImageMetadata& like) {
        RenderOptions options = pltOptions(128, spp, seed);
        const auto depth = like.extra.find("maxDepth");
        if (depth != like.extra.end()) options.maxDepth = std::stoi(depth->second);
        Renderer renderer(engine(), Scene::builtin(scene), options);
        renderer.renderFrame();
        EXPECT_EQ(renderer.statistics().invalidBeams, 0u);
        return renderer.image();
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

    // Unbiased: 4x the samples, about half the error, against the stored reference.
    const double e4 = testing::rmae(render(scene, 4, 1002, meta).layers[0], reference);
    const double e16 = testing::rmae(render(scene, 16, 1003, meta).layers[0], reference);
    EXPECT_NEAR(e16 / e4, 0.5, 0.15) << e4 << " -> " << e16;
}

INSTANTIATE_TEST_SUITE_P(Scenes, ReferenceTest, ::testing::Values("brewster", "cornell-box", "thin-film-sphere"));

}  // namespace
}  // namespace huygens
