// Per-frame constants and the g-buffer.
#ifndef HUYGENS_FRAME_LAYOUT_H
#define HUYGENS_FRAME_LAYOUT_H
#include "host_device.h"
#include "dispatch.h"

HD_BEGIN_NAMESPACE

// gbuffer.comp's bindings (set 0); the scene's follow from kGBufferSceneBinding.
HD_CONST(uint, kGBufferFrameBinding, 0u);   // FrameConstants
HD_CONST(uint, kGBufferOutputBinding, 1u);  // GBufferTexel per pixel (written)
HD_CONST(uint, kGBufferAlbedoBinding, 2u);  // vec4 per pixel (written)
HD_CONST(uint, kGBufferStatsBinding, 3u);   // FrameStats
HD_CONST(uint, kGBufferSceneBinding, 4u);

// accumulate.comp's bindings; the scene's follow from kAccumulateSceneBinding.
HD_CONST(uint, kAccumulateFrameBinding, 0u);
HD_CONST(uint, kAccumulateGBufferBinding, 1u);
HD_CONST(uint, kAccumulateAlbedoBinding, 2u);
HD_CONST(uint, kAccumulateOutputBinding, 3u);    // AccumTexel per pixel
HD_CONST(uint, kAccumulateRadianceBinding, 4u);  // this round's beauty (plt and resampling)
HD_CONST(uint, kAccumulateSceneBinding, 5u);

// FrameConstants::projection, the values of huygens::Projection.
HD_CONST(uint, kProjectionPerspective, 0u);
HD_CONST(uint, kProjectionOrthographic, 1u);

struct FrameConstants {
    mat4 worldFromCamera;    // camera looks down -Z
    mat4 prevWorldToClip;    // previous frame's view-projection, for motion vectors
    vec2 filmHalfExtent;     // perspective: tan(half the field of view); orthographic: half
                             // the view's size in world units (x: horizontal, y: vertical)
    uint frameIndex;
    uint seed;
    uint triangleCount;
    uint nodeCount;
    uint materialCount;
    uint textureCount;
    TileDispatch dispatch;
    uint projection;         // kProjectionPerspective or kProjectionOrthographic
    uint pad0;
    uint pad1;
    uint pad2;
};
HD_CHECK_SIZE(FrameConstants, 208);
HD_CHECK_OFFSET(FrameConstants, filmHalfExtent, 128);
HD_CHECK_OFFSET(FrameConstants, dispatch, 160);

// Changes every dispatch round (one sample per round).
struct SamplePush {
    uint sampleIndex;   // index in the running average
    uint randomIndex;   // which random numbers: the round counted over every frame
    uint beautySource;  // accumulate: 0 preview shading, 1 the PLT radiance buffer
    uint jitter;        // 1: the camera ray goes through a random point of the pixel
};
HD_CHECK_SIZE(SamplePush, 16);

// The visible point x1 of one pixel sample: 64 bytes.
struct GBufferTexel {
    vec3 position;        // world space
    float depth;          // view-space distance along -Z; 0 where nothing was hit
    vec3 shadingNormal;   // interpolated, facing the camera
    uint material;        // kInvalidIndex where nothing was hit
    vec3 geometricNormal; // facing the camera
    uint triangle;        // GPU order; kInvalidIndex where nothing was hit
    vec2 prevPixel;       // where x1 was in the previous frame (pixel coordinates)
    vec2 barycentrics;    // of the hit in `triangle` (lib/surface.glsl surfaceAt); where nothing
                          // was hit, the camera ray's direction (lib/surface.glsl octEncode)
};
HD_CHECK_SIZE(GBufferTexel, 64);
HD_CHECK_OFFSET(GBufferTexel, shadingNormal, 16);
HD_CHECK_OFFSET(GBufferTexel, prevPixel, 48);

// Running averages of the output layers, one per pixel: 80 bytes.
// 64 B: a 1920x1080 image's accumulation buffer (133 MB) must stay inside the 128 MiB
// storage-buffer binding limit.
struct AccumTexel {
    vec4 beauty;           // rgb, a = coverage
    vec4 albedoDepth;      // rgb albedo, w view depth
    vec4 normalMotionX;    // xyz shading normal, w motion x (prevPixel - pixel)
    vec4 positionMotionY;  // xyz position, w motion y
};
HD_CHECK_SIZE(AccumTexel, 64);

// Counters the host reads after a frame, to catch lost work.
struct FrameStats {
    uint truncatedRays;   // rays that ran out of kTraversalBudget
    uint invalidBeams;    // PLT beams measured as NaN or Inf (dropped)
    uint pad1;
    uint pad2;
};
HD_CHECK_SIZE(FrameStats, 16);

HD_END_NAMESPACE
#endif
