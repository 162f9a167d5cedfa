#version 460
// Final pass (docs/resampling.md): each layer's selected sample's beams go through the
// non-delta scatter at x1 toward the detector, are measured and weighted by the reservoir's
// contribution weight W, and are added to what the solve pass measured directly
// (emission at x1 and the paths through x1's delta lobes) — every pixel's in temporal
// mode; in spatiotemporal mode the spatial pass resolves all but the mirror pixels'
// (shared/resample_layout.h kSpatialStoresConstantId). A mirror receiver's beams
// scatter toward x1 and reach the detector through x1's mirror, with the receiver's own
// emission (docs/resampling.md "Mirror receivers").
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_scalar_block_layout : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#extension GL_EXT_control_flow_attributes : require

#define SCENE_BINDING kFinalSceneBinding
#define HUYGENS_RESOLVES_MIRROR_RECEIVERS
#include "shared/frame_layout.h"
#include "shared/resample_layout.h"
#include "lib/dispatch.glsl"
#include "lib/reservoir_shift.glsl"
#include "lib/resolve.glsl"

layout(local_size_x = kTileSize, local_size_y = kTileSize) in;

// Which pixels this pipeline resolves (shared/resample_layout.h): the plain one compiles
// the mirror code out and leaves mirror pixels to the mirror one, dispatched over the
// tiles that hold them.
layout(constant_id = kFinalPixelsConstantId) const uint kFinalPixels = kFinalPlainPixels;

void main() {
    uvec2 pixel;
    bool mirrorDispatch = kFinalPixels == kFinalMirrorPixels;
    if (!(mirrorDispatch ? mirrorTilePixel(resampling, frame.dispatch, pixel) : tilePixel(frame.dispatch, pixel))) return;
    uint index = pixel.y * frame.dispatch.imageSize.x + pixel.x;
    MirrorTexel mirror = loadMirrorTexel(resampling, index);
    if ((mirror.triangle != kInvalidIndex) != mirrorDispatch) return;  // the other pipeline's pixel
    if (!mirrorDispatch) mirror = MirrorTexel(kInvalidIndex, 0u);      // compiles the mirror code out
    Receiver rc;
    float unusedDepth;
    if (!pixelReceiverAt(index, mirror, rc, unusedDepth)) return;
    vec3 rgb = vec3(0.0);
    uint invalid = 0u;
    ViewPath view = straightView(cameraPosition(rc.position));
    if (mirror.triangle != kInvalidIndex) {
        GBufferTexel g = gbuffer[index];
        view.eye = cameraPosition(g.position);
        view.throughMirror = true;
        view.mirror = receiverAt(g, view.eye);
        // The receiver's own emission toward x1, seen through the mirror in every frame
        // (the solve leaves the path's hit of it out), as the solve measures x1's.
        SurfacePoint p = surfaceAt(mirror.triangle, unpackUnorm2x16(mirror.barycentrics));
        if (rc.bsdf.emission.w > 0.0 && dot(p.geometricNormal, rc.toCamera) > 0.0) {
            RandomStream pathRng = pathStream(pixel, tile.sampleIndex, frame.seed);
            rgb += measureSourceSets(rc.bsdf.emission, 1.0, rc.toCamera, coherenceFromAreaSource(triangleArea(p.triangle)),
                                     false, kEmissionSpectra, rc, nextRandom(pathRng), view, frame.worldFromCamera[0].xyz,
                                     tile, invalid);
        }
    }
    for (uint layer = 0u; layer < kReservoirLayers; ++layer) {
        ReservoirStore store = tile.resample == kFinalFromSpatial ? spatialStore(resampling, layer)
                                                                  : currentStore(resampling, layer);
        rgb += resolveWeighted(loadFrom(store, index), rc, view, pixel, invalid);
    }
    if (invalid > 0u) atomicAdd(stats.invalidBeams, invalid);
    radiance[index].rgb += rgb;
}
