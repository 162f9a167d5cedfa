// huygens-traversal-bench: BVH traversal throughput on the device, in Mrays/s, for
// primary and incoherent secondary rays, with Embree 3 on the same rays when built in.
// An internal benchmark (it drives the library's GpuScene and the bvh_trace test
// kernel directly), built beside the CLI and not installed.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <thread>

#include <CLI/CLI.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "engine_impl.hpp"
#include "huygens/huygens.hpp"
#include "scene/gpu_scene.hpp"
#include "testing/trace_kernel.hpp"
#include "traversal_bench.hpp"
#include "traversal_scene.hpp"

namespace huygens::bench {
namespace {

struct Args {
    int width = 512;
    int height = 512;
    int triangles = 100000;
    int repeats = 3;
    int threads = 0;  // Embree threads; 0 = hardware concurrency
    int device = -1;
    bool validation = false;
};

RaySet primaryRays(const Scene& scene, int width, int height) {
    const Camera camera = scene.framingCamera(float(width) / float(height));
    const glm::mat4 look =
        glm::inverse(glm::lookAt(glm::vec3(0.0f, 4.0f, 7.5f), glm::vec3(0.0f, 0.0f, 0.0f), glm::vec3(0, 1, 0)));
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

int run(const Args& args) {
    EngineOptions options = EngineOptions::fromEnvironment();
    if (args.device >= 0) options.device = args.device;
    if (args.validation) options.validation = Validation::On;
    Engine engine(options);
    vk::Context& context = contextOf(engine);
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
            if (gpuHit != embreeHit || (gpuHit && std::abs(result->hits[i].t - embreeT[i]) > 1e-3f * embreeT[i]))
                ++disagree;
        }
        std::printf(" %14.2f %8.2f   (%d threads; %zu rays disagree)", embree, result->mraysPerSecond / embree, threads,
                    disagree);
#endif
        std::printf("\n");
    }
#ifndef HUYGENS_HAVE_EMBREE
    std::printf("(built without Embree: install libembree-dev and rebuild to compare)\n");
#endif
    if (!engine.validationMessages().empty()) {
        std::fprintf(stderr, "huygens-traversal-bench: error: %zu Vulkan validation message(s)\n",
                     engine.validationMessages().size());
        return 3;
    }
    return 0;
}

}  // namespace
}  // namespace huygens::bench

int main(int argc, char** argv) {
    huygens::bench::Args args;
    CLI::App app{"huygens-traversal-bench: BVH traversal throughput (GPU timestamps) vs Embree 3",
                 "huygens-traversal-bench"};
    app.add_option("--width", args.width, "Primary ray grid width")->check(CLI::Range(1, 8192))->capture_default_str();
    app.add_option("--height", args.height, "Primary ray grid height")
        ->check(CLI::Range(1, 8192))
        ->capture_default_str();
    app.add_option("--triangles", args.triangles, "Scene size")
        ->check(CLI::Range(1000, 10000000))
        ->capture_default_str();
    app.add_option("--repeats", args.repeats, "Timed repeats (best is reported)")
        ->check(CLI::Range(1, 100))
        ->capture_default_str();
    app.add_option("--threads", args.threads, "Embree threads (default: all cores)")->check(CLI::NonNegativeNumber);
    app.add_option("--device", args.device, "Vulkan device index from `huygens devices` (default: best)")
        ->check(CLI::NonNegativeNumber);
    app.add_flag("--validation", args.validation, "Enable VK_LAYER_KHRONOS_validation; any message exits 3");
    CLI11_PARSE(app, argc, argv);
    try {
        return huygens::bench::run(args);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "huygens-traversal-bench: error: %s\n", e.what());
        return 1;
    }
}
