// Emissive textures (lib/emission.glsl): glTF's emission is factor × strength × texel,
// seen directly, through light sampling (plt's NEE) and through resampled light samples,
// whose stored light point must find its own texel again.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "huygens/renderer.hpp"
#include "spectrum/spectrum.hpp"
#include "support/gpu_test.hpp"

namespace huygens {
namespace {

// A 4×1 texture of two texel pairs: (a, a, b, b). glTF's bilinear, repeating lookup gives
// exactly a for u in [1/8, 3/8] and exactly b for u in [5/8, 7/8].
Texture pairTexture(glm::u8vec3 a, glm::u8vec3 b) {
    Texture t;
    t.name = "emission pairs";
    t.width = 4;
    t.height = 1;
    for (glm::u8vec3 c : {a, a, b, b}) t.rgba8.insert(t.rgba8.end(), {c.r, c.g, c.b, 255});
    return t;
}

double srgbToLinear(double byte) {
    const double c = byte / 255.0;
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

// The texture's linear value at u (one channel), glTF's sampler written out: texel
// centres at (i + 1/2)/4, linear between neighbours, repeating.
double pairTextureAt(const Texture& t, int channel, double u) {
    const double p = u * t.width - 0.5;
    const double base = std::floor(p), f = p - base;
    auto texel = [&](double i) {
        const int x = ((int(i) % t.width) + t.width) % t.width;
        return srgbToLinear(t.rgba8[std::size_t(x) * 4 + channel]);
    };
    return (1.0 - f) * texel(base) + f * texel(base + 1.0);
}

// A quad z = height, x, y in the given ranges, facing `normal` (±z), u = (x + 1)/2 so the
// texture's pairs run along x, v = y.
void addQuadZ(Scene& scene, float height, glm::vec2 y, glm::vec3 normal, std::uint32_t material) {
    const auto first = static_cast<std::uint32_t>(scene.vertices.size());
    const glm::vec2 corners[] = {{-1.0f, y.x}, {1.0f, y.x}, {1.0f, y.y}, {-1.0f, y.y}};
    for (glm::vec2 c : corners) scene.vertices.push_back({{c.x, c.y, height}, normal, {(c.x + 1.0f) / 2.0f, c.y}});
    if (normal.z > 0.0f)
        scene.triangles.insert(scene.triangles.end(), {{first, first + 1, first + 2}, {first, first + 2, first + 3}});
    else
        scene.triangles.insert(scene.triangles.end(), {{first, first + 2, first + 1}, {first, first + 3, first + 2}});
    scene.triangleMaterial.insert(scene.triangleMaterial.end(), {material, material});
}

Material texturedEmitter(float strength) {
    Material m;
    m.baseColorFactor = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    m.metallicFactor = 0.0f;
    m.specularFactor = 0.0f;
    m.emissiveFactor = glm::vec3(1.0f);
    m.emissiveStrength = strength;
    m.emissiveTexture.index = 0;
    return m;
}

// Looks down −z from (0, 0, 3) at the square x, y in [−1, 1] of the plane z = 0, which
// fills the image.
Camera squareCamera() {
    Camera camera;
    camera.name = "square";
    camera.worldFromCamera = glm::inverse(glm::lookAt(glm::vec3(0, 0, 3), glm::vec3(0.0f), glm::vec3(0, 1, 0)));
    camera.yfov = 2.0f * std::atan(1.0f / 3.0f);
    return camera;
}

// Mean RGB of the image's columns [x0, x1), all rows.
glm::dvec3 columnsMean(const Image& image, int x0, int x1) {
    glm::dvec3 sum(0.0);
    for (int y = 0; y < image.height; ++y)
        for (int x = x0; x < x1; ++x) {
            const float* p = &image.layers[0].pixels[(std::size_t(y) * image.width + x) * 4];
            sum += glm::dvec3(p[0], p[1], p[2]);
        }
    return sum / double((x1 - x0) * image.height);
}

class EmissionTest : public testing::GpuTest {};

// Seen directly, each texel pair reads factor × strength × the texel's linear colour:
// the texture is decoded as sRGB and factor × texel uplifted to a spectrum per texel. The
// same colour as an untextured emissive factor (uplifted on the host) reads the same.
class TexturedEmitterTest : public EmissionTest {
protected:
    static constexpr float kStrength = 2.0f;

    // Columns 1–2 see u in [1/8, 3/8] (the first pair), columns 5–6 u in [5/8, 7/8].
    std::pair<glm::dvec3, glm::dvec3> renderPairs(const Material& material, const std::vector<Texture>& textures) {
        Scene scene;
        scene.name = "emitter";
        scene.materials = {material};
        scene.textures = textures;
        addQuadZ(scene, 0.0f, {-1.0f, 1.0f}, {0, 0, 1}, 0);
        scene.cameras = {squareCamera()};
        scene.finalize();
        Renderer renderer(engine(), scene, pltOptions(8, 4));
        renderer.renderFrame();
        const Image image = renderer.image();
        return {columnsMean(image, 1, 3), columnsMean(image, 5, 7)};
    }
};

TEST_F(TexturedEmitterTest, ShowsItsTexelColours) {
    const glm::u8vec3 colours[] = {{230, 120, 60}, {60, 140, 220}};
    const auto [first, second] = renderPairs(texturedEmitter(kStrength), {pairTexture(colours[0], colours[1])});
    const glm::dvec3 rendered[] = {first, second};
    for (int pair = 0; pair < 2; ++pair) {
        glm::dvec3 expected;
        for (int c = 0; c < 3; ++c) expected[c] = kStrength * srgbToLinear(colours[pair][c]);
        // The uplift's round trip: within 1% of the colour's largest channel.
        const double tolerance = 0.01 * std::max({expected.r, expected.g, expected.b});
        Material plain = texturedEmitter(1.0f);
        plain.emissiveTexture = {};
        plain.emissiveFactor = glm::vec3(expected);
        const glm::dvec3 untextured = renderPairs(plain, {}).first;
        for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(rendered[pair][c], expected[c], tolerance) << "pair " << pair << " channel " << c;
            EXPECT_NEAR(rendered[pair][c], untextured[c], tolerance) << "pair " << pair << " channel " << c;
        }
    }
}

// A grey Lambertian square z = 0 lit by an emitter strip above it (z = 0.6, y in
// [1, 1.6], facing down, outside the view) whose texture is white for x < 0 and black for
// x > 0 (ramps between): the square's radiance is ρ/π ∫ L_e(u) cos θ cos θ' / r² dA,
// brighter on the left. Integrated here over the strip, texture written out.
class TexturedLightTest : public EmissionTest {
protected:
    static constexpr float kHeight = 0.6f, kStrength = 4.0f, kAlbedo = 0.5f;
    static constexpr glm::vec2 kStripY{1.0f, 1.6f};
    static constexpr int kSize = 16;

