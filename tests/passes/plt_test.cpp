// The PLT passes end to end (issue #3): energy, colour and polarization checks through
// the whole renderer.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <optional>
#include <vector>

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "huygens/renderer.hpp"
#include "shared/materials_constants.h"
#include "shared/spectral_constants.h"
#include "spectrum/spectrum.hpp"
#include "support/ggx_reference.hpp"
#include "support/gpu_test.hpp"
#include "support/image_metrics.hpp"
#include "support/scene_builders.hpp"

namespace huygens {
namespace {

using testing::addQuad;
using testing::addSphere;
using testing::blackEmitter;
using testing::diffuseMaterial;
using testing::silverGrating;

// A white (albedo 1) Lambertian sphere inside a cube whose black walls emit a uniform
// white radiance 1 (D65, luminance 1): every pixel, wall or sphere, must read (1, 1, 1).
Scene whiteFurnace(const Material& sphere = diffuseMaterial(glm::vec3(1.0f))) {
    Scene scene;
    scene.name = "white furnace";
    scene.materials = {sphere, blackEmitter()};
    const float h = 2.0f;
    const glm::vec3 corners[8] = {{-h, -h, -h}, {h, -h, -h}, {h, h, -h}, {-h, h, -h},
                                  {-h, -h, h},  {h, -h, h},  {h, h, h},  {-h, h, h}};
    addQuad(scene, corners[0], corners[1], corners[2], corners[3], {0, 0, 1}, 1);   // back, facing in
    addQuad(scene, corners[4], corners[5], corners[6], corners[7], {0, 0, -1}, 1);  // front
    addQuad(scene, corners[0], corners[4], corners[7], corners[3], {1, 0, 0}, 1);   // left
    addQuad(scene, corners[1], corners[5], corners[6], corners[2], {-1, 0, 0}, 1);  // right
    addQuad(scene, corners[0], corners[1], corners[5], corners[4], {0, 1, 0}, 1);   // floor
    addQuad(scene, corners[3], corners[2], corners[6], corners[7], {0, -1, 0}, 1);  // ceiling
    addSphere(scene, glm::vec3(0.0f), 0.7f, 0);                                     // radius 0.7, smooth normals
    Camera camera;
    camera.name = "inside";
    camera.worldFromCamera =
        glm::inverse(glm::lookAt(glm::vec3(0.0f, 0.0f, 1.8f), glm::vec3(0.0f), glm::vec3(0, 1, 0)));
    camera.yfov = 1.0f;
    scene.cameras.push_back(camera);
    scene.finalize();
    return scene;
}

class PltTest : public testing::GpuTest {
protected:
    Image render(const Scene& scene, int size, int spp, int maxDepth = 5) {
        RenderOptions options = pltOptions(size, spp);
        options.maxDepth = maxDepth;
        options.tileSize = 32;  // several tiles even for small images
        options.defaultLight = false;  // closed forms of the scene's own lights, punctual ones alone too
        Renderer renderer(engine(), scene, options);
        renderer.renderFrame();
        EXPECT_EQ(renderer.statistics().truncatedRays, 0u);
        EXPECT_EQ(renderer.statistics().invalidBeams, 0u);
        return renderer.image();
    }
};

TEST_F(PltTest, WhiteFurnaceReturnsOne) {
    const Image image = render(whiteFurnace(), 32, 16);
    glm::dvec3 sum(0.0), sphereSum(0.0);
    int sphere = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const float* p = &image.layers[0].pixels[(std::size_t(y) * image.width + x) * 4];
            sum += glm::dvec3(p[0], p[1], p[2]);
            const float dx = x + 0.5f - image.width / 2.0f, dy = y + 0.5f - image.height / 2.0f;
            if (dx * dx + dy * dy < 64.0f) sphereSum += glm::dvec3(p[0], p[1], p[2]), ++sphere;
        }
    const glm::dvec3 mean = sum / double(image.width * image.height);
    const glm::dvec3 sphereMean = sphereSum / double(sphere);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(mean[c], 1.0, 0.01) << "channel " << c;
        EXPECT_NEAR(sphereMean[c], 1.0, 0.01) << "sphere, channel " << c;
    }
}

// The furnace's sphere with a base colour texture: it sees only walls of radiance 1, so
// it reads its own reflectance, the texel's linear colour. The texel is uplifted on its
// own (lib/uplift.glsl); scaling the factor's spectrum by the texel's luminance instead
// would read grey.
TEST_F(PltTest, TexturedSphereInTheFurnaceReadsItsTexelColour) {
    auto srgbToLinear = [](int byte) {
        const double c = byte / 255.0;
        return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
    };
    for (const glm::ivec3 bytes : {glm::ivec3(224, 96, 48), glm::ivec3(40, 120, 220)}) {
        Scene scene = whiteFurnace();
        Texture texel;
        texel.name = "base colour";
        texel.width = texel.height = 1;
        texel.rgba8 = {std::uint8_t(bytes.r), std::uint8_t(bytes.g), std::uint8_t(bytes.b), 255};
        scene.textures.push_back(texel);
        scene.materials[0].baseColorTexture.index = 0;
        scene.finalize();
        const Image image = render(scene, 32, 16);
        glm::dvec3 sphere(0.0);
        int count = 0;
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x) {
                const float dx = x + 0.5f - image.width / 2.0f, dy = y + 0.5f - image.height / 2.0f;
                if (dx * dx + dy * dy >= 64.0f) continue;
                const float* p = &image.layers[0].pixels[(std::size_t(y) * image.width + x) * 4];
                sphere += glm::dvec3(p[0], p[1], p[2]), ++count;
            }
        const glm::dvec3 expected(srgbToLinear(bytes.r), srgbToLinear(bytes.g), srgbToLinear(bytes.b));
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(sphere[c] / count, expected[c], 0.02 * std::max({expected.r, expected.g, expected.b}))
                << "texel (" << bytes.r << ", " << bytes.g << ", " << bytes.b << "), channel " << c;
    }
}

// A white Lambertian wall at z = 0 facing +z (the framing camera looks from +z), its
// UVs glTF-style: u along +x, v down the image (along −y), so the tangent frame of the
// normal map is (+x, +y, +z). A directional light of irradiance π from `toLight`, and a
// one-texel normal map of the given bytes.
Scene normalMappedWall(glm::ivec3 texel, glm::vec3 toLight) {
    Scene scene;
    scene.name = "normal-mapped wall";
    Material white;
    white.baseColorFactor = glm::vec4(0.8f, 0.8f, 0.8f, 1.0f);
    white.metallicFactor = 0.0f;
    white.specularFactor = 0.0f;  // Lambertian
    white.normalTexture.index = 0;
    scene.materials.push_back(white);
    Texture map;
    map.name = "normal map";
    map.width = map.height = 1;
    map.rgba8 = {std::uint8_t(texel.x), std::uint8_t(texel.y), std::uint8_t(texel.z), 255};
    scene.textures.push_back(map);
    const glm::vec2 uvs[] = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
    const glm::vec3 corners[] = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    for (int i = 0; i < 4; ++i) scene.vertices.push_back({corners[i], glm::vec3(0, 0, 1), uvs[i]});
    scene.triangles = {{0, 1, 2}, {0, 2, 3}};
    scene.triangleMaterial = {0, 0};
    PunctualLight sun;
    sun.type = LightType::Directional;
    sun.intensity = glm::pi<float>();
    sun.direction = -glm::normalize(toLight);
    scene.lights.push_back(sun);
    scene.finalize();
    return scene;
}

