// Where reservoirs live between passes (shared/resample_layout.h): a buffer pair per
// round, reached through device addresses, in one of two layouts compiled in by
// kBeamStorage (--beam-storage; docs/resampling.md "Beam storage"). Every pass works on
// the Reservoir in registers; only loading and storing know the layout.
// Included by lib/reservoir.glsl after the Reservoir type.
#ifndef HUYGENS_RESERVOIR_STORAGE_GLSL
#define HUYGENS_RESERVOIR_STORAGE_GLSL

layout(constant_id = kBeamStorageConstantId) const uint kBeamStorage = kBeamStorageCompact;

layout(buffer_reference, scalar, buffer_reference_align = 4) buffer HeaderRef { ReservoirHeader header; };
layout(buffer_reference, scalar, buffer_reference_align = 4) buffer BeamRef { StoredBeam stored; };
layout(buffer_reference, scalar, buffer_reference_align = 4) buffer CompactReceiverRef { CompactReceiver receiver; };
layout(buffer_reference, scalar, buffer_reference_align = 4) buffer CompactHeaderRef { CompactHeader header; };
layout(buffer_reference, scalar, buffer_reference_align = 4) buffer CompactBeamRef { CompactBeam stored; };

const uint kHeaderBytes = 64u;
const uint kBeamBytes = 60u;
const uint kCompactReceiverBytes = 20u;
const uint kCompactHeaderBytes = 24u;
const uint kCompactBeamBytes = 28u;

// ---- the full layout -------------------------------------------------------------------

StoredBeam packBeam(Beam b, bool heroOnly) {
    StoredBeam s;
    s.s0 = beamIntensity(b);
    float h[12];
    for (uint i = 0u; i < 4u; ++i) {
        h[3u * i] = b.stokes[i].y;
        h[3u * i + 1u] = b.stokes[i].z;
        h[3u * i + 2u] = b.stokes[i].w;
    }
    for (uint j = 0u; j < 6u; ++j) s.s123[j] = packHalf2x16(vec2(h[2u * j], h[2u * j + 1u]));
    float angle = frameRotationAngle(b.frame.direction, perpendicularTangent(b.frame.direction), b.frame.tangent);
    s.frameFlags = (packHalf2x16(vec2(angle, 0.0)) & 0xffffu) | ((heroOnly ? kBeamHeroOnly : 0u) << 16);
    s.coherence = b.coherence;
    return s;
}

Beam unpackBeam(StoredBeam s, vec3 direction, out bool heroOnly) {
    float h[12];
    for (uint j = 0u; j < 6u; ++j) {
        vec2 pair = unpackHalf2x16(s.s123[j]);
        h[2u * j] = pair.x;
        h[2u * j + 1u] = pair.y;
    }
    Beam b;
    for (uint i = 0u; i < 4u; ++i) b.stokes[i] = vec4(s.s0[i], h[3u * i], h[3u * i + 1u], h[3u * i + 2u]);
    b.frame = rotateBeamFrame(beamFrame(direction), unpackHalf2x16(s.frameFlags & 0xffffu).x);
    b.coherence = s.coherence;
    heroOnly = ((s.frameFlags >> 16) & kBeamHeroOnly) != 0u;
    return b;
}

// ---- the compact layout ----------------------------------------------------------------

const uint kCompactMantissaMax = (1u << kCompactMantissaBits) - 1u;
const int kCompactExponentBias = 63;  // 7 bits: S0 from 2^-63 up to 2^64
const uint kCompactHeroOnlyBit = 1u << 31;

// S0: four mantissas of the largest's exponent (relative precision 2^-13 for the largest).
uvec2 packSharedExponent(vec4 v, bool heroOnly) {
    v = max(v, vec4(0.0));
    float largest = max(max(v.x, v.y), max(v.z, v.w));
    uint flag = heroOnly ? kCompactHeroOnlyBit : 0u;
    if (!(largest > 0.0) || isinf(largest)) return uvec2(0u, flag);
    int exponent;
    frexp(largest, exponent);  // largest = f 2^exponent, f in [0.5, 1)
    exponent = clamp(exponent, -kCompactExponentBias, 127 - kCompactExponentBias);
    uvec4 q = uvec4(round(clamp(ldexp(v, ivec4(-exponent)), 0.0, 1.0) * float(kCompactMantissaMax)));
    uint biased = uint(exponent + kCompactExponentBias);
    return uvec2(q.x | (q.y << kCompactMantissaBits) | ((biased & 15u) << 28),
                 q.z | (q.w << kCompactMantissaBits) | ((biased >> 4) << 28) | flag);
}
vec4 unpackSharedExponent(uvec2 bits, out bool heroOnly) {
    heroOnly = (bits.y & kCompactHeroOnlyBit) != 0u;
    int exponent = int((bits.x >> 28) | (((bits.y >> 28) & 7u) << 4)) - kCompactExponentBias;
    uvec4 q = uvec4(bits.x, bits.x >> kCompactMantissaBits, bits.y, bits.y >> kCompactMantissaBits) & kCompactMantissaMax;
    return ldexp(vec4(q) / float(kCompactMantissaMax), ivec4(exponent));
}