    Scene scene() const {
        Scene s;
        s.name = "textured light";
        Material wall;
        wall.baseColorFactor = glm::vec4(glm::vec3(kAlbedo), 1.0f);
        wall.metallicFactor = 0.0f;
        wall.specularFactor = 0.0f;
        s.materials = {wall, texturedEmitter(kStrength)};
        s.textures = {pairTexture({255, 255, 255}, {0, 0, 0})};
        addQuadZ(s, 0.0f, {-1.0f, 1.0f}, {0, 0, 1}, 0);
        addQuadZ(s, kHeight, kStripY, {0, 0, -1}, 1);
        s.cameras = {squareCamera()};
        s.finalize();
        return s;
    }

    // The square's radiance at (x, y, 0), by the midpoint rule over the strip.
    static double expectedRadiance(const Texture& texture, double x, double y) {
        const int nu = 400, nv = 120;
        const double du = 2.0 / nu, dv = (kStripY.y - kStripY.x) / nv;
        double irradiance = 0.0;
        for (int i = 0; i < nu; ++i)
            for (int j = 0; j < nv; ++j) {
                const double qx = -1.0 + (i + 0.5) * du, qy = kStripY.x + (j + 0.5) * dv;
                const glm::dvec3 d(qx - x, qy - y, kHeight);
                const double r2 = glm::dot(d, d), cosine = kHeight / std::sqrt(r2);
                irradiance += kStrength * pairTextureAt(texture, 0, (qx + 1.0) / 2.0) * cosine * cosine / r2 * du * dv;
            }
        return kAlbedo / glm::pi<double>() * irradiance;
    }

