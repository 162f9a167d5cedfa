#include "huygens/renderer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>

#include <glm/gtc/matrix_transform.hpp>

#include "engine_impl.hpp"
#include "frame/frame_pipeline.hpp"
#include "huygens/error.hpp"
#include "passes/accumulate_pass.hpp"
#include "passes/gbuffer_pass.hpp"
#include "scene/gpu_scene.hpp"
#include "scene/scene_values.hpp"
#include "shared/plt_layout.h"
#include "shared/resample_layout.h"
#include "vk/commands.hpp"
#include "vk/context.hpp"
#include "vk/timer.hpp"
#include "vk/workgroups.hpp"

namespace huygens {

const char* aovName(Aov aov) {
    switch (aov) {
        case Aov::Albedo:
            return "albedo";
        case Aov::Normal:
            return "normal";
        case Aov::Depth:
            return "depth";
        case Aov::Position:
            return "position";
        case Aov::Motion:
            return "motion";
    }
    return "?";
}

const char* modeName(Mode mode) {
    switch (mode) {
        case Mode::Preview:
            return "preview";
        case Mode::Plt:
            return "plt";
        case Mode::Temporal:
            return "temporal";
        case Mode::Spatiotemporal:
            return "spatiotemporal";
    }
    return "?";
}
bool resamples(Mode mode) { return mode == Mode::Temporal || mode == Mode::Spatiotemporal; }
const char* biasName(Bias bias) {
    switch (bias) {
        case Bias::Biased:
            return "biased";
        case Bias::Unbiased:
            return "unbiased";
        case Bias::Pairwise:
            return "pairwise";
    }
    return "?";
}
const char* historyName(History history) { return history == History::Spatial ? "spatial" : "temporal"; }
const char* beamStorageName(BeamStorage storage) { return storage == BeamStorage::Full ? "full" : "compact"; }
const char* targetName(Target target) { return target == Target::Incident ? "incident" : "response"; }

std::string describe(const Polarizer& polarizer) {
    return std::to_string(polarizer.angle_deg) + " deg, strength " + std::to_string(polarizer.strength);
}

template <typename Enum, std::size_t N>
static std::optional<Enum> parseName(const std::string& name, const Enum (&values)[N], const char* (*nameOf)(Enum)) {
    for (Enum value : values)
        if (name == nameOf(value)) return value;
    return std::nullopt;
}
std::optional<Mode> parseMode(const std::string& name) {
    static const Mode all[] = {Mode::Preview, Mode::Plt, Mode::Temporal, Mode::Spatiotemporal};
    return parseName(name, all, modeName);
}
std::optional<Bias> parseBias(const std::string& name) {
    static const Bias all[] = {Bias::Biased, Bias::Unbiased, Bias::Pairwise};
    return parseName(name, all, biasName);
}
std::optional<History> parseHistory(const std::string& name) {
    static const History all[] = {History::Spatial, History::Temporal};
    return parseName(name, all, historyName);
}
std::optional<BeamStorage> parseBeamStorage(const std::string& name) {
    static const BeamStorage all[] = {BeamStorage::Full, BeamStorage::Compact};
    return parseName(name, all, beamStorageName);
}
std::optional<Target> parseTarget(const std::string& name) {
    static const Target all[] = {Target::Incident, Target::Response};
    return parseName(name, all, targetName);
}

std::optional<Aov> parseAov(const std::string& name) {
    for (Aov aov : {Aov::Albedo, Aov::Normal, Aov::Depth, Aov::Position, Aov::Motion})
        if (name == aovName(aov)) return aov;
    return std::nullopt;
}

static OptionError optionError(std::string field, std::string problem) {
    return OptionError("RenderOptions", std::move(field), std::move(problem));
}

void RenderOptions::validate() const {
    constexpr int kMaxSide = 16384;
    if (width <= 0 || height <= 0)
        throw InputError("image size " + std::to_string(width) + "x" + std::to_string(height) + " must be positive");
    if (width > kMaxSide || height > kMaxSide)
        throw InputError("image size " + std::to_string(width) + "x" + std::to_string(height) + " exceeds " +
                         std::to_string(kMaxSide) + " pixels per side");
    if (samplesPerPixel <= 0)
        throw optionError("samplesPerPixel", std::to_string(samplesPerPixel) + " must be at least 1");
    if (samplesPerPixel > (1 << 24))
        throw optionError("samplesPerPixel", std::to_string(samplesPerPixel) + " is absurd");
    if (maxDepth < 0 || maxDepth > int(gpu::kMaxPathVertices))
        throw optionError("maxDepth",
                          std::to_string(maxDepth) + " must be in 0.." + std::to_string(gpu::kMaxPathVertices));
    if (tileSize < int(gpu::kTileSize) || tileSize > 4096 || tileSize % int(gpu::kTileSize) != 0)
        throw optionError("tileSize", std::to_string(tileSize) + " must be a multiple of " +
                                          std::to_string(gpu::kTileSize) + " in " + std::to_string(gpu::kTileSize) +
                                          "..4096");
    if (polarizer && !(polarizer->strength >= 0.0f && polarizer->strength <= 1.0f))
        throw optionError("polarizer.strength", std::to_string(polarizer->strength) + " must be in [0, 1]");
    if (polarizer && !std::isfinite(polarizer->angle_deg))
        throw optionError("polarizer.angle_deg", "must be a finite number of degrees");
    if (frames < 1 || frames > (1 << 24))
        throw optionError("frames", std::to_string(frames) + " must be in 1..16777216");
    if (std::uint64_t(firstSample) + std::uint64_t(samplesPerPixel) * std::uint64_t(frames) > 0xffffffffull)
        throw InputError("first sample " + std::to_string(firstSample) + " + " + std::to_string(samplesPerPixel) +
                         " spp x " + std::to_string(frames) + " frames overflows the 32-bit sample index");
    if (!std::isfinite(orbitStartDegrees)) throw optionError("orbitStartDegrees", "must be a finite angle");
    if (!std::isfinite(orbitDegreesPerFrame) || std::abs(orbitDegreesPerFrame) > 360.0f)
        throw optionError("orbitDegreesPerFrame",
                          std::to_string(orbitDegreesPerFrame) + " must be within +-360 degrees per frame");
    const ResamplingOptions& r = resampling;
    if (r.beamsPerPixel < 1 || r.beamsPerPixel > int(gpu::kMaxStoredBeams))
        throw optionError("resampling.beamsPerPixel",
                          std::to_string(r.beamsPerPixel) + " must be in 1.." + std::to_string(gpu::kMaxStoredBeams));
    if (r.directNeighbours < 0 || r.directNeighbours > int(gpu::kMaxSpatialNeighbours))
        throw optionError("resampling.directNeighbours", std::to_string(r.directNeighbours) + " must be in 0.." +
                                                             std::to_string(gpu::kMaxSpatialNeighbours));
    if (r.neighbours < 1 || r.neighbours > int(gpu::kMaxSpatialNeighbours))
        throw optionError("resampling.neighbours", std::to_string(r.neighbours) + " must be in 1.." +
                                                       std::to_string(gpu::kMaxSpatialNeighbours));
    if (!(r.radius > 0.0f && r.radius <= 0.5f))
        throw optionError("resampling.radius", std::to_string(r.radius) + " must be in (0, 0.5] of the image height");
    if (!(r.historyCap >= 0.0f && r.historyCap <= 1000.0f))
        throw optionError("resampling.historyCap", std::to_string(r.historyCap) + " must be in 0..1000");
    if (r.maxAge < 1 || r.maxAge > 255)
        throw optionError("resampling.maxAge", std::to_string(r.maxAge) + " must be in 1..255");
    if (!(r.normalThreshold >= -1.0f && r.normalThreshold <= 1.0f) || !(r.depthThreshold >= 0.0f))
        throw InputError("reuse thresholds out of range (normal in [-1, 1], depth >= 0)");
}

namespace {
// Which lights a scene brings of its own, for the default-lighting rule (docs/decisions.md
// "Scenes"). Files made for viewers' image-based lighting often carry emissive details (a
// helmet's lamps, a test sheet's labels, a car's lamps) that light nothing else: core glTF
// emission (at most 1) through an emissive texture. An emitter counts as a light when
// KHR_materials_emissive_strength lifts it above 1, or when it is a uniform (untextured)
// emitter: a panel or a bulb someone placed. Every built-in scene has such a light.
// Punctual lights alone are accents: glTF viewers always add their environment to them.
enum class OwnLight { Complete, PunctualOnly, EmissiveDetailsOnly, None };
OwnLight ownLight(const Scene& scene) {
    if (scene.environment) return OwnLight::Complete;
    for (const Material& m : scene.materials) {
        if (!m.isEmissive()) continue;
        const glm::vec3 e = m.emission();
        if (std::max({e.r, e.g, e.b}) > 1.0f || !m.emissiveTexture.valid()) return OwnLight::Complete;
    }
    if (!scene.lights.empty()) return OwnLight::PunctualOnly;
    return scene.emissiveTriangles.empty() ? OwnLight::None : OwnLight::EmissiveDetailsOnly;
}
// The per-pixel buffers the passes bind whole (g-buffer, accumulation) must fit the
// device's storage-buffer range: a clear error before any allocation, not an internal one.
void checkImageFitsDevice(const vk::Context& context, const RenderOptions& o) {
    const VkDeviceSize perPixel = std::max(sizeof(gpu::GBufferTexel), sizeof(gpu::AccumTexel));
    const VkDeviceSize bytes = VkDeviceSize(o.width) * VkDeviceSize(o.height) * perPixel;
    const VkDeviceSize limit = context.limits().maxStorageBufferRange;
    if (bytes <= limit) return;
    throw InputError("image size " + std::to_string(o.width) + "x" + std::to_string(o.height) + " needs " +
                     std::to_string(bytes >> 20) + " MiB per-pixel buffers; this device binds at most " +
                     std::to_string(limit >> 20) + " MiB (" + std::to_string(limit / perPixel) + " pixels)");
}
std::string unlitReason(const Scene& scene, OwnLight own) {
    switch (own) {
        case OwnLight::PunctualOnly:
            return " has only punctual lights (" + std::to_string(scene.lights.size()) +
                   " KHR_lights_punctual, no environment, no emitter meant as a light), which glTF viewers pair "
                   "with an environment";
        case OwnLight::EmissiveDetailsOnly:
            return " has no lights but emissive details (no KHR_lights_punctual, no environment; its only "
                   "emission is textured, at core glTF strength)";
        default:
            return " has no lights (no KHR_lights_punctual, no emitter, no environment)";
    }
}
// The environment as the EXR header names it: its name, and its intensity and rotation
// where they are not 1 and 0.
std::string describe(const Environment& env) {
    std::string text = env.name;
    char part[64];
    if (env.intensity != 1.0f) std::snprintf(part, sizeof part, ", intensity %g", env.intensity), text += part;
    if (env.rotation_deg != 0.0f) std::snprintf(part, sizeof part, ", rotated %g deg", env.rotation_deg), text += part;
    return text;
}
bool needsDefaultLight(const Scene& scene, const RenderOptions& options) {
    return options.defaultLight && frame::transportsLight(options.mode) && ownLight(scene) != OwnLight::Complete;
}

// Made first in the Renderer: when its construction began and how many pipelines the
// context had made before (Renderer::startupStatistics).
struct StartupMark {
    explicit StartupMark(const vk::Context& context)
        : began(std::chrono::steady_clock::now()), pipelinesBefore(context.pipelineCreationCount()) {}
    StartupStatistics finish(const vk::Context& context) const {
        StartupStatistics s;
        s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
        for (const vk::Context::PipelineCreation& made : context.pipelineCreationsSince(pipelinesBefore))
            s.pipelines.push_back({made.shader, made.milliseconds, made.reused});
        return s;
    }
    std::chrono::steady_clock::time_point began;
    std::size_t pipelinesBefore;
};

// The camera a render uses, checked: a library user may build any Camera.
Camera usableCamera(Camera camera) {
    detail::checkCameraValues(camera, "camera '" + camera.name + "'");
    return camera;
}

}  // namespace

struct Renderer::Impl {
    Impl(Engine& engine, const Scene& scene, const RenderOptions& opts)
        : context(contextOf(engine)),
          startupMark(context),
          options((opts.validate(), checkImageFitsDevice(context, opts), opts)),
          sceneName(scene.name),
          camera(usableCamera(scene.selectCamera(opts.camera, float(opts.width) / float(opts.height)))),
          defaultEnvironment(needsDefaultLight(scene, opts) ? std::optional<Environment>(Environment::studio())
                                                            : std::nullopt),
          environmentName(scene.environment    ? describe(*scene.environment)
                          : defaultEnvironment ? describe(*defaultEnvironment)
                                               : std::string()),
          gpuScene(context, scene, defaultEnvironment ? &*defaultEnvironment : nullptr, options.specializeShaders),
          pixelCount(std::size_t(opts.width) * std::size_t(opts.height)),
          frame(context, "frame constants", sizeof(gpu::FrameConstants), vk::MemoryUse::Upload),
          gbuffer(context, "gbuffer", pixelCount * sizeof(gpu::GBufferTexel)),
          albedo(context, "albedo", pixelCount * sizeof(glm::vec4)),
          stats(context, "frame stats", sizeof(gpu::FrameStats), vk::MemoryUse::Readback),
          accum(context, "accumulation", pixelCount * sizeof(gpu::AccumTexel)),
          modePipeline(frame::makeFramePipeline({context, options, gpuScene, frame, gbuffer, stats, pixelCount})),
          gbufferPass(context, {&frame, &gpuScene}, {&gbuffer, &albedo, &stats}),
          accumulatePass(context, {&frame, &gbuffer, &albedo, &modePipeline->radiance(), &gpuScene}, &accum),
          sequence(context),
          timer(context) {
        const OwnLight own = ownLight(scene);
        if (defaultEnvironment)
            warnings.push_back(scene.name + unlitReason(scene, own) +
                               (own == OwnLight::PunctualOnly ? ": lit by them and the default studio environment"
                                                              : ": lit by the default studio environment") +
                               " (choose one with --env FILE or Scene::environment; none with --env none or "
                               "RenderOptions::defaultLight = false)");
        else if (modePipeline->transportsLight() && (own == OwnLight::None || own == OwnLight::EmissiveDetailsOnly))
            warnings.push_back(scene.name + unlitReason(scene, own) +
                               " and the default light is off: the image is dark");
        randomIndex = opts.firstSample;
        initialWorldFromCamera = camera.worldFromCamera;
        orbitCentre = scene.bounds.empty() ? glm::vec3(0.0f) : scene.bounds.center();
        dispatch = vk::tileDispatch(opts.width, opts.height, opts.interleaveTiles);
        placeCamera();
        previousWorldToClip = worldToClip();
        uploadFrameConstants();
        context.finishPipelines();  // made side by side: a pipeline's error is the constructor's
        startup = startupMark.finish(context);
    }

