#version 460
// Spatial reuse (docs/resampling.md): the temporal pass's reservoir at this pixel merges
// with those of k neighbours in a disc (a golden-angle spiral turned per pixel), each
// validated on normal, depth and material, its sample moved here with the reconnection
// Jacobian; the chosen sample's visibility is traced once, at the end (pairwise MIS's
// reverse visibility: one more ray). Combined by pairwise MIS, 1/Z or 1/M (--bias,
// compiled in as kSpatialBias). Resolves the chosen sample into the pixel's radiance
// (lib/resolve.glsl), but at mirror pixels, whose reservoirs it stores for the final pass;
// with --history spatial it stores every pixel's, the next frame's history.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_scalar_block_layout : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require

#define SCENE_BINDING kSpatialSceneBinding
#include "shared/frame_layout.h"
#include "shared/resample_layout.h"
#include "lib/dispatch.glsl"
#include "lib/reservoir_shift.glsl"
#include "lib/resolve.glsl"

layout(local_size_x = kTileSize, local_size_y = kTileSize) in;
layout(constant_id = kSpatialBiasConstantId) const uint kSpatialBias = kBiasPairwise;
layout(constant_id = kSpatialStoresConstantId) const uint kSpatialStores = kSpatialStoresMirrorPixels;

// The neighbour pixels that pass validation, and Σ of their M (the confidence weights).
struct Neighbourhood {
    uint pixels[kMaxSpatialNeighbours];
    uint count;
    float M;
};

// The neighbour slots of this pass's layer (the spiral's points, before validation).
uint neighbourSlots() {
    uint layerNeighbours = kReservoirLayer == kLayerDirect ? resampling.directNeighbours : resampling.neighbours;
    return min(layerNeighbours, kMaxSpatialNeighbours);
}

// The least cosine between the receiver's normal and a neighbour's, beside the one every
// reuse validates (similarReceivers): a glossy lobe with no diffuse base (a rough metal)
// gathers the camera's light from a cone a few α wide, and a neighbour whose normal turns
// by α/2 turns that cone by α: its samples, drawn in its own lobe, only add noise here
// (docs/resampling.md "Narrow lobes").
float neighbourNormalCosine(Receiver rc) {
    bool narrowLobe = rc.bsdf.alpha > 0.0 && !hasDiffuseBase(rc.bsdf);
    return narrowLobe ? cos(0.5 * rc.bsdf.alpha) : -1.0;
}

Neighbourhood findNeighbours(uvec2 pixel, float depth, Receiver rc, ReservoirStore store, inout RandomStream rng) {
    Neighbourhood nb;
    nb.count = 0u;
    nb.M = 0.0;
    float normalCosine = neighbourNormalCosine(rc);
    uint neighbours = neighbourSlots();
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
        vec3 nq;
        float depthQ;
        uint materialQ;
        if (!receiverOutline(qIndex, nq, depthQ, materialQ) ||
            !similarReceivers(rc.normal, depth, rc.material, nq, depthQ, materialQ, resampling) ||
            dot(rc.normal, nq) < normalCosine)
            continue;
        float M = loadHeaderFrom(store, qIndex).M;
        if (M <= 0.0) continue;
        nb.pixels[nb.count++] = qIndex;
        nb.M += M;
    }
    return nb;
}

// Balance weight of a technique of confidence `c` and density `p` against another's.
float balance(float c, float p, float cOther, float pOther) {
    float own = c * p, denominator = own + cOther * pOther;
    return denominator > 0.0 ? own / denominator : 0.0;
}

