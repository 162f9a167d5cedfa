// Bindings and helpers the temporal, spatial and final passes share (SCENE_BINDING 4).
#ifndef HUYGENS_RESAMPLE_PASS_GLSL
#define HUYGENS_RESAMPLE_PASS_GLSL
#include "shared/frame_layout.h"
#include "shared/plt_layout.h"
#include "shared/resample_layout.h"
#include "lib/camera.glsl"
#include "lib/mirror_receiver.glsl"
#include "lib/reservoir.glsl"
#include "lib/reservoir_shift.glsl"

layout(set = 0, binding = kResampleFrameBinding, scalar) readonly buffer FrameBuffer { FrameConstants frame; };
layout(set = 0, binding = kResampleGBufferBinding, scalar) readonly buffer GBuffer { GBufferTexel gbuffer[]; };
layout(set = 0, binding = kResampleConstantsBinding, scalar) readonly buffer ResampleBuffer { ResampleConstants resampling; };
layout(set = 0, binding = kResampleStatsBinding, scalar) buffer StatsBuffer { FrameStats stats; };

// tile.resample: which reservoirs the final pass resolves (temporal and spatial passes
// have their layer compiled in: lib/reservoir.glsl kReservoirLayer).
layout(push_constant, scalar) uniform Push { TilePush tile; };

// Where the camera ray seeing x starts (lib/camera.glsl cameraEye).
vec3 cameraPosition(vec3 x) { return cameraEye(frame, x); }
// View-space distance along the camera's forward axis, as the g-buffer stores depth.
float viewDepth(vec3 x) { return dot(x - frame.worldFromCamera[3].xyz, -normalize(frame.worldFromCamera[2].xyz)); }

// A stored receiver's depth as reuse compares it (lib/mirror_receiver.glsl).
float storedReceiverDepth(ReservoirHeader h) {
    return receiverDepth(h.x1, h.material, frame.worldFromCamera[3].xyz, viewDepth(h.x1));
}

// The pixel's receiver — x1, or the mirror receiver of its `mirror` texel
// (lib/mirror_receiver.glsl) — and its depth for reuse validation; false where the pixel
// holds no reservoir.
bool pixelReceiverAt(uint index, MirrorTexel mirror, out Receiver rc, out float depth) {
    GBufferTexel g = gbuffer[index];
    if (g.material == kInvalidIndex) return false;
    bool mirrored = mirror.triangle != kInvalidIndex;
    // One receiverOn for both cases: lavapipe would run two.
    rc = receiverOn(mirrored ? mirror.triangle : g.triangle,
                    mirrored ? unpackUnorm2x16(mirror.barycentrics) : g.barycentrics,
                    mirrored ? g.position : cameraPosition(g.position));
    if (mirrored) rc.material |= kMirrorReceiverFlag;
    depth = receiverDepth(rc.position, rc.material, frame.worldFromCamera[3].xyz, g.depth);
    return mirrored || receiverResamples(rc);
}
bool pixelReceiver(uint index, out Receiver rc, out float depth) {
    return pixelReceiverAt(index, loadMirrorTexel(resampling, index), rc, depth);
}

// The receiver of a neighbour pixel that passed validation against `rc` (the same
// material), as pixelReceiver builds it. Where nothing lets a material vary over a
// surface (no textures, vertex colours, normal maps or gratings) and no pixel can be a
// mirror receiver, that is rc's scatter with the neighbour's geometry from the g-buffer:
// the triangle and the material are not read again (scattered loads are most of the
// spatial pass's cost on lavapipe). The coat's normal is the shading normal there
// (lib/materials/clearcoat.glsl coatNormalFor turns it to the receiver's side).
Receiver neighbourReceiver(uint index, Receiver rc) {
    Receiver rq;
    float unusedDepth;
    if (sceneHas(kSceneFeatureTextures | kSceneFeatureVertexColors | kSceneFeatureNormalMaps | kSceneFeatureGrating |
                 kSceneFeatureMirrors)) {
        pixelReceiver(index, rq, unusedDepth);
        return rq;
    }
    GBufferTexel g = gbuffer[index];
    SurfacePoint p;
    p.position = g.position;
    // The g-buffer's normals face the camera ray, as a pair: receiverFrom turns both to
    // the receiver's camera point, as it turns the surface's.
    p.geometricNormal = g.geometricNormal;
    p.shadingNormal = g.shadingNormal;
    p.material = g.material;
    rq = receiverFrom(p, rc.bsdf, cameraPosition(g.position));
    rq.bsdf.coatNormal = rq.normal;
    return rq;
}

// What reuse validation compares of a pixel's receiver, without its material's
// parameters; false where nothing was hit.
bool receiverOutline(uint index, out vec3 normal, out float depth, out uint material) {
    GBufferTexel g = gbuffer[index];
    normal = g.shadingNormal;
    depth = g.depth;
    material = g.material;
    if (g.material == kInvalidIndex) return false;
    MirrorTexel mirror = loadMirrorTexel(resampling, index);
    if (mirror.triangle != kInvalidIndex) {
        SurfacePoint p = surfaceAt(mirror.triangle, unpackUnorm2x16(mirror.barycentrics));
        normal = dot(p.geometricNormal, g.position - p.position) > 0.0 ? p.shadingNormal : -p.shadingNormal;
        material = p.material | kMirrorReceiverFlag;
        depth = receiverDepth(p.position, material, frame.worldFromCamera[3].xyz, 0.0);
    }
    return true;
}
#endif