// glTF normal maps (lib/surface.glsl normalMapped): the wall's radiance is ρ E/π n·l with
// the texel's normal n, so a normal tilted toward the light reads brighter than one tilted
// away, by the cosines, along x (∂P/∂u) and along y (up in the image: −∂P/∂v).
TEST_F(PltTest, NormalMappedWallShadesWithTheTexelNormal) {
    const float tilt = glm::radians(40.0f);
    struct Case {
        glm::ivec3 texel;
        glm::vec3 toLight;
    };
    // Texels tilted 30° toward ±x and ±y: 255 (1 + sin 30°) / 2 = 191, (1 − sin 30°) → 64,
    // cos 30° → 238.
    const Case cases[] = {{{191, 128, 238}, {std::sin(tilt), 0.0f, std::cos(tilt)}},
                          {{64, 128, 238}, {std::sin(tilt), 0.0f, std::cos(tilt)}},
                          {{128, 191, 238}, {0.0f, std::sin(tilt), std::cos(tilt)}},
                          {{128, 64, 238}, {0.0f, std::sin(tilt), std::cos(tilt)}}};
    for (const Case& c : cases) {
        const Image image = render(normalMappedWall(c.texel, c.toLight), 24, 16);
        // The shader's decoding: byte / 255 · 2 − 1, normalized (scale 1).
        const glm::dvec3 n = glm::normalize(glm::dvec3(c.texel) / 255.0 * 2.0 - 1.0);
        const double expected = 0.8 * glm::dot(n, glm::normalize(glm::dvec3(c.toLight)));
        double sum = 0.0;
        int count = 0;
        for (int y = 8; y < 16; ++y)
            for (int x = 8; x < 16; ++x) {
                const float* p = &image.layers[0].pixels[(std::size_t(y) * image.width + x) * 4];
                sum += (p[0] + p[1] + p[2]) / 3.0, ++count;
            }
        EXPECT_NEAR(sum / count, expected, 0.02 * expected)
            << "texel (" << c.texel.x << ", " << c.texel.y << ", " << c.texel.z << ")";
    }
}

}  // namespace
}  // namespace huygens

namespace huygens {
namespace {

// Mean RGB luminance of the centre square (2*half pixels wide) of the beauty layer.
double centreLuminance(const Image& image, int half) {
    double sum = 0.0;
    int count = 0;
    for (int y = image.height / 2 - half; y < image.height / 2 + half; ++y)
        for (int x = image.width / 2 - half; x < image.width / 2 + half; ++x) {
            const float* p = &image.layers[0].pixels[(std::size_t(y) * image.width + x) * 4];
            sum += 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
            ++count;
        }
    return sum / count;
}

class PltPolarizerTest : public PltTest {
protected:
    Image renderBrewster(std::optional<Polarizer> polarizer) {
        RenderOptions options = pltOptions(64, 8);
        options.polarizer = polarizer;
        Renderer renderer(engine(), Scene::builtin("brewster"), options);
        renderer.renderFrame();
        EXPECT_EQ(renderer.statistics().invalidBeams, 0u);
        return renderer.image();
    }
};

// Black glass (n = 1.5) reflects the light at Brewster's angle: the reflection is
// s-polarized (along the image's x axis), so a polarizer along y removes it.
TEST_F(PltPolarizerTest, BrewsterReflectionVanishesThroughTheCrossedPolarizer) {
    const double unpolarized = centreLuminance(renderBrewster(std::nullopt), 3);
    const double along = centreLuminance(renderBrewster(Polarizer{0.0f, 1.0f}), 3);
    const double crossed = centreLuminance(renderBrewster(Polarizer{90.0f, 1.0f}), 3);
    ASSERT_GT(unpolarized, 0.05) << "the light's reflection is not in the centre";
    EXPECT_NEAR(along / unpolarized, 1.0, 0.05) << "s-polarized light passes a polarizer along s";
    EXPECT_LT(crossed, 0.02 * along) << "crossed " << crossed << " vs uncrossed " << along;
    // A half-strength polarizer passes the mean of the two.
    const double half = centreLuminance(renderBrewster(Polarizer{90.0f, 0.5f}), 3);
    EXPECT_NEAR(half / along, 0.5 * (1.0 + crossed / along), 0.05);
}

}  // namespace
}  // namespace huygens

