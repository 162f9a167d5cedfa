// `huygens render` and `huygens devices`.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <optional>
#include <regex>
#include <string>

#include "commands.hpp"
#include "huygens/huygens.hpp"
#include "progress.hpp"

namespace huygens::cli {

void DeviceOptions::add(CLI::App& command) {
    command.add_option("--device", device, "Vulkan device index from `huygens devices` (default: best)")
        ->check(CLI::NonNegativeNumber);
    command.add_flag("--validation", validation,
                     "Enable VK_LAYER_KHRONOS_validation; any message makes the exit status 3");
}

EngineOptions DeviceOptions::engineOptions() const {
    EngineOptions options = EngineOptions::fromEnvironment();
    if (device >= 0) options.device = device;
    if (validation) options.validation = Validation::On;
    return options;
}

int validationStatus(const Engine& engine, int status) {
    const auto messages = engine.validationMessages();
    if (messages.empty()) return status;
    std::fprintf(stderr, "huygens: error: %zu Vulkan validation message(s)\n", messages.size());
    return 3;
}

namespace {

struct RenderArgs {
    std::string scene;
    std::string output = "render.exr";
    std::string preview;
    RenderOptions render;
    std::string camera;
    std::vector<std::string> aovs;
    std::string mode;  // default: plt for one frame, spatiotemporal for more
    std::string bias = "unbiased";
    std::string jitter = "auto";
    std::string target;
    std::optional<float> polarizerAngle;
    float polarizerStrength = 1.0f;
    bool halfFloat = false;
    bool quiet = false;
    DeviceOptions device;
};

// Fails before a long render, not after it: the output must be writable EXR.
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

Scene loadScene(const std::string& argument) {
    if (argument.empty()) return Scene::builtin(Scene::defaultBuiltin());
    const std::string prefix = "builtin:";
    if (argument.rfind(prefix, 0) == 0) return Scene::builtin(argument.substr(prefix.size()));
    return Scene::load(argument);
}

// `-o 'frame_%04d.exr'`: one file per frame. Exactly one integer conversion is allowed.
std::optional<std::string> framePattern(const std::string& output) {
    if (output.find('%') == std::string::npos) return std::nullopt;
    static const std::regex pattern(R"(^[^%]*%0?[0-9]*d[^%]*$)");
    if (!std::regex_match(output, pattern))
        throw InputError("output '" + output + "': a frame pattern needs exactly one %d-style field, like frame_%04d.exr");
    return output;
}

std::string frameFile(const std::string& pattern, int frame) {
    std::vector<char> name(pattern.size() + 32);
    std::snprintf(name.data(), name.size(), pattern.c_str(), frame);
    return name.data();
}

void parseResamplingChoices(RenderArgs& args) {
    using Jitter = RenderOptions::Jitter;
    if (args.jitter == "auto") args.render.jitter = Jitter::Auto;
    else if (args.jitter == "on") args.render.jitter = Jitter::On;
    else if (args.jitter == "off") args.render.jitter = Jitter::Off;
    else throw InputError("unknown --jitter '" + args.jitter + "'; known: auto, on, off");
    const auto bias = parseBias(args.bias);
    if (!bias) throw InputError("unknown --bias '" + args.bias + "'; known: biased, unbiased");
    args.render.resampling.bias = *bias;
    if (!args.target.empty()) {
        const auto target = parseTarget(args.target);
        if (!target) throw InputError("unknown --target '" + args.target + "'; known: incident, response");
        args.render.resampling.target = *target;
    }
}

int runRender(RenderArgs& args) {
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
    const auto pattern = framePattern(args.output);
    checkOutputPath(pattern ? frameFile(*pattern, 0) : args.output, "output", ".exr");
    if (!args.preview.empty()) checkOutputPath(args.preview, "preview", ".png");

    Scene scene = loadScene(args.scene);
    for (const std::string& warning : scene.warnings)
        if (!args.quiet) std::fprintf(stderr, "huygens: warning: %s\n", warning.c_str());
    Engine engine(args.device.engineOptions());
    Renderer renderer(engine, scene, args.render);
    for (const std::string& warning : renderer.warnings())
        if (!args.quiet) std::fprintf(stderr, "huygens: warning: %s\n", warning.c_str());
    const int frames = args.render.frames;
    const int spp = args.render.samplesPerPixel;
    double seconds = 0.0;
    {
        ProgressBar bar("render", !args.quiet);
        for (int f = 0; f < frames; ++f) {
            renderer.renderFrame([&](int done, int) { bar.update(f * spp + done, frames * spp); });
            seconds += renderer.statistics().wallSeconds;
            if (pattern) writeExr(frameFile(*pattern, f), renderer.image(), renderer.metadata(), {args.halfFloat});
        }
    }
    const Image image = renderer.image();
    if (!pattern) writeExr(args.output, image, renderer.metadata(), {args.halfFloat});
    if (!args.preview.empty()) writePngPreview(args.preview, image);
    if (!args.quiet) {
        std::fprintf(stderr, "huygens: %s: %dx%d, %d frame(s) x %d spp (%s) on %s in %.2fs -> %s\n", scene.name.c_str(),
                     image.width, image.height, frames, spp, modeName(args.render.mode), engine.device().name.c_str(),
                     seconds, args.output.c_str());
        std::string passes;
        for (const PassTiming& t : renderer.statistics().passes) {
            char entry[96];
            std::snprintf(entry, sizeof(entry), "%s%s %.2f ms", passes.empty() ? "" : ", ", t.pass.c_str(), t.milliseconds);
            passes += entry;
        }
        if (!passes.empty()) std::fprintf(stderr, "huygens: GPU time: %s\n", passes.c_str());
    }
    return validationStatus(engine, 0);
}

}  // namespace

void addResamplingOptions(CLI::App* cmd, RenderArgs& args) {
    ResamplingOptions& r = args.render.resampling;
    cmd->add_option("--frames", args.render.frames, "Frames to render (-o with %04d writes every frame)")
        ->capture_default_str();
    cmd->add_flag("--accumulate", args.render.accumulate, "Average all frames into the image (convergence studies)");
    cmd->add_option("--orbit", args.render.orbitDegreesPerFrame,
                    "Camera motion: turn about the vertical axis through the scene centre, degrees per frame");
    cmd->add_option("--orbit-start", args.render.orbitStartDegrees, "Camera motion: the first frame's turn in degrees");
    cmd->add_option("--beams-per-pixel", r.beamsPerPixel, "Resampling: beams stored per pixel (K)")->capture_default_str();
    cmd->add_option("--bias", args.bias, "Resampling normalization: biased (1/M, the paper's) or unbiased (1/Z)")
        ->capture_default_str();
    cmd->add_option("--target", args.target, "Resampling target: incident (sum of S0 at x1) or response (after x1's scatter)");
    cmd->add_option("--neighbours", r.neighbours, "Spatial reuse: neighbours per pixel")->capture_default_str();
    cmd->add_option("--radius", r.radius, "Spatial reuse: radius in pixels")->capture_default_str();
    cmd->add_option("--history-cap", r.historyCap, "Temporal reuse: history M cap, x the current M")->capture_default_str();
    cmd->add_option("--max-age", r.maxAge, "Temporal reuse: frames a sample may be reused")->capture_default_str();
}

// The options `render` and `reference` share; `reference` only changes defaults.
void addRenderOptions(CLI::App* cmd, RenderArgs& args, bool reference) {
    cmd->add_option("scene", args.scene, "Scene file (.gltf or .glb), or builtin:NAME");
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
    cmd->add_flag("!--no-default-light", args.render.defaultLight,
                  "Render a scene without lights black instead of lighting it with a default key light");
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

Command addRenderCommand(CLI::App& app) {
    auto args = std::make_shared<RenderArgs>();
    CLI::App* cmd = app.add_subcommand("render", "Render a glTF scene (default: the built-in Cornell box) to EXR");
    addRenderOptions(cmd, *args, false);
    return [cmd, args]() -> int { return cmd->parsed() ? runRender(*args) : 0; };
}

Command addReferenceCommand(CLI::App& app) {
    auto args = std::make_shared<RenderArgs>();
    args->mode = "plt";
    args->output = "reference.exr";
    args->render.width = 128;
    args->render.height = 128;
    args->render.samplesPerPixel = 4096;
    CLI::App* cmd = app.add_subcommand(
        "reference", "Accumulate a PLT reference image (many samples, progress and ETA) for the quality suite");
    addRenderOptions(cmd, *args, true);
    return [cmd, args]() -> int { return cmd->parsed() ? runRender(*args) : 0; };
}

Command addDevicesCommand(CLI::App& app) {
    CLI::App* cmd = app.add_subcommand("devices", "List the Vulkan devices and whether huygens can use them");
    return [cmd]() -> int {
        if (!cmd->parsed()) return 0;
        const auto devices = listDevices();
        if (devices.empty()) {
            std::fprintf(stderr, "huygens: error: no Vulkan device found\n");
            return 1;
        }
        for (const DeviceInfo& d : devices) {
            std::printf("%d: %s (%s), Vulkan %s, %s\n   max storage buffer range %llu MiB, device memory %llu MiB%s\n",
                        d.index, d.name.c_str(), deviceTypeName(d.type), d.apiVersion.c_str(), d.driver.c_str(),
                        (unsigned long long)(d.maxStorageBufferRange >> 20),
                        (unsigned long long)(d.deviceMemoryBytes >> 20),
                        d.unsupported.empty() ? "" : ("\n   unusable: lacks " + d.unsupported).c_str());
        }
        return 0;
    };
}

}  // namespace huygens::cli
