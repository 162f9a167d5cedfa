// `huygens bench`: per-pass frame times of a scene (frame_bench.cpp) and the g-buffer's
// workgroup-to-tile mapping (--tiles). BVH traversal: huygens-traversal-bench.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <thread>

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "commands.hpp"
#include "frame_bench.hpp"
#include "huygens/huygens.hpp"
#include "traversal_scene.hpp"

namespace huygens::cli {

namespace {

struct BenchArgs {
    bool tiles = false;
    int width = 512;
    int height = 512;
    int triangles = 100000;
    int repeats = 3;
    std::string scene;  // a scene: the frame benchmark
    bool frame = false;
    bool specialization = false;
    bool gratingConnections = false;
    int soakFrames = 0;
    bool startup = false;
    std::string startupMode = "plt";
    DeviceOptions device;
};

// G-buffer pass time with scan-order vs interleaved workgroup→tile mapping, on a view
// whose upper half is empty sky (the case lavapipe's contiguous thread blocks handle worst).
void benchTiles(Engine& engine, const BenchArgs& args) {
    Scene scene = bench::makeTraversalScene(args.triangles);
    Camera horizon;
    horizon.name = "horizon";
    horizon.worldFromCamera =
        glm::inverse(glm::lookAt(glm::vec3(0.0f, 0.6f, 6.0f), glm::vec3(0.0f, 0.6f, 0.0f), glm::vec3(0, 1, 0)));
    horizon.yfov = 0.9f;
    scene.cameras.push_back(horizon);
    std::printf("tile mapping: %zu triangles, %dx%d, 8 spp, upper half sky\n", scene.triangles.size(), args.width,
                args.height);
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
                if (t.pass == "gbuffer")
                    ms[interleave] = repeat == 0 ? t.milliseconds : std::min(ms[interleave], t.milliseconds);
        }
    }
    std::printf("gbuffer pass, scan order   %8.2f ms\n", ms[0]);
    std::printf("gbuffer pass, interleaved  %8.2f ms\n", ms[1]);
    std::printf("speed-up                   %8.2fx\n", ms[0] / ms[1]);
}

int runBench(const BenchArgs& args) {
    const bool pairs = args.specialization || args.gratingConnections;
    const bool soak = args.soakFrames > 0;
    const bool frames = !pairs && !soak && !args.startup && (args.frame || !args.scene.empty());
    if (!args.tiles && !frames && !pairs && !soak && !args.startup) {
        std::fprintf(stderr,
                     "huygens: error: choose a benchmark: a scene (frame passes), --frame, --specialization, "
                     "--grating-connections, --soak FRAMES, --startup or --tiles (BVH traversal: "
                     "huygens-traversal-bench)\n");
        return 1;
    }
    const auto engineStart = std::chrono::steady_clock::now();
    Engine engine(args.device.engineOptions());
    const double engineSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - engineStart).count();
    if (args.startup)
        benchStartup(engine, {args.scene, args.width, args.height, 1}, *parseMode(args.startupMode), engineSeconds);
    if (frames) benchFrames(engine, {args.scene, args.width, args.height, args.repeats});
    if (args.specialization) benchSpecialization(engine, {args.scene, args.width, args.height, args.repeats});
    if (args.gratingConnections) benchGratingConnections(engine, {args.scene, args.width, args.height, args.repeats});
    if (args.tiles) benchTiles(engine, args);
    const int soakStatus = soak ? benchSoak(engine, {args.scene, args.width, args.height, 1}, args.soakFrames) : 0;
    return validationStatus(engine, soakStatus);
}

}  // namespace

Command addBenchCommand(CLI::App& app) {
    auto args = std::make_shared<BenchArgs>();
    CLI::App* cmd = app.add_subcommand("bench", "Benchmarks (GPU timestamps); see docs/performance.md");
    cmd->add_option("scene", args->scene,
                    "Frame benchmark of this scene (file or builtin:NAME): per-pass times of plt "
                    "1 and 2 spp and spatiotemporal 1 spp (pairwise MIS, and 1/Z), buffer bytes, ratios");
    cmd->add_flag("--frame", args->frame, "Frame benchmark of the default scene");
    cmd->add_flag("--specialization", args->specialization,
                  "plt frame of the scene (default: the default scene) with pipelines specialized for its features "
                  "vs one with every feature");
    cmd->add_flag("--grating-connections", args->gratingConnections,
                  "plt frame of the scene (default: the default scene) with and without the grating connections");
    cmd->add_flag("--startup", args->startup,
                  "Start-up of a render of the scene (default: the default scene; plt unless --startup-mode): "
                  "engine, scene load, each "
                  "pipeline, first frame (host wall time; use a small --width/--height)");
    cmd->add_option("--startup-mode", args->startupMode, "Mode of the --startup render")
        ->check(CLI::IsMember({"preview", "plt", "temporal", "spatiotemporal"}))
        ->capture_default_str();
    cmd->add_flag("--tiles", args->tiles, "G-buffer time with scan-order vs interleaved workgroup tiles");
    cmd->add_option("--soak", args->soakFrames,
                    "Soak: this many spatiotemporal frames of the scene with the camera orbiting; reports NaN/Inf "
                    "pixels, invalid beams, resident memory and mean luminance (exit 4 on any bad frame)")
        ->check(CLI::Range(1, 1000000));
    cmd->add_option("--width", args->width, "Image width (frame) / primary ray grid width")
        ->check(CLI::Range(1, 8192))
        ->capture_default_str();
    cmd->add_option("--height", args->height, "Image height (frame) / primary ray grid height")
        ->check(CLI::Range(1, 8192))
        ->capture_default_str();
    cmd->add_option("--triangles", args->triangles, "Scene size")
        ->check(CLI::Range(1000, 10000000))
        ->capture_default_str();
    cmd->add_option("--repeats", args->repeats, "Timed repeats (best is reported)")
        ->check(CLI::Range(1, 100))
        ->capture_default_str();
    args->device.add(*cmd);
    return [cmd, args]() -> int { return cmd->parsed() ? runBench(*args) : 0; };
}

}  // namespace huygens::cli