void main() {
    uvec2 pixel;
    if (!tilePixel(frame.dispatch, pixel)) return;
    uint index = pixel.y * frame.dispatch.imageSize.x + pixel.x;
    uint layer = kReservoirLayer;
    ReservoirStore store = currentStore(resampling, layer);
    Receiver rc;
    float depth;
    if (!pixelReceiver(index, rc, depth)) {
        // Nothing to resolve here (not a mirror pixel either: those always have a receiver).
        if (kSpatialStores == kSpatialStoresEveryPixel) storeTo(spatialStore(resampling, layer), index, loadFrom(store, index));
        return;
    }
    // Every sample is weighed as a TargetSource; only the chosen one's beams are loaded
    // (below): a reservoir's beams cost more to load than its target to weigh.
    TargetSource own = loadTargetSourceFrom(store, index);

    RandomStream rng = randomStream(pixel, frame.frameIndex, frame.seed ^ (0x7f4a7c15u + layer));
    Neighbourhood nb = findNeighbours(pixel, depth, rc, store, rng);
    float ownM = own.h.M, ownTarget = own.h.targetValue;
    float M = ownM + nb.M;
    Merge merge = beginMerge();
    float chosenTarget = ownTarget;
    uint chosenPixel = index;
    ReservoirHeader chosenHeader = own.h;  // as stored
    uint truncated = 0u;
    // Pairwise MIS (Bitterli 2022, with confidence weights M): the receiver's own sample
    // is paired with each neighbour's, each pair splitting its share M_i / ΣM by a balance
    // heuristic in which the neighbour stands for all neighbours (ΣM − M_own). The own
    // sample also keeps M_own / ΣM outright. The weights sum to one for every sample (the
    // own sample's in expectation: its reverse visibility below).
    float ownMis = ownM / M;
    // The neighbour slot whose visibility of our sample is traced, the same for every
    // pixel of the frame: lavapipe runs a ray for its whole SIMD group if one lane traces.
    uint slots = neighbourSlots();
    uint checkedSlot = pcgHash(frame.frameIndex ^ pcgHash(frame.seed ^ (0x2545f491u + layer))) % max(slots, 1u);
    // What the checked slot's ray needs, traced after the loop: one call site, run once.
    bool checked = false;
    Receiver checkedReceiver;
    float checkedShare = 0.0, checkedUnshadowed = 0.0;
    if (kSpatialBias != kBiasPairwise) streamSource(merge, 0, ownTarget * own.h.W * ownM, 0.0);
    for (uint s = 0u; s < nb.count; ++s) {
        uint qIndex = nb.pixels[s];
        // Weighed where it is: only the chosen sample's beams are loaded and moved here,
        // below. Its target here is taken unshadowed: whether the receiver sees it
        // matters only if it is chosen, and one ray decides that below.
        TargetSource moved = loadTargetSourceFrom(store, qIndex);
        float jacobian;
        float target = shiftedTarget(moved, rc, resampling.target, false, truncated, jacobian);
        float w = target * moved.h.W * jacobian;
        if (kSpatialBias == kBiasPairwise) {
            // Densities in the receiver's domain: the neighbour's p̂ / |J| against ours.
            float share = moved.h.M / M;
            w *= share * balance(nb.M, moved.h.targetValue, ownM, target * jacobian);
            // Our sample at the neighbour: its density there, for our own weight. It needs
            // the neighbour's visibility (the neighbour's own samples are all visible from
            // it: a sample it cannot see is one it cannot have produced), which one ray
            // per pixel settles: the weight is taken unshadowed at every neighbour, and at
            // the frame's checked slot the ray's correction is added k times — zero where
            // the neighbour sees the sample, so its expectation is the exact weight
            // (docs/resampling.md "Visibility of moved samples").
            Receiver rq = neighbourReceiver(qIndex, rc);
            float ownJacobian;
            float ownTargetThere =
                ownTarget > 0.0 ? shiftedTarget(own, rq, resampling.target, false, truncated, ownJacobian) : 0.0;
            float unshadowed = balance(ownM, ownTarget, nb.M, ownTargetThere * ownJacobian);
            ownMis += share * unshadowed;
            if (s == checkedSlot && ownTargetThere > 0.0) {
                checked = true;
                checkedReceiver = rq;
                checkedShare = share;
                checkedUnshadowed = unshadowed;
            }
        } else {
            w *= moved.h.M;
        }
        if (streamSource(merge, int(s + 1u), w, nextRandom(rng))) {
            chosenPixel = qIndex;
            chosenHeader = moved.h;
            chosenTarget = target;
        }
    }
    float normalization = M;
    if (kSpatialBias == kBiasPairwise) {
        if (checked && !seenFrom(own.h, checkedReceiver.position, checkedReceiver.side, truncated))
            ownMis += float(slots) * checkedShare * (balance(ownM, ownTarget, nb.M, 0.0) - checkedUnshadowed);
        if (streamSource(merge, 0, ownMis * ownTarget * own.h.W, nextRandom(rng))) {
            chosenPixel = index;
            chosenHeader = own.h;
            chosenTarget = ownTarget;
        }
        normalization = 1.0;
    }
    // The chosen sample, a neighbour's moved here: x1 and the beams change, not W, M or
    // the target cached at the neighbour.
    Reservoir chosen = loadWithHeader(store, chosenPixel, chosenHeader);
    if (merge.chosen > 0) repropagate(chosen, rc.position, rc.normal);
    if (kSpatialBias == kBiasUnbiased && merge.chosen >= 0) {
        // 1/Z over the sources that could have produced the chosen sample (the receiver
        // could: it just took it or drew it; the source it came from could).
        normalization = ownM;
        for (uint s = 0u; s < nb.count; ++s) {
            ReservoirHeader h = loadHeaderFrom(store, nb.pixels[s]);
            vec3 n = unpackDirection(h.n1);
            float unused;
            bool produces = int(s + 1u) == merge.chosen || canTake(chosen.h, h.x1, n, n, true, truncated, unused);
            if (produces) normalization += h.M;
        }
    }
    // A neighbour's sample was weighed unshadowed: if the receiver does not see it, it
    // contributes nothing here (f = 0), whatever its weight was (docs/resampling.md
    // "Visibility of moved samples").
    bool occluded = merge.chosen > 0 && !sampleVisible(chosen.h, rc.position, rc.side, truncated);
    if (truncated > 0u) atomicAdd(stats.truncatedRays, truncated);
    chosen.h.W = occluded ? 0.0 : contributionWeight(merge, normalization, chosenTarget);
    chosen.h.targetValue = chosenTarget;
    chosen.h.M = M;
    chosen.h.x1 = rc.position;
    chosen.h.n1 = packDirection(rc.normal);
    chosen.h.material = rc.material;
    chosen.h.depth = depth;
    if (merge.chosen < 0) chosen.h.info = kSampleNone;
    bool mirrorPixel = (rc.material & kMirrorReceiverFlag) != 0u;
    if (kSpatialStores == kSpatialStoresEveryPixel || mirrorPixel) storeTo(spatialStore(resampling, layer), index, chosen);
    if (!mirrorPixel) {
        uint invalid = 0u;
        vec3 rgb = resolveWeighted(chosen, rc, straightView(cameraPosition(rc.position)), pixel, invalid);
        if (invalid > 0u) atomicAdd(stats.invalidBeams, invalid);
        radiance[index].rgb += rgb;
    }
}
