#version 460
// Spatial reuse (docs/resampling.md): the temporal pass's reservoir at this pixel merges
// with those of k neighbours in a disc (a golden-angle spiral turned per pixel), each
// validated on normal, depth and material, its sample moved here with the reconnection
// Jacobian and a visibility ray. Writes the frame's final reservoirs (the next frame's
// history) into the spatial buffer.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_scalar_block_layout : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require

#define SCENE_BINDING kSpatialSceneBinding
#include "shared/frame_layout.h"
#include "shared/resample_layout.h"
#include "lib/dispatch.glsl"
#include "lib/reservoir_shift.glsl"
#include "lib/resample_pass.glsl"

layout(local_size_x = kTileSize, local_size_y = kTileSize) in;

// What the 1/Z normalization needs of each source after the merge.
struct Source {
    vec3 x1;
    vec3 normal;
    float M;
};

void main() {
    uvec2 pixel;
    if (!tilePixel(frame.dispatch, pixel)) return;
    uint index = pixel.y * frame.dispatch.imageSize.x + pixel.x;
    uint layer = tile.resample;
    Reservoir own = loadFrom(currentStore(resampling, layer), index);
    GBufferTexel g = gbuffer[index];
    Receiver rc;
    bool resamples = g.material != kInvalidIndex;
    if (resamples) {
        rc = receiverAt(g, cameraPosition(g.position));
        resamples = receiverResamples(rc);
    }
    if (!resamples) {
        storeTo(spatialStore(resampling, layer), index, own);
        return;
    }

    RandomStream rng = randomStream(pixel, frame.frameIndex, frame.seed ^ (0x7f4a7c15u + layer));
    Merge merge = beginMerge();
    streamSource(merge, 0, own.h.targetValue * own.h.W * own.h.M, 0.0);
    Reservoir chosen = own;
    float chosenTarget = own.h.targetValue;
    float M = own.h.M;
    Source sources[kMaxSpatialNeighbours];
    uint sourceCount = 0u;
    uint truncated = 0u;
    uint neighbours = min(resampling.neighbours, kMaxSpatialNeighbours);
    float turn = nextRandom(rng);
    float shrink = nextRandom(rng);
    for (uint k = 0u; k < neighbours; ++k) {
        float radius = resampling.radius_px * sqrt((float(k) + shrink) / float(neighbours));
        float angle = 6.28318530718 * (turn + float(k) * 0.618033988749);
        ivec2 q = ivec2(vec2(pixel) + 0.5 + radius * vec2(cos(angle), sin(angle)));
        if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, ivec2(frame.dispatch.imageSize))) ||
            all(equal(uvec2(q), pixel)))
            continue;
        uint qIndex = uint(q.y) * frame.dispatch.imageSize.x + uint(q.x);
        GBufferTexel gq = gbuffer[qIndex];
        if (gq.material == kInvalidIndex ||
            !similarReceivers(rc.normal, g.depth, rc.material, gq.shadingNormal, gq.depth, gq.material, resampling))
            continue;
        Reservoir neighbour = loadFrom(currentStore(resampling, layer), qIndex);
        if (neighbour.h.M <= 0.0) continue;
        sources[sourceCount++] = Source(neighbour.h.x1, unpackDirection(neighbour.h.n1), neighbour.h.M);
        M += neighbour.h.M;
        float jacobian;
        if (!shiftGeometry(neighbour.h, rc.position, rc.normal, jacobian) ||
            !sampleVisible(neighbour.h, rc.position, rc.side, truncated))
            continue;
        repropagate(neighbour, rc.position, rc.normal);
        float target = targetFunction(neighbour, rc, resampling.target);
        if (streamSource(merge, int(sourceCount), target * neighbour.h.W * neighbour.h.M * jacobian, nextRandom(rng))) {
            chosen = neighbour;
            chosenTarget = target;
        }
    }
    float normalization = M;
    if (resampling.bias == kBiasUnbiased && merge.chosen >= 0) {
        // 1/Z over the sources that could have produced the chosen sample (the receiver
        // could: it just took it or drew it; the source it came from could).
        normalization = own.h.M;
        for (uint s = 0u; s < sourceCount; ++s) {
            float unused;
            bool produces = int(s + 1u) == merge.chosen ||
                            (shiftGeometry(chosen.h, sources[s].x1, sources[s].normal, unused) &&
                             sampleVisible(chosen.h, sources[s].x1, sources[s].normal, truncated));
            if (produces) normalization += sources[s].M;
        }
    }
    if (truncated > 0u) atomicAdd(stats.truncatedRays, truncated);
    chosen.h.W = contributionWeight(merge, normalization, chosenTarget);
    chosen.h.targetValue = chosenTarget;
    chosen.h.M = M;
    chosen.h.x1 = rc.position;
    chosen.h.n1 = packDirection(rc.normal);
    chosen.h.material = rc.material;
    chosen.h.depth = g.depth;
    if (merge.chosen < 0) chosen.h.info = kSampleNone;
    storeTo(spatialStore(resampling, layer), index, chosen);
}
