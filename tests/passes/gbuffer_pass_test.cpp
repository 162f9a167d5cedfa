// The g-buffer pass end to end through the Renderer, on the built-in Cornell box.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/type_ptr.hpp>

#include "huygens/error.hpp"
#include "huygens/renderer.hpp"
#include "support/gpu_test.hpp"
#include "support/scene_builders.hpp"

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
        const RenderOptions options = gbufferOptions(32, {Aov::Albedo, Aov::Position});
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

namespace huygens {
namespace {

// An orthographic camera: parallel rays from the camera's plane. A quad [-1, 1]² seen from
// z = 4 with ymag 2 on a 64² image covers the pixels whose centres lie within ±1 (the
// central 32 x 32), every one at depth 4, at the position the pixel centre maps to; and in
// plt under a uniform sky of radiance 1 the Lambertian quad reflects its albedo.
class OrthographicCameraTest : public testing::GpuTest {
protected:
    static Scene quadScene() {
        Scene scene;
        scene.name = "orthographic quad";
        scene.materials = {testing::diffuseMaterial(glm::vec3(0.5f))};
        testing::addQuad(scene, {-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}, {0, 0, 1}, 0);
        testing::underUniformSkyFromAbove(scene, 2.0f, 4.0f);
        return scene;
    }
};

TEST_F(OrthographicCameraTest, ParallelRaysSeeTheQuadAtItsTrueSize) {
    const RenderOptions options = gbufferOptions(64, {Aov::Depth, Aov::Position});
    Renderer renderer(engine(), quadScene(), options);
    renderer.renderFrame();
    const Image image = renderer.image();
    const ImageLayer* depth = image.find("depth.Z");
    const ImageLayer* position = image.find("position.X");
    ASSERT_TRUE(depth && position);
    int covered = 0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            const std::size_t i = std::size_t(y) * 64 + x;
            const float wx = ((x + 0.5f) / 32.0f - 1.0f) * 2.0f, wy = (1.0f - (y + 0.5f) / 32.0f) * 2.0f;
            const bool inside = std::abs(wx) < 1.0f && std::abs(wy) < 1.0f;
            EXPECT_EQ(depth->pixels[i] > 0.0f, inside) << x << "," << y;
            if (!inside) continue;
            ++covered;
            EXPECT_NEAR(depth->pixels[i], 4.0f, 1e-4f);
            EXPECT_NEAR(position->pixels[3 * i], wx, 1e-4f);
            EXPECT_NEAR(position->pixels[3 * i + 1], wy, 1e-4f);
        }
    EXPECT_EQ(covered, 32 * 32);
}

TEST_F(OrthographicCameraTest, PltUnderAUniformSkyReflectsTheAlbedo) {
    Renderer renderer(engine(), quadScene(), pltOptions(16, 8));
    renderer.renderFrame();
    EXPECT_EQ(renderer.statistics().invalidBeams, 0u);
    const Image image = renderer.image();
    glm::dvec3 sum(0.0);  // over the quad's 8 x 8 pixels
    for (int y = 4; y < 12; ++y)
        for (int x = 4; x < 12; ++x) sum += glm::dvec3(glm::make_vec3(&image.layers[0].pixels[(std::size_t(y) * 16 + x) * 4]));
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(sum[c] / 64.0, 0.5, 0.02) << "channel " << c;
    EXPECT_NEAR(image.layers[0].pixels[0], 1.0f, 0.01f);  // the sky past the quad
}

TEST_F(OrthographicCameraTest, UnusableCamerasAreOneLineErrors) {
    Scene scene = quadScene();
    RenderOptions options;
    options.width = 8;
    options.height = 8;
    options.mode = Mode::Preview;
    scene.cameras[0].ymag = 0.0f;
    EXPECT_THROW(
        {
            try {
                Renderer(engine(), scene, options);
            } catch (const InputError& e) {
                EXPECT_STREQ(e.what(), "camera 'orthographic': ymag must be positive and finite (not 0)");
                throw;
            }
        },
        InputError);
    scene.cameras[0].projection = Projection::Perspective;
    scene.cameras[0].yfov = 3.2f;
    EXPECT_THROW(Renderer(engine(), scene, options), InputError);
}

}  // namespace
}  // namespace huygens
