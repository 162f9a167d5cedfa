// Bindings and helpers the temporal, spatial and final passes share (SCENE_BINDING 4).
#ifndef HUYGENS_RESAMPLE_PASS_GLSL
#define HUYGENS_RESAMPLE_PASS_GLSL
#include "shared/frame_layout.h"
#include "shared/plt_layout.h"
#include "shared/resample_layout.h"
#include "lib/camera.glsl"
#include "lib/reservoir.glsl"

layout(set = 0, binding = kResampleFrameBinding, scalar) readonly buffer FrameBuffer { FrameConstants frame; };
layout(set = 0, binding = kResampleGBufferBinding, scalar) readonly buffer GBuffer { GBufferTexel gbuffer[]; };
layout(set = 0, binding = kResampleConstantsBinding, scalar) readonly buffer ResampleBuffer { ResampleConstants resampling; };
layout(set = 0, binding = kResampleStatsBinding, scalar) buffer StatsBuffer { FrameStats stats; };

// tile.resample: the layer (temporal, spatial) or which reservoirs to resolve (final).
layout(push_constant, scalar) uniform Push { TilePush tile; };

// Where the camera ray seeing x starts (lib/camera.glsl cameraEye).
vec3 cameraPosition(vec3 x) { return cameraEye(frame, x); }
// View-space distance along the camera's forward axis, as the g-buffer stores depth.
float viewDepth(vec3 x) { return dot(x - frame.worldFromCamera[3].xyz, -normalize(frame.worldFromCamera[2].xyz)); }
#endif
