// Grating connections (shaders/lib/grating_connection.glsl, docs/physics.md "Grating
// connections"): next-event estimation through a grating plane's orders. They must keep
// the image's mean (the same integral as BSDF sampling alone), take the noise of a
// small light's caustic down, and stay out of the resampling modes' frames.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "huygens/renderer.hpp"
#include "support/gpu_test.hpp"
#include "support/image_metrics.hpp"
#include "support/scene_builders.hpp"

namespace huygens {
namespace {

using testing::addQuad;

// A white floor lit only through a grating: a silvered 1.6 µm grating plate 1 m above it
// faces down, and a square light of side `lightSide` halfway between faces up at the plate
// with its black back to the floor. The orders spread along x, across the view of a
// camera looking down.
// The light's power is the same at any size.
Scene floorUnderGrating(float lightSide) {
    Scene scene;
    scene.name = "floor under a grating";
    scene.materials = {testing::diffuseMaterial(glm::vec3(0.8f)), testing::silverGrating(),
                       testing::blackEmitter(0.25f / (lightSide * lightSide))};
    addQuad(scene, {-2, 0, -2}, {2, 0, -2}, {2, 0, 2}, {-2, 0, 2}, {0, 1, 0}, 0);
    addQuad(scene, {-0.6f, 1, -0.6f}, {0.6f, 1, -0.6f}, {0.6f, 1, 0.6f}, {-0.6f, 1, 0.6f}, {0, -1, 0}, 1);
    const float h = 0.5f * lightSide;
    addQuad(scene, {-h, 0.5f, -h}, {h, 0.5f, -h}, {h, 0.5f, h}, {-h, 0.5f, h}, {0, 1, 0}, 2);
    Camera camera;
    // Just under the light, looking down: the floor fills the view.
    camera.worldFromCamera =
        glm::inverse(glm::lookAt(glm::vec3(0.0f, 0.45f, 0.0f), glm::vec3(0.0f), glm::vec3(0, 0, -1)));
    camera.yfov = 1.6f;
    scene.cameras.push_back(camera);
    scene.finalize();
    return scene;
}

class GratingConnectionTest : public testing::GpuTest {
protected:
    Image render(const Scene& scene, bool connections, int spp, std::uint32_t seed) {
        RenderOptions options = pltOptions(24, spp, seed);
        options.maxDepth = 3;
        options.gratingConnections = connections;
        Renderer renderer(engine(), scene, options);
        renderer.renderFrame();
        EXPECT_EQ(renderer.statistics().truncatedRays, 0u);
        EXPECT_EQ(renderer.statistics().invalidBeams, 0u);
        return renderer.image();
    }
    static double meanLuminance(const Image& image) {
        const std::vector<float>& p = image.layers[0].pixels;
        double sum = 0.0;
        for (std::size_t i = 0; i < p.size(); i += 4) sum += 0.2126 * p[i] + 0.7152 * p[i + 1] + 0.0722 * p[i + 2];
        return sum / double(p.size() / 4);
    }
};

// Under a large light BSDF sampling alone converges too, if slowly: both estimate one
// integral. (Four seed pairs, measured: the means differ by 0.15% on average; one pair's
// by up to 1.5%, the noise of BSDF sampling alone at 2048 spp.)
TEST_F(GratingConnectionTest, KeepTheMeanOfBsdfSamplingAlone) {
    const Scene scene = floorUnderGrating(0.4f);
    const double with = meanLuminance(render(scene, true, 256, 1));
    const double without = meanLuminance(render(scene, false, 2048, 2));
    RecordProperty("with_connections", std::to_string(with));
    RecordProperty("without_connections", std::to_string(without));
    ASSERT_GT(without, 0.0) << "no light reached the floor";
    EXPECT_NEAR(with / without, 1.0, 0.03) << with << " with connections, " << without << " without";
}

// Under a 5 cm light a BSDF sample rarely finds it through the grating: two renders with
// different seeds differ by far less with the connections than without.
TEST_F(GratingConnectionTest, TakeASmallLightsCausticNoiseDown) {
    const Scene scene = floorUnderGrating(0.05f);
    const double with = testing::rmae(render(scene, true, 64, 3).layers[0], render(scene, true, 64, 4).layers[0]);
    const double without = testing::rmae(render(scene, false, 64, 3).layers[0], render(scene, false, 64, 4).layers[0]);
    RecordProperty("noise_with_connections", std::to_string(with));
    RecordProperty("noise_without_connections", std::to_string(without));
    EXPECT_LT(with, 0.25 * without) << "seed-to-seed RMAE " << with << " with connections, " << without << " without";
}

// Resampling frames use BSDF sampling alone for the grating caustics (docs/resampling.md
// "Grating connections"): a temporal run of the grating scene, whose walls are x2 of
// paths to the light through the plate, is the same image with and without the option.
TEST_F(GratingConnectionTest, ResamplingFramesLeaveThemOut) {
    const Scene scene = Scene::builtin("grating");
    auto temporal = [&](bool connections) {
        RenderOptions options = pltOptions(32, 1, 5);
        options.mode = Mode::Temporal;
        options.frames = 2;
        options.gratingConnections = connections;
        Renderer renderer(engine(), scene, options);
        for (int f = 0; f < options.frames; ++f) renderer.renderFrame();
        return renderer.image();
    };
    const Image with = temporal(true), without = temporal(false);
    ASSERT_GT(meanLuminance(without), 0.0);
    EXPECT_EQ(with.layers[0].pixels, without.layers[0].pixels);
}

}  // namespace
}  // namespace huygens