namespace huygens {
namespace {

// Independent unpolarized Airy reflectance of a film (n1, d) on a substrate n2 from air,
// double precision: r = (r01 + r12 e^{2iβ}) / (1 + r01 r12 e^{2iβ}), β = 2π n1 d cosθ1 / λ.
double airyReflectance(double lambda_nm, double cos0, double n1, double n2, double d_nm) {
    using C = std::complex<double>;
    const double sin0 = std::sqrt(1.0 - cos0 * cos0);
    const double cos1 = std::sqrt(1.0 - sin0 * sin0 / (n1 * n1));
    const double cos2 = std::sqrt(1.0 - sin0 * sin0 / (n2 * n2));
    auto rs = [](double na, double ca, double nb, double cb) { return (na * ca - nb * cb) / (na * ca + nb * cb); };
    auto rp = [](double na, double ca, double nb, double cb) { return (nb * ca - na * cb) / (nb * ca + na * cb); };
    const C phase = std::exp(C(0.0, 4.0 * M_PI * n1 * d_nm * cos1 / lambda_nm));
    auto airy = [&](double r01, double r12) { return std::norm((r01 + r12 * phase) / (1.0 + r01 * r12 * phase)); };
    return 0.5 * (airy(rs(1.0, cos0, n1, cos1), rs(n1, cos1, n2, cos2)) +
                  airy(rp(1.0, cos0, n1, cos1), rp(n1, cos1, n2, cos2)));
}

// Incoherent sum of the film's partial waves, unpolarized: R01 + T01² R12 / (1 − R01 R12)
// per polarization (intensities), the limit μ → 0 of the Airy reflectance.
double incoherentFilmReflectance(double cos0, double n1, double n2) {
    const double sin0 = std::sqrt(1.0 - cos0 * cos0);
    const double cos1 = std::sqrt(1.0 - sin0 * sin0 / (n1 * n1));
    const double cos2 = std::sqrt(1.0 - sin0 * sin0 / (n2 * n2));
    auto rs = [](double na, double ca, double nb, double cb) { return (na * ca - nb * cb) / (na * ca + nb * cb); };
    auto rp = [](double na, double ca, double nb, double cb) { return (nb * ca - na * cb) / (nb * ca + na * cb); };
    auto sum = [](double r01, double r12) {
        const double R01 = r01 * r01, R12 = r12 * r12, T01 = 1.0 - R01;
        return R01 + T01 * T01 * R12 / (1.0 - R01 * R12);
    };
    return 0.5 * (sum(rs(1.0, cos0, n1, cos1), rs(n1, cos1, n2, cos2)) +
                  sum(rp(1.0, cos0, n1, cos1), rp(n1, cos1, n2, cos2)));
}

// A small plate of `plate` seen at 45° in the mirror image of a square white light of
// side `lightSide` at `lightDistance` along the mirror direction, by a narrow camera. The
// plate's front faces `facing` (down: the camera and the light see its back).
Scene mirrorPlate(const Material& plate, float lightSide, float lightDistance, glm::vec3 facing = {0, 1, 0}) {
    Scene scene;
    scene.name = "mirror plate";
    scene.materials = {plate, blackEmitter()};
    // A small plate, so that a large light close to it cannot cut through it.
    addQuad(scene, {-0.25f, 0, -0.25f}, {0.25f, 0, -0.25f}, {0.25f, 0, 0.25f}, {-0.25f, 0, 0.25f}, facing, 0);
    const float c45 = std::sqrt(0.5f);
    const glm::vec3 toLight{0.0f, c45, -c45}, lightCenter = lightDistance * toLight;
    const glm::vec3 u{0.5f * lightSide, 0.0f, 0.0f}, v = 0.5f * lightSide * glm::cross(toLight, glm::vec3(1, 0, 0));
    addQuad(scene, lightCenter - u - v, lightCenter + u - v, lightCenter + u + v, lightCenter - u + v, -toLight, 1);
    Camera camera;
    camera.worldFromCamera = glm::inverse(glm::lookAt(glm::vec3(0.0f, c45, c45), glm::vec3(0.0f), glm::vec3(0, 1, 0)));
    camera.yfov = 0.004f;  // every pixel sees the light's mirror image
    scene.cameras.push_back(camera);
    scene.finalize();
    return scene;
}

// A soap-like film (n 1.33) on black glass (n 1.5).
Scene thinFilmPlate(float thickness_nm, float lightSide, float lightDistance) {
    Material film;
    film.baseColorFactor = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    film.metallicFactor = 0.0f;
    film.roughnessFactor = 0.0f;
    film.ior = 1.5f;
    film.thinFilm.factor = 1.0f;
    film.thinFilm.ior = 1.33f;
    film.thinFilm.thicknessMax_nm = thickness_nm;
    return mirrorPlate(film, lightSide, lightDistance);
}

glm::dvec3 meanRgb(const Image& image) {
    glm::dvec3 sum(0.0);
    for (std::size_t i = 0; i < image.layers[0].pixels.size(); i += 4)
        sum += glm::dvec3(image.layers[0].pixels[i], image.layers[0].pixels[i + 1], image.layers[0].pixels[i + 2]);
    return sum / double(image.width * image.height);
}

// ∫ D65 (luminance-1 white) · R(λ) · w(λ) dλ with the library's observer.
template <typename Reflectance>
glm::dvec3 reflectedWhite(Reflectance reflectance) {
    glm::dvec3 rgb(0.0);
    const int steps = 3400;
    for (int k = 0; k < steps; ++k) {
        const double lambda = 380.0 + 340.0 * (k + 0.5) / steps;
        rgb += spectrum::illuminantD65(lambda) * reflectance(lambda) * spectrum::wavelengthToRgbWeight(lambda) *
               (340.0 / steps);
    }
    return rgb;
}

void expectColour(const glm::dvec3& rendered, const glm::dvec3& expected, double tolerance, const char* what) {
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(rendered[c], expected[c], tolerance * std::max({expected.r, expected.g, expected.b}))
            << what << ", channel " << c << ": rendered (" << rendered.r << ", " << rendered.g << ", " << rendered.b
            << "), analytic (" << expected.r << ", " << expected.g << ", " << expected.b << ")";
}

double saturation(const glm::dvec3& rgb) { return std::max({rgb.r, rgb.g, rgb.b}) / std::min({rgb.r, rgb.g, rgb.b}); }

// A 450 nm film under a small distant light (10 cm at 10 m: coherent over the film's
// shear): the plate's colour is the analytic Airy spectrum integrated against the observer.
TEST_F(PltTest, ThinFilmPlateMatchesTheAnalyticReflectanceSpectrum) {
    const float c45 = std::sqrt(0.5f);
    const glm::dvec3 rendered = meanRgb(render(thinFilmPlate(450.0f, 0.1f, 10.0f), 16, 64, 2));
    const glm::dvec3 expected = reflectedWhite([&](double l) { return airyReflectance(l, c45, 1.33, 1.5, 450.0); });
    expectColour(rendered, expected, 0.02, "coherent 450 nm film");
    EXPECT_GT(saturation(expected), 1.2) << "interference is visible at all";
}

// KHR_materials_iridescence's textures: the thickness runs from the minimum to the maximum
// with the thickness texture's green channel, the factor scales by the iridescence
// texture's red one. A uniform texel of green 128/255 makes the 250..650 nm film
// 450.8 nm thick, and the plate shows that thickness's Airy colour, not the maximum's.
TEST_F(PltTest, ThinFilmThicknessComesFromTheThicknessTexture) {
    Scene scene = thinFilmPlate(650.0f, 0.1f, 10.0f);
    Texture texel;
    texel.name = "film";
    texel.width = texel.height = 1;
    texel.rgba8 = {255, 128, 0, 255};
    scene.textures.push_back(texel);
    ThinFilm& film = scene.materials[0].thinFilm;
    film.thicknessMin_nm = 250.0f;
    film.thicknessTexture.index = film.texture.index = int(scene.textures.size() - 1);
    scene.finalize();
    const double c45 = std::sqrt(0.5), thickness = 250.0 + 400.0 * (128.0 / 255.0);
    const glm::dvec3 rendered = meanRgb(render(scene, 16, 64, 2));
    const glm::dvec3 expected = reflectedWhite([&](double l) { return airyReflectance(l, c45, 1.33, 1.5, thickness); });
    const glm::dvec3 untextured = reflectedWhite([&](double l) { return airyReflectance(l, c45, 1.33, 1.5, 650.0); });
    expectColour(rendered, expected, 0.02, "450.8 nm film from the thickness texture");
    EXPECT_GT(glm::length(expected - untextured), 0.1 * std::max({expected.r, expected.g, expected.b}))
        << "the textured and untextured films must look different for this test to mean anything";
}

// The same plate with a 1200 nm film: under the small light its colours show; under a
// 1 m light at 0.35 m (triangles of 0.5 m²) the coherence width λr/√A ≈ 0.35 µm at
// 700 nm is a third of the film's 1.06 µm shear (μ < 0.01 over the visible): the colours
// fade to the incoherent sum.
TEST_F(PltTest, ThinFilmColoursFadeUnderALargeSource) {
    const float c45 = std::sqrt(0.5f);
    const glm::dvec3 small = meanRgb(render(thinFilmPlate(1200.0f, 0.1f, 10.0f), 16, 64, 2));
    const glm::dvec3 large = meanRgb(render(thinFilmPlate(1200.0f, 1.0f, 0.35f), 16, 64, 2));
    const glm::dvec3 coherent = reflectedWhite([&](double l) { return airyReflectance(l, c45, 1.33, 1.5, 1200.0); });
    const glm::dvec3 incoherent = reflectedWhite([&](double) { return incoherentFilmReflectance(c45, 1.33, 1.5); });
    expectColour(small, coherent, 0.03, "small source");
    expectColour(large, incoherent, 0.05, "large source");
    EXPECT_GT(saturation(small), 1.15);
    EXPECT_LT(saturation(large), 1.0 + 0.5 * (saturation(small) - 1.0)) << "the colours did not fade";
}

}  // namespace
}  // namespace huygens

namespace huygens {
namespace {

class PltConvergenceTest : public PltTest {
protected:
    Image cornell(int spp, std::uint32_t seed) {
        Renderer renderer(engine(), Scene::builtin("cornell-box"), pltOptions(24, spp, seed));
        renderer.renderFrame();
        EXPECT_EQ(renderer.statistics().invalidBeams, 0u);
        return renderer.image();
    }
};

// Unbiased: the error against a high-spp reference falls as 1/sqrt(spp) (4x the samples,
// about half the error); a bias would flatten the curve. Each error is the mean over
// independent frames: at 24x24 the few pixels on the light's edge (coverage noise of the
// jittered rays) dominate one frame's RMAE, and one frame's ratio strays by ±0.15 alone.
TEST_F(PltConvergenceTest, ErrorFallsAsOneOverSqrtSpp) {
    const Image reference = cornell(1024, 1);
    auto meanError = [&](int spp, std::uint32_t seed) {
        constexpr int kRealizations = 4;
        Renderer renderer(engine(), Scene::builtin("cornell-box"), pltOptions(24, spp, seed));
        double sum = 0.0;
        for (int i = 0; i < kRealizations; ++i) {
            renderer.renderFrame();  // every frame draws new random numbers
            EXPECT_EQ(renderer.statistics().invalidBeams, 0u);
            sum += testing::rmae(renderer.image().layers[0], reference.layers[0]);
        }
        return sum / kRealizations;
    };
    const double e4 = meanError(4, 2);
    const double e16 = meanError(16, 3);
    const double e64 = meanError(64, 4);
    RecordProperty("rmae_4", std::to_string(e4));
    RecordProperty("rmae_16", std::to_string(e16));
    RecordProperty("rmae_64", std::to_string(e64));
    EXPECT_NEAR(e16 / e4, 0.5, 0.15) << e4 << " -> " << e16;
    EXPECT_NEAR(e64 / e16, 0.5, 0.15) << e16 << " -> " << e64;
}

}  // namespace
}  // namespace huygens

