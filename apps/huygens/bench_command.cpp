// `huygens bench --traversal`: BVH traversal throughput on the device, in Mrays/s, for
// primary and incoherent secondary rays, with Embree 3 on the same rays when built in.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <thread>

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "commands.hpp"
#include "huygens/huygens.hpp"
#include "scene/gpu_scene.hpp"
#include "scene/trace_kernel.hpp"
#include "frame_bench.hpp"
#include "traversal_bench.hpp"
#include "vk/context.hpp"

namespace huygens::cli {

Scene makeTraversalScene(int targetTriangles) {
    Scene scene;
    scene.name = "bench-terrain-spheres";
    scene.materials.push_back(Material{});
    scene.materials[0].metallicFactor = 0.0f;
    auto addTriangle = [&](glm::vec3 a, glm::vec3 b, glm::vec3 c) {
        const auto base = static_cast<std::uint32_t>(scene.vertices.size());
        const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
        for (glm::vec3 p : {a, b, c}) scene.vertices.push_back({p, n, glm::vec2(0.0f)});
        scene.triangles.push_back({base, base + 1, base + 2});
        scene.triangleMaterial.push_back(0);
    };
    // Terrain: half of the budget.
    const int side = int(std::sqrt(targetTriangles / 4.0));
    auto height = [](float x, float z) { return 0.3f * std::sin(3.1f * x) * std::cos(2.3f * z) + 0.1f * std::sin(17.0f * x * z); };
    for (int j = 0; j < side; ++j)
        for (int i = 0; i < side; ++i) {
            const float x0 = -5.0f + 10.0f * i / side, x1 = -5.0f + 10.0f * (i + 1) / side;
            const float z0 = -5.0f + 10.0f * j / side, z1 = -5.0f + 10.0f * (j + 1) / side;
            const glm::vec3 a{x0, height(x0, z0), z0}, b{x1, height(x1, z0), z0};
            const glm::vec3 c{x1, height(x1, z1), z1}, d{x0, height(x0, z1), z1};
            addTriangle(a, d, c);
            addTriangle(a, c, b);
        }
    // Spheres: UV spheres of 32x16 quads, on a grid above the terrain.
    const int spheres = std::max(1, (targetTriangles - int(scene.triangles.size())) / (32 * 16 * 2));
    const int grid = int(std::ceil(std::sqrt(double(spheres))));
    for (int s = 0; s < spheres; ++s) {
        const glm::vec3 center{-4.0f + 8.0f * (s % grid + 0.5f) / grid, 0.8f, -4.0f + 8.0f * (s / grid + 0.5f) / grid};
        const float radius = 3.0f / grid;
        auto point = [&](int u, int v) {
            const float phi = glm::two_pi<float>() * u / 32, theta = glm::pi<float>() * v / 16;
            return center + radius * glm::vec3(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
        };
        for (int v = 0; v < 16; ++v)
            for (int u = 0; u < 32; ++u) {
                addTriangle(point(u, v), point(u + 1, v), point(u + 1, v + 1));
                addTriangle(point(u, v), point(u + 1, v + 1), point(u, v + 1));
            }
    }
    scene.finalize();
    return scene;
}

namespace {

struct BenchArgs {
    bool traversal = false;
    bool tiles = false;
    int width = 512;
    int height = 512;
    int triangles = 100000;
    int repeats = 3;
    int threads = 0;  // Embree threads; 0 = hardware concurrency
    std::string scene;  // a scene: the frame benchmark
    bool frame = false;
    bool specialization = false;
    bool gratingConnections = false;
    DeviceOptions device;
};

RaySet primaryRays(const Scene& scene, int width, int height) {
    const Camera camera = scene.framingCamera(float(width) / float(height));
    const glm::mat4 look = glm::inverse(glm::lookAt(glm::vec3(0.0f, 4.0f, 7.5f), glm::vec3(0.0f, 0.0f, 0.0f), glm::vec3(0, 1, 0)));
    const float tanY = std::tan(0.5f * camera.yfov), tanX = tanY * width / height;
    RaySet set{{}, "primary"};
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const glm::vec2 ndc{2.0f * (x + 0.5f) / width - 1.0f, 2.0f * (y + 0.5f) / height - 1.0f};
            const glm::vec3 d = glm::normalize(glm::mat3(look) * glm::vec3(ndc.x * tanX, -ndc.y * tanY, -1.0f));
            set.rays.push_back({glm::vec3(look[3]), 1e30f, d, 0u});
        }
    return set;
}

// From each primary hit, one ray in a uniformly random direction of the upper hemisphere.
RaySet secondaryRays(const RaySet& primary, const std::vector<gpu::TraceResult>& hits) {
    RaySet set{{}, "secondary"};
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
    for (std::size_t i = 0; i < hits.size(); ++i) {
        if (hits[i].triangle == gpu::kInvalidIndex) continue;
        const gpu::TraceRay& r = primary.rays[i];
        const glm::vec3 p = r.origin + hits[i].t * r.direction;
        const float z = uniform(rng), phi = glm::two_pi<float>() * uniform(rng);
        const float s = std::sqrt(std::max(0.0f, 1.0f - z * z));
        glm::vec3 d{s * std::cos(phi), z, s * std::sin(phi)};  // upper hemisphere (+Y)
        set.rays.push_back({p + 1e-3f * glm::vec3(0, 1, 0) - 1e-3f * r.direction, 1e30f, d, 0u});
    }
    return set;
}

struct GpuTraceResult {
    double mraysPerSecond = 0.0;  // from GPU timestamps, best of the repeats
    std::vector<gpu::TraceResult> hits;
};

GpuTraceResult traceOnDevice(vk::Context& context, const GpuScene& scene, const RaySet& set, int repeats) {
    TraceKernel kernel(context, scene);
    TraceKernel::Run run = kernel.trace(set.rays, repeats);
    for (const auto& h : run.results)
        if (h.truncated) throw Error("bench: a ray ran out of the traversal budget");
    return {set.rays.size() / (run.bestMilliseconds * 1e-3) * 1e-6, std::move(run.results)};
}

// G-buffer pass time with scan-order vs interleaved workgroup→tile mapping, on a view
// whose upper half is empty sky (the case lavapipe's contiguous thread blocks handle worst).
void benchTiles(Engine& engine, const BenchArgs& args) {
    Scene scene = makeTraversalScene(args.triangles);
    Camera horizon;
    horizon.name = "horizon";
    horizon.worldFromCamera = glm::inverse(glm::lookAt(glm::vec3(0.0f, 0.6f, 6.0f), glm::vec3(0.0f, 0.6f, 0.0f), glm::vec3(0, 1, 0)));
    horizon.yfov = 0.9f;
    scene.cameras.push_back(horizon);
    std::printf("tile mapping: %zu triangles, %dx%d, 8 spp, upper half sky\n", scene.triangles.size(), args.width, args.height);
    double ms[2] = {0.0, 0.0};
    for (int repeat = 0; repeat < args.repeats; ++repeat) {
        for (int interleave = 0; interleave < 2; ++interleave) {
            RenderOptions options;
            options.width = args.width;
            options.height = args.height;
            options.samplesPerPixel = 8;
            options.interleaveTiles = interleave == 1;
            Renderer renderer(engine, scene, options);
            renderer.renderFrame();
            for (const PassTiming& t : renderer.statistics().passes)
                if (t.pass == "gbuffer") ms[interleave] = repeat == 0 ? t.milliseconds : std::min(ms[interleave], t.milliseconds);
        }
    }
    std::printf("gbuffer pass, scan order   %8.2f ms\n", ms[0]);
    std::printf("gbuffer pass, interleaved  %8.2f ms\n", ms[1]);
    std::printf("speed-up                   %8.2fx\n", ms[0] / ms[1]);
}

int runBench(const BenchArgs& args) {
    const bool pairs = args.specialization || args.gratingConnections;
    const bool frames = !pairs && (args.frame || !args.scene.empty());
    if (!args.traversal && !args.tiles && !frames && !pairs) {
        std::fprintf(stderr, "huygens: error: choose a benchmark: a scene (frame passes), --frame, --specialization, "
                             "--grating-connections, --traversal or --tiles\n");
        return 1;
    }
    Engine engine(args.device.engineOptions());
    if (frames) benchFrames(engine, {args.scene, args.width, args.height, args.repeats});
    if (args.specialization) benchSpecialization(engine, {args.scene, args.width, args.height, args.repeats});
    if (args.gratingConnections) benchGratingConnections(engine, {args.scene, args.width, args.height, args.repeats});
    if (args.tiles) benchTiles(engine, args);
    if (!args.traversal) return validationStatus(engine, 0);
    if (frames) std::printf("\n");
    vk::Context& context = engine.context();
    const Scene scene = makeTraversalScene(args.triangles);
    const auto buildStart = std::chrono::steady_clock::now();
    const GpuScene gpuScene(context, scene);
    const double buildSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - buildStart).count();
    std::printf("traversal benchmark: %zu triangles, BVH %u nodes (depth %u), build+upload %.2fs, device %s\n",
                scene.triangles.size(), gpuScene.nodeCount(), gpuScene.bvhDepth(), buildSeconds,
                engine.device().name.c_str());
    const RaySet primary = primaryRays(scene, args.width, args.height);
    const GpuTraceResult primaryResult = traceOnDevice(context, gpuScene, primary, args.repeats);
    const RaySet secondary = secondaryRays(primary, primaryResult.hits);
    const GpuTraceResult secondaryResult = traceOnDevice(context, gpuScene, secondary, args.repeats);
    std::printf("%-10s %10s %14s %6s", "rays", "count", "huygens Mray/s", "steps");
#ifdef HUYGENS_HAVE_EMBREE
    const int threads = args.threads > 0 ? args.threads : int(std::max(1u, std::thread::hardware_concurrency()));
    std::printf(" %14s %8s", "embree Mray/s", "ratio");
#endif
    std::printf("\n");
    for (const auto& [set, result] : {std::pair{&primary, &primaryResult}, std::pair{&secondary, &secondaryResult}}) {
        double steps = 0.0;
        for (const auto& h : result->hits) steps += h.steps;
        std::printf("%-10s %10zu %14.2f %6.1f", set->name, set->rays.size(), result->mraysPerSecond,
                    steps / double(result->hits.size()));
#ifdef HUYGENS_HAVE_EMBREE
        std::vector<float> embreeT;
        const double embree = embreeMraysPerSecond(scene, *set, threads, embreeT);
        std::size_t disagree = 0;
        for (std::size_t i = 0; i < embreeT.size(); ++i) {
            const bool gpuHit = result->hits[i].triangle != gpu::kInvalidIndex;
            const bool embreeHit = std::isfinite(embreeT[i]);
            if (gpuHit != embreeHit || (gpuHit && std::abs(result->hits[i].t - embreeT[i]) > 1e-3f * embreeT[i])) ++disagree;
        }
        std::printf(" %14.2f %8.2f   (%d threads; %zu rays disagree)", embree, result->mraysPerSecond / embree, threads,
                    disagree);
#endif
        std::printf("\n");
    }
#ifndef HUYGENS_HAVE_EMBREE
    std::printf("(built without Embree: install libembree-dev and rebuild to compare)\n");
#endif
    return validationStatus(engine, 0);
}

}  // namespace