    // What every mode's round shares; the mode pipeline sets its own fields.
    gpu::TilePush tilePush(std::uint32_t rounds) const {
        gpu::TilePush tile{};
        tile.sampleIndex = randomIndex;
        tile.sampleCount = rounds;
        tile.maxDepth = std::uint32_t(options.maxDepth);
        tile.emissiveCount = gpuScene.emissiveCount();
        tile.lightCount = gpuScene.lightCount();
        if (options.polarizer) {
            tile.polarizer = 1;
            tile.polarizerAngle_rad = glm::radians(options.polarizer->angle_deg);
            tile.polarizerStrength = options.polarizer->strength;
        }
        return tile;
    }

    glm::mat4 projection() const {
        const float aspect = float(options.width) / float(options.height);
        const float zfar = camera.zfar > camera.znear ? camera.zfar : 1e6f;
        if (camera.projection == Projection::Orthographic)
            return glm::ortho(-camera.ymag * aspect, camera.ymag * aspect, -camera.ymag, camera.ymag, camera.znear,
                              zfar);
        return glm::perspective(camera.yfov, aspect, camera.znear, zfar);
    }
    glm::mat4 worldToClip() const { return projection() * glm::inverse(camera.worldFromCamera); }

    // --orbit: frame f sees the scene from the first camera turned by f x the rate about
    // the vertical axis through the scene's centre.
    void placeCamera() {
        if (options.orbitDegreesPerFrame == 0.0f && options.orbitStartDegrees == 0.0f) return;
        const float angle = glm::radians(options.orbitStartDegrees + options.orbitDegreesPerFrame * float(frameIndex));
        const glm::mat4 turn = glm::translate(glm::mat4(1.0f), orbitCentre) *
                               glm::rotate(glm::mat4(1.0f), angle, glm::vec3(0.0f, 1.0f, 0.0f)) *
                               glm::translate(glm::mat4(1.0f), -orbitCentre);
        camera.worldFromCamera = turn * initialWorldFromCamera;
    }

