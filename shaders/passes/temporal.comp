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
    ReservoirStore store = currentStore(resampling, layer);
    GBufferTexel g = gbuffer[index];
    Receiver rc;
    float depth;
    if (!pixelReceiver(index, rc, depth)) return;
    // Both sources are weighed as TargetSources; only the chosen one's beams are loaded.
    TargetSource current = loadTargetSourceFrom(store, index);
    ReservoirHeader currentStored = current.h;    // The candidate was drawn at the sample pass's x1, whose barycentrics the path buffer
    // keeps at 16 bits: it is the g-buffer's x1 to that precision. Every later pass (and
    // the next frame, as history) compares receivers by position, and a sample that may
    // only stay (x2 not rough) would look moved by the rounding: 1/Z would then leave the
    // history out of Z and brighten (+9 % after 16 frames on a glTF Cornell box whose
    // walls are glossy). So the candidate's receiver is the g-buffer's.
    current.h.x1 = rc.position;
    current.h.n1 = packDirection(rc.normal);

    ivec2 previous = ivec2(floor(g.prevPixel));
    if (resampling.historyValid == 0u || any(lessThan(previous, ivec2(0))) ||
        any(greaterThanEqual(previous, ivec2(frame.dispatch.imageSize)))) {
        storeHeaderTo(store, index, current.h);  // the candidate stays, at the g-buffer's x1
        return;
    }
    uint previousIndex = uint(previous.y) * frame.dispatch.imageSize.x + uint(previous.x);
    ReservoirStore past = historyStore(resampling, layer);
    TargetSource history = loadTargetSourceFrom(past, previousIndex);
    ReservoirHeader historyStored = history.h;    vec3 historyNormal = unpackDirection(history.h.n1);
    if (history.h.M <= 0.0 || sampleAge(history.h) >= resampling.maxAge ||
        !similarReceivers(rc.normal, depth, rc.material, historyNormal, storedReceiverDepth(history.h),
                          history.h.material, resampling)) {
        storeHeaderTo(store, index, current.h);
        return;
    }
    history.h.M = min(history.h.M, resampling.historyCap * max(current.h.M, 1.0));

    RandomStream rng = randomStream(pixel, frame.frameIndex, frame.seed ^ (0x2c1b3c6du + layer));
    Merge merge = beginMerge();
    streamSource(merge, 0, current.h.targetValue * current.h.W * current.h.M, 0.0);
    float jacobian;
    uint truncated = 0u;
    float historyTarget = shiftedTarget(history, rc, resampling.target, true, truncated, jacobian);
    streamSource(merge, 1, historyTarget * history.h.W * history.h.M * jacobian, nextRandom(rng));
    float M = current.h.M + history.h.M;
    bool historyChosen = merge.chosen == 1;
    ReservoirHeader chosen = historyChosen ? history.h : current.h;
    float chosenTarget = historyChosen ? historyTarget : current.h.targetValue;
    float normalization = M;
    if (resampling.bias != kBiasBiased && merge.chosen >= 0) {
        // 1/Z: only the sources that could have produced the chosen sample count. (Under
        // pairwise MIS too: for a static camera both sources share the receiver and the
        // target, where 1/Z is the balance heuristic.)
        normalization = current.h.M;
        bool historyProduces = historyChosen;
        if (!historyProduces) {
            float unused;
            historyProduces = canTake(chosen, history.h.x1, historyNormal, historyNormal, true, truncated, unused);
        }
        if (historyProduces) normalization += history.h.M;
    }
    if (truncated > 0u) atomicAdd(stats.truncatedRays, truncated);
    // The chosen sample's beams: the history's moved here, or the candidate's as the
    // solve stored them.
    Reservoir r = loadWithHeader(historyChosen ? past : store, historyChosen ? previousIndex : index,
                                 historyChosen ? historyStored : currentStored);
    if (historyChosen) repropagate(r, rc.position, rc.normal);
    r.h = chosen;
    r.h.W = contributionWeight(merge, normalization, chosenTarget);
    r.h.targetValue = chosenTarget;
    r.h.M = M;
    r.h.x1 = rc.position;
    r.h.n1 = packDirection(rc.normal);
    r.h.material = rc.material;
    r.h.depth = depth;
    uint age = historyChosen ? sampleAge(history.h) + 1u : 0u;
    r.h.info = (r.h.info & ~(255u << kSampleAgeShift)) | (min(age, 255u) << kSampleAgeShift);
    if (merge.chosen < 0) r.h.info = kSampleNone;
    storeTo(store, index, r);
}
