// Temporal and spatiotemporal resampling of stored PLT beams (docs/resampling.md): the
// PLT stage writes candidate reservoirs, then temporal (and spatial) reuse merge them
// with last frame's and the neighbours', and the final pass resolves the chosen beams.
#pragma once
#include <memory>

#include "frame/frame_pipeline.hpp"

namespace huygens::frame {

std::unique_ptr<FramePipeline> makeResamplingPipeline(const FrameInputs& in);

}  // namespace huygens::frame
