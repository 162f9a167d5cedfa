// The environment light end to end (lib/environment.glsl, docs/physics.md "Environment
// light"): a furnace of constant sky, the irradiance of a non-uniform map against its own
// integral, the map's rotation, and the default lighting of a scene without lights.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <glm/gtc/matrix_transform.hpp>

#include "huygens/renderer.hpp"
#include "scene/environment_table.hpp"
#include "support/environment_reference.hpp"
#include "support/gpu_test.hpp"
#include "support/scene_builders.hpp"

namespace huygens {
namespace {

using testing::addQuad;
using testing::addSphere;
using testing::diffuseMaterial;
using testing::lambertianRadiance;

class EnvironmentLightTest : public testing::GpuTest {
protected:
    Image render(const Scene& scene, RenderOptions options) {
        Renderer renderer(engine(), scene, options);
        for (int f = 0; f < options.frames; ++f) {
            renderer.renderFrame();
            EXPECT_EQ(renderer.statistics().truncatedRays, 0u);
            EXPECT_EQ(renderer.statistics().invalidBeams, 0u);
        }
        return renderer.image();
    }
};

// Mean RGB of the pixels within `radius` of the image centre, and of the corners' pixels.
glm::dvec3 discMean(const Image& image, float radius, bool inside) {
    glm::dvec3 sum(0.0);
    int count = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const float dx = x + 0.5f - image.width / 2.0f, dy = y + 0.5f - image.height / 2.0f;
            if ((dx * dx + dy * dy < radius * radius) != inside) continue;
            const float* p = &image.layers[0].pixels[(std::size_t(y) * image.width + x) * 4];
            sum += glm::dvec3(p[0], p[1], p[2]);
            ++count;
        }
    return sum / double(std::max(count, 1));
}

// A Lambertian sphere of albedo ρ under a uniform sky of radiance 1 sees nothing but the
// sky: every point of it reflects ρ (a convex body never sees itself), and the sky seen
// past it reads 1. Light sampling, BSDF sampling and their MIS must add up to that.
Scene skyFurnace(float albedo) {
    Scene scene;
    scene.name = "sky furnace";
    scene.materials = {diffuseMaterial(glm::vec3(albedo))};
    addSphere(scene, glm::vec3(0.0f), 0.7f, 0);
    Camera camera;
    camera.worldFromCamera =
        glm::inverse(glm::lookAt(glm::vec3(0.0f, 0.0f, 2.5f), glm::vec3(0.0f), glm::vec3(0, 1, 0)));
    camera.yfov = 0.8f;
    scene.cameras.push_back(camera);
    scene.environment = Environment::constant(glm::vec3(1.0f));
    scene.finalize();
    return scene;
}

TEST_F(EnvironmentLightTest, SphereUnderAUniformSkyReflectsItsAlbedo) {
    RenderOptions options = pltOptions(32, 16);
    const Image image = render(skyFurnace(0.5f), options);
    const glm::dvec3 sphere = discMean(image, 8.0f, true), sky = discMean(image, 15.0f, false);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(sphere[c], 0.5, 0.02) << "sphere, channel " << c;
        EXPECT_NEAR(sky[c], 1.0, 0.01) << "sky, channel " << c;
    }
}

TEST_F(EnvironmentLightTest, ResamplingModesSeeTheSameSky) {
    RenderOptions options = pltOptions(32, 1);
    options.mode = Mode::Spatiotemporal;
    options.frames = 4;
    options.accumulate = true;
    const Image image = render(skyFurnace(0.5f), options);
    const glm::dvec3 sphere = discMean(image, 8.0f, true), sky = discMean(image, 15.0f, false);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(sphere[c], 0.5, 0.04) << "sphere, channel " << c;
        EXPECT_NEAR(sky[c], 1.0, 0.01) << "sky, channel " << c;
    }
}

// RMAE of the disc's pixels (RGB summed) against the same pixels of a reference.
double discError(const Image& image, const Image& reference, float radius) {
    double error = 0.0, sum = 0.0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const float dx = x + 0.5f - image.width / 2.0f, dy = y + 0.5f - image.height / 2.0f;
            if (dx * dx + dy * dy >= radius * radius) continue;
            for (int c = 0; c < 3; ++c) {
                const std::size_t i = (std::size_t(y) * image.width + x) * 4 + c;
                error += std::abs(image.layers[0].pixels[i] - reference.layers[0].pixels[i]);
                sum += reference.layers[0].pixels[i];
            }
        }
    return error / sum;
}