Command addBenchCommand(CLI::App& app) {
    auto args = std::make_shared<BenchArgs>();
    CLI::App* cmd = app.add_subcommand("bench", "Benchmarks (GPU timestamps); see docs/performance.md");
    cmd->add_option("scene", args->scene, "Frame benchmark of this scene (file or builtin:NAME): per-pass times of plt "
                                          "1 and 2 spp and spatiotemporal 1 spp, buffer bytes, ratios");
    cmd->add_flag("--frame", args->frame, "Frame benchmark of the default scene");
    cmd->add_flag("--specialization", args->specialization,
                  "plt frame of the scene (default: the default scene) with pipelines specialized for its features "
                  "vs one with every feature");
    cmd->add_flag("--grating-connections", args->gratingConnections,
                  "plt frame of the scene (default: the default scene) with and without the grating connections");
    cmd->add_flag("--traversal", args->traversal, "BVH traversal throughput, primary and secondary rays");
    cmd->add_flag("--tiles", args->tiles, "G-buffer time with scan-order vs interleaved workgroup tiles");
    cmd->add_option("--width", args->width, "Image width (frame) / primary ray grid width")->check(CLI::Range(1, 8192))->capture_default_str();
    cmd->add_option("--height", args->height, "Image height (frame) / primary ray grid height")->check(CLI::Range(1, 8192))->capture_default_str();
    cmd->add_option("--triangles", args->triangles, "Scene size")->check(CLI::Range(1000, 10000000))->capture_default_str();
    cmd->add_option("--repeats", args->repeats, "Timed repeats (best is reported)")->check(CLI::Range(1, 100))->capture_default_str();
    cmd->add_option("--threads", args->threads, "Embree threads (default: all cores)")->check(CLI::NonNegativeNumber);
    args->device.add(*cmd);
    return [cmd, args]() -> int { return cmd->parsed() ? runBench(*args) : 0; };
}

}  // namespace huygens::cli