namespace huygens {
namespace {

// A 10 cm square light 10 m from the origin along toLight, facing it, and a camera 10 m
// along toCamera seeing only the origin's neighbourhood (2 mrad); finalizes the scene.
void addFarLightAndNarrowCamera(Scene& scene, glm::vec3 toLight, glm::vec3 toCamera, std::uint32_t lightMaterial) {
    const glm::vec3 lightCenter = 10.0f * toLight;
    const glm::vec3 u{0.0f, 0.0f, 0.05f}, v = 0.05f * glm::normalize(glm::cross(toLight, u));
    addQuad(scene, lightCenter - u - v, lightCenter + u - v, lightCenter + u + v, lightCenter - u + v, -toLight,
            lightMaterial);
    Camera camera;
    camera.worldFromCamera = glm::inverse(glm::lookAt(10.0f * toCamera, glm::vec3(0.0f), glm::vec3(0, 0, 1)));
    camera.yfov = 0.002f;
    scene.cameras.push_back(camera);
    scene.finalize();
}

// A silvered 1.6 µm grating seen from 15° by a far, narrow camera and lit from 7.43° on
// the camera's side of the normal (both in the plane of the grating vector): the mirror
// direction misses the light, and only the first order back toward the camera's side
// connects them, at λ* = Λ (sin θc + sin θL) = 621 nm (sin θm = sin θi + mλ/Λ), so the
// plate shows the colour of 621 nm light — where the grating equation puts it.
TEST_F(PltTest, GratingFirstOrderHasTheGratingEquationsWavelength) {
    Scene scene;
    scene.name = "grating equation";
    scene.materials = {silverGrating(), blackEmitter(50.0f)};
    // Grooves along z: the first edge of the plate's triangles runs along x.
    addQuad(scene, {-1, 0, -1}, {1, 0, -1}, {1, 0, 1}, {-1, 0, 1}, {0, 1, 0}, 0);
    const float thetaC = glm::radians(15.0f), thetaL = glm::radians(7.43f);
    const glm::vec3 toCamera{-std::sin(thetaC), std::cos(thetaC), 0.0f};
    const glm::vec3 toLight{-std::sin(thetaL), std::cos(thetaL), 0.0f};
    addFarLightAndNarrowCamera(scene, toLight, toCamera, 1);

    const Image image = render(scene, 8, 512, 1);
    glm::dvec3 rendered(0.0);
    for (std::size_t i = 0; i < image.layers[0].pixels.size(); i += 4)
        rendered += glm::dvec3(image.layers[0].pixels[i], image.layers[0].pixels[i + 1], image.layers[0].pixels[i + 2]);
    ASSERT_GT(glm::length(rendered), 0.0) << "no diffracted light reached the camera";

    // The light's 0.1 m at 10 m spans Δ(sin θL) ≈ 0.01: a band of Λ·0.01 = 16 nm.
    const double lambdaStar = 1600.0 * (std::sin(thetaC) + std::sin(thetaL));
    ASSERT_NEAR(lambdaStar, 621.0, 0.5);
    glm::dvec3 expected(0.0);
    for (int k = 0; k < 64; ++k) expected += spectrum::wavelengthToRgbWeight(lambdaStar - 8.0 + 16.0 * (k + 0.5) / 64);
    const glm::dvec3 renderedDirection = glm::normalize(rendered), expectedDirection = glm::normalize(expected);
    EXPECT_LT(glm::length(renderedDirection - expectedDirection), 0.05)
        << "rendered colour (" << renderedDirection.r << ", " << renderedDirection.g << ", " << renderedDirection.b
        << ") vs 621 nm (" << expectedDirection.r << ", " << expectedDirection.g << ", " << expectedDirection.b << ")";
    // And not the colour of a wavelength 30 nm away.
    const glm::dvec3 shifted = glm::normalize(spectrum::wavelengthToRgbWeight(lambdaStar - 30.0));
    EXPECT_GT(glm::length(renderedDirection - shifted), 0.05);
}

// Clear smooth glass (KHR_materials_transmission 1) of index n_d.
Material glassMaterial(const char* name, float ior, float dispersion = 0.0f) {
    Material glass;
    glass.name = name;
    glass.baseColorFactor = glm::vec4(1.0f);
    glass.metallicFactor = 0.0f;
    glass.roughnessFactor = 0.0f;
    glass.transmissionFactor = 1.0f;
    glass.ior = ior;
    glass.dispersion = dispersion;
    return glass;
}

// KHR_materials_dispersion's index: Cauchy through n_d at 587.6 nm, Abbe number 20/dispersion.
double cauchyIndex(double nd, double dispersion, double lambda_nm) {
    return std::max(nd + (nd - 1.0) * (dispersion / 20.0) * (523655.0 / (lambda_nm * lambda_nm) - 1.5168), 1.0);
}

// Snell's law for a ray d arriving at a surface whose normal n faces it (dot(d, n) < 0),
// from index n1 into n2; false under total internal reflection. Also gives the
// unpolarized-per-component transmittances Ts, Tp (1 − Fresnel R).
bool refractThrough(glm::dvec3& d, glm::dvec3 n, double n1, double n2, double& ts, double& tp) {
    const double cosI = -glm::dot(d, n), eta = n1 / n2;
    const double k = 1.0 - eta * eta * (1.0 - cosI * cosI);
    if (k < 0.0) return false;
    const double cosT = std::sqrt(k);
    const double rs = (n1 * cosI - n2 * cosT) / (n1 * cosI + n2 * cosT);
    const double rp = (n2 * cosI - n1 * cosT) / (n2 * cosI + n1 * cosT);
    ts = 1.0 - rs * rs;
    tp = 1.0 - rp * rp;
    d = glm::normalize(eta * d + (eta * cosI - cosT) * n);
    return true;
}

// Where the ray o + t d meets the plane through p with normal n.
glm::dvec3 hitPlane(glm::dvec3 o, glm::dvec3 d, glm::dvec3 p, glm::dvec3 n) {
    return o + d * (glm::dot(p - o, n) / glm::dot(d, n));
}

// A 60° glass prism (n_d 1.5, dispersion 1: Abbe number 20) seen by a far, narrow camera
// through its left face at the angle of minimum deviation for 550 nm, and behind it, 20 m
// along that wavelength's exit direction, a 10 cm light: only a band of wavelengths
// around 550 nm bends onto the light. The plate's RGB must be this band's, computed here
// with an independent Snell + Fresnel trace of the same camera rays through the prism for
// 1360 wavelengths. Without dispersion every wavelength would leave at 587.6 nm's angle,
// 7 mrad off the light (it spans 5 mrad): the image would be black.
TEST_F(PltTest, PrismBendsTheCauchyBandOntoTheLight) {
    const double nd = 1.5, dispersion = 1.0, design_nm = 550.0;
    const double nDesign = cauchyIndex(nd, dispersion, design_nm);
    const glm::dvec3 leftNormal(-std::sqrt(0.75), 0.5, 0.0), rightNormal(std::sqrt(0.75), 0.5, 0.0);
    const glm::dvec3 leftMid(-0.25, std::sqrt(0.75) / 2.0, 0.0), rightMid(0.25, std::sqrt(0.75) / 2.0, 0.0);
    // Minimum deviation: inside the prism the design ray runs along +x. Reversing it out
    // through the left face gives the camera's direction.
    glm::dvec3 toCamera(-1.0, 0.0, 0.0), designOut(1.0, 0.0, 0.0);
    double ts, tp;
    ASSERT_TRUE(refractThrough(toCamera, -leftNormal, nDesign, 1.0, ts, tp));
    ASSERT_TRUE(refractThrough(designOut, -rightNormal, nDesign, 1.0, ts, tp));
    const glm::dvec3 eye = leftMid + 10.0 * toCamera, lightCenter = rightMid + 20.0 * designOut;
    const glm::dvec3 lightU(0.0, 0.0, 1.0), lightV = glm::normalize(glm::cross(designOut, lightU));
    constexpr double kLightHalf = 0.05;

    Scene scene;
    scene.name = "dispersive prism";
    scene.materials = {glassMaterial("flint", float(nd), float(dispersion)), blackEmitter(50.0f)};
    const float h = std::sqrt(0.75f), zl = 1.0f;
    addQuad(scene, {-0.5f, 0, -zl}, {0, h, -zl}, {0, h, zl}, {-0.5f, 0, zl}, glm::vec3(leftNormal), 0);
    addQuad(scene, {0.5f, 0, -zl}, {0, h, -zl}, {0, h, zl}, {0.5f, 0, zl}, glm::vec3(rightNormal), 0);
    addQuad(scene, {-0.5f, 0, -zl}, {0.5f, 0, -zl}, {0.5f, 0, zl}, {-0.5f, 0, zl}, {0, -1, 0}, 0);
    for (float z : {-zl, zl}) {
        const auto base = static_cast<std::uint32_t>(scene.vertices.size());
        for (glm::vec3 p : {glm::vec3(-0.5f, 0, z), glm::vec3(0.5f, 0, z), glm::vec3(0, h, z)})
            scene.vertices.push_back({p, {0, 0, z > 0 ? 1.0f : -1.0f}, {}});
        scene.triangles.push_back(z > 0 ? glm::uvec3(base, base + 1, base + 2) : glm::uvec3(base, base + 2, base + 1));
        scene.triangleMaterial.push_back(0);
    }
    const glm::vec3 c = glm::vec3(lightCenter), u = glm::vec3(kLightHalf * lightU), v = glm::vec3(kLightHalf * lightV);
    addQuad(scene, c - u - v, c + u - v, c + u + v, c - u + v, glm::vec3(-designOut), 1);
    Camera camera;
    constexpr float kFov = 0.001f;
    camera.worldFromCamera = glm::inverse(glm::lookAt(glm::vec3(eye), glm::vec3(leftMid), glm::vec3(0, 0, 1)));
    camera.yfov = kFov;
    scene.cameras.push_back(camera);
    scene.finalize();

    const Image image = render(scene, 8, 1024, 3);
    const glm::dvec3 rendered = meanRgb(image);
    ASSERT_GT(glm::length(rendered), 0.0) << "no light through the prism reached the camera";

    // The same camera rays (a 32 x 32 grid over the square image), traced through the
    // prism per wavelength: light D65 x 50, transmitted (s and p stay s and p: both
    // faces share the plane of incidence), radiance's n² in and 1/n² out cancel.
    const glm::dvec3 forward = glm::normalize(leftMid - eye), right = glm::normalize(glm::cross(forward, {0, 0, 1}));
    const glm::dvec3 up = glm::cross(right, forward);
    const double tanHalf = std::tan(0.5 * kFov);
    constexpr int kGrid = 32, kLambdas = 1360;
    glm::dvec3 expected(0.0);
    for (int k = 0; k < kLambdas; ++k) {
        const double lambda = 380.0 + 340.0 * (k + 0.5) / kLambdas, n = cauchyIndex(nd, dispersion, lambda);
        const glm::dvec3 weight = 50.0 * spectrum::illuminantD65(lambda) * spectrum::wavelengthToRgbWeight(lambda) *
                                  (340.0 / kLambdas) / double(kGrid * kGrid);
        for (int i = 0; i < kGrid; ++i)
            for (int j = 0; j < kGrid; ++j) {
                glm::dvec3 d = glm::normalize(forward + tanHalf * ((2.0 * (i + 0.5) / kGrid - 1.0) * right +
                                                                   (2.0 * (j + 0.5) / kGrid - 1.0) * up));
                double ts1, tp1, ts2, tp2;
                const glm::dvec3 entry = hitPlane(eye, d, leftMid, leftNormal);
                if (!refractThrough(d, leftNormal, 1.0, n, ts1, tp1)) continue;
                const glm::dvec3 exit = hitPlane(entry, d, rightMid, rightNormal);
                if (!refractThrough(d, -rightNormal, n, 1.0, ts2, tp2)) continue;
                const glm::dvec3 onLight = hitPlane(exit, d, lightCenter, designOut) - lightCenter;
                if (std::abs(glm::dot(onLight, lightU)) > kLightHalf ||
                    std::abs(glm::dot(onLight, lightV)) > kLightHalf)
                    continue;
                expected += 0.5 * (ts1 * ts2 + tp1 * tp2) * weight;
            }
    }
    ASSERT_GT(glm::length(expected), 0.0) << "the test's geometry misses the light";
    expectColour(rendered, expected, 0.05, "the prism's band");
    const glm::dvec3 shifted = glm::normalize(spectrum::wavelengthToRgbWeight(design_nm + 40.0));
    EXPECT_GT(glm::length(glm::normalize(rendered) - shifted), 0.05) << "the colour of 590 nm, not of the band";
}

// The colour of light in a band of wavelengths (the observer's weights, flat spectrum),
// as a direction in RGB.
glm::dvec3 bandColour(double centre_nm, double width_nm) {
    glm::dvec3 sum(0.0);
    for (int k = 0; k < 64; ++k)
        sum += spectrum::wavelengthToRgbWeight(centre_nm - 0.5 * width_nm + width_nm * (k + 0.5) / 64);
    return glm::normalize(sum);
}

// A 2 cm glass slab (n 1.5) whose top face is a 1.6 µm sinusoidal phase grating, seen
// from 10° above by a far, narrow camera, with a small light 10 m below on the other side
// of the normal at 35°. Through the grating (n sin θ gains m λ/Λ) and the plain bottom
// face (n sin θ kept) the slab obeys the grating equation in air, sin θ_out = sin θ_in +
// m λ/Λ: only the first transmitted order connects light and camera, at
// λ* = Λ (sin 35° − sin 10°) = 640 nm, and the slab shows that wavelength's colour.
TEST_F(PltTest, GlassGratingTransmitsTheFirstOrderWhereTheGratingEquationPutsIt) {
    Scene scene;
    scene.name = "transmission grating";
    const Material glass = glassMaterial("glass", 1.5f);
    Material grating = glass;
    grating.name = "glass grating";
    grating.grating = Grating{1.6f, GratingProfile::Sinusoidal, 1.84f, 3};
    scene.materials = {grating, glass, blackEmitter(50.0f)};
    const float t = 0.02f;
    addQuad(scene, {-1, 0, -1}, {1, 0, -1}, {1, 0, 1}, {-1, 0, 1}, {0, 1, 0}, 0);
    addQuad(scene, {-1, -t, -1}, {1, -t, -1}, {1, -t, 1}, {-1, -t, 1}, {0, -1, 0}, 1);
    addQuad(scene, {-1, -t, -1}, {-1, 0, -1}, {-1, 0, 1}, {-1, -t, 1}, {-1, 0, 0}, 1);
    addQuad(scene, {1, -t, -1}, {1, 0, -1}, {1, 0, 1}, {1, -t, 1}, {1, 0, 0}, 1);
    addQuad(scene, {-1, -t, -1}, {1, -t, -1}, {1, 0, -1}, {-1, 0, -1}, {0, 0, -1}, 1);
    addQuad(scene, {-1, -t, 1}, {1, -t, 1}, {1, 0, 1}, {-1, 0, 1}, {0, 0, 1}, 1);
    const float thetaC = glm::radians(10.0f), thetaL = glm::radians(35.0f);
    const glm::vec3 toCamera{-std::sin(thetaC), std::cos(thetaC), 0.0f};
    const glm::vec3 toLight{std::sin(thetaL), -std::cos(thetaL), 0.0f};
    addFarLightAndNarrowCamera(scene, toLight, toCamera, 2);

    const glm::dvec3 rendered = meanRgb(render(scene, 8, 512, 3));
    ASSERT_GT(glm::length(rendered), 0.0) << "no diffracted light came through the slab";
    const double lambdaStar = 1600.0 * (std::sin(thetaL) - std::sin(thetaC));
    ASSERT_NEAR(lambdaStar, 640.0, 0.5);
    // The light's 0.1 m at 10 m spans Δ(sin θL) ≈ 0.0082: a band of Λ·0.0082 = 13 nm.
    const glm::dvec3 renderedDirection = glm::normalize(rendered), expected = bandColour(lambdaStar, 13.0);
    EXPECT_LT(glm::length(renderedDirection - expected), 0.05)
        << "rendered colour (" << renderedDirection.r << ", " << renderedDirection.g << ", " << renderedDirection.b
        << ") vs 640 nm (" << expected.r << ", " << expected.g << ", " << expected.b << ")";
    EXPECT_GT(glm::length(renderedDirection - bandColour(lambdaStar - 30.0, 13.0)), 0.05) << "610 nm, not 640 nm";
}

}  // namespace
}  // namespace huygens