// A glossy metal sphere (roughness 0.3: a narrow GGX lobe beside its coherent mirror)
// under the uniform sky. The resampling modes' direct light must be drawn as plt draws
// it, by light sampling and by the lobe's own ray, MIS-weighted: with light sampling
// alone the sky's samples seldom fall into the lobe, and 8 frames of temporal reuse
// scored an RMAE of 1.40 against plt's 1-spp 0.30. And spatial reuse must not add the
// noise of neighbours whose normals turn the lobe elsewhere (it scored 0.24 against
// temporal's 0.11 before "Narrow lobes", docs/resampling.md). Pixel-centre rays in every
// render, as the frames use.
TEST_F(EnvironmentLightTest, ResamplingDrawsAGlossyLobesSkyLightAsPltDoes) {
    Material metal;
    metal.baseColorFactor = glm::vec4(0.9f, 0.9f, 0.9f, 1.0f);
    metal.metallicFactor = 1.0f;
    metal.roughnessFactor = 0.3f;
    Scene scene = skyFurnace(0.5f);
    scene.materials = {metal};
    scene.finalize();
    auto centred = [](RenderOptions options) {
        options.jitter = RenderOptions::Jitter::Off;
        return options;
    };
    const Image reference = render(scene, centred(pltOptions(32, 256, 1)));
    const double plt = discError(render(scene, centred(pltOptions(32, 1, 2))), reference, 8.0f);
    double temporal = 0.0;
    for (Mode mode : {Mode::Temporal, Mode::Spatiotemporal}) {
        RenderOptions options = centred(pltOptions(32, 1, 2));
        options.mode = mode;
        options.frames = 8;
        const double resampled = discError(render(scene, options), reference, 8.0f);
        RecordProperty(mode == Mode::Temporal ? "temporal_rmae" : "spatiotemporal_rmae", std::to_string(resampled));
        EXPECT_LT(resampled, plt) << "plt 1 spp: " << plt;
        if (mode == Mode::Temporal) temporal = resampled;
        else EXPECT_LE(resampled, 1.05 * temporal) << "temporal: " << temporal;
    }
    RecordProperty("plt_rmae", std::to_string(plt));
}

// The sky seen directly reads its texel's spectrum's RGB (spectrum::emissionRgb) at every
// pixel and sample, in every mode: no colour noise from the wavelengths drawn.
TEST_F(EnvironmentLightTest, SkySeenDirectlyIsItsSpectrumsRgbAtEverySample) {
    Scene scene = skyFurnace(0.5f);
    scene.environment = Environment::constant(glm::vec3(0.9f, 0.5f, 0.2f));
    const glm::vec3 expected = packEnvironment(&*scene.environment).texels[0].rgb;
    for (Mode mode : {Mode::Plt, Mode::Spatiotemporal}) {
        RenderOptions options = pltOptions(32, 1);
        options.mode = mode;
        const Image image = render(scene, options);
        for (int y = 0; y < 3; ++y)  // the top rows: sky alone
            for (int x = 0; x < image.width; ++x)
                for (int c = 0; c < 3; ++c)
                    ASSERT_NEAR(image.layers[0].pixels[(std::size_t(y) * image.width + x) * 4 + c], expected[c],
                                1e-5 * expected.r)
                        << "pixel " << x << ", " << y << ", channel " << c;
    }
    EXPECT_NEAR(expected.r, 0.9f, 0.01f);  // the uplift's round trip
    EXPECT_NEAR(expected.b, 0.2f, 0.01f);
}

// A white Lambertian plate facing +Y under a grey map with one bright patch, seen from
// straight above by a narrow camera: its radiance is (1/π) Σ L_texel cos θ ΔΩ over the
// texels above its horizon, integrated here from the map itself. The patch makes light
// sampling matter (a wrong texel pdf or a wrong direction would show), and turning the
// map by 180° about +Y must not change a plate that sees the whole upper hemisphere.
Environment patchMap() {
    Environment env;
    env.name = "patch";
    env.width = 64;
    env.height = 32;
    env.radiance.assign(std::size_t(env.width) * env.height, glm::vec3(0.2f));
    for (int v = 6; v < 10; ++v)  // about 45° from the zenith
        for (int u = 40; u < 44; ++u) env.radiance[std::size_t(v) * env.width + u] = glm::vec3(40.0f, 30.0f, 20.0f);
    return env;
}

