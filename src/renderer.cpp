#include "huygens/renderer.hpp"

#include <chrono>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "huygens/error.hpp"
#include "passes/accumulate_pass.hpp"
#include "passes/gbuffer_pass.hpp"
#include "passes/plt_passes.hpp"
#include "scene/gpu_scene.hpp"
#include "shared/plt_layout.h"
#include "vk/commands.hpp"
#include "vk/context.hpp"
#include "vk/timer.hpp"
#include "vk/workgroups.hpp"

namespace huygens {

const char* aovName(Aov aov) {
    switch (aov) {
        case Aov::Albedo: return "albedo";
        case Aov::Normal: return "normal";
        case Aov::Depth: return "depth";
        case Aov::Position: return "position";
        case Aov::Motion: return "motion";
    }
    return "?";
}

const char* modeName(Mode mode) { return mode == Mode::Plt ? "plt" : "preview"; }

std::optional<Mode> parseMode(const std::string& name) {
    for (Mode mode : {Mode::Preview, Mode::Plt})
        if (name == modeName(mode)) return mode;
    return std::nullopt;
}

std::optional<Aov> parseAov(const std::string& name) {
    for (Aov aov : {Aov::Albedo, Aov::Normal, Aov::Depth, Aov::Position, Aov::Motion})
        if (name == aovName(aov)) return aov;
    return std::nullopt;
}

void RenderOptions::validate() const {
    constexpr int kMaxSide = 16384;
    if (width <= 0 || height <= 0)
        throw InputError("image size " + std::to_string(width) + "x" + std::to_string(height) + " must be positive");
    if (width > kMaxSide || height > kMaxSide)
        throw InputError("image size " + std::to_string(width) + "x" + std::to_string(height) + " exceeds " +
                         std::to_string(kMaxSide) + " pixels per side");
    if (samplesPerPixel <= 0) throw InputError("--spp " + std::to_string(samplesPerPixel) + " must be at least 1");
    if (samplesPerPixel > (1 << 24)) throw InputError("--spp " + std::to_string(samplesPerPixel) + " is absurd");
    if (maxDepth < 0 || maxDepth > int(gpu::kMaxPathVertices))
        throw InputError("--max-depth " + std::to_string(maxDepth) + " must be in 0.." +
                         std::to_string(gpu::kMaxPathVertices));
    if (tileSize < int(gpu::kTileSize) || tileSize > 4096 || tileSize % int(gpu::kTileSize) != 0)
        throw InputError("--tile " + std::to_string(tileSize) + " must be a multiple of " +
                         std::to_string(gpu::kTileSize) + " in " + std::to_string(gpu::kTileSize) + "..4096");
    if (polarizer && !(polarizer->strength >= 0.0f && polarizer->strength <= 1.0f))
        throw InputError("--polarizer-strength " + std::to_string(polarizer->strength) + " must be in [0, 1]");
    if (polarizer && !std::isfinite(polarizer->angle_deg))
        throw InputError("--polarizer angle must be a finite number of degrees");
}

struct Renderer::Impl {
    Impl(Engine& engine, const Scene& scene, const RenderOptions& opts)
        : context(engine.context()), options((opts.validate(), opts)), sceneName(scene.name),
          camera(scene.selectCamera(opts.camera, float(opts.width) / float(opts.height))),
          gpuScene(context, scene),
          pixelCount(std::size_t(opts.width) * std::size_t(opts.height)),
          frame(context, "frame constants", sizeof(gpu::FrameConstants), vk::MemoryUse::Upload),
          gbuffer(context, "gbuffer", pixelCount * sizeof(gpu::GBufferTexel)),
          albedo(context, "albedo", pixelCount * sizeof(glm::vec4)),
          stats(context, "frame stats", sizeof(gpu::FrameStats), vk::MemoryUse::Readback),
          accum(context, "accumulation", pixelCount * sizeof(gpu::AccumTexel)),
          radiance(context, "plt radiance", opts.mode == Mode::Plt ? pixelCount * sizeof(glm::vec4) : sizeof(glm::vec4)),
          gbufferPass(context, {&frame, &gpuScene}, {&gbuffer, &albedo, &stats}),
          accumulatePass(context, {&frame, &gbuffer, &albedo, &radiance, &gpuScene}, &accum),
          sequence(context), timer(context) {
        dispatch = vk::tileDispatch(opts.width, opts.height, opts.interleaveTiles);
        uploadFrameConstants();
        if (opts.mode == Mode::Plt) createPlt();
    }

    // The PLT passes and their tile-sized path buffers.
    void createPlt() {
        const std::size_t side = std::size_t(options.tileSize);
        const std::size_t tilePixels = std::min(side * side, pixelCount);
        pathVertices = vk::Buffer(context, "plt path vertices", tilePixels * gpu::kPathSlots * sizeof(gpu::PathVertex));
        pathCounts = vk::Buffer(context, "plt path vertex counts", tilePixels * sizeof(std::uint32_t));
        const passes::PathBuffers paths{&pathVertices, &pathCounts};
        samplePass = std::make_unique<passes::SamplePass>(context, &frame, &gbuffer, paths, &stats, gpuScene);
        solvePass = std::make_unique<passes::SolvePass>(context, &frame, &gbuffer, paths, &stats, &radiance, gpuScene);
    }

