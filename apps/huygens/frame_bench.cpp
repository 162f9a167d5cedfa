#include "frame_bench.hpp"

#include <algorithm>
#include <cstdio>
#include <iterator>
#include <map>

#include "huygens/huygens.hpp"
#include "render_args.hpp"

namespace huygens::cli {

namespace {

struct Run {
    const char* name;
    Mode mode;
    int spp;
    bool specialize = true;  // RenderOptions::specializeShaders
    bool gratingConnections = true;
    Bias bias = ResamplingOptions{}.bias;
    BeamStorage storage = ResamplingOptions{}.beamStorage;
};

// GPU milliseconds per pass group of the last frame (best of the repeats), after a
// warm-up frame: lavapipe compiles a pipeline at its first dispatch, inside the first
// frame's timestamps, and the resampling modes need history.
std::map<std::string, double> timeFrame(Engine& engine, const Scene& scene, const FrameBenchArgs& args, const Run& run,
                                        std::vector<BufferInfo>* buffers, SceneStatistics* sceneStatistics = nullptr) {
    RenderOptions options;
    options.width = args.width;
    options.height = args.height;
    options.samplesPerPixel = run.spp;
    options.mode = run.mode;
    options.frames = 2;
    options.jitter = RenderOptions::Jitter::Off;
    options.specializeShaders = run.specialize;
    options.gratingConnections = run.gratingConnections;
    options.resampling.bias = run.bias;
    options.resampling.beamStorage = run.storage;
    Renderer renderer(engine, scene, options);
    renderer.renderFrame();
    std::map<std::string, double> best;
    for (int repeat = 0; repeat < args.repeats; ++repeat) {
        renderer.renderFrame();
        std::map<std::string, double> groups;
        for (const PassTiming& t : renderer.statistics().passes) {
            const bool pltPass = t.pass == "sample" || t.pass == "solve";
            groups[pltPass ? "sample+solve" : t.pass] += t.milliseconds;
            groups["frame"] += t.milliseconds;
        }
        for (const auto& [group, ms] : groups) best[group] = repeat == 0 ? ms : std::min(best[group], ms);
    }
    if (buffers) *buffers = renderer.buffers();
    if (sceneStatistics) *sceneStatistics = renderer.sceneStatistics();
    return best;
}

// Two plt 1-spp runs of the scene that differ in one option: both rows and their ratio.
void benchPair(Engine& engine, const FrameBenchArgs& args, const char* what, const char* column, const Run (&runs)[2],
               const char* ratio) {
    const Scene scene = loadSceneFile(args.scene);
    std::printf("%s: %s, %dx%d, plt 1 spp, device %s (GPU timestamps, ms)\n", what, scene.name.c_str(), args.width,
                args.height, engine.device().name.c_str());
    double ms[2][2] = {};
    std::printf("%-22s %12s %12s\n", column, "sample+solve", "frame");
    for (int i = 0; i < 2; ++i) {
        auto times = timeFrame(engine, scene, args, runs[i], nullptr);
        ms[i][0] = times["sample+solve"];
        ms[i][1] = times["frame"];
        std::printf("%-22s %12.2f %12.2f\n", runs[i].name, ms[i][0], ms[i][1]);
    }
    std::printf("%-22s %11.2fx %11.2fx\n", ratio, ms[0][0] / ms[1][0], ms[0][1] / ms[1][1]);
}

}  // namespace

void benchSpecialization(Engine& engine, const FrameBenchArgs& args) {
    const Run runs[] = {{"every feature", Mode::Plt, 1, false}, {"scene's features", Mode::Plt, 1, true}};
    benchPair(engine, args, "scene specialization", "pipelines", runs, "speed-up");
}

void benchGratingConnections(Engine& engine, const FrameBenchArgs& args) {
    const Run runs[] = {{"with", Mode::Plt, 1, true, true}, {"without", Mode::Plt, 1, true, false}};
    benchPair(engine, args, "grating connections", "grating connections", runs, "cost (with / without)");
}

void benchFrames(Engine& engine, const FrameBenchArgs& args) {
    const Scene scene = loadSceneFile(args.scene);
    std::printf("frame benchmark: %s, %dx%d, device %s (GPU timestamps, ms)\n", scene.name.c_str(), args.width,
                args.height, engine.device().name.c_str());
    // The last rows: the same spatiotemporal frame combined by 1/Z instead of pairwise MIS,
    // and with the full beam storage.
    const Bias pairwise = Bias::Pairwise;
    const Run runs[] = {{"plt 1 spp", Mode::Plt, 1},
                        {"plt 2 spp", Mode::Plt, 2},
                        {"spatiotemporal 1 spp", Mode::Spatiotemporal, 1},
                        {"  ... with 1/Z", Mode::Spatiotemporal, 1, true, true, Bias::Unbiased},
                        {"  ... full storage", Mode::Spatiotemporal, 1, true, true, pairwise, BeamStorage::Full}};
    constexpr int kRuns = int(std::size(runs));
    const char* groups[] = {"gbuffer", "sample+solve", "temporal", "spatial", "final", "accumulate", "frame"};
    std::printf("%-22s", "run");
    for (const char* g : groups) std::printf(" %12s", g);
    std::printf("\n");
    std::vector<BufferInfo> buffers;
    SceneStatistics sceneStatistics;
    double frame[kRuns] = {};
    for (int i = 0; i < kRuns; ++i) {
        auto times = timeFrame(engine, scene, args, runs[i], i == 2 ? &buffers : nullptr, &sceneStatistics);
        std::printf("%-22s", runs[i].name);
        for (const char* g : groups) std::printf(" %12.2f", times.count(g) ? times[g] : 0.0);
        std::printf("\n");
        frame[i] = times["frame"];
    }
    std::printf("\nscene: %u triangles; BVH of %u nodes, depth %u, built in %.1f ms on the host\n",
                sceneStatistics.triangles, sceneStatistics.bvhNodes, sceneStatistics.bvhDepth,
                1e3 * sceneStatistics.bvhBuildSeconds);
    std::printf("\nbuffers of the spatiotemporal run:\n");
    std::uint64_t total = 0, reservoirBytes = 0;
    for (const BufferInfo& b : buffers) {
        std::printf("  %-34s %12.2f MiB\n", b.name.c_str(), double(b.bytes) / (1 << 20));
        total += b.bytes;
        if (b.name.rfind("reservoirs", 0) == 0) reservoirBytes += b.bytes;
    }
    const RenderOptions defaults;
    const int K = defaults.resampling.beamsPerPixel;
    // Per pixel and buffer pair: K beams in the indirect layer, one in the direct layer
    // (compact storage rebuilds that one instead of storing it).
    const double pairBytesPerPixel = double(reservoirBytes) / (double(args.width) * args.height) / 2.0;
    const int stored = defaults.resampling.beamStorage == BeamStorage::Compact ? K : K + 1;
    std::printf("  %-34s %12.2f MiB\n", "total", double(total) / (1 << 20));
    std::printf("\nratios (paper: 1.35x, 0.70x, ~90 B):\n");
    std::printf("  spatiotemporal 1 spp / plt 1 spp   %6.2fx\n", frame[2] / frame[0]);
    std::printf("  spatiotemporal 1 spp / plt 2 spp   %6.2fx\n", frame[2] / frame[1]);
    std::printf("  the same with 1/Z                  %6.2fx, %.2fx\n", frame[3] / frame[0], frame[3] / frame[1]);
    std::printf("  the same with full storage         %6.2fx, %.2fx\n", frame[4] / frame[0], frame[4] / frame[1]);
    std::printf("  reservoirs (%s storage): %.1f B per pixel and buffer pair = %.1f B per beam (K + 1 = %d), "
                "%.1f B per stored beam (%d stored); both pairs %.1f MB\n",
                beamStorageName(defaults.resampling.beamStorage), pairBytesPerPixel, pairBytesPerPixel / (K + 1), K + 1,
                pairBytesPerPixel / stored, stored, double(reservoirBytes) / 1e6);
}

}  // namespace huygens::cli