    void uploadFrameConstants() {
        gpu::FrameConstants constants{};
        constants.worldFromCamera = camera.worldFromCamera;
        constants.prevWorldToClip = previousWorldToClip;  // for motion vectors and reprojection
        const float halfY = camera.projection == Projection::Orthographic ? camera.ymag : std::tan(0.5f * camera.yfov);
        constants.filmHalfExtent = {halfY * float(options.width) / float(options.height), halfY};
        constants.projection =
            camera.projection == Projection::Orthographic ? gpu::kProjectionOrthographic : gpu::kProjectionPerspective;
        constants.frameIndex = randomIndex;
        constants.seed = options.seed;
        constants.triangleCount = gpuScene.triangleCount();
        constants.nodeCount = gpuScene.nodeCount();
        constants.materialCount = gpuScene.materialCount();
        constants.textureCount = gpuScene.textureCount();
        constants.dispatch = dispatch;
        frame.upload(&constants, sizeof(constants));
    }

    void renderFrame(const Progress& progress) {
        const auto start = std::chrono::steady_clock::now();
        const gpu::FrameStats zero{};
        stats.upload(&zero, sizeof(zero));
        timer.clearTotals();
        const int rounds = options.samplesPerPixel;
        placeCamera();
        const bool transport = modePipeline->transportsLight();
        const bool jitter = options.jitter == RenderOptions::Jitter::Auto ? rounds > 1 || options.accumulate
                                                                          : options.jitter == RenderOptions::Jitter::On;
        for (int round = 0; round < rounds; ++round) {
            // One sample per dispatch round: no sample loop inside an invocation.
            uploadFrameConstants();
            modePipeline->beginRound(randomIndex);
            const std::uint32_t meanIndex = options.accumulate ? accumulated : std::uint32_t(round);
            const gpu::SamplePush push{meanIndex, randomIndex, transport ? 1u : 0u, jitter ? 1u : 0u};
            VkCommandBuffer commands = sequence.begin();
            timer.reset(commands);
            const passes::RecordContext rc{commands, &timer};
            gbufferPass.record(rc, dispatch, push);
            vk::computeBarrier(commands);
            modePipeline->record(rc, dispatch, tilePush(std::uint32_t(rounds)));
            accumulatePass.record(rc, dispatch, push);
            vk::computeBarrier(commands);
            sequence.submitAndWait();
            timer.collect();
            modePipeline->endRound();
            previousWorldToClip = worldToClip();
            ++randomIndex;
            ++accumulated;
            if (progress) progress(round + 1, rounds);
        }
        gpu::FrameStats result{};
        stats.download(&result, sizeof(result));
        statistics.truncatedRays = result.truncatedRays;
        statistics.invalidBeams = result.invalidBeams;
        statistics.passes.clear();
        for (const vk::PassTime& t : timer.totals()) statistics.passes.push_back({t.pass, t.milliseconds, t.count});
        statistics.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        ++frameIndex;
        if (result.truncatedRays > 0)
            throw Error(std::to_string(result.truncatedRays) +
                        " rays ran out of the BVH traversal budget; the image would be missing work");
        rendered = true;
    }

