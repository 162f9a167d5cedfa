// Moving a stored sample to another receiver (temporal and spatial reuse): the ReSTIR GI
// reconnection Jacobian, the beams re-propagated from x2 to the new x1, visibility, and
// the validation of reuse candidates. docs/resampling.md has the derivations.
#ifndef HUYGENS_RESERVOIR_SHIFT_GLSL
#define HUYGENS_RESERVOIR_SHIFT_GLSL
#include "lib/plt_path.glsl"
#include "lib/reservoir.glsl"

const float kMaxJacobian = 10.0;

// The receiver of a g-buffer texel, as the solve pass sees x1.
Receiver receiverAt(GBufferTexel g, vec3 cameraPosition) { return receiverOn(g.triangle, g.barycentrics, cameraPosition); }

// A receiver may hold a reservoir only where its scatter has a non-delta lobe (delta lobes
// at x1 are solved directly, docs/resampling.md).
bool receiverResamples(Receiver rc) { return resamplesAt(rc.bsdf); }

// Reuse validation between two visible points (docs/resampling.md "Reuse": normals,
// depth, material).
bool similarReceivers(vec3 nA, float depthA, uint materialA, vec3 nB, float depthB, uint materialB,
                      ResampleConstants rs) {
    return materialA == materialB && dot(nA, nB) >= rs.normalThreshold &&
           abs(depthA - depthB) <= rs.depthThreshold * max(depthA, 1e-6);
}

// Whether x1 is the receiver the sample already has (to rounding).
bool staysAt(ReservoirHeader h, vec3 x1) { return distance(x1, h.x1) <= 1e-5 * (1.0 + length(x1)); }

// Whether a receiver at (x1, n1) may take the sample at all, and with which Jacobian
// |J| = (|cos φ2ʳ| / |cos φ2ᑫ|) · (‖x1ᑫ − x2‖² / ‖x1ʳ − x2‖²) for surface samples (1 for
// lights, whose measure is discrete). Samples whose x2 is not rough may only stay where
// they are: their outgoing beams depend on the direction toward x1.
bool shiftGeometry(ReservoirHeader h, vec3 x1, vec3 n1, out float jacobian) {
    jacobian = 0.0;
    uint kind = sampleKind(h);
    if (kind == kSampleNone) return false;
    bool stays = staysAt(h, x1);
    if (!sampleRough(h) && !stays) return false;
    vec3 toSample = kind == kSampleDirectional ? h.x2 : h.x2 - x1;
    if (dot(toSample, n1) <= 0.0) return false;
    if (kind != kSampleSurface || stays) {
        jacobian = 1.0;
        return true;
    }
    vec3 n2 = unpackDirection(h.n2);
    vec3 fromOld = h.x1 - h.x2;
    vec3 fromNew = x1 - h.x2;
    float d2Old = dot(fromOld, fromOld);
    float d2New = dot(fromNew, fromNew);
    float cosOld = dot(n2, fromOld) * inversesqrt(max(d2Old, 1e-30));
    float cosNew = dot(n2, fromNew) * inversesqrt(max(d2New, 1e-30));
    if (cosOld * cosNew <= 0.0 || d2New <= 1e-12 || d2Old <= 1e-12) return false;  // other side of x2
    jacobian = (abs(cosNew) / abs(cosOld)) * (d2Old / d2New);
    // A shift that stretches the measure by more than kMaxJacobian (or shrinks it by as
    // much) turns a sample into a firefly. J of the reverse shift is 1/J, so the bound is
    // symmetric and the 1/Z count stays consistent (docs/resampling.md).
    return !(isnan(jacobian) || isinf(jacobian)) && jacobian <= kMaxJacobian && jacobian >= 1.0 / kMaxJacobian;
}

