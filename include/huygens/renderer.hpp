// Renders a scene on an Engine and hands back the image in memory.
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "huygens/engine.hpp"
#include "huygens/image.hpp"
#include "huygens/scene.hpp"

namespace huygens {

// How the beauty image is made.
//   Preview: emission + albedo lit from the camera (no light transport; instant).
//   Plt:     Physical Light Transport (Steinberg et al. 2024), the baseline estimator:
//            spectral, polarimetric, coherent beams; sample + solve passes.
enum class Mode { Preview, Plt };
const char* modeName(Mode mode);
std::optional<Mode> parseMode(const std::string& name);

// A linear polarizer in front of the detector: M = (1 - s) I + s Mpol(angle).
struct Polarizer {
    float angle_deg = 0.0f;  // transmission axis, from the image's +x axis toward +y (up)
    float strength = 1.0f;   // s in [0, 1]
};

// Output layers besides the beauty image.
enum class Aov { Albedo, Normal, Depth, Position, Motion };
const char* aovName(Aov aov);
std::optional<Aov> parseAov(const std::string& name);  // "albedo", "normal", ...

struct RenderOptions {
    int width = 512;
    int height = 512;
    int samplesPerPixel = 1;  // one dispatch round each
    std::uint32_t seed = 0;
    std::optional<std::string> camera;  // name or index; none: first camera or framing
    std::vector<Aov> aovs;              // extra layers in the image
    bool interleaveTiles = true;        // spread workgroups over lavapipe's threads
    Mode mode = Mode::Plt;
    int maxDepth = 5;                   // PLT: scattering vertices after the visible point
    int tileSize = 128;                 // PLT: sample/solve work on tiles of this many pixels square
    std::optional<Polarizer> polarizer; // PLT: none = an ideal unpolarized detector

    // Throws InputError naming the first absurd value.
    void validate() const;
};

struct PassTiming {
    std::string pass;
    double milliseconds = 0.0;  // GPU time summed over the frame's dispatch rounds
    std::uint32_t dispatches = 0;
};

struct BufferInfo {
    std::string name;
    std::uint64_t bytes = 0;
};

struct FrameStatistics {
    std::uint32_t truncatedRays = 0;  // rays that ran out of their loop budget
    std::uint32_t invalidBeams = 0;   // PLT beams that measured NaN/Inf and were dropped
    std::vector<PassTiming> passes;
    double wallSeconds = 0.0;
};

class Renderer {
public:
    Renderer(Engine& engine, const Scene& scene, const RenderOptions& options);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // Renders one frame of samplesPerPixel rounds. `progress(done, total)` is called after
    // every round. Throws Error if work was lost (truncated rays) or the device failed.
    using Progress = std::function<void(int done, int total)>;
    void renderFrame(const Progress& progress = {});

    // The last frame: layers[0] = RGBA beauty, then one layer per requested AOV.
    Image image() const;
    ImageMetadata metadata() const;
    const FrameStatistics& statistics() const;
    std::vector<BufferInfo> buffers() const;
    const Camera& camera() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace huygens