    Image image() const {
        if (!rendered) throw std::logic_error("Renderer::image() before renderFrame()");
        std::vector<gpu::AccumTexel> texels(pixelCount);
        accum.download(texels.data(), texels.size() * sizeof(gpu::AccumTexel));
        Image img;
        img.width = options.width;
        img.height = options.height;
        auto addLayer = [&](std::vector<std::string> names, auto&& value) {
            ImageLayer layer;
            layer.channelNames = std::move(names);
            const std::size_t channels = layer.channelNames.size();
            layer.pixels.resize(pixelCount * channels);
            for (std::size_t i = 0; i < pixelCount; ++i) {
                const glm::vec4 v = value(texels[i]);
                for (std::size_t c = 0; c < channels; ++c) layer.pixels[i * channels + c] = v[int(c)];
            }
            img.layers.push_back(std::move(layer));
        };
        addLayer({"R", "G", "B", "A"}, [](const gpu::AccumTexel& t) { return t.beauty; });
        for (Aov aov : options.aovs) {
            switch (aov) {
                case Aov::Albedo:
                    addLayer({"albedo.R", "albedo.G", "albedo.B"},
                             [](const gpu::AccumTexel& t) { return t.albedoDepth; });
                    break;
                case Aov::Normal:
                    addLayer({"normal.X", "normal.Y", "normal.Z"},
                             [](const gpu::AccumTexel& t) { return t.normalMotionX; });
                    break;
                case Aov::Depth:
                    addLayer({"depth.Z"}, [](const gpu::AccumTexel& t) { return glm::vec4(t.albedoDepth.w); });
                    break;
                case Aov::Position:
                    addLayer({"position.X", "position.Y", "position.Z"},
                             [](const gpu::AccumTexel& t) { return t.positionMotionY; });
                    break;
                case Aov::Motion:
                    addLayer({"motion.X", "motion.Y"}, [](const gpu::AccumTexel& t) {
                        return glm::vec4(t.normalMotionX.w, t.positionMotionY.w, 0.0f, 0.0f);
                    });
                    break;
            }
        }
        return img;
    }

