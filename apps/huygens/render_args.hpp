// The options `render` and `reference` share, and the checks both make before a long
// render (the output must be writable, the scene must load).
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "huygens/huygens.hpp"

namespace huygens::cli {

struct RenderArgs {
    std::string scene;
    SceneLoadOptions load;  // --allow-external-files
    std::string output = "render.exr";
    std::string preview;
    RenderOptions render;
    std::string camera;
    std::vector<std::string> aovs;
    std::string mode;  // default: plt for one frame, spatiotemporal for more
    std::string bias = "pairwise";
    std::string jitter = "auto";
    std::string target;
    std::string history = "temporal";
    std::string beamStorage = "compact";
    std::string glossyX2 = "split";
    std::string mirrorReceivers = "on";
    std::string environment;  // --env: a file, constant:R,G,B, none, or "" (the scene's / the default)
    std::optional<float> environmentIntensity;
    std::optional<float> environmentRotation;
    std::optional<float> polarizerAngle;
    float polarizerStrength = 1.0f;
    bool halfFloat = false;
    bool quiet = false;
    DeviceOptions device;
};

// Registers the shared options; `reference` has no --mode and no resampling options.
void addRenderOptions(CLI::App* cmd, RenderArgs& args, bool reference);

// Turns the parsed strings into args.render and validates it (throws InputError).
void prepareRenderOptions(RenderArgs& args);

// Fails before a long render, not after it: the output must be a writable `extension` file.
void checkOutputPath(const std::filesystem::path& path, const char* what, const char* extension);

// A scene file, builtin:NAME, or (empty) the default built-in scene, as it is (bench).
Scene loadSceneFile(const std::string& argument, const SceneLoadOptions& options = {});

// A scene file, builtin:NAME, or (empty) the default built-in scene, with the lighting
// of --env, --env-intensity and --env-rotation applied.
Scene loadScene(const RenderArgs& args);

// An option error in the words of the command line: the library names a RenderOptions or
// EngineOptions field, the CLI its flag ("--spp 0 must be at least 1").
std::string describeWithFlags(const OptionError& error);

// Prints warnings unless quiet, one "huygens: warning:" line each.
void printWarnings(const std::vector<std::string>& warnings, bool quiet);

// "huygens: GPU time: pass 1.23 ms, ..." (nothing when there were no timed passes).
void printPassTimes(const FrameStatistics& statistics);

}  // namespace huygens::cli
