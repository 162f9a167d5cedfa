// The g-buffer pass end to end through the Renderer, on the built-in Cornell box.
#include <gtest/gtest.h>

#include <cmath>

#include "huygens/error.hpp"
#include "huygens/renderer.hpp"
#include "support/gpu_test.hpp"

namespace huygens {
namespace {

class GBufferPassTest : public testing::GpuTest {
protected:
    Image render(int width, int height, int spp, bool interleave = true) {
        RenderOptions options;
        options.width = width;
        options.height = height;
        options.samplesPerPixel = spp;
        options.aovs = {Aov::Albedo, Aov::Normal, Aov::Depth, Aov::Position, Aov::Motion};
        options.interleaveTiles = interleave;
        options.mode = Mode::Preview;  // the g-buffer is what is tested here
        Renderer renderer(engine(), scene_, options);
        renderer.renderFrame();
        EXPECT_EQ(renderer.statistics().truncatedRays, 0u);
        return renderer.image();
    }
    static glm::vec3 at(const Image& image, const std::string& firstChannel, int x, int y) {
        const ImageLayer* layer = image.find(firstChannel);
        EXPECT_NE(layer, nullptr) << firstChannel;
        const std::size_t c = layer->channelNames.size();
        const float* p = &layer->pixels[(std::size_t(y) * image.width + x) * c];
        return glm::vec3(p[0], c > 1 ? p[1] : 0.0f, c > 2 ? p[2] : 0.0f);
    }
    Scene scene_ = Scene::builtin("cornell-box");
};

TEST_F(GBufferPassTest, WritesEveryPixelOfTheCornellBox) {
    const Image image = render(64, 64, 1);
    ASSERT_EQ(image.layers.size(), 6u);
    int covered = 0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            const float alpha = image.layers[0].pixels[(y * 64 + x) * 4 + 3];
            ASSERT_TRUE(alpha == 0.0f || alpha == 1.0f);
            if (alpha == 0.0f) continue;
            ++covered;
            const glm::vec3 n = at(image, "normal.X", x, y);
            EXPECT_NEAR(glm::length(n), 1.0f, 1e-4f) << x << "," << y;
            EXPECT_GT(at(image, "depth.Z", x, y).x, 0.0f);
            const glm::vec3 motion = at(image, "motion.X", x, y);
            EXPECT_NEAR(glm::length(motion), 0.0f, 1e-2f) << "static camera has no motion";
        }
    EXPECT_GT(covered, 64 * 64 * 9 / 10) << "the box fills most of the frame";
}

TEST_F(GBufferPassTest, SeesTheWallColoursAndFacingNormals) {
    const Image image = render(64, 64, 1);
    const glm::vec3 left = at(image, "albedo.R", 3, 32), right = at(image, "albedo.R", 60, 32);
    EXPECT_GT(left.r, 3 * left.g) << "left wall is red";
    EXPECT_GT(right.g, 2 * right.r) << "right wall is green";
    EXPECT_GT(at(image, "normal.X", 3, 32).x, 0.9f) << "left wall faces +x";
    EXPECT_LT(at(image, "normal.X", 60, 32).x, -0.9f) << "right wall faces -x";
    EXPECT_GT(at(image, "normal.X", 32, 62).y, 0.9f) << "floor faces up";
    const glm::vec3 p = at(image, "position.X", 3, 32);
    EXPECT_NEAR(p.x, -0.5f, 0.02f) << "left wall at x = -0.5";
}

TEST_F(GBufferPassTest, InterleavedTilesGiveTheSameImageAsScanOrder) {
    const Image interleaved = render(67, 45, 2, true);
    const Image scan = render(67, 45, 2, false);
    ASSERT_EQ(interleaved.layers.size(), scan.layers.size());
    for (std::size_t l = 0; l < scan.layers.size(); ++l)
        EXPECT_EQ(interleaved.layers[l].pixels, scan.layers[l].pixels) << "layer " << l;
}

TEST_F(GBufferPassTest, SameSeedSameImageAndAllFinite) {
    const Image a = render(40, 24, 3), b = render(40, 24, 3);
    EXPECT_EQ(a.layers[0].pixels, b.layers[0].pixels);
    for (const ImageLayer& layer : a.layers)
        for (float v : layer.pixels) ASSERT_TRUE(std::isfinite(v));
}

TEST_F(GBufferPassTest, RejectsAbsurdOptions) {
    RenderOptions options;
    options.width = 0;
    EXPECT_THROW({ Renderer r(engine(), scene_, options); }, InputError);
    options.width = 16;
    options.samplesPerPixel = -1;
    EXPECT_THROW({ Renderer r(engine(), scene_, options); }, InputError);
    options.samplesPerPixel = 1;
    options.camera = "no such camera";
    EXPECT_THROW({ Renderer r(engine(), scene_, options); }, InputError);
}

}  // namespace
}  // namespace huygens

