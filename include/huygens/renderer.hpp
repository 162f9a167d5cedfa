// Renders a scene on an Engine and hands back the image in memory.
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "huygens/engine.hpp"
#include "huygens/export.hpp"
#include "huygens/image.hpp"
#include "huygens/scene.hpp"

namespace huygens {

// How the beauty image is made.
//   Preview:        emission + albedo lit from the camera (no light transport; instant).
//   Plt:            Physical Light Transport (Steinberg et al. 2024), the baseline
//                   estimator: spectral, polarimetric, coherent beams; sample + solve.
//   Temporal:       PLT whose beams arriving at the visible point are resampled with
//                   last frame's (reservoirs; docs/resampling.md).
//   Spatiotemporal: temporal, then spatial reuse among neighbouring pixels.
enum class Mode { Preview, Plt, Temporal, Spatiotemporal };
HUYGENS_API const char* modeName(Mode mode);
HUYGENS_API std::optional<Mode> parseMode(const std::string& name);
HUYGENS_API bool resamples(Mode mode);

// How merged reservoirs are normalized (docs/resampling.md).
//   Biased:   1/M, the paper's; darkens where neighbours cannot produce a sample.
//   Unbiased: 1/Z over the sources that can produce it, with visibility rays.
//   Pairwise: spatial reuse weighs each neighbour against the pixel's own sample by
//             pairwise MIS (Bitterli 2022); temporal reuse as Unbiased.
enum class Bias { Biased, Unbiased, Pairwise };
HUYGENS_API const char* biasName(Bias bias);
HUYGENS_API std::optional<Bias> parseBias(const std::string& name);

// The resampling target p̂ (docs/resampling.md).
//   Incident: Σ S0 of the beams arriving at x1 (the paper's).
//   Response: Σ S0 after x1's diffuse scatter toward the camera.
enum class Target { Incident, Response };
HUYGENS_API const char* targetName(Target target);
HUYGENS_API std::optional<Target> parseTarget(const std::string& name);

// Which reservoirs the next frame's temporal reuse reads in spatiotemporal mode
// (docs/resampling.md "Decorrelation").
//   Spatial:  the spatial output (the paper's): one sample spreads over a region.
//   Temporal: the temporal output, before spatial reuse.
enum class History { Spatial, Temporal };
HUYGENS_API const char* historyName(History history);
HUYGENS_API std::optional<History> parseHistory(const std::string& name);

// How the reservoir buffers store beams (docs/resampling.md "Beam storage").
//   Full:    32-bit S0, half-float S1..S3, the beam frame's angle, 32-bit coherence,
//            a 64-byte header per layer: 85.6 B per beam.
//   Compact: shared-exponent S0, S1..S3 as 8-bit fractions of S0, 16-bit coherence, one
//            receiver for both layers, light samples' beams rebuilt: 36 B per beam.
enum class BeamStorage { Full, Compact };
HUYGENS_API const char* beamStorageName(BeamStorage storage);
HUYGENS_API std::optional<BeamStorage> parseBeamStorage(const std::string& name);

inline constexpr float kMinSpatialRadiusPixels = 1.5f;

struct ResamplingOptions {
    int beamsPerPixel = 4;  // K: beams stored per pixel (1..4)
    Bias bias = Bias::Pairwise;  // measured better than 1/Z (docs/resampling.md)
    Target target = Target::Response;  // measured better (docs/resampling.md)
    History history = History::Temporal;  // measured better (docs/resampling.md "Decorrelation")
    BeamStorage beamStorage = BeamStorage::Compact;  // scores within 1 % of full (docs/resampling.md)
    float historyCap = 20.0f;          // history M at most this x the current M
    int maxAge = 30;                   // frames a sample may be reused
    int neighbours = 4;                // spatial: k of the indirect layer (1..6)
    // spatial: k of the direct layer (0..6; 0: no spatial reuse of light samples)
    int directNeighbours = 1;
    // spatial: disc radius as a fraction of the image height, so that every resolution
    // reuses the same part of the scene (docs/resampling.md "Reuse"); at least
    // kMinSpatialRadiusPixels
    float radius = 0.03f;
    // spatiotemporal: a path sample whose x2 has a diffuse base under a glossy interface
    // keeps the base's light only, so that spatial reuse can move it; the interface's is
    // measured per pixel (docs/resampling.md "Glossy x2"). false: the whole scatter at x2.
    bool splitGlossyX2 = true;
    // where x1 is a smooth mirror that outweighs its base, the pixel's reservoirs live at
    // the point the mirror sees (docs/resampling.md "Mirror receivers"); false: such
    // pixels are resampled at x1's base only, their mirror solved per pixel
    bool mirrorReceivers = true;
    float normalThreshold = 0.8f;      // reuse where n·n' >= this
    float depthThreshold = 0.1f;       // ... and |Δdepth| <= this x depth
};

// A linear polarizer in front of the detector: M = (1 - s) I + s Mpol(angle).
struct Polarizer {
    float angle_deg = 0.0f;  // transmission axis, from the image's +x axis toward +y (up)
    float strength = 1.0f;   // s in [0, 1]
};
// "ANGLE deg, strength S": how EXR metadata and reference fingerprints name it.
HUYGENS_API std::string describe(const Polarizer& polarizer);

// Output layers besides the beauty image.
enum class Aov { Albedo, Normal, Depth, Position, Motion };
HUYGENS_API const char* aovName(Aov aov);
HUYGENS_API std::optional<Aov> parseAov(const std::string& name);  // "albedo", "normal", ...

struct HUYGENS_API RenderOptions {
    int width = 512;
    int height = 512;
    int samplesPerPixel = 1;  // one dispatch round each
    std::uint32_t seed = 0;
    // Index of the first round in the seed's random sequence. Round i of a render draws
    // the same numbers as round firstSample + i of one started at 0: a reference can be
    // rendered in pieces (`huygens reference --resume`) and equal the one-piece image.
    std::uint32_t firstSample = 0;
    std::optional<std::string> camera;  // name or index; none: first camera or framing
    std::vector<Aov> aovs;              // extra layers in the image
    bool interleaveTiles = true;        // spread workgroups over lavapipe's threads
    Mode mode = Mode::Plt;
    int maxDepth = 5;                    // PLT: scattering vertices after the visible point
    int tileSize = 128;                  // PLT: sample/solve work on tiles of this many pixels square
    std::optional<Polarizer> polarizer;  // PLT: none = an ideal unpolarized detector
    // PLT (plt frames only): at x1 and x2, also connect to the area lights through each grating plane's
    // orders (docs/physics.md "Grating connections"): the wall-lit caustics of a grating
    // converge as 1/sqrt(spp) instead of waiting for a BSDF sample to hit a small light.
    // false: BSDF sampling alone finds them (the same mean, for comparisons).
    bool gratingConnections = true;
    ResamplingOptions resampling;  // temporal and spatiotemporal modes
    int frames = 1;                // frames the caller will render (jitter, metadata)
    bool accumulate = false;       // average every frame into the image (else: the last)
    // Camera rays through random points of the pixel: Auto jitters when rounds are
    // averaged (spp > 1 or accumulate), else rays go through pixel centres.
    enum class Jitter { Auto, On, Off } jitter = Jitter::Auto;
    float orbitDegreesPerFrame = 0.0f;  // camera turns about the vertical axis through the scene centre
    float orbitStartDegrees = 0.0f;     // ... starting this far along
    // A scene that brings no light of its own (no environment, and no emitters or only
    // faint ones: files made for image-based lighting) would render black: it is lit by
    // Environment::studio() instead, beside its KHR_lights_punctual lights if it has only
    // those, as glTF viewers do (Renderer::warnings says so). false: render it as it is.
    bool defaultLight = true;
    // Compile each pass for the features the scene's materials and lights have (thin
    // film, gratings, glass, ...), leaving the rest of the code out: on lavapipe, which
    // runs both sides of every branch, 1.6–3.3x faster on the built-in scenes, the same
    // image (docs/performance.md "Scene specialization"). false: one pipeline with every
    // feature, shared by every scene (one shader compile for many scenes).
    bool specializeShaders = true;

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

// The scene as the device holds it (Renderer::sceneStatistics; the bytes of each of its
// buffers are in Renderer::buffers).
struct SceneStatistics {
    std::uint32_t triangles = 0;
    std::uint32_t bvhNodes = 0;
    std::uint32_t bvhDepth = 0;
    double bvhBuildSeconds = 0.0;  // host time of the BVH build
};

// What making the Renderer cost (Renderer::startupStatistics): on a driver that compiles
// shaders when a pipeline is made (lavapipe) most of a small render's wall time.
struct PipelineTiming {
    std::string shader;
    double milliseconds = 0.0;  // host wall time of making the pipeline (several are made at once)
    bool reused = false;        // an earlier Renderer on the same Engine made it
};
struct StartupStatistics {
    double seconds = 0.0;                  // the Renderer's constructor: buffers, upload, pipelines
    std::vector<PipelineTiming> pipelines;  // in the order they were made
};

struct FrameStatistics {
    std::uint32_t truncatedRays = 0;  // rays that ran out of their loop budget
    std::uint32_t invalidBeams = 0;   // PLT beams that measured NaN/Inf and were dropped
    std::vector<PassTiming> passes;
    double wallSeconds = 0.0;
};

class HUYGENS_API Renderer {
public:
    Renderer(Engine& engine, const Scene& scene, const RenderOptions& options);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // Renders the next frame: samplesPerPixel rounds (in resampling modes every round
    // reuses the previous round's reservoirs). `progress(done, total)` is called after
    // every round. Throws Error if work was lost (truncated rays) or the device failed.
    using Progress = std::function<void(int done, int total)>;
    void renderFrame(const Progress& progress = {});

    // The last frame: layers[0] = RGBA beauty, then one layer per requested AOV.
    Image image() const;
    ImageMetadata metadata() const;
    const FrameStatistics& statistics() const;
    std::vector<BufferInfo> buffers() const;
    SceneStatistics sceneStatistics() const;
    const StartupStatistics& startupStatistics() const;
    const Camera& camera() const;
    // Things the user should know about this render, one line each (e.g. the default
    // key light of a scene without lights).
    const std::vector<std::string>& warnings() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace huygens