// D and r: log2 in 16 bits; 0 stays exactly 0.
uint packLog16(float x) {
    if (!(x > 0.0)) return 0u;
    return uint(clamp(round((log2(x) - kCoherenceLogMin) * kCoherenceLogSteps), 1.0, 65535.0));
}
float unpackLog16(uint q) { return q == 0u ? 0.0 : exp2(float(q) / kCoherenceLogSteps + kCoherenceLogMin); }

uvec2 packCoherence(Coherence c) {
    float d11 = max(c.D.x, 0.0), d22 = max(c.D.z, 0.0);
    float scale = sqrt(d11 * d22);
    float correlation = scale > 0.0 ? clamp(c.D.y / scale, -1.0, 1.0) : 0.0;
    return uvec2(packLog16(d11) | (packLog16(d22) << 16),
                 (packSnorm2x16(vec2(correlation, 0.0)) & 0xffffu) | (packLog16(c.distance_m) << 16));
}
Coherence unpackCoherence(uvec2 bits) {
    float d11 = unpackLog16(bits.x & 0xffffu), d22 = unpackLog16(bits.x >> 16);
    Coherence c;
    c.D = vec3(d11, unpackSnorm2x16(bits.y).x * sqrt(d11 * d22), d22);
    c.distance_m = unpackLog16(bits.y >> 16);
    return c;
}

// The beam turned into perpendicularTangent(direction)'s frame, so that loading rebuilds
// the frame from the direction alone.
CompactBeam packCompactBeam(Beam b, bool heroOnly) {
    beamRotateTo(b, perpendicularTangent(b.frame.direction));
    CompactBeam s;
    vec4 s0 = beamIntensity(b);
    s.s0 = packSharedExponent(s0, heroOnly);
    float relative[12];
    for (uint i = 0u; i < 4u; ++i) {
        float inverse = s0[i] > 0.0 ? 1.0 / s0[i] : 0.0;
        relative[3u * i] = b.stokes[i].y * inverse;
        relative[3u * i + 1u] = b.stokes[i].z * inverse;
        relative[3u * i + 2u] = b.stokes[i].w * inverse;
    }
    for (uint j = 0u; j < 3u; ++j)
        s.s123[j] = packSnorm4x8(vec4(relative[4u * j], relative[4u * j + 1u], relative[4u * j + 2u], relative[4u * j + 3u]));
    s.coherence = packCoherence(b.coherence);
    return s;
}

Beam unpackCompactBeam(CompactBeam s, vec3 direction, out bool heroOnly) {
    vec4 s0 = unpackSharedExponent(s.s0, heroOnly);
    float relative[12];
    for (uint j = 0u; j < 3u; ++j) {
        vec4 four = unpackSnorm4x8(s.s123[j]);
        for (uint c = 0u; c < 4u; ++c) relative[4u * j + c] = four[c];
    }
    Beam b;
    for (uint i = 0u; i < 4u; ++i)
        b.stokes[i] = s0[i] * vec4(1.0, relative[3u * i], relative[3u * i + 1u], relative[3u * i + 2u]);
    b.frame = beamFrame(direction);
    b.coherence = unpackCoherence(s.coherence);
    return b;
}

CompactHeader packCompactHeader(ReservoirHeader h) {
    CompactHeader c;
    uint kind = sampleKind(h);
    c.primitive = kind == kSampleSurface ? h.x2Triangle : h.n2;
    c.location = 0u;
    if (kind == kSampleSurface && h.x2Triangle != kInvalidIndex)
        c.location = packUnorm2x16(barycentricsOf(h.x2Triangle, h.x2));
    if (kind == kSampleDirectional) c.location = packDirection(h.x2);
    c.W = h.W;
    c.targetValue = h.targetValue;
    c.confidenceInfo = (packHalf2x16(vec2(h.M, 0.0)) & 0xffffu) | (h.info << 16);
    c.heroU = h.heroU;
    return c;
}