namespace huygens {
namespace {

// Independent unpolarized Fresnel reflectance of a conductor n + iκ from air.
double conductorReflectance(double cos0, std::complex<double> n) {
    const double sin2 = 1.0 - cos0 * cos0;
    const std::complex<double> cosT = std::sqrt(1.0 - sin2 / (n * n));
    const std::complex<double> rs = (cos0 - n * cosT) / (cos0 + n * cosT);
    const std::complex<double> rp = (n * cos0 - cosT) / (n * cos0 + cosT);
    return 0.5 * (std::norm(rs) + std::norm(rp));
}

// Gold's tabulated complex index (Johnson & Christy, shared/materials_constants.h),
// linearly interpolated and held constant past the table's ends, as the shader does.
std::complex<double> goldIndex(double lambda) {
    const std::uint32_t first = gpu::kMetalTableFirst[gpu::kMetalGold];
    const std::uint32_t last = first + gpu::kMetalTableRows[gpu::kMetalGold] - 1;
    const double l =
        std::clamp(lambda, double(gpu::kMetalTableLambda_nm[first]), double(gpu::kMetalTableLambda_nm[last]));
    std::uint32_t i = first;
    while (i + 1 < last && l > gpu::kMetalTableLambda_nm[i + 1]) ++i;
    const double w =
        (l - gpu::kMetalTableLambda_nm[i]) / (gpu::kMetalTableLambda_nm[i + 1] - gpu::kMetalTableLambda_nm[i]);
    return {(1 - w) * gpu::kMetalTableN[i] + w * gpu::kMetalTableN[i + 1],
            (1 - w) * gpu::kMetalTableK[i] + w * gpu::kMetalTableK[i + 1]};
}

Material namedGold(float roughness) {
    Material gold;
    gold.name = "gold";
    gold.baseColorFactor = glm::vec4(1.0f);  // ignored: the named metal wins
    gold.metallicFactor = 1.0f;
    gold.roughnessFactor = roughness;
    gold.metal = Metal::Gold;
    return gold;
}

// A gold mirror declared by name in the extras reflects the colour its tabulated optical
// constants (Johnson & Christy) give at 45°.
TEST_F(PltTest, NamedGoldMirrorHasTheTabulatedColour) {
    const glm::dvec3 rendered = meanRgb(render(mirrorPlate(namedGold(0.0f), 0.1f, 10.0f), 8, 32, 1));
    const double c45 = std::sqrt(0.5);
    const glm::dvec3 expected =
        reflectedWhite([&](double lambda) { return conductorReflectance(c45, goldIndex(lambda)); });
    expectColour(rendered, expected, 0.03, "gold");
    EXPECT_GT(expected.r, 1.5 * expected.b) << "gold is yellow";
}

// glTF's metallic-roughness texture scales the factors (roughness by green, metalness by
// blue): roughness factor 1 with a texel of green 0 is a mirror again, and shows the
// mirror's colour under a small distant light (at roughness 1 it would be nearly black).
TEST_F(PltTest, MetallicRoughnessTextureScalesTheFactors) {
    Material gold = namedGold(1.0f);
    gold.metallicRoughnessTexture.index = 0;
    Scene scene = mirrorPlate(gold, 0.1f, 10.0f);
    Texture texel;
    texel.name = "metallic-roughness";
    texel.width = texel.height = 1;
    texel.rgba8 = {255, 0, 255, 255};
    scene.textures.push_back(texel);
    scene.finalize();
    const glm::dvec3 rendered = meanRgb(render(scene, 8, 32, 1));
    const double c45 = std::sqrt(0.5);
    const glm::dvec3 expected =
        reflectedWhite([&](double lambda) { return conductorReflectance(c45, goldIndex(lambda)); });
    expectColour(rendered, expected, 0.03, "gold, roughness 1 x texel 0");
}

// The single-scattering microfacet reflection of mirrorPlate's light off a plate of GGX
// α seen at 45°: Σ Le F(λ, θh) D G2 (1 − α_c) / (4 cos θo) · cos θe dA / r², with an
// independent GGX; `reflectance(cosH, λ)` is the interface's Fresnel reflectance and
// `index` the medium the viewer is in (the coherent fraction's path difference
// n (cos θi + cos θo) σ).
template <typename Reflectance>
glm::dvec3 microfacetReflection(float lightSide, float lightDistance, double alpha, double index,
                                Reflectance reflectance) {
    const double sigma_nm = 0.5 * alpha * gpu::kSurfaceCorrelationLength_um * 1000.0;
    const double c45 = std::sqrt(0.5);
    const glm::dvec3 toCamera{0.0, c45, c45}, toLight{0.0, c45, -c45}, n{0.0, 1.0, 0.0};
    const glm::dvec3 u{1.0, 0.0, 0.0}, v = glm::cross(toLight, u);
    struct Facet {
        double cosH, weight, cosSum;  // microfacet angle; D G2 cos θe dA / (4 cos θo r²); cos θi + cos θo
    };
    std::vector<Facet> facets;
    constexpr int kGrid = 64;
    const double dA = double(lightSide) * lightSide / (kGrid * kGrid);
    for (int i = 0; i < kGrid; ++i)
        for (int j = 0; j < kGrid; ++j) {
            const glm::dvec3 point = double(lightDistance) * toLight +
                                     (double(lightSide) * ((i + 0.5) / kGrid - 0.5)) * u +
                                     (double(lightSide) * ((j + 0.5) / kGrid - 0.5)) * v;
            const double r = glm::length(point);
            const glm::dvec3 wi = point / r, h = glm::normalize(wi + toCamera);
            const double cosE = glm::dot(-wi, -toLight);
            const glm::dvec3 hl{0.0, glm::length(h - glm::dot(h, n) * n), glm::dot(h, n)};
            const glm::dvec3 wol{0.0, c45, c45}, wil{glm::length(wi - glm::dot(wi, n) * n), 0.0, glm::dot(wi, n)};
            facets.push_back(
                {glm::dot(wi, h),
                 testing::ggxD(hl, alpha) * testing::ggxG2(wol, wil, alpha) * cosE * dA / (4.0 * c45 * r * r),
                 wil.z + c45});
        }
    return reflectedWhite([&](double lambda) {
        double sum = 0.0;
        for (const Facet& f : facets) {
            const double phase = index * f.cosSum * sigma_nm * 2.0 * std::numbers::pi / lambda;
            sum += f.weight * reflectance(f.cosH, lambda) * (1.0 - std::exp(-phase * phase));
        }
        return sum;
    });
}

// Rough gold (roughness 0.5, GGX α = 0.25) in the mirror geometry of a 40 cm light at
// 1 m: the plate's radiance is microfacetReflection's integral with gold's Fresnel. The
// light covers a good part of the lobe, so both NEE and BSDF-sampled hits carry weight:
// a wrong lobe pdf or MIS weight would show.
TEST_F(PltTest, RoughGoldPlateMatchesTheMicrofacetIntegral) {
    const float lightSide = 0.4f, lightDistance = 1.0f;
    const glm::dvec3 rendered = meanRgb(render(mirrorPlate(namedGold(0.5f), lightSide, lightDistance), 16, 32, 2));
    const glm::dvec3 expected =
        microfacetReflection(lightSide, lightDistance, 0.25, 1.0,
                             [](double cosH, double lambda) { return conductorReflectance(cosH, goldIndex(lambda)); });
    RecordProperty("rendered_rgb",
                   std::to_string(rendered.r) + " " + std::to_string(rendered.g) + " " + std::to_string(rendered.b));
    RecordProperty("analytic_rgb",
                   std::to_string(expected.r) + " " + std::to_string(expected.g) + " " + std::to_string(expected.b));
    expectColour(rendered, expected, 0.03, "rough gold");
    EXPECT_GT(expected.r, 1.3 * expected.b) << "rough gold is still yellow";
}

}  // namespace
}  // namespace huygens