Scene plateUnder(const Environment& env) {
    Scene scene;
    scene.name = "plate under a map";
    scene.materials = {diffuseMaterial(glm::vec3(1.0f))};
    addQuad(scene, {-50, 0, -50}, {50, 0, -50}, {50, 0, 50}, {-50, 0, 50}, {0, 1, 0}, 0);
    Camera camera;
    camera.worldFromCamera = glm::inverse(glm::lookAt(glm::vec3(0, 1, 0), glm::vec3(0.0f), glm::vec3(0, 0, -1)));
    camera.yfov = 0.01f;
    scene.cameras.push_back(camera);
    scene.environment = env;
    scene.finalize();
    return scene;
}

TEST_F(EnvironmentLightTest, PlateIrradianceMatchesTheMapsIntegral) {
    const Environment env = patchMap();
    for (float rotation : {0.0f, 180.0f}) {
        Environment turned = env;
        turned.rotation_deg = rotation;
        const glm::dvec3 expected = lambertianRadiance(turned, {0.0, 1.0, 0.0});
        const Image image = render(plateUnder(turned), pltOptions(16, 64));
        const glm::dvec3 mean = discMean(image, 100.0f, true);
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(mean[c] / expected[c], 1.0, 0.03)
                << "rotation " << rotation << ", channel " << c << ": " << mean[c] << " vs " << expected[c];
    }
}

// A plate tilted 60° toward +X sees the patch (at φ ≈ +x, 45° up) head on, and the one
// turned by 180° sees it behind its horizon: rotation turns the light, not just the
// picture.
TEST_F(EnvironmentLightTest, RotationTurnsTheLight) {
    Environment env = patchMap();
    double radiance[2];
    for (int i = 0; i < 2; ++i) {
        env.rotation_deg = i == 0 ? 0.0f : 180.0f;
        Scene scene;
        scene.name = "tilted plate";
        scene.materials = {diffuseMaterial(glm::vec3(1.0f))};
        const glm::vec3 n = glm::normalize(glm::vec3(std::sin(1.0472f), std::cos(1.0472f), 0.0f));
        const glm::vec3 t = glm::normalize(glm::cross(n, glm::vec3(0, 0, 1))), b = glm::cross(n, t);
        addQuad(scene, -50.0f * t - 50.0f * b, 50.0f * t - 50.0f * b, 50.0f * t + 50.0f * b, -50.0f * t + 50.0f * b, n,
                0);
        Camera camera;
        camera.worldFromCamera = glm::inverse(glm::lookAt(n, glm::vec3(0.0f), b));
        camera.yfov = 0.01f;
        scene.cameras.push_back(camera);
        scene.environment = env;
        scene.finalize();
        const glm::dvec3 mean = discMean(render(scene, pltOptions(8, 32)), 100.0f, true);
        radiance[i] = mean.r;
    }
    EXPECT_GT(radiance[0], 3.0 * radiance[1]) << radiance[0] << " vs " << radiance[1];
}

// A scene without any light gets the studio, says so, and names it in the metadata; one
// with an environment of its own gets no default.
TEST_F(EnvironmentLightTest, SceneWithoutLightsIsLitByTheStudio) {
    Scene scene = skyFurnace(0.5f);
    scene.environment.reset();
    Renderer renderer(engine(), scene, pltOptions(16, 2));
    renderer.renderFrame();
    ASSERT_EQ(renderer.warnings().size(), 1u);
    EXPECT_NE(renderer.warnings()[0].find("default studio environment"), std::string::npos) << renderer.warnings()[0];
    EXPECT_EQ(renderer.metadata().extra.at("environment"), "studio");
    EXPECT_GT(discMean(renderer.image(), 4.0f, true).g, 0.05);

    const Scene lit = skyFurnace(0.5f);
    Renderer litRenderer(engine(), lit, pltOptions(16, 1));
    EXPECT_TRUE(litRenderer.warnings().empty());
    EXPECT_EQ(litRenderer.metadata().extra.at("environment"), lit.environment->name);
    EXPECT_EQ(litRenderer.metadata().extra.count("lighting"), 0u);
}

}  // namespace
}  // namespace huygens