ReservoirHeader unpackCompactHeader(CompactReceiver receiver, CompactHeader c) {
    ReservoirHeader h;
    h.x1 = receiver.x1;
    h.n1 = receiver.n1;
    h.material = receiver.material;
    h.depth = 0.0;  // not kept: reuse compares depths of the g-buffer
    h.W = c.W;
    h.targetValue = c.targetValue;
    h.M = unpackHalf2x16(c.confidenceInfo).x;
    h.info = c.confidenceInfo >> 16;
    h.heroU = c.heroU;
    h.x2Triangle = kInvalidIndex;
    h.n2 = c.primitive;
    h.x2 = vec3(0.0);
    uint kind = sampleKind(h);
    if (kind == kSampleSurface && c.primitive != kInvalidIndex) {
        // As surfaceAt rebuilds a path vertex: bit-identical to the solve pass's x2.
        GpuTriangle tri = loadTriangle(c.primitive);
        h.x2 = trianglePoint(tri, unpackUnorm2x16(c.location));
        h.n2 = packDirection(triangleNormal(tri));
        h.x2Triangle = c.primitive;
    } else if (kind == kSamplePointLight) {
        h.x2 = punctualLights[c.primitive].position;
    } else if (kind == kSampleDirectional) {
        h.x2 = unpackDirection(c.location);
    }
    return h;
}

// A light sample's one beam, arriving at x1: its direction and coherence as the solve
// pass's light sampling made them (its Stokes vector is never read: the final pass and
// the target take the light's spectrum).
Beam rebuiltLightBeam(ReservoirHeader h) {
    uint kind = sampleKind(h);
    bool environment = kind == kSampleDirectional && h.n2 == kEnvironmentLight;
    Coherence c = lightSourceCoherence(kind, h.n2, h.x2Triangle, environment ? environmentPdf(h.x2) : 0.0);
    if (kind != kSampleDirectional) c = propagate(c, distance(h.x1, h.x2));
    return sourceBeam(vec4(0.0), sampleDirection(h), c);
}

// ---- one layer of a buffer pair ----------------------------------------------------------
// Where the layer is known at compile time (a pass of one layer, the solve's stores), the
// store's layer compiles the other layer's code out of loading and storing.

// Full: headers = both layers' ReservoirHeaders, beams = indirect (K per pixel) then
// direct (one per pixel). Compact: headers = the CompactReceivers, then both layers'
// CompactHeaders; beams = indirect only (the direct layer holds light samples alone,
// whose beam is rebuilt).
struct ReservoirStore {
    uint64_t receivers;  // compact only
    uint64_t headers;
    uint64_t beams;
    uint beamsPerPixel;
    bool lightSamples;  // the direct layer's: light samples alone
};

ReservoirStore layerStore(uint64_t headers, uint64_t beams, uint layer, uint pixelCount, uint K) {
    ReservoirStore s;
    s.beamsPerPixel = layer == kLayerDirect ? 1u : K;
    s.lightSamples = layer == kLayerDirect;
    if (kBeamStorage == kBeamStorageCompact) {
        s.receivers = headers;
        s.headers = headers + uint64_t(pixelCount) * (kCompactReceiverBytes + uint64_t(layer) * kCompactHeaderBytes);
        s.beams = beams;
    } else {
        s.receivers = 0ul;
        s.headers = headers + uint64_t(layer) * uint64_t(pixelCount) * kHeaderBytes;
        s.beams = layer == kLayerDirect ? beams + uint64_t(pixelCount) * uint64_t(K) * kBeamBytes : beams;
    }
    return s;
}
// The buffer pairs of shared/resample_layout.h, one layer each.
ReservoirStore currentStore(ResampleConstants rs, uint layer) {
    return layerStore(rs.currentHeaders, rs.currentBeams, layer, rs.pixelCount, rs.beamsPerPixel);
}
ReservoirStore historyStore(ResampleConstants rs, uint layer) {
    return layerStore(rs.historyHeaders, rs.historyBeams, layer, rs.pixelCount, rs.beamsPerPixel);
}
ReservoirStore spatialStore(ResampleConstants rs, uint layer) {
    return layerStore(rs.spatialHeaders, rs.spatialBeams, layer, rs.pixelCount, rs.beamsPerPixel);
}

ReservoirHeader loadHeaderFrom(ReservoirStore s, uint pixel) {
    if (kBeamStorage == kBeamStorageCompact)
        return unpackCompactHeader(CompactReceiverRef(s.receivers + uint64_t(pixel) * kCompactReceiverBytes).receiver,
                                   CompactHeaderRef(s.headers + uint64_t(pixel) * kCompactHeaderBytes).header);
    return HeaderRef(s.headers + uint64_t(pixel) * kHeaderBytes).header;
}