namespace huygens {
namespace {

// KHR_texture_transform through the g-buffer's albedo: a quad whose UVs run 0..1 left to
// right shows an 8x1 texture (4 red texels | 4 blue); offset 0.5 swaps the halves (repeat
// wrap), scale (-1, 1) with offset 1 mirrors them, and a quarter turn reads along v (the
// image's one row): the transform reaches the GPU as the glTF extension defines it. The
// pixel at quad coordinate u is found from the position AOV (x = 2u − 1).
class TextureTransformTest : public testing::GpuTest {
protected:
    glm::vec3 albedoAt(const TextureTransform& transform, float u) {
        Scene scene;
        scene.name = "transformed texture";
        Material m;
        m.baseColorTexture.index = 0;
        m.baseColorTexture.transform = transform;
        scene.materials = {m};
        Texture texture{"red | blue", 8, 1, {}};
        for (int t = 0; t < 8; ++t)
            texture.rgba8.insert(texture.rgba8.end(),
                                 {std::uint8_t(t < 4 ? 255 : 0), 0, std::uint8_t(t < 4 ? 0 : 255), 255});
        scene.textures = {texture};
        for (glm::vec2 p : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)})
            scene.vertices.push_back({glm::vec3(p, 0.0f), glm::vec3(0, 0, 1), glm::vec2(0.5f * (p.x + 1.0f), 0.5f)});
        scene.triangles = {{0, 1, 2}, {0, 2, 3}};
        scene.triangleMaterial = {0, 0};
        scene.finalize();
        RenderOptions options;
        options.width = 32;
        options.height = 32;
        options.mode = Mode::Preview;
        options.jitter = RenderOptions::Jitter::Off;
        options.aovs = {Aov::Albedo, Aov::Position};
        Renderer renderer(engine(), scene, options);
        renderer.renderFrame();
        const Image image = renderer.image();
        const ImageLayer* albedo = image.find("albedo.R");
        const ImageLayer* position = image.find("position.X");
        EXPECT_TRUE(albedo && position);
        if (!albedo || !position) return glm::vec3(0.0f);
        const std::size_t row = 16 * 32;
        std::size_t best = row;
        for (std::size_t x = 0; x < 32; ++x)
            if (std::abs(position->pixels[(row + x) * 3] - (2.0f * u - 1.0f)) <
                std::abs(position->pixels[best * 3] - (2.0f * u - 1.0f)))
                best = row + x;
        const float* p = &albedo->pixels[best * 3];
        return {p[0], p[1], p[2]};
    }
};

TEST_F(TextureTransformTest, OffsetScaleAndRotationMoveTheTexture) {
    EXPECT_GT(albedoAt({}, 0.2f).r, 0.9f);
    EXPECT_GT(albedoAt({}, 0.8f).b, 0.9f);
    TextureTransform shift;
    shift.offset = {0.5f, 0.0f};
    EXPECT_GT(albedoAt(shift, 0.2f).b, 0.9f);
    EXPECT_GT(albedoAt(shift, 0.8f).r, 0.9f);
    TextureTransform mirror;
    mirror.offset = {1.0f, 0.0f};
    mirror.scale = {-1.0f, 1.0f};
    EXPECT_GT(albedoAt(mirror, 0.2f).b, 0.9f);
    EXPECT_GT(albedoAt(mirror, 0.8f).r, 0.9f);
    // A quarter turn: u' = −v = −0.5 everywhere (repeat: 0.5, the red | blue edge), so
    // the colour no longer changes along the quad.
    TextureTransform turn;
    turn.rotation = 1.5707963f;
    const glm::vec3 left = albedoAt(turn, 0.2f), right = albedoAt(turn, 0.8f);
    EXPECT_NEAR(left.r, right.r, 0.05f);
    EXPECT_NEAR(left.b, right.b, 0.05f);
}

}  // namespace
}  // namespace huygens
