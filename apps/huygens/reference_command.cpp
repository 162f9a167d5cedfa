// `huygens reference`: a PLT image accumulated over many samples, rendered in pieces of
// --checkpoint-every samples. After each piece the mean so far goes to a checkpoint EXR
// beside the output, so an interrupted run (Ctrl-C, a session's time limit) loses at most
// one piece: `--resume` continues it, and a finished reference can be extended to more
// samples the same way. Piece k renders rounds [first, first + n) of the seed's random
// sequence (RenderOptions::firstSample), so the pieces together are the one-piece image.
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "interruption.hpp"
#include "progress.hpp"
#include "render_args.hpp"

namespace huygens::cli {

namespace {

namespace fs = std::filesystem;

struct ReferenceArgs {
    RenderArgs render;
    int checkpointEvery = 64;
    std::optional<int> pauseAfter;  // none: run to --spp
    bool resume = false;
};

// "out.exr" -> "out.partial.exr".
fs::path checkpointPathFor(const fs::path& output) {
    fs::path path = output;
    path.replace_extension(".partial.exr");
    return path;
}

// Everything that decides the image, as EXR string attributes "reference.KEY": a resumed
// run must match them all, or it would average two different images.
std::map<std::string, std::string> fingerprint(const RenderArgs& args) {
    const RenderOptions& o = args.render;
    std::string aovs;
    for (Aov aov : o.aovs) aovs += (aovs.empty() ? "" : ",") + std::string(aovName(aov));
    return {{"scene", args.scene.empty() ? "builtin:" + Scene::defaultBuiltin() : args.scene},
            {"width", std::to_string(o.width)},
            {"height", std::to_string(o.height)},
            {"seed", std::to_string(o.seed)},
            {"jitter", o.jitter == RenderOptions::Jitter::On ? "on" : "off"},
            {"max-depth", std::to_string(o.maxDepth)},
            {"camera", o.camera.value_or("default")},
            {"polarizer", o.polarizer ? describe(*o.polarizer) : "none"},
            {"default-light", o.defaultLight ? "on" : "off"},
            {"env", args.environment.empty() ? "scene" : args.environment},
            {"env-intensity", std::to_string(args.environmentIntensity.value_or(1.0f))},
            {"env-rotation", std::to_string(args.environmentRotation.value_or(0.0f))},
            {"grating-connections", o.gratingConnections ? "on" : "off"},
            {"aov", aovs.empty() ? "none" : aovs},
            {"software", versionString()}};
}

// The running sum of every layer's samples, in double so that 4096 pieces add exactly enough.
struct Accumulation {
    Image layout;                          // sizes and channel names; pixels unused
    std::vector<std::vector<double>> sum;  // per layer
    int samples = 0;
    double seconds = 0.0;  // render time over every run that contributed

    // Layers are matched by their channel names: an EXR read back lists them in its own
    // (sorted) order, the renderer in the order of --aov.
    void add(const Image& mean, int count) {
        if (sum.empty()) {
            layout = mean;
            for (const ImageLayer& layer : mean.layers) sum.emplace_back(layer.pixels.size(), 0.0);
        }
        for (std::size_t l = 0; l < sum.size(); ++l) {
            const ImageLayer* layer = mean.find(layout.layers[l].channelNames.at(0));
            if (!layer || layer->channelNames != layout.layers[l].channelNames || layer->pixels.size() != sum[l].size())
                throw InputError("the checkpoint's layers differ from this run's (layer '" +
                                 layout.layers[l].channelNames.at(0) + "')");
            for (std::size_t i = 0; i < sum[l].size(); ++i) sum[l][i] += double(layer->pixels[i]) * count;
        }
        if (mean.layers.size() != sum.size()) throw InputError("the checkpoint's layers differ from this run's");
        samples += count;
    }