    // One dispatch round of sample + solve over every tile of the image.
    void recordPlt(const passes::RecordContext& rc, std::uint32_t round, std::uint32_t rounds) {
        gpu::TilePush tile{};
        tile.sampleIndex = round;
        tile.sampleCount = rounds;
        tile.maxDepth = std::uint32_t(options.maxDepth);
        tile.emissiveCount = gpuScene.emissiveCount();
        tile.lightCount = gpuScene.lightCount();
        if (options.polarizer) {
            tile.polarizer = 1;
            tile.polarizerAngle_rad = glm::radians(options.polarizer->angle_deg);
            tile.polarizerStrength = options.polarizer->strength;
        }
        const auto side = std::uint32_t(options.tileSize);
        for (std::uint32_t y = 0; y < std::uint32_t(options.height); y += side)
            for (std::uint32_t x = 0; x < std::uint32_t(options.width); x += side) {
                // Tiles reuse the path buffers: the barrier orders them.
                tile.origin = {x, y};
                tile.size = {std::min(side, std::uint32_t(options.width) - x), std::min(side, std::uint32_t(options.height) - y)};
                samplePass->record(rc, tile);
                vk::computeBarrier(rc.commands);
                solvePass->record(rc, tile);
                vk::computeBarrier(rc.commands);
            }
    }

    glm::mat4 projection() const {
        const float aspect = float(options.width) / float(options.height);
        const float zfar = camera.zfar > camera.znear ? camera.zfar : 1e6f;
        return glm::perspective(camera.yfov, aspect, camera.znear, zfar);
    }
    glm::mat4 worldToClip() const { return projection() * glm::inverse(camera.worldFromCamera); }

    void uploadFrameConstants() {
        gpu::FrameConstants constants{};
        constants.worldFromCamera = camera.worldFromCamera;
        constants.prevWorldToClip = worldToClip();  // static camera: the previous frame is this one
        const float tanHalfY = std::tan(0.5f * camera.yfov);
        constants.tanHalfFov = {tanHalfY * float(options.width) / float(options.height), tanHalfY};
        constants.frameIndex = frameIndex;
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
        for (int round = 0; round < rounds; ++round) {
            // One sample per dispatch round: no sample loop inside an invocation.
            const bool plt = options.mode == Mode::Plt;
            const gpu::SamplePush push{std::uint32_t(round), std::uint32_t(rounds), plt ? 1u : 0u, 0};
            VkCommandBuffer commands = sequence.begin();
            timer.reset(commands);
            const passes::RecordContext rc{commands, &timer};
            gbufferPass.record(rc, dispatch, push);
            vk::computeBarrier(commands);
            if (plt) recordPlt(rc, std::uint32_t(round), std::uint32_t(rounds));
            accumulatePass.record(rc, dispatch, push);
            vk::computeBarrier(commands);
            sequence.submitAndWait();
            timer.collect();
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
                    addLayer({"albedo.R", "albedo.G", "albedo.B"}, [](const gpu::AccumTexel& t) { return t.albedo; });
                    break;
                case Aov::Normal:
                    addLayer({"normal.X", "normal.Y", "normal.Z"}, [](const gpu::AccumTexel& t) { return t.normal; });
                    break;
                case Aov::Depth:
                    addLayer({"depth.Z"}, [](const gpu::AccumTexel& t) { return glm::vec4(t.depthMotion.x); });
                    break;
                case Aov::Position:
                    addLayer({"position.X", "position.Y", "position.Z"},
                             [](const gpu::AccumTexel& t) { return t.position; });
                    break;
                case Aov::Motion:
                    addLayer({"motion.X", "motion.Y"}, [](const gpu::AccumTexel& t) {
                        return glm::vec4(t.depthMotion.y, t.depthMotion.z, 0.0f, 0.0f);
                    });
                    break;
            }
        }
        return img;
    }

    vk::Context& context;
    RenderOptions options;
    std::string sceneName;
    Camera camera;
    GpuScene gpuScene;
    std::size_t pixelCount;
    vk::Buffer frame, gbuffer, albedo, stats, accum, radiance;
    vk::Buffer pathVertices, pathCounts;  // PLT only
    passes::GBufferPass gbufferPass;
    passes::AccumulatePass accumulatePass;
    std::unique_ptr<passes::SamplePass> samplePass;  // PLT only
    std::unique_ptr<passes::SolvePass> solvePass;
    vk::CommandSequence sequence;
    vk::PassTimer timer;
    gpu::TileDispatch dispatch{};
    std::uint32_t frameIndex = 0;
    FrameStatistics statistics;
    bool rendered = false;
};

Renderer::Renderer(Engine& engine, const Scene& scene, const RenderOptions& options)
    : impl_(std::make_unique<Impl>(engine, scene, options)) {}
Renderer::~Renderer() = default;
void Renderer::renderFrame(const Progress& progress) { impl_->renderFrame(progress); }
Image Renderer::image() const { return impl_->image(); }
const FrameStatistics& Renderer::statistics() const { return impl_->statistics; }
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
    if (impl_->options.mode == Mode::Plt) {
        m.extra["maxDepth"] = std::to_string(impl_->options.maxDepth);
        if (impl_->options.polarizer)
            m.extra["polarizer"] = std::to_string(impl_->options.polarizer->angle_deg) + " deg, strength " +
                                   std::to_string(impl_->options.polarizer->strength);
    }
    return m;
}

std::vector<BufferInfo> Renderer::buffers() const {
    std::vector<BufferInfo> list;
    for (const vk::Buffer* b : impl_->gpuScene.allBuffers()) list.push_back({b->name(), b->size()});
    for (const vk::Buffer* b : {&impl_->frame, &impl_->gbuffer, &impl_->albedo, &impl_->stats, &impl_->accum,
                                &impl_->radiance, &impl_->pathVertices, &impl_->pathCounts})
        if (*b) list.push_back({b->name(), b->size()});
    return list;
}

}  // namespace huygens