    // Mean expected radiance over pixel columns [x0, x1) (2×2 points per pixel).
    static double expectedColumns(const Texture& texture, int x0, int x1) {
        double sum = 0.0;
        int count = 0;
        for (int py = 0; py < kSize; ++py)
            for (int px = x0; px < x1; ++px)
                for (double sy : {0.25, 0.75})
                    for (double sx : {0.25, 0.75}) {
                        const double x = (px + sx) / kSize * 2.0 - 1.0, y = 1.0 - (py + sy) / kSize * 2.0;
                        sum += expectedRadiance(texture, x, y), ++count;
                    }
        return sum / count;
    }

    // Four strips of four columns, each against the integral (grey: every channel).
    void expectStripsMatch(const Image& image, const Texture& texture, const char* what) {
        for (int strip = 0; strip < 4; ++strip) {
            const glm::dvec3 rendered = columnsMean(image, strip * 4, strip * 4 + 4);
            const double expected = expectedColumns(texture, strip * 4, strip * 4 + 4);
            for (int c = 0; c < 3; ++c)
                EXPECT_NEAR(rendered[c], expected, 0.05 * expected) << what << ": strip " << strip << " channel " << c;
        }
    }
};

TEST_F(TexturedLightTest, PltLightsTheWallByTheTexels) {
    const Scene s = scene();
    RenderOptions options = pltOptions(kSize, 128);
    Renderer renderer(engine(), s, options);
    renderer.renderFrame();
    EXPECT_EQ(renderer.statistics().invalidBeams, 0u);
    expectStripsMatch(renderer.image(), s.textures[0], "plt");
}

// The direct layer's reservoirs store the light point; the final pass and the targets
// look its texel up again from the stored emissive triangle.
TEST_F(TexturedLightTest, ResampledLightSamplesKeepTheirTexels) {
    const Scene s = scene();
    RenderOptions options;
    options.width = options.height = kSize;
    options.mode = Mode::Spatiotemporal;
    options.frames = 256;
    options.accumulate = true;
    // Little reuse, so the accumulated frames are nearly independent: the check is of
    // what a reused sample contributes, not of how far it travels. 256 frames: at 64 one
    // band strays by up to 5% (measured).
    options.resampling.historyCap = 1.0f;
    options.resampling.radius = 3.0f / kSize;  // 3 px
    Renderer renderer(engine(), s, options);
    for (int f = 0; f < options.frames; ++f) renderer.renderFrame();
    EXPECT_EQ(renderer.statistics().invalidBeams, 0u);
    expectStripsMatch(renderer.image(), s.textures[0], "spatiotemporal");
}

// Seen directly, an untextured emitter reads its spectrum's RGB (spectrum::emissionRgb)
// at every pixel and sample: the detector's mean, with no colour noise to average away.
// A polarizer of strength s passes 1 − s/2 of it (unpolarized light).
TEST_F(EmissionTest, UntexturedEmitterSeenDirectlyIsItsSpectrumsRgbAtEverySample) {
    Material emitter = texturedEmitter(1.0f);
    emitter.emissiveTexture = {};
    emitter.emissiveFactor = glm::vec3(3.0f, 1.5f, 0.5f);
    Scene scene;
    scene.name = "emitter";
    scene.materials = {emitter};
    addQuadZ(scene, 0.0f, {-1.0f, 1.0f}, {0, 0, 1}, 0);
    scene.cameras = {squareCamera()};
    scene.finalize();
    const glm::dvec3 expected(
        spectrum::emissionRgb(spectrum::fitEmission(glm::dvec3(emitter.emissiveFactor)).coefficientsScale));
    for (float strength : {0.0f, 1.0f}) {
        RenderOptions options = pltOptions(8, 1);
        if (strength > 0.0f) options.polarizer = Polarizer{30.0f, strength};
        Renderer renderer(engine(), scene, options);
        renderer.renderFrame();
        const Image image = renderer.image();
        const double gain = 1.0 - 0.5 * strength;
        for (int i = 0; i < image.width * image.height; ++i)
            for (int c = 0; c < 3; ++c)
                ASSERT_NEAR(image.layers[0].pixels[std::size_t(i) * 4 + c], gain * expected[c], 1e-5 * expected.r)
                    << "pixel " << i << ", channel " << c << ", polarizer strength " << strength;
    }
}

}  // namespace
}  // namespace huygens