    Image mean() const {
        Image image = layout;
        for (std::size_t l = 0; l < sum.size(); ++l)
            for (std::size_t i = 0; i < sum[l].size(); ++i) image.layers[l].pixels[i] = float(sum[l][i] / samples);
        return image;
    }
};

ImageMetadata referenceMetadata(ImageMetadata base, const Accumulation& acc,
                                const std::map<std::string, std::string>& keys) {
    base.samplesPerPixel = acc.samples;
    base.renderTimeSeconds = acc.seconds;
    for (const auto& [key, value] : keys) base.extra["reference." + key] = value;
    return base;
}

// Loads what a resumed run continues from and checks it was made with the same options.
Accumulation resumeFrom(const fs::path& source, const std::map<std::string, std::string>& keys, int target) {
    ImageMetadata meta;
    const Image image = readExr(source, &meta);
    for (const auto& [key, value] : keys) {
        const auto found = meta.extra.find("reference." + key);
        if (found == meta.extra.end())
            throw InputError("cannot resume '" + source.string() + "': it has no 'reference." + key +
                             "' attribute (not written by a resumable huygens reference)");
        if (found->second != value)
            throw InputError("cannot resume '" + source.string() + "': it was rendered with " + key + " " +
                             found->second + ", this run asks for " + value);
    }
    if (meta.samplesPerPixel < 1 || meta.samplesPerPixel > target)
        throw InputError("cannot resume '" + source.string() + "': it holds " + std::to_string(meta.samplesPerPixel) +
                         " spp, this run asks for --spp " + std::to_string(target));
    Accumulation acc;
    acc.add(image, meta.samplesPerPixel);
    acc.seconds = meta.renderTimeSeconds;
    return acc;
}

void checkReferenceOptions(const ReferenceArgs& a) {
    if (a.checkpointEvery < 1)
        throw InputError("--checkpoint-every " + std::to_string(a.checkpointEvery) + " must be at least 1");
    if (a.pauseAfter && *a.pauseAfter < 1)
        throw InputError("--pause-after " + std::to_string(*a.pauseAfter) +
                         " must be at least 1 (leave it out to run to --spp)");
    if (a.render.output.size() > 12 && a.render.output.rfind(".partial.exr") == a.render.output.size() - 12)
        throw InputError("output '" + a.render.output +
                         "' is a checkpoint name; choose one not ending in .partial.exr");
}

int runReference(ReferenceArgs& a) {
    RenderArgs& args = a.render;
    prepareRenderOptions(args);
    checkReferenceOptions(a);
    const int target = args.render.samplesPerPixel;
    // A reference averages jittered rays unless asked for pixel centres: decide once, so
    // every piece (and a resumed run) agrees whatever its own sample count.
    if (args.render.jitter == RenderOptions::Jitter::Auto)
        args.render.jitter = target > 1 ? RenderOptions::Jitter::On : RenderOptions::Jitter::Off;
    const fs::path output = args.output, checkpoint = checkpointPathFor(output);
    checkOutputPath(output, "output", ".exr");
    if (!args.preview.empty()) checkOutputPath(args.preview, "preview", ".png");
    const auto keys = fingerprint(args);

    Accumulation acc;
    if (a.resume) {
        const fs::path source = fs::exists(checkpoint) ? checkpoint : output;
        if (!fs::exists(source))
            throw InputError("nothing to resume: neither '" + checkpoint.string() + "' nor '" + output.string() +
                             "' exists");
        acc = resumeFrom(source, keys, target);
        if (acc.samples == target && source == output) {
            if (!args.quiet)
                std::fprintf(stderr, "huygens: %s already holds %d spp; nothing to do\n", output.c_str(), target);
            return 0;
        }
        if (!args.quiet)
            std::fprintf(stderr, "huygens: resuming %s at %d/%d spp\n", source.c_str(), acc.samples, target);
    } else if (fs::exists(checkpoint)) {
        throw InputError("'" + checkpoint.string() +
                         "' holds an interrupted reference: pass --resume to continue it, "
                         "or delete it to start over");
    }
    const int stopAt = a.pauseAfter ? std::min(target, acc.samples + *a.pauseAfter) : target;
    const int firstOfRun = acc.samples;

    Scene scene = loadScene(args);
    printWarnings(scene.warnings, args.quiet);
    Engine engine(args.device.engineOptions());
    std::unique_ptr<Renderer> renderer;
    int pieceSize = 0;
    ImageMetadata base;
    FrameStatistics lastStatistics;
    std::optional<Image> image;  // the finished reference
    try {
        const Deferral deferral;  // checkpoints and the output are written whole, or not at all
        ProgressBar bar("reference", !args.quiet);
        while (acc.samples < stopAt) {
            const int piece = std::min(a.checkpointEvery, stopAt - acc.samples);
            if (!renderer || piece != pieceSize) {
                RenderOptions options = args.render;
                options.samplesPerPixel = piece;
                options.firstSample = std::uint32_t(acc.samples);
                renderer = std::make_unique<Renderer>(engine, scene, options);
                if (pieceSize == 0) printWarnings(renderer->warnings(), args.quiet);
                pieceSize = piece;
            }
            const int before = acc.samples;
            renderer->renderFrame([&](int done, int) {
                stopIfInterrupted();
                bar.update(before + done, target, firstOfRun);
            });
            acc.add(renderer->image(), piece);
            acc.seconds += renderer->statistics().wallSeconds;
            base = renderer->metadata();
            lastStatistics = renderer->statistics();
            if (acc.samples < target) writeExr(checkpoint, acc.mean(), referenceMetadata(base, acc, keys));
            stopIfInterrupted();
        }
        if (acc.samples == target) {
            image = acc.mean();
            writeExr(output, *image, referenceMetadata(base, acc, keys), {args.halfFloat});
            std::error_code ignored;
            fs::remove(checkpoint, ignored);
            if (!args.preview.empty()) writePngPreview(args.preview, *image);
        }
        stopIfInterrupted();
    } catch (const Interrupted& stop) {
        if (image)
            std::fprintf(stderr, "huygens: interrupted (%s); the reference had been written whole to %s\n",
                         signalName(stop.signal), output.c_str());
        else if (fs::exists(checkpoint))
            std::fprintf(stderr,
                         "huygens: interrupted (%s); %d/%d spp are in %s: run the same command with --resume to go "
                         "on\n",
                         signalName(stop.signal), acc.samples, target, checkpoint.c_str());
        else
            std::fprintf(stderr,
                         "huygens: interrupted (%s) before the first checkpoint (--checkpoint-every %d); nothing "
                         "saved\n",
                         signalName(stop.signal), a.checkpointEvery);
        return 128 + stop.signal;
    }

    if (!image) {
        if (!args.quiet)
            std::fprintf(stderr, "huygens: paused at %d/%d spp in %s: run the same command with --resume to go on\n",
                         acc.samples, target, checkpoint.c_str());
        return validationStatus(engine, 0);
    }
    if (!args.quiet) {
        std::fprintf(stderr, "huygens: %s: %dx%d, %d spp (plt) on %s in %.2fs (%d spp in this run) -> %s\n",
                     scene.name.c_str(), image->width, image->height, target, engine.device().name.c_str(), acc.seconds,
                     target - firstOfRun, output.c_str());
        printPassTimes(lastStatistics);
    }
    return validationStatus(engine, 0);
}

}  // namespace

Command addReferenceCommand(CLI::App& app) {
    auto a = std::make_shared<ReferenceArgs>();
    RenderArgs& args = a->render;
    args.mode = "plt";
    args.output = "reference.exr";
    args.render.width = 128;
    args.render.height = 128;
    args.render.samplesPerPixel = 4096;
    CLI::App* cmd = app.add_subcommand(
        "reference",
        "Accumulate a PLT reference image (many samples, progress and ETA, resumable) for the quality suite");
    addRenderOptions(cmd, args, true);
    cmd->add_option("--checkpoint-every", a->checkpointEvery,
                    "Write the mean so far to OUTPUT.partial.exr after every this many samples")
        ->capture_default_str();
    cmd->add_flag("--resume", a->resume,
                  "Continue OUTPUT.partial.exr (or extend a finished OUTPUT to --spp); the other options must match");
    cmd->add_option("--pause-after", a->pauseAfter,
                    "Stop after this many samples of this run, keeping the checkpoint for --resume");
    return [cmd, a]() -> int { return cmd->parsed() ? runReference(*a) : 0; };
}

}  // namespace huygens::cli
