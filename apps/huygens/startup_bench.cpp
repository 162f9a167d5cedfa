// `huygens bench --startup [SCENE]`: where the seconds before a small render's first
// image go — the engine, the scene's load, the Renderer (buffers, upload, and each
// pipeline, which lavapipe compiles or fetches from Mesa's cache when it is made) and
// the first frame (docs/performance.md "Start-up").
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <thread>

#include "frame_bench.hpp"
#include "huygens/huygens.hpp"
#include "render_args.hpp"

namespace huygens::cli {

void benchStartup(Engine& engine, const FrameBenchArgs& args, Mode mode, double engineSeconds) {
    using Clock = std::chrono::steady_clock;
    const auto since = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
    const auto loadStart = Clock::now();
    const Scene scene = loadSceneFile(args.scene);
    const double loadSeconds = since(loadStart);
    RenderOptions options;
    options.width = args.width;
    options.height = args.height;
    options.mode = mode;
    Renderer renderer(engine, scene, options);
    const StartupStatistics& startup = renderer.startupStatistics();
    const auto frameStart = Clock::now();
    renderer.renderFrame();
    const double frameSeconds = since(frameStart);
    std::printf("start-up: %s, %s 1 spp %dx%d, device %s (host wall time)\n", scene.name.c_str(), modeName(mode),
                args.width, args.height, engine.device().name.c_str());
    std::printf("  %-34s %10.3f s\n", "engine (instance, device)", engineSeconds);
    std::printf("  %-34s %10.3f s\n", "scene load", loadSeconds);
    std::printf("  %-34s %10.3f s\n", "renderer", startup.seconds);
    // The pipelines are made side by side (vk::Context::makeInParallel), so their times
    // overlap within the renderer's.
    std::printf("    pipelines, made %u at a time:\n", std::max(1u, std::thread::hardware_concurrency()));
    for (const PipelineTiming& p : startup.pipelines)
        std::printf("      pipeline %-21s %10.3f s%s\n", p.shader.c_str(), p.milliseconds / 1000.0,
                    p.reused ? " (reused)" : "");
    std::printf("  %-34s %10.3f s\n", "first frame", frameSeconds);
    std::printf("  %-34s %10.3f s\n", "total", engineSeconds + loadSeconds + startup.seconds + frameSeconds);
}

}  // namespace huygens::cli
