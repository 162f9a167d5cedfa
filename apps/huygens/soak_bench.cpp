// `huygens bench --soak FRAMES SCENE`: a long spatiotemporal run with the camera orbiting,
// checking what a short test cannot: no NaN or Inf pixel and no invalid beam in any
// frame, resident memory flat, mean luminance stable (docs/performance.md "Soak").
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "frame_bench.hpp"
#include "huygens/huygens.hpp"
#include "render_args.hpp"

namespace huygens::cli {
namespace {

double residentMiB() {
    long pages = 0, resident = 0;
    if (std::FILE* statm = std::fopen("/proc/self/statm", "r")) {
        if (std::fscanf(statm, "%ld %ld", &pages, &resident) != 2) resident = 0;
        std::fclose(statm);
    }
    return double(resident) * double(sysconf(_SC_PAGESIZE)) / double(1 << 20);
}

}  // namespace

int benchSoak(Engine& engine, const FrameBenchArgs& args, int frames) {
    const Scene scene = loadSceneFile(args.scene);
    RenderOptions options;
    options.width = args.width;
    options.height = args.height;
    options.mode = Mode::Spatiotemporal;
    options.frames = frames;
    options.orbitDegreesPerFrame = 1.0f;
    Renderer renderer(engine, scene, options);
    std::printf("soak: %s, %dx%d, %d spatiotemporal frames orbiting 1 degree per frame, device %s\n",
                scene.name.c_str(), args.width, args.height, frames, engine.device().name.c_str());
    std::printf("%8s %14s %12s %14s %12s\n", "frame", "mean lum.", "RSS MiB", "invalid beams", "non-finite");
    // The camera turns 1 degree per frame: frames f, f + 360 and f + 720 see the same view,
    // so their mean luminance must agree (to the noise) if nothing drifts.
    constexpr int kTurn = 360, kWindow = 100;
    std::vector<double> windows((frames - kWindow) / kTurn + 1, 0.0), counts(windows.size(), 0.0);
    double rssStart = 0.0;
    std::uint64_t invalid = 0, nonFinite = 0;
    for (int f = 0; f < frames; ++f) {
        renderer.renderFrame();
        invalid += renderer.statistics().invalidBeams;
        const Image image = renderer.image();
        const std::vector<float>& rgba = image.layers[0].pixels;
        double luminance = 0.0;
        for (std::size_t i = 0; i + 3 < rgba.size(); i += 4) {
            if (!std::isfinite(rgba[i]) || !std::isfinite(rgba[i + 1]) || !std::isfinite(rgba[i + 2])) {
                ++nonFinite;
                continue;
            }
            luminance += 0.2126 * rgba[i] + 0.7152 * rgba[i + 1] + 0.0722 * rgba[i + 2];
        }
        luminance /= double(rgba.size() / 4);
        if (f % kTurn < kWindow && std::size_t(f / kTurn) < windows.size())
            windows[f / kTurn] += luminance, counts[f / kTurn] += 1.0;
        if (f == std::min(9, frames - 1)) rssStart = residentMiB();  // after the first frames' one-time allocations
        if ((f + 1) % 100 == 0 || f + 1 == frames)
            std::printf("%8d %14.5f %12.1f %14llu %12llu\n", f + 1, luminance, residentMiB(),
                        (unsigned long long)invalid, (unsigned long long)nonFinite);
        std::fflush(stdout);
    }
    std::printf("soak: RSS %.1f MiB after %d frames, %.1f MiB after %d; %llu invalid beams, %llu non-finite pixels\n",
                rssStart, std::min(10, frames), residentMiB(), frames, (unsigned long long)invalid,
                (unsigned long long)nonFinite);
    for (std::size_t w = 0; w < windows.size(); ++w)
        std::printf("soak: mean luminance of frames %zu-%zu (turn %zu, the same views): %.5f\n", w * kTurn + 1,
                    std::min<std::size_t>(w * kTurn + kWindow, std::size_t(frames)), w + 1,
                    windows[w] / std::max(counts[w], 1.0));
    return invalid == 0 && nonFinite == 0 ? 0 : 4;
}

}  // namespace huygens::cli
