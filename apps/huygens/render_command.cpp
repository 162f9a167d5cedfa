// `huygens render` and `huygens devices`.
#include <cstdio>
#include <optional>
#include <regex>
#include <string>

#include "interruption.hpp"
#include "progress.hpp"
#include "render_args.hpp"

namespace huygens::cli {

void DeviceOptions::add(CLI::App& command) {
    command.add_option("--device", device, "Vulkan device index from `huygens devices` (default: best)")
        ->check(CLI::NonNegativeNumber);
    command.add_flag("--validation", validation,
                     "Enable VK_LAYER_KHRONOS_validation; any message makes the exit status 3");
    command.add_flag("--whole-shaders", wholeShaders,
                     "Hand the driver each kernel whole, to specialize itself, instead of pruned of the code of "
                     "the scene's absent features (the same image; slower to start on lavapipe)");
}

EngineOptions DeviceOptions::engineOptions() const {
    EngineOptions options = EngineOptions::fromEnvironment();
    if (device >= 0) options.device = device;
    if (validation) options.validation = Validation::On;
    if (wholeShaders) options.pruneShaders = false;
    return options;
}

int validationStatus(const Engine& engine, int status) {
    const auto messages = engine.validationMessages();
    if (messages.empty()) return status;
    std::fprintf(stderr, "huygens: error: %zu Vulkan validation message(s)\n", messages.size());
    return 3;
}

namespace {

// `-o 'frame_%04d.exr'`: one file per frame. Exactly one integer conversion is allowed.
std::optional<std::string> framePattern(const std::string& output) {
    if (output.find('%') == std::string::npos) return std::nullopt;
    static const std::regex pattern(R"(^[^%]*%0?[0-9]*d[^%]*$)");
    if (!std::regex_match(output, pattern))
        throw InputError("output '" + output +
                         "': a frame pattern needs exactly one %d-style field, like frame_%04d.exr");
    return output;
}

std::string frameFile(const std::string& pattern, int frame) {
    std::vector<char> name(pattern.size() + 32);
    std::snprintf(name.data(), name.size(), pattern.c_str(), frame);
    return name.data();
}

int runRender(RenderArgs& args) {
    prepareRenderOptions(args);
    const auto pattern = framePattern(args.output);
    checkOutputPath(pattern ? frameFile(*pattern, 0) : args.output, "output", ".exr");
    if (!args.preview.empty()) checkOutputPath(args.preview, "preview", ".png");

    Scene scene = loadScene(args);
    printWarnings(scene.warnings, args.quiet);
    Engine engine(args.device.engineOptions());
    Renderer renderer(engine, scene, args.render);
    printWarnings(renderer.warnings(), args.quiet);
    const int frames = args.render.frames;
    const int spp = args.render.samplesPerPixel;
    double seconds = 0.0;
    int written = 0;            // frames of a pattern already on disk, whole
    bool imageWritten = false;  // the one image of a render without a pattern
    try {
        const Deferral deferral;
        {
            ProgressBar bar("render", !args.quiet);
            for (int f = 0; f < frames; ++f) {
                renderer.renderFrame([&](int done, int) {
                    stopIfInterrupted();
                    bar.update(f * spp + done, frames * spp);
                });
                seconds += renderer.statistics().wallSeconds;
                stopIfInterrupted();
                if (pattern) writeExr(frameFile(*pattern, f), renderer.image(), renderer.metadata(), {args.halfFloat});
                written = f + 1;
                stopIfInterrupted();
            }
        }
        const Image image = renderer.image();
        stopIfInterrupted();
        if (!pattern) writeExr(args.output, image, renderer.metadata(), {args.halfFloat});
        imageWritten = !pattern;
        if (!args.preview.empty()) writePngPreview(args.preview, image);
        if (!args.quiet) {
            std::fprintf(stderr, "huygens: %s: %dx%d, %d frame(s) x %d spp (%s) on %s in %.3fs -> %s\n",
                         scene.name.c_str(), image.width, image.height, frames, spp, modeName(args.render.mode),
                         engine.device().name.c_str(), seconds, args.output.c_str());
            printPassTimes(renderer.statistics());
        }
        stopIfInterrupted();  // a signal during the last write: the files are whole, the exit says so
    } catch (const Interrupted& stop) {
        if (pattern && written > 0)
            std::fprintf(stderr, "huygens: interrupted (%s) after %d whole frame(s) of %d\n", signalName(stop.signal),
                         written, frames);
        else
            std::fprintf(stderr, "huygens: interrupted (%s); %s\n", signalName(stop.signal),
                         imageWritten ? "the image had been written whole" : "nothing written");
        return 128 + stop.signal;
    }
    return validationStatus(engine, 0);
}

}  // namespace

Command addRenderCommand(CLI::App& app) {
    auto args = std::make_shared<RenderArgs>();
    CLI::App* cmd =
        app.add_subcommand("render", "Render a glTF scene (default: the built-in wave-optics scene) to EXR");
    addRenderOptions(cmd, *args, false);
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