    vk::Context& context;
    StartupMark startupMark;
    RenderOptions options;
    std::string sceneName;
    Camera camera;
    std::optional<Environment> defaultEnvironment;  // the studio, for a scene that brings no light
    std::string environmentName;                    // the environment in use, described ("" for none)
    GpuScene gpuScene;
    std::vector<std::string> warnings;
    std::size_t pixelCount;
    vk::Buffer frame, gbuffer, albedo, stats, accum;
    std::unique_ptr<frame::FramePipeline> modePipeline;  // the mode's buffers and passes
    passes::GBufferPass gbufferPass;
    passes::AccumulatePass accumulatePass;
    std::uint32_t randomIndex = 0;  // firstSample + rounds rendered so far, over every frame
    std::uint32_t accumulated = 0;  // rounds in the running average (--accumulate)
    glm::mat4 previousWorldToClip{1.0f};
    glm::mat4 initialWorldFromCamera{1.0f};
    glm::vec3 orbitCentre{0.0f};
    vk::CommandSequence sequence;
    vk::PassTimer timer;
    gpu::TileDispatch dispatch{};
    std::uint32_t frameIndex = 0;
    FrameStatistics statistics;
    StartupStatistics startup;
    bool rendered = false;
};

Renderer::Renderer(Engine& engine, const Scene& scene, const RenderOptions& options)
    : impl_(std::make_unique<Impl>(engine, scene, options)) {}
Renderer::~Renderer() = default;
void Renderer::renderFrame(const Progress& progress) { impl_->renderFrame(progress); }
Image Renderer::image() const { return impl_->image(); }
const FrameStatistics& Renderer::statistics() const { return impl_->statistics; }
const StartupStatistics& Renderer::startupStatistics() const { return impl_->startup; }
const std::vector<std::string>& Renderer::warnings() const { return impl_->warnings; }
const Camera& Renderer::camera() const { return impl_->camera; }

ImageMetadata Renderer::metadata() const {
    ImageMetadata m;
    m.software = versionString();
    m.scene = impl_->sceneName;
    m.seed = impl_->options.seed;
    m.samplesPerPixel = impl_->options.samplesPerPixel;
    m.renderTimeSeconds = impl_->statistics.wallSeconds;
    m.worldToCamera = glm::inverse(impl_->camera.worldFromCamera);
    m.worldToNDC = impl_->worldToClip();
    m.extra["camera"] = impl_->camera.name;
    m.extra["device"] = impl_->context.info().name;
    m.extra["mode"] = modeName(impl_->options.mode);
    if (impl_->defaultEnvironment) m.extra["lighting"] = "default studio environment (the scene brings no light)";
    if (!impl_->environmentName.empty()) m.extra["environment"] = impl_->environmentName;
    impl_->modePipeline->describe(m, impl_->frameIndex);
    return m;
}

SceneStatistics Renderer::sceneStatistics() const {
    const GpuScene& scene = impl_->gpuScene;
    return {scene.triangleCount(), scene.nodeCount(), scene.bvhDepth(), scene.bvhBuildSeconds()};
}

std::vector<BufferInfo> Renderer::buffers() const {
    std::vector<BufferInfo> list;
    for (const vk::Binding& b : impl_->gpuScene.bindings(0)) list.push_back({b.buffer->name(), b.buffer->size()});
    for (const vk::Buffer* b : {&impl_->frame, &impl_->gbuffer, &impl_->albedo, &impl_->stats, &impl_->accum})
        list.push_back({b->name(), b->size()});
    impl_->modePipeline->listBuffers(list);
    return list;
}

}  // namespace huygens