namespace huygens {
namespace {

// A narrow camera 0.5 m above the origin, looking straight down at the spot there.
void addCameraLookingDown(Scene& scene) {
    Camera camera;
    camera.worldFromCamera =
        glm::inverse(glm::lookAt(glm::vec3(0.0f, 0.5f, 0.0f), glm::vec3(0.0f), glm::vec3(0, 0, 1)));
    camera.yfov = 0.01f;
    scene.cameras.push_back(camera);
}

// A point light of intensity I (cd, as radiometric units) 1 m above a white Lambertian
// floor: the spot right below reads ρ I / (π d²), in the light's colour.
TEST_F(PltTest, PointLightIlluminatesByInverseSquareInItsColour) {
    for (const glm::vec3 colour : {glm::vec3(1.0f), glm::vec3(1.0f, 0.2f, 0.1f)}) {
        Scene scene;
        scene.name = "point light";
        scene.materials = {diffuseMaterial(glm::vec3(1.0f))};
        addQuad(scene, {-5, 0, -5}, {5, 0, -5}, {5, 0, 5}, {-5, 0, 5}, {0, 1, 0}, 0);
        PunctualLight light;
        light.type = LightType::Point;
        light.color = colour;
        light.intensity = 4.0f;
        light.position = {0.0f, 1.0f, 0.0f};
        scene.lights.push_back(light);
        addCameraLookingDown(scene);
        scene.finalize();
        const glm::dvec3 rendered = meanRgb(render(scene, 8, 16, 1));
        const glm::dvec3 expected = glm::dvec3(colour) * (4.0 / glm::pi<double>());
        expectColour(rendered, expected, 0.03, colour.g < 1.0f ? "orange light" : "white light");
    }
}

// A white Lambertian floor 1 m below a 4 m square emitter of radiance 1 (white, luminance
// 1): the spot below its centre reads the view factor F = (4/π) (A/√(1+A²)) atan(A/√(1+A²)),
// A = 2 (half the side over the distance), at every --max-depth (nothing else is in the
// scene to bounce off). At depth 0 NEE is the only technique; a weight taken against the
// BSDF sample that the path's last vertex never draws darkens the light (to 0.42 of F
// with a light this large).
TEST_F(PltTest, LargeAreaLightGivesTheViewFactorAtEveryDepth) {
    Scene scene;
    scene.name = "floor under a large light";
    scene.materials = {diffuseMaterial(glm::vec3(1.0f)), blackEmitter()};
    addQuad(scene, {-8, 0, -8}, {8, 0, -8}, {8, 0, 8}, {-8, 0, 8}, {0, 1, 0}, 0);
    addQuad(scene, {-2, 1, -2}, {2, 1, -2}, {2, 1, 2}, {-2, 1, 2}, {0, -1, 0}, 1);
    addCameraLookingDown(scene);
    scene.finalize();
    const double a = 2.0 / std::sqrt(5.0);
    const double viewFactor = 4.0 / glm::pi<double>() * a * std::atan(a);
    for (const int maxDepth : {0, 1, 3}) {
        const glm::dvec3 rendered = meanRgb(render(scene, 8, 64, maxDepth));
        expectColour(rendered, glm::dvec3(viewFactor), 0.02, ("max depth " + std::to_string(maxDepth)).c_str());
    }
}

}  // namespace
}  // namespace huygens

