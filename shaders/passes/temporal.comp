#version 460
// Temporal reuse (docs/resampling.md): this frame's candidate reservoir at x1 (written by
// the solve pass) merges, in place, with last frame's final reservoir where x1 was —
// reprojected through the g-buffer's previous-frame pixel, validated on normal, depth
// and material, its M capped and its age limited, its sample moved to this x1.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_scalar_block_layout : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require

#define SCENE_BINDING kTemporalSceneBinding
#include "shared/frame_layout.h"
#include "shared/resample_layout.h"
#include "lib/dispatch.glsl"
#include "lib/reservoir_shift.glsl"
#include "lib/resample_pass.glsl"

layout(local_size_x = kTileSize, local_size_y = kTileSize) in;

void main() {
    uvec2 pixel;
    if (!tilePixel(frame.dispatch, pixel)) return;
    uint index = pixel.y * frame.dispatch.imageSize.x + pixel.x;
    uint layer = kReservoirLayer;
    Reservoir current = loadFrom(currentStore(resampling, layer), index);
    GBufferTexel g = gbuffer[index];
    Receiver rc;
    float depth;
    if (!pixelReceiver(index, rc, depth)) return;
    // The candidate was drawn at the sample pass's x1, whose barycentrics the path buffer
    // keeps at 16 bits: it is the g-buffer's x1 to that precision. Every later pass (and
    // the next frame, as history) compares receivers by position, and a sample that may
    // only stay (x2 not rough) would look moved by the rounding: 1/Z would then leave the
    // history out of Z and brighten (+9 % after 16 frames on a glTF Cornell box whose
    // walls are glossy). So the candidate's receiver is the g-buffer's.
    current.h.x1 = rc.position;
    current.h.n1 = packDirection(rc.normal);
    storeHeaderTo(currentStore(resampling, layer), index, current.h);
    if (resampling.historyValid == 0u) return;

    ivec2 previous = ivec2(floor(g.prevPixel));
    if (any(lessThan(previous, ivec2(0))) || any(greaterThanEqual(previous, ivec2(frame.dispatch.imageSize)))) return;
    uint previousIndex = uint(previous.y) * frame.dispatch.imageSize.x + uint(previous.x);
    Reservoir history = loadFrom(historyStore(resampling, layer), previousIndex);
    vec3 historyNormal = unpackDirection(history.h.n1);
    if (history.h.M <= 0.0 || sampleAge(history.h) >= resampling.maxAge ||
        !similarReceivers(rc.normal, depth, rc.material, historyNormal, storedReceiverDepth(history.h),
                          history.h.material, resampling))
        return;
    history.h.M = min(history.h.M, resampling.historyCap * max(current.h.M, 1.0));

    RandomStream rng = randomStream(pixel, frame.frameIndex, frame.seed ^ (0x2c1b3c6du + layer));
    Merge merge = beginMerge();
    streamSource(merge, 0, current.h.targetValue * current.h.W * current.h.M, 0.0);
    Reservoir moved = history;
    float jacobian;
    uint truncated = 0u;
    float historyTarget = movedTarget(moved, rc, resampling.target, true, truncated, jacobian);
    streamSource(merge, 1, historyTarget * history.h.W * history.h.M * jacobian, nextRandom(rng));
    float M = current.h.M + history.h.M;
    Reservoir chosen = merge.chosen == 1 ? moved : current;
    float chosenTarget = merge.chosen == 1 ? historyTarget : current.h.targetValue;
    float normalization = M;
    if (resampling.bias != kBiasBiased && merge.chosen >= 0) {
        // 1/Z: only the sources that could have produced the chosen sample count. (Under
        // pairwise MIS too: for a static camera both sources share the receiver and the
        // target, where 1/Z is the balance heuristic.)
        normalization = current.h.M;
        bool historyProduces = merge.chosen == 1;
        if (!historyProduces) {
            float unused;
            historyProduces = canTake(chosen.h, history.h.x1, historyNormal, historyNormal, true, truncated, unused);
        }
        if (historyProduces) normalization += history.h.M;
    }
    if (truncated > 0u) atomicAdd(stats.truncatedRays, truncated);
    chosen.h.W = contributionWeight(merge, normalization, chosenTarget);
    chosen.h.targetValue = chosenTarget;
    chosen.h.M = M;
    chosen.h.x1 = rc.position;
    chosen.h.n1 = packDirection(rc.normal);
    chosen.h.material = rc.material;
    chosen.h.depth = depth;
    uint age = merge.chosen == 1 ? sampleAge(history.h) + 1u : 0u;
    chosen.h.info = (chosen.h.info & ~(255u << kSampleAgeShift)) | (min(age, 255u) << kSampleAgeShift);
    if (merge.chosen < 0) chosen.h.info = kSampleNone;
    storeTo(currentStore(resampling, layer), index, chosen);
}
