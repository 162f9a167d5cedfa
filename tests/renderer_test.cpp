// The Renderer's own decisions (src/renderer.cpp): a scene without any light is lit by
// the default studio environment, and says so (one lit by punctual lights alone gets it beside
// them); without it, the image is black and says so; the
// passes are specialized for the scene's features without changing the image.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <thread>

#include "huygens/renderer.hpp"
#include "support/environment_reference.hpp"
#include "support/gpu_test.hpp"

namespace huygens {
namespace {

// A white Lambertian square at z = 0 facing +Z, where the framing camera looks from.
Scene unlitWall() {
    Scene scene;
    scene.name = "unlit wall";
    Material white;
    white.baseColorFactor = glm::vec4(0.8f, 0.8f, 0.8f, 1.0f);
    white.metallicFactor = 0.0f;
    white.roughnessFactor = 1.0f;
    white.specularFactor = 0.0f;  // Lambertian: the analytic value below has no coat
    scene.materials.push_back(white);
    for (glm::vec3 p : {glm::vec3(-1, -1, 0), glm::vec3(1, -1, 0), glm::vec3(1, 1, 0), glm::vec3(-1, 1, 0)})
        scene.vertices.push_back({p, glm::vec3(0, 0, 1), {}});
    scene.triangles = {{0, 1, 2}, {0, 2, 3}};
    scene.triangleMaterial = {0, 0};
    scene.finalize();
    return scene;
}

RenderOptions smallPlt() {
    RenderOptions options;
    options.width = 16;
    options.height = 16;
    options.samplesPerPixel = 4;
    return options;
}

// Mean of R, G, B over the pixels the wall covers wholly.
glm::dvec3 meanCoveredRgb(const Image& image) {
    const std::vector<float>& rgba = image.layers[0].pixels;
    glm::dvec3 sum(0.0);
    double covered = 0.0;
    for (std::size_t i = 0; i + 3 < rgba.size(); i += 4) {
        if (rgba[i + 3] < 1.0f) continue;  // wholly on the wall
        sum += glm::dvec3(rgba[i], rgba[i + 1], rgba[i + 2]);
        covered += 1.0;
    }
    return covered > 0.0 ? sum / covered : glm::dvec3(0.0);
}

class RendererTest : public testing::GpuTest {};

TEST_F(RendererTest, SceneWithoutLightsGetsTheStudioAndSaysSo) {
    const Scene scene = unlitWall();
    Renderer renderer(engine(), scene, smallPlt());
    renderer.renderFrame();
    ASSERT_EQ(renderer.warnings().size(), 1u);
    EXPECT_NE(renderer.warnings()[0].find("no lights"), std::string::npos) << renderer.warnings()[0];
    EXPECT_EQ(renderer.metadata().extra.count("lighting"), 1u);
    // The wall (albedo 0.8, facing +Z) reflects 0.8 of the studio's cosine-weighted
    // radiance over its front hemisphere; the wall itself hides the back one.
    const double expected = 0.8 * testing::lambertianRadiance(Environment::studio(), {0.0, 0.0, 1.0}).g;
    const glm::dvec3 mean = meanCoveredRgb(renderer.image());
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(mean[c], expected, 0.1 * expected) << "channel " << c;
}

// Emission at core glTF strength through an emissive texture is a detail, not a light:
// such a scene gets the studio too; an emitter above strength 1, or an untextured one,
// is a light.
TEST_F(RendererTest, EmissiveDetailsAreNotLights) {
    Scene scene = unlitWall();
    Material label = scene.materials[0];
    label.emissiveFactor = glm::vec3(1.0f);
    label.emissiveTexture.index = 0;
    scene.textures.push_back({"label", 1, 1, {255, 255, 255, 255}});
    scene.materials.push_back(label);
    scene.triangleMaterial = {0, 1};
    scene.finalize();
    ASSERT_FALSE(scene.emissiveTriangles.empty());
    RenderOptions options = smallPlt();
    options.samplesPerPixel = 1;
    EXPECT_EQ(Renderer(engine(), scene, options).metadata().extra.count("lighting"), 1u);
    scene.materials[1].emissiveStrength = 5.0f;
    scene.finalize();
    EXPECT_EQ(Renderer(engine(), scene, options).metadata().extra.count("lighting"), 0u);
    // A uniform emitter at strength 1 is a light someone placed.
    scene.materials[1].emissiveStrength = 1.0f;
    scene.materials[1].emissiveTexture = {};
    scene.finalize();
    EXPECT_EQ(Renderer(engine(), scene, options).metadata().extra.count("lighting"), 0u);
}

// Punctual lights alone are accents that glTF viewers pair with their environment: such a
// scene keeps its lights and gets the studio too, and says so; without the default light
// it is lit by its lights alone, without a warning (it is not dark).
TEST_F(RendererTest, PunctualLightsAloneGetTheStudioBesideThem) {
    Scene scene = unlitWall();
    PunctualLight sun;
    sun.type = LightType::Directional;
    sun.intensity = 1.0f;
    sun.direction = {0.0f, 0.0f, -1.0f};  // straight onto the wall
    scene.lights.push_back(sun);
    scene.finalize();
    Renderer withStudio(engine(), scene, smallPlt());
    withStudio.renderFrame();
    ASSERT_EQ(withStudio.warnings().size(), 1u);
    EXPECT_NE(withStudio.warnings()[0].find("only punctual lights"), std::string::npos) << withStudio.warnings()[0];
    EXPECT_EQ(withStudio.metadata().extra.count("lighting"), 1u);
    // The sun adds ρ E / π = 0.8 / π on top of the studio's light (the test above).
    const double sunAlone = 0.8 / std::numbers::pi;
    const double expected = sunAlone + 0.8 * testing::lambertianRadiance(Environment::studio(), {0.0, 0.0, 1.0}).g;
    const glm::dvec3 mean = meanCoveredRgb(withStudio.image());
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(mean[c], expected, 0.1 * expected) << "channel " << c;

    RenderOptions options = smallPlt();
    options.defaultLight = false;
    Renderer alone(engine(), scene, options);
    alone.renderFrame();
    EXPECT_TRUE(alone.warnings().empty()) << alone.warnings()[0];
    const glm::dvec3 lit = meanCoveredRgb(alone.image());
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(lit[c], sunAlone, 0.05 * sunAlone) << "channel " << c;
}

TEST_F(RendererTest, WithoutTheDefaultLightAnUnlitSceneIsBlackAndSaysSo) {
    const Scene scene = unlitWall();
    RenderOptions options = smallPlt();
    options.defaultLight = false;
    Renderer renderer(engine(), scene, options);
    renderer.renderFrame();
    ASSERT_EQ(renderer.warnings().size(), 1u);
    EXPECT_NE(renderer.warnings()[0].find("dark"), std::string::npos) << renderer.warnings()[0];
    EXPECT_EQ(meanCoveredRgb(renderer.image()), glm::dvec3(0.0));
}

TEST_F(RendererTest, LitScenesAndPreviewsGetNoDefaultLight) {
    const Scene lit = Scene::builtin("cornell-box");
    RenderOptions options = smallPlt();
    options.samplesPerPixel = 1;
    EXPECT_TRUE(Renderer(engine(), lit, options).warnings().empty());
    options.mode = Mode::Preview;
    EXPECT_TRUE(Renderer(engine(), unlitWall(), options).warnings().empty());
}

// Pipelines specialized for a scene's features (shared/scene_features.h) leave out code
// the scene cannot reach: the image must be the one the every-feature pipelines render.
// The two scenes leave out different code (grating: the film; thin film: the grating).
// Σ|a − b| / Σ|b| over the beauty's channels (b must not be black).
double relativeDifference(const Image& imageA, const Image& imageB) {
    const std::vector<float>& a = imageA.layers[0].pixels;
    const std::vector<float>& b = imageB.layers[0].pixels;
    EXPECT_EQ(a.size(), b.size());
    double difference = 0.0, total = 0.0;
    for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
        difference += std::abs(double(a[i]) - double(b[i]));
        total += std::abs(double(b[i]));
    }
    EXPECT_GT(total, 0.0);
    return difference / total;
}

// Where a start-up's time goes (huygens bench --startup): every pipeline the Renderer
// made, named, within the constructor's time.
TEST_F(RendererTest, StartupStatisticsNameEveryPipelineMade) {
    Renderer renderer(engine(), Scene::builtin("cornell-box"), smallPlt());
    const StartupStatistics& startup = renderer.startupStatistics();
    std::vector<std::string> shaders;
    double pipelineSeconds = 0.0;
    for (const PipelineTiming& p : startup.pipelines) {
        shaders.push_back(p.shader);
        EXPECT_GT(p.milliseconds, 0.0) << p.shader;
        pipelineSeconds += p.milliseconds / 1000.0;
    }
    std::sort(shaders.begin(), shaders.end());
    EXPECT_EQ(shaders, (std::vector<std::string>{"accumulate", "gbuffer", "sample", "solve"}));
    // Made side by side, as many at once as there are cores: each within the
    // constructor's time, all of them within that time on every core.
    for (const PipelineTiming& p : startup.pipelines) EXPECT_GE(startup.seconds, p.milliseconds / 1000.0) << p.shader;
    EXPECT_GE(startup.seconds * std::max(1u, std::thread::hardware_concurrency()), pipelineSeconds);
}

// A second Renderer of the same scene and options on the same Engine compiles nothing:
// it reuses every pipeline the first made, and renders the same image.
TEST_F(RendererTest, LaterRenderersReuseThePipelines) {
    RenderOptions options = smallPlt();
    options.seed = 3;
    Renderer first(engine(), Scene::builtin("glossy-blocks"), options);
    Renderer second(engine(), Scene::builtin("glossy-blocks"), options);
    ASSERT_EQ(second.startupStatistics().pipelines.size(), first.startupStatistics().pipelines.size());
    for (const PipelineTiming& p : second.startupStatistics().pipelines) EXPECT_TRUE(p.reused) << p.shader;
    first.renderFrame();
    second.renderFrame();
    EXPECT_EQ(relativeDifference(first.image(), second.image()), 0.0);
}

// Issue #15: at 1920x1080 with K = 4 the reservoirs (both buffer pairs) fit the paper's
// +750 MB in compact storage, at most 48 B per stored beam; full storage is the old
// 85.6 B per beam of one pair (K + 1 = 5 beams per pixel and pair).
TEST_F(RendererTest, CompactReservoirsFitThePapersMemoryAt1080p) {
    auto reservoirBytes = [&](BeamStorage storage) {
        RenderOptions options = smallPlt();
        options.width = 1920;
        options.height = 1080;
        options.mode = Mode::Temporal;
        options.frames = 2;
        options.resampling.beamStorage = storage;
        Renderer renderer(engine(), Scene::builtin("cornell-box"), options);
        std::uint64_t bytes = 0;
        for (const BufferInfo& b : renderer.buffers())
            if (b.name.rfind("reservoirs", 0) == 0) bytes += b.bytes;
        return double(bytes);
    };
    const double pixels = 1920.0 * 1080.0, beamsPerPixelAndPair = 4 + 1;
    const double compact = reservoirBytes(BeamStorage::Compact), full = reservoirBytes(BeamStorage::Full);
    RecordProperty("compact MB", std::to_string(compact / 1e6));
    EXPECT_LE(compact, 750e6);
    EXPECT_LE(compact / (2 * pixels * 4), 48.0) << "bytes per stored beam (K = 4 stored per pixel and pair)";
    EXPECT_NEAR(full / (2 * pixels * beamsPerPixelAndPair), 85.6, 0.05);
}

TEST_F(RendererTest, SceneSpecializedPipelinesRenderTheEveryFeatureImage) {
    for (const char* name : {"grating", "thin-film-sphere-large-light"}) {
        const Scene scene = Scene::builtin(name);
        RenderOptions options = smallPlt();
        options.width = options.height = 24;
        options.samplesPerPixel = 2;
        options.seed = 5;
        options.jitter = RenderOptions::Jitter::Off;
        Renderer specialized(engine(), scene, options);
        options.specializeShaders = false;
        Renderer everyFeature(engine(), scene, options);
        specialized.renderFrame();
        everyFeature.renderFrame();
        // Same arithmetic in both; only the compiler's instruction choices may differ.
        EXPECT_LE(relativeDifference(specialized.image(), everyFeature.image()), 1e-5) << name;
    }
}

// Pruning the specialized kernels (EngineOptions::pruneShaders) removes only code the
// specialization turns off: the image is the whole kernels' bit for bit, in plt and in
// the resampling passes.
TEST_F(RendererTest, PrunedKernelsRenderTheWholeKernelsImageBitForBit) {
    EngineOptions wholeOptions;
    wholeOptions.validation = Validation::On;
    wholeOptions.pruneShaders = false;
    Engine wholeEngine(wholeOptions);
    const Scene scene = Scene::builtin("cornell-box");
    for (Mode mode : {Mode::Plt, Mode::Spatiotemporal}) {
        RenderOptions options = smallPlt();
        options.mode = mode;
        options.samplesPerPixel = 1;
        options.seed = 7;
        Renderer pruned(engine(), scene, options);
        Renderer whole(wholeEngine, scene, options);
        for (int frame = 0; frame < 2; ++frame) {
            pruned.renderFrame();
            whole.renderFrame();
        }
        EXPECT_TRUE(pruned.image().layers[0].pixels == whole.image().layers[0].pixels) << static_cast<int>(mode);
    }
    EXPECT_TRUE(wholeEngine.validationMessages().empty());
}

// The one spelling of a polarizer in EXR metadata and in a reference's resume
// fingerprint: a resumed reference made before must still match it.
TEST(PolarizerTest, DescribeNamesTheAngleAndTheStrength) {
    EXPECT_EQ(describe(Polarizer{90.0f, 0.5f}), "90.000000 deg, strength 0.500000");
}

}  // namespace
}  // namespace huygens