namespace huygens {
namespace {

// Deterministic for a given --seed (the sample and solve passes regenerate the same
// streams), different for another seed.
TEST_F(PltTest, SameSeedSameImage) {
    auto renderWithSeed = [&](std::uint32_t seed) {
        RenderOptions options = pltOptions(16, 2, seed);
        options.tileSize = 8;
        Renderer renderer(engine(), Scene::builtin("wave-optics"), options);
        renderer.renderFrame();
        return renderer.image().layers[0].pixels;
    };
    const auto a = renderWithSeed(5), b = renderWithSeed(5), c = renderWithSeed(6);
    EXPECT_EQ(a, b);
    EXPECT_NE(a, c);
}

}  // namespace
}  // namespace huygens

namespace huygens {
namespace {

// Rough glass (lib/materials/glass.glsl) in the white furnace: a lossless dielectric inside a
// uniformly emitting enclosure is invisible. Smooth glass returns 1. Rough glass may only
// lose what single scattering leaves out, the microfacet interreflections, and never gain:
// at roughness 0.3 (α = 0.09) the BSDF's own albedo (a one-off numerical integration) is
// ≈ 0.99 per passage through the sphere (air → glass → air, near normal incidence), and
// the light reflected inside loses more on its way out: 0.970 is measured (docs/physics.md
// "Rough glass"). The exact values are the integral tests below.
TEST_F(PltTest, RoughGlassInTheFurnaceKeepsItsEnergy) {
    for (float roughness : {0.0f, 0.3f}) {
        Material glass = glassMaterial("furnace glass", 1.5f);
        glass.roughnessFactor = roughness;
        const Image image = render(whiteFurnace(glass), 32, 32, 8);
        const double mean = centreLuminance(image, 6);
        RecordProperty(roughness > 0.0f ? "rough_mean" : "smooth_mean", std::to_string(mean));
        EXPECT_LE(mean, 1.01) << "roughness " << roughness;
        EXPECT_GE(mean, roughness > 0.0f ? 0.95 : 0.99) << "roughness " << roughness;
    }
}

// A glass plane y = 0 (its front facing up, or down: the camera then looks from inside
// the glass) over a white square light of side `lightSide` at depth `depth`, offset along
// x, seen straight down by a narrow camera at the origin.
Scene glassOverLight(const Material& glass, bool viewerInGlass, float lightSide, float lightOffset, float depth) {
    Scene s;
    s.name = "glass over a light";
    s.materials = {glass, blackEmitter()};
    addQuad(s, {-2, 0, -2}, {2, 0, -2}, {2, 0, 2}, {-2, 0, 2}, {0, viewerInGlass ? -1.0f : 1.0f, 0}, 0);
    const float h = 0.5f * lightSide, x = lightOffset, y = -depth;
    addQuad(s, {x - h, y, -h}, {x + h, y, -h}, {x + h, y, h}, {x - h, y, h}, {0, 1, 0}, 1);
    Camera camera;
    camera.worldFromCamera = glm::inverse(glm::lookAt(glm::vec3(0, 1, 0), glm::vec3(0.0f), glm::vec3(0, 0, -1)));
    camera.yfov = 0.004f;  // every pixel sees the surface at the origin
    s.cameras.push_back(camera);
    s.finalize();
    return s;
}

// A rough glass surface (roughness 0.5, α = 0.25) over a 40 cm light 1 m below it,
// seen from straight above, once from the air (the light in the glass) and once from the
// glass (the surface's front faces down: the viewer is in the glass, the light in air):
// the surface's radiance is the single-scattering transmission integral over the light
// (Walter et al.'s BTDF), Σ Le (1 − F(i·h)) n_v² D G2 |i·h| (o·h) / (cos θo (n_v o·h +
// n_f i·h)²) · (1 − α_c) · cos θe dA / r², evaluated here with an independent GGX and
// Fresnel. The coherent part is nil at this roughness, so NEE and BSDF-sampled hits
// through the glossy transmission are all there is: a wrong BTDF, Jacobian or MIS
// weight would show.
class RoughGlassTransmissionTest : public PltTest {
protected:
    static constexpr float kLightSide = 0.4f, kLightOffset = 0.15f, kDepth = 1.0f, kIor = 1.5f;
    static constexpr double kAlpha = 0.25;

    static Scene scene(bool viewerInGlass) {
        Material glass = glassMaterial("rough glass", kIor);
        glass.roughnessFactor = 0.5f;
        return glassOverLight(glass, viewerInGlass, kLightSide, kLightOffset, kDepth);
    }

