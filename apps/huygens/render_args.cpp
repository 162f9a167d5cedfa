#include "render_args.hpp"

#include <cmath>
#include <cstdio>

#include <unistd.h>

namespace huygens::cli {

namespace {

void parseResamplingChoices(RenderArgs& args) {
    using Jitter = RenderOptions::Jitter;
    if (args.jitter == "auto")
        args.render.jitter = Jitter::Auto;
    else if (args.jitter == "on")
        args.render.jitter = Jitter::On;
    else if (args.jitter == "off")
        args.render.jitter = Jitter::Off;
    else
        throw InputError("unknown --jitter '" + args.jitter + "'; known: auto, on, off");
    const auto bias = parseBias(args.bias);
    if (!bias) throw InputError("unknown --bias '" + args.bias + "'; known: biased, unbiased, pairwise");
    args.render.resampling.bias = *bias;
    if (!args.target.empty()) {
        const auto target = parseTarget(args.target);
        if (!target) throw InputError("unknown --target '" + args.target + "'; known: incident, response");
        args.render.resampling.target = *target;
    }
    if (!args.history.empty()) {
        const auto history = parseHistory(args.history);
        if (!history) throw InputError("unknown --history '" + args.history + "'; known: spatial, temporal");
        args.render.resampling.history = *history;
    }
    if (args.glossyX2 != "split" && args.glossyX2 != "whole")
        throw InputError("unknown --glossy-x2 '" + args.glossyX2 + "'; known: split, whole");
    args.render.resampling.splitGlossyX2 = args.glossyX2 == "split";
    if (args.mirrorReceivers != "on" && args.mirrorReceivers != "off")
        throw InputError("unknown --mirror-receivers '" + args.mirrorReceivers + "'; known: on, off");
    args.render.resampling.mirrorReceivers = args.mirrorReceivers == "on";
    const auto storage = parseBeamStorage(args.beamStorage);
    if (!storage) throw InputError("unknown --beam-storage '" + args.beamStorage + "'; known: full, compact");
    args.render.resampling.beamStorage = *storage;
}

void addResamplingOptions(CLI::App* cmd, RenderArgs& args) {
    ResamplingOptions& r = args.render.resampling;
    cmd->add_option("--frames", args.render.frames, "Frames to render (-o with %04d writes every frame)")
        ->capture_default_str();
    cmd->add_flag("--accumulate", args.render.accumulate, "Average all frames into the image (convergence studies)");
    cmd->add_option("--orbit", args.render.orbitDegreesPerFrame,
                    "Camera motion: turn about the vertical axis through the scene centre, degrees per frame");
    cmd->add_option("--orbit-start", args.render.orbitStartDegrees, "Camera motion: the first frame's turn in degrees");
    cmd->add_option("--beams-per-pixel", r.beamsPerPixel, "Resampling: beams stored per pixel (K)")
        ->capture_default_str();
    cmd->add_option("--bias", args.bias, "Resampling normalization: biased (1/M, the paper's), unbiased (1/Z) or pairwise (pairwise MIS in "
                    "spatial reuse)")
        ->capture_default_str();
    cmd->add_option("--target", args.target,
                    "Resampling target: incident (sum of S0 at x1) or response (after x1's scatter)");
    cmd->add_option("--neighbours", r.neighbours, "Spatial reuse: neighbours per pixel (the indirect layer)")
        ->capture_default_str();
    cmd->add_option("--direct-neighbours", r.directNeighbours,
                    "Spatial reuse: neighbours per pixel of the direct layer (light samples; 0: none)")
        ->capture_default_str();
    cmd->add_option("--radius", r.radius, "Spatial reuse: disc radius, a fraction of the image height (at least 1.5 px)")->capture_default_str();
    cmd->add_option("--history", args.history,
                    "Spatiotemporal: next frame's temporal reuse reads the spatial output (spatial) or the temporal "
                    "output (temporal)")
        ->capture_default_str();
    cmd->add_option("--glossy-x2", args.glossyX2,
                    "Spatiotemporal: path samples through a glossy x2 keep its diffuse base, movable (split), or the "
                    "whole scatter, which cannot move (whole)")
        ->capture_default_str();
    cmd->add_option("--mirror-receivers", args.mirrorReceivers,
                    "Resampling: pixels that see a smooth mirror brighter than its base keep their reservoirs where the "
                    "mirror looks (on), or resample the base alone (off)")
        ->capture_default_str();
    cmd->add_option("--beam-storage", args.beamStorage,
                    "Resampling: reservoir layout, compact (36 B per beam) or full (85.6 B; for comparisons)")
        ->capture_default_str();
    cmd->add_option("--history-cap", r.historyCap, "Temporal reuse: history M cap, x the current M")
        ->capture_default_str();
    cmd->add_option("--max-age", r.maxAge, "Temporal reuse: frames a sample may be reused")->capture_default_str();
}

}  // namespace

void addRenderOptions(CLI::App* cmd, RenderArgs& args, bool reference) {
    cmd->add_option("scene", args.scene, "Scene file (.gltf or .glb), or builtin:NAME");
    cmd->add_flag("--allow-external-files", args.load.allowExternalFiles,
                  "Let the scene's buffer and image URIs name files outside its folder (default: refused, so a "
                  "file from elsewhere cannot read the rest of the machine)");
    cmd->add_option("-o,--outfile", args.output, "Output EXR file")->capture_default_str();
    cmd->add_option("--width", args.render.width, "Image width in pixels")->capture_default_str();
    cmd->add_option("--height", args.render.height, "Image height in pixels")->capture_default_str();
    cmd->add_option("--spp", args.render.samplesPerPixel, "Samples per pixel (one dispatch round each)")
        ->capture_default_str();
    cmd->add_option("--seed", args.render.seed, "Random seed")->capture_default_str();
    cmd->add_option("--camera", args.camera, "glTF camera by name or index (default: first, else framed)");
    cmd->add_option("--aov", args.aovs, "Extra EXR layers: albedo, normal, depth, position, motion")->delimiter(',');
    if (!reference)
        cmd->add_option("--mode", args.mode,
                        "preview (no light transport), plt (Physical Light Transport), temporal or spatiotemporal "
                        "(PLT with reservoir resampling of beams); default: plt, spatiotemporal when --frames > 1");
    if (!reference) addResamplingOptions(cmd, args);
    cmd->add_option("--env", args.environment,
                    "Environment light: an equirectangular .exr or .hdr map, constant:R,G,B (a uniform sky), or "
                    "none (no environment, and no default lighting); default: the scene's own, else, for a scene "
                    "that brings no light, a neutral studio");
    cmd->add_option("--env-intensity", args.environmentIntensity, "Scales the --env radiance (default 1)");
    cmd->add_option("--env-rotation", args.environmentRotation,
                    "Turns the --env map about +Y, in degrees (default 0: the map's centre looks along -Z)");
    cmd->add_flag("!--no-default-light", args.render.defaultLight,
                  "Render a scene that brings no light (or only emissive details, or only punctual lights) as "
                  "it is instead of adding the default studio environment");
    cmd->add_flag("!--no-specialize", args.render.specializeShaders,
                  "One pipeline with every material feature for any scene, instead of pipelines compiled for this "
                  "scene's features (slower to run, but one shader compile serves every scene)");
    cmd->add_flag("!--no-grating-connections", args.render.gratingConnections,
                  "PLT: find the light a grating plane reflects onto a surface by BSDF sampling alone, without "
                  "connecting through the grating's orders (slower to converge, the same mean)");
    cmd->add_option("--max-depth", args.render.maxDepth, "PLT: scattering vertices after the visible point")
        ->capture_default_str();
    cmd->add_option("--tile", args.render.tileSize, "PLT: sample/solve tile size in pixels (bounds the vertex buffer)")
        ->capture_default_str();
    cmd->add_option("--polarizer", args.polarizerAngle,
                    "PLT: linear polarizer in front of the detector, transmission axis in degrees from +x");
    cmd->add_option("--polarizer-strength", args.polarizerStrength, "PLT: polarizer strength in [0, 1]")
        ->capture_default_str();
    cmd->add_option("--jitter", args.jitter,
                    "Camera rays: auto (random in the pixel when spp > 1 or --accumulate), on, off (pixel centres)")
        ->capture_default_str();
    cmd->add_flag("--half", args.halfFloat, "Store half floats instead of 32-bit floats");
    cmd->add_option("--preview", args.preview, "Also write a tone-mapped PNG preview");
    cmd->add_flag("-q,--quiet", args.quiet, "No progress bar or summary");
    args.device.add(*cmd);
}

void prepareRenderOptions(RenderArgs& args) {
    for (const std::string& name : args.aovs) {
        const auto aov = parseAov(name);
        if (!aov) throw InputError("unknown --aov '" + name + "'; known: albedo, normal, depth, position, motion");
        args.render.aovs.push_back(*aov);
    }
    if (!args.camera.empty()) args.render.camera = args.camera;
    if (args.mode.empty()) args.mode = args.render.frames > 1 ? "spatiotemporal" : "plt";
    const auto mode = parseMode(args.mode);
    if (!mode) throw InputError("unknown --mode '" + args.mode + "'; known: preview, plt, temporal, spatiotemporal");
    args.render.mode = *mode;
    parseResamplingChoices(args);
    if (args.polarizerAngle) args.render.polarizer = Polarizer{*args.polarizerAngle, args.polarizerStrength};
    args.render.validate();
}

void checkOutputPath(const std::filesystem::path& path, const char* what, const char* extension) {
    if (path.extension() != extension)
        throw InputError(std::string(what) + " '" + path.string() + "' must end in " + extension);
    const auto parent = path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
    std::error_code ec;
    if (!std::filesystem::is_directory(parent, ec))
        throw InputError(std::string(what) + " '" + path.string() + "': directory '" + parent.string() +
                         "' does not exist");
    if (access(parent.c_str(), W_OK) != 0)
        throw InputError(std::string(what) + " '" + path.string() + "': directory '" + parent.string() +
                         "' is not writable");
}

Scene loadSceneFile(const std::string& argument, const SceneLoadOptions& options) {
    if (argument.empty()) return Scene::builtin(Scene::defaultBuiltin());
    const std::string prefix = "builtin:";
    if (argument.rfind(prefix, 0) == 0) return Scene::builtin(argument.substr(prefix.size()));
    return Scene::load(argument, options);
}

namespace {

// --env constant:R,G,B (or constant:V for grey).
Environment constantEnvironment(const std::string& spec) {
    const std::string values = spec.substr(std::string("constant:").size());
    float rgb[3];
    char extra = 0;
    const int n = std::sscanf(values.c_str(), "%f,%f,%f%c", &rgb[0], &rgb[1], &rgb[2], &extra);
    if (n == 1 && values.find(',') == std::string::npos)
        rgb[1] = rgb[2] = rgb[0];
    else if (n != 3)
        throw InputError("--env '" + spec.substr(0, 64) +
                         "': expected constant:R,G,B (or constant:V), e.g. constant:1,1,1");
    for (float v : rgb)
        if (!std::isfinite(v) || v < 0.0f || v > 1e6f)
            throw InputError("--env '" + spec.substr(0, 64) + "': radiance must be in [0, 1e6]");
    return Environment::constant(glm::vec3(rgb[0], rgb[1], rgb[2]));
}
}  // namespace

Scene loadScene(const RenderArgs& args) {
    Scene scene = loadSceneFile(args.scene, args.load);
    const std::string& env = args.environment;
    if (env == "none")
        scene.environment.reset();
    else if (env.rfind("constant:", 0) == 0)
        scene.environment = constantEnvironment(env);
    else if (!env.empty())
        scene.environment = Environment::load(env);
    if ((args.environmentIntensity || args.environmentRotation) && (env.empty() || env == "none"))
        throw InputError("--env-intensity and --env-rotation need --env FILE or --env constant:R,G,B");
    if (args.environmentIntensity) {
        if (!std::isfinite(*args.environmentIntensity) || *args.environmentIntensity < 0.0f ||
            *args.environmentIntensity > 1e6f)
            throw InputError("--env-intensity must be in [0, 1e6]");
        scene.environment->intensity = *args.environmentIntensity;
    }
    if (args.environmentRotation) {
        if (!std::isfinite(*args.environmentRotation)) throw InputError("--env-rotation must be a finite angle");
        scene.environment->rotation_deg = *args.environmentRotation;
    }
    return scene;
}

void printWarnings(const std::vector<std::string>& warnings, bool quiet) {
    if (quiet) return;
    for (const std::string& warning : warnings) std::fprintf(stderr, "huygens: warning: %s\n", warning.c_str());
}

void printPassTimes(const FrameStatistics& statistics) {
    std::string passes;
    for (const PassTiming& t : statistics.passes) {
        char entry[96];
        std::snprintf(entry, sizeof(entry), "%s%s %.2f ms", passes.empty() ? "" : ", ", t.pass.c_str(), t.milliseconds);
        passes += entry;
    }
    if (!passes.empty()) std::fprintf(stderr, "huygens: GPU time: %s\n", passes.c_str());
}

std::string describeWithFlags(const OptionError& error) {
    static const std::pair<const char*, const char*> flags[] = {
        {"samplesPerPixel", "--spp"},
        {"maxDepth", "--max-depth"},
        {"tileSize", "--tile"},
        {"polarizer.strength", "--polarizer-strength"},
        {"polarizer.angle_deg", "--polarizer"},
        {"frames", "--frames"},
        {"orbitStartDegrees", "--orbit-start"},
        {"orbitDegreesPerFrame", "--orbit"},
        {"resampling.beamsPerPixel", "--beams-per-pixel"},
        {"resampling.neighbours", "--neighbours"},
        {"resampling.directNeighbours", "--direct-neighbours"},
        {"resampling.radius", "--radius"},
        {"resampling.historyCap", "--history-cap"},
        {"resampling.maxAge", "--max-age"},
        {"device", "--device"},
    };
    for (const auto& [field, flag] : flags)
        if (error.field() == field) return std::string(flag) + " " + error.problem();
    return error.what();
}

}  // namespace huygens::cli
