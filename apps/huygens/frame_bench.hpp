// `huygens bench SCENE`: per-pass GPU times of one frame in plt at 1 and 2 spp and in
// spatiotemporal at 1 spp, the bytes of every buffer, and the ratios of the paper's
// Table 1 (docs/performance.md).
#pragma once
#include <string>

#include "huygens/engine.hpp"
#include "huygens/renderer.hpp"

namespace huygens::cli {

struct FrameBenchArgs {
    std::string scene;  // file, builtin:NAME, or empty for the default scene
    int width = 1920;
    int height = 1080;
    int repeats = 1;
};

void benchFrames(Engine& engine, const FrameBenchArgs& args);
// `--soak FRAMES` (soak_bench.cpp): spatiotemporal frames with the camera orbiting; exit
// status 4 if any frame had a non-finite pixel or an invalid beam.
int benchSoak(Engine& engine, const FrameBenchArgs& args, int frames);
// `--startup` (startup_bench.cpp): the host time of the engine (made by the caller, in
// engineSeconds), the scene's load, the Renderer and each pipeline, and the first frame
// of a render in `mode` (1 spp).
void benchStartup(Engine& engine, const FrameBenchArgs& args, Mode mode, double engineSeconds);
// plt 1 spp with pipelines specialized for the scene's features vs with every feature
// (RenderOptions::specializeShaders), per pass group and the ratio.
void benchSpecialization(Engine& engine, const FrameBenchArgs& args);
// plt 1 spp with and without the grating connections (RenderOptions::gratingConnections).
void benchGratingConnections(Engine& engine, const FrameBenchArgs& args);

}  // namespace huygens::cli