    static glm::dvec3 expected(bool viewerInGlass) {
        const double sigma_nm = 0.5 * kAlpha * gpu::kSurfaceCorrelationLength_um * 1000.0;
        const double nv = viewerInGlass ? kIor : 1.0, nf = viewerInGlass ? 1.0 : kIor;
        const glm::dvec3 toCamera{0.0, 1.0, 0.0};
        struct Facet {
            double weight, pathDifference;  // without the coherent fraction; |cos θo − n cos θi|
        };
        std::vector<Facet> facets;
        constexpr int kGrid = 64;
        const double dA = double(kLightSide) * kLightSide / (kGrid * kGrid);
        auto local = [](double cosine) {
            return glm::dvec3(std::sqrt(std::max(0.0, 1.0 - cosine * cosine)), 0.0, cosine);
        };
        for (int i = 0; i < kGrid; ++i)
            for (int j = 0; j < kGrid; ++j) {
                const glm::dvec3 point{kLightOffset + kLightSide * ((i + 0.5) / kGrid - 0.5), -double(kDepth),
                                       kLightSide * ((j + 0.5) / kGrid - 0.5)};
                const double r = glm::length(point);
                const glm::dvec3 wi = point / r;  // toward the light, on the far side
                glm::dvec3 h = glm::normalize(nv * toCamera + nf * wi);
                if (h.y < 0.0) h = -h;
                const double ih = glm::dot(wi, h), oh = glm::dot(toCamera, h);
                if (ih >= 0.0 || oh <= 0.0) continue;
                glm::dvec3 travel = -wi;  // from the light, through the microfacet facing it (−h)
                double ts = 0.0, tp = 0.0;
                if (!refractThrough(travel, -h, nf, nv, ts, tp)) continue;
                const double g2 =
                    1.0 / (1.0 + testing::ggxLambda(local(1.0), kAlpha) + testing::ggxLambda(local(-wi.y), kAlpha));
                const double denominator = nv * oh + nf * ih;
                const double btdfCos = nv * nv * 0.5 * (ts + tp) * testing::ggxD(local(h.y), kAlpha) * g2 *
                                       std::abs(ih) * oh / (denominator * denominator);
                const double cosE = -wi.y;
                facets.push_back({btdfCos * cosE * dA / (r * r), std::abs(nv - nf * (-wi.y))});
            }
        return reflectedWhite([&](double lambda) {
            double sum = 0.0;
            for (const Facet& f : facets) {
                const double phase = f.pathDifference * sigma_nm * 2.0 * std::numbers::pi / lambda;
                sum += f.weight * (1.0 - std::exp(-phase * phase));
            }
            return sum;
        });
    }
};

TEST_F(RoughGlassTransmissionTest, MatchesTheMicrofacetIntegral) {
    for (bool viewerInGlass : {false, true}) {
        const glm::dvec3 rendered = meanRgb(render(scene(viewerInGlass), 16, 64, 1));
        const glm::dvec3 analytic = expected(viewerInGlass);
        const std::string side = viewerInGlass ? "from_glass" : "from_air";
        RecordProperty("rendered_" + side, std::to_string(rendered.r) + " " + std::to_string(rendered.g) + " " +
                                               std::to_string(rendered.b));
        RecordProperty("analytic_" + side, std::to_string(analytic.r) + " " + std::to_string(analytic.g) + " " +
                                               std::to_string(analytic.b));
        ASSERT_GT(analytic.g, 0.01) << "the light is outside the lobe: the test checks nothing";
        expectColour(rendered, analytic, 0.03,
                     viewerInGlass ? "rough glass, seen from the glass" : "rough glass, seen from the air");
    }
}

// Rough glass reflects like any rough interface: microfacetReflection with the
// dielectric's Fresnel, from the air (n 1 → 1.5) and from inside the glass (1.5 → 1,
// total internal reflection past each microfacet's critical angle).
TEST_F(PltTest, RoughGlassReflectionMatchesTheMicrofacetIntegral) {
    Material glass = glassMaterial("rough glass", 1.5f);
    glass.roughnessFactor = 0.5f;
    for (bool fromGlass : {false, true}) {
        const double n1 = fromGlass ? 1.5 : 1.0, n2 = fromGlass ? 1.0 : 1.5;
        const glm::vec3 facing = fromGlass ? glm::vec3(0, -1, 0) : glm::vec3(0, 1, 0);
        const glm::dvec3 rendered = meanRgb(render(mirrorPlate(glass, 0.4f, 1.0f, facing), 16, 32, 1));
        const glm::dvec3 expected = microfacetReflection(0.4f, 1.0f, 0.25, n1, [&](double cosH, double) {
            glm::dvec3 d{std::sqrt(1.0 - cosH * cosH), -cosH, 0.0};
            double ts = 0.0, tp = 0.0;
            return refractThrough(d, {0.0, 1.0, 0.0}, n1, n2, ts, tp) ? 1.0 - 0.5 * (ts + tp) : 1.0;
        });
        ASSERT_GT(expected.g, 0.01) << "the light is outside the lobe: the test checks nothing";
        expectColour(rendered, expected, 0.03, fromGlass ? "rough glass reflection inside" : "rough glass reflection");
    }
}

// KHR_materials_transmission below 1 (glTF's mix of the specular BTDF and the diffuse
// base under one dielectric interface): the plate reflects its mirror image of the light
// as glass does, and its base takes the share 1 − t of what the interface lets through,
// as the same material without transmission (a coated dielectric) does. A single plate
// over nothing: the refracted light never comes back, so the image is linear in t.
TEST_F(PltTest, PartialTransmissionMixesGlassWithItsBase) {
    // Smooth, and rough (roughness 0.5: the glossy reflection and transmission beside the
    // base, the sum of their pdfs in MIS).
    for (float roughness : {0.0f, 0.5f}) {
        auto plate = [&](float transmission) {
            Material m = glassMaterial("part glass", 1.5f);
            m.baseColorFactor = glm::vec4(0.9f, 0.6f, 0.3f, 1.0f);
            m.roughnessFactor = roughness;
            m.transmissionFactor = transmission;
            return m;
        };
        const std::string name = roughness > 0.0f ? "rough_t" : "smooth_t";
        glm::dvec3 rendered[3];
        const float shares[3] = {0.0f, 0.5f, 1.0f};
        // 256k paths each: the smooth mirror image is a delta lobe picked with probability
        // ≈ R, whose Bernoulli noise at 16k paths (5% of it) would be as large as the tolerance.
        for (int k = 0; k < 3; ++k) {
            rendered[k] = meanRgb(render(mirrorPlate(plate(shares[k]), 0.6f, 1.0f), 32, 256));
            RecordProperty(name + std::to_string(k), std::to_string(rendered[k].r) + " " +
                                                         std::to_string(rendered[k].g) + " " +
                                                         std::to_string(rendered[k].b));
        }
        ASSERT_GT(rendered[0].r - rendered[2].r, 0.3 * rendered[0].r)
            << "the base must be a large part: the test checks nothing";
        expectColour(rendered[1], 0.5 * (rendered[0] + rendered[2]), 0.02,
                     roughness > 0.0f ? "rough, transmission 0.5 against the mean of 0 and 1"
                                      : "transmission 0.5 against the mean of 0 and 1");
    }
}

// What glass refracts is tinted by the base colour (glTF's BTDF × baseColor) and scaled
// by the transmission factor times the transmission texture's red channel; seen from
// inside, the share 1 − t is absorbed (the base faces the front). The light is straight
// below: the smooth refraction sees it, the base cannot.
TEST_F(PltTest, TransmissionIsTintedAndScaledByItsFactorAndTexture) {
    const glm::vec3 colour{0.9f, 0.6f, 0.3f};
    for (bool viewerInGlass : {false, true}) {
        const Material clear = glassMaterial("clear glass", 1.5f);
        const glm::dvec3 white = meanRgb(render(glassOverLight(clear, viewerInGlass, 0.4f, 0.0f, 1.0f), 16, 16));
        ASSERT_GT(white.g, 0.01) << "the light must be seen through the glass";
        Material tinted = clear;
        tinted.baseColorFactor = glm::vec4(colour, 1.0f);
        tinted.transmissionFactor = 0.5f;
        expectColour(meanRgb(render(glassOverLight(tinted, viewerInGlass, 0.4f, 0.0f, 1.0f), 16, 16)),
                     0.5 * glm::dvec3(colour) * white, 0.02, viewerInGlass ? "factor 0.5, from inside" : "factor 0.5");
        Scene textured = glassOverLight(tinted, viewerInGlass, 0.4f, 0.0f, 1.0f);
        Texture mask;
        mask.name = "transmission 128";
        mask.width = mask.height = 1;
        mask.rgba8 = {128, 0, 0, 255};  // linear: 128/255, in the red channel
        textured.textures.push_back(mask);
        textured.materials[0].transmissionFactor = 1.0f;
        textured.materials[0].transmissionTexture.index = 0;
        textured.finalize();
        expectColour(meanRgb(render(textured, 16, 16)), (128.0 / 255.0) * glm::dvec3(colour) * white, 0.02,
                     viewerInGlass ? "texture 128, from inside" : "texture 128");
    }
}

// The resampling modes leave x1 on rough glass to the per-pixel solve (docs/resampling.md):
// the same image as plt, nothing counted twice by a reservoir.
TEST_F(RoughGlassTransmissionTest, ResamplingModesSolveItPerPixel) {
    RenderOptions options = pltOptions(16, 1);
    options.mode = Mode::Spatiotemporal;
    options.maxDepth = 1;
    options.frames = 64;
    options.accumulate = true;
    Renderer renderer(engine(), scene(false), options);
    for (int f = 0; f < options.frames; ++f) renderer.renderFrame();
    EXPECT_EQ(renderer.statistics().invalidBeams, 0u);
    expectColour(meanRgb(renderer.image()), expected(false), 0.03, "rough glass, spatiotemporal");
}

}  // namespace
}  // namespace huygens