// Re-propagates the sample's beams from x2 to the new receiver: the distance travelled
// changes (coherence r; 1/d² and the spot cone for punctual lights), the direction turns
// and the polarization frame is carried along by projection (the Stokes vectors and D
// stay in the transported frame). Never copies beams as they are.
void repropagate(inout Reservoir r, vec3 x1, vec3 n1) {
    uint kind = sampleKind(r.h);
    vec3 direction = kind == kSampleDirectional ? -r.h.x2 : normalize(x1 - r.h.x2);
    float extra = kind == kSampleDirectional ? 0.0 : distance(x1, r.h.x2) - distance(r.h.x1, r.h.x2);
    float scale = 1.0;
    if (sceneHas(kSceneFeaturePunctualLights) && kind == kSamplePointLight) {
        GpuPunctualLight l = punctualLights[r.h.n2];
        scale = punctualFalloff(l, x1) / max(punctualFalloff(l, r.h.x1), 1e-30);
    }
    [[unroll]] for (uint k = 0u; k < kMaxStoredBeams; ++k) {
        if (k >= beamSlots() || k >= beamCount(r.h)) break;
        Beam b = r.beams[k];
        b.frame.tangent = transverseTangent(direction, b.frame.tangent);
        b.frame.direction = direction;
        b.coherence.distance_m = max(b.coherence.distance_m + extra, 0.0);
        beamScale(b, vec4(scale));
        r.beams[k] = b;
    }
    r.h.x1 = x1;
    r.h.n1 = packDirection(n1);
}

// Whether x2 is visible from the receiver (one shadow ray; lights: up to the light).
bool sampleVisible(ReservoirHeader h, vec3 x1, vec3 side, inout uint truncatedRays) {
    uint kind = sampleKind(h);
    Ray ray;
    ray.origin = offsetRayOrigin(x1, side);
    float length_m = 1.0 / 0.0;
    if (kind == kSampleDirectional) {
        ray.direction = h.x2;
    } else {
        vec3 target = h.x2;
        if (kind == kSampleSurface) {
            vec3 n2 = unpackDirection(h.n2);
            target = offsetRayOrigin(h.x2, dot(n2, x1 - h.x2) > 0.0 ? n2 : -n2);
        }
        vec3 segment = target - ray.origin;
        length_m = length(segment);
        if (length_m <= 0.0) return false;
        ray.direction = segment / length_m;
        length_m *= 1.0 - 1e-4;
    }
    bool truncated;
    bool blocked = traceAny(ray, length_m, truncated);
    if (truncated) ++truncatedRays;
    return !blocked && !truncated;
}
// Whether a receiver at x1 sees the sample's x2. A sample that stays where it is needs no
// ray: every reservoir's sample is visible from its receiver (drawn so — the path's ray,
// the light's shadow ray — or moved there through canTake), and that pair of points was
// traced already.
bool seenFrom(ReservoirHeader h, vec3 x1, vec3 side, inout uint truncatedRays) {
    return staysAt(h, x1) || sampleVisible(h, x1, side, truncatedRays);
}
// Whether the receiver at (x1, n1, side) can take the sample: geometry, and with
// `visibility` seenFrom.
bool canTake(ReservoirHeader h, vec3 x1, vec3 n1, vec3 side, bool visibility, inout uint truncatedRays,
             out float jacobian) {
    return shiftGeometry(h, x1, n1, jacobian) && (!visibility || seenFrom(h, x1, side, truncatedRays));
}

// p̂ of the source's sample moved to the receiver (with `visibility`: 0 where the receiver
// does not see it), and the shift's |J|; 0 where it cannot move. The beams stay where
// they are: only the chosen sample's are loaded and moved (repropagate).
float shiftedTarget(TargetSource source, Receiver rc, uint target, bool visibility, inout uint truncatedRays,
                    out float jacobian) {
    if (!canTake(source.h, rc.position, rc.normal, rc.side, visibility, truncatedRays, jacobian)) return 0.0;
    vec3 toSample = sampleKind(source.h) == kSampleDirectional ? source.h.x2 : normalize(source.h.x2 - rc.position);
    return targetAt(source.h, source.incident, toSample, rc, target, holdsLightSample(source.h));
}
#endif