// Both layers write the pixel's receiver (the same x1: every pass stores both layers at
// one receiver).
void storeHeaderTo(ReservoirStore s, uint pixel, ReservoirHeader h) {
    if (kBeamStorage == kBeamStorageCompact) {
        CompactReceiverRef(s.receivers + uint64_t(pixel) * kCompactReceiverBytes).receiver =
            CompactReceiver(h.x1, h.n1, h.material);
        CompactHeaderRef(s.headers + uint64_t(pixel) * kCompactHeaderBytes).header = packCompactHeader(h);
    } else {
        HeaderRef(s.headers + uint64_t(pixel) * kHeaderBytes).header = h;
    }
}

uint64_t beamAddress(ReservoirStore s, uint pixel, uint k) {
    uint bytes = kBeamStorage == kBeamStorageCompact ? kCompactBeamBytes : kBeamBytes;
    return s.beams + (uint64_t(pixel) * s.beamsPerPixel + k) * bytes;
}

// The reservoir at `pixel` whose header `h` was read already (loadHeaderFrom, as it is
// stored): its beams loaded beside it.
Reservoir loadWithHeader(ReservoirStore s, uint pixel, ReservoirHeader h) {
    Reservoir r;
    r.h = h;
    r.heroMask = 0u;
    uint count = min(beamCount(r.h), s.beamsPerPixel);
    bool rebuilt = kBeamStorage == kBeamStorageCompact && s.lightSamples;
    if (rebuilt && count > 0u) r.beams[0] = rebuiltLightBeam(r.h);
    vec3 direction = sampleKind(r.h) == kSampleNone ? vec3(0.0, 0.0, 1.0) : sampleDirection(r.h);
    [[unroll]] for (uint k = 0u; k < kMaxStoredBeams; ++k) {
        if (k >= s.beamsPerPixel || k >= count || rebuilt) break;
        bool heroOnly;
        if (kBeamStorage == kBeamStorageCompact)
            r.beams[k] = unpackCompactBeam(CompactBeamRef(beamAddress(s, pixel, k)).stored, direction, heroOnly);
        else
            r.beams[k] = unpackBeam(BeamRef(beamAddress(s, pixel, k)).stored, direction, heroOnly);
        if (heroOnly) r.heroMask |= 1u << k;
    }
    return r;
}
Reservoir loadFrom(ReservoirStore s, uint pixel) { return loadWithHeader(s, pixel, loadHeaderFrom(s, pixel)); }

// The sample as the target function weighs it, read without its beams' polarization,
// frames and coherence: targetSourceOf(loadFrom(s, pixel)), bit for bit.
TargetSource loadTargetSourceFrom(ReservoirStore s, uint pixel) {
    TargetSource t;
    t.h = loadHeaderFrom(s, pixel);
    t.incident = vec4(0.0);
    if (s.lightSamples) {
        t.incident = lightIncidentIntensity(t.h);
        return t;
    }
    uint count = min(beamCount(t.h), s.beamsPerPixel);
    [[unroll]] for (uint k = 0u; k < kMaxStoredBeams; ++k) {
        if (k >= s.beamsPerPixel || k >= count) break;
        bool heroOnly;
        vec4 s0;
        if (kBeamStorage == kBeamStorageCompact) {
            s0 = unpackSharedExponent(CompactBeamRef(beamAddress(s, pixel, k)).stored.s0, heroOnly);
        } else {
            BeamRef beam = BeamRef(beamAddress(s, pixel, k));
            s0 = beam.stored.s0;
            heroOnly = ((beam.stored.frameFlags >> 16) & kBeamHeroOnly) != 0u;
        }
        t.incident += incidentOfBeam(s0, heroOnly);
    }
    return t;
}

void storeTo(ReservoirStore s, uint pixel, Reservoir r) {
    storeHeaderTo(s, pixel, r.h);
    uint count = min(beamCount(r.h), s.beamsPerPixel);
    if (kBeamStorage == kBeamStorageCompact && s.lightSamples) return;
    [[unroll]] for (uint k = 0u; k < kMaxStoredBeams; ++k) {
        if (k >= s.beamsPerPixel || k >= count) break;
        bool heroOnly = (r.heroMask & (1u << k)) != 0u;
        if (kBeamStorage == kBeamStorageCompact)
            CompactBeamRef(beamAddress(s, pixel, k)).stored = packCompactBeam(r.beams[k], heroOnly);
        else
            BeamRef(beamAddress(s, pixel, k)).stored = packBeam(r.beams[k], heroOnly);
    }
}
#endif
