// Spatiotemporal resampling of PLT beams (issue #4, docs/resampling.md): the reservoir a
// pixel keeps between the solve, temporal, spatial and final passes, and the constants
// those passes share. Reservoirs are full-frame (hundreds of MB at 1080p with K = 4), so
// they are reached through buffer device addresses, never bound as storage buffers.
#ifndef HUYGENS_RESAMPLE_LAYOUT_H
#define HUYGENS_RESAMPLE_LAYOUT_H
#include "host_device.h"
#include "beam_coherence.h"

HD_BEGIN_NAMESPACE

// Most beams one stored sample carries (--beams-per-pixel is 1..kMaxStoredBeams).
HD_CONST(uint, kMaxStoredBeams, 4u);

// Spatial neighbours per pixel at most: each costs two rays (reuse visibility and the
// 1/Z check), and lavapipe ends an invocation after 65,535 loop trips.
HD_CONST(uint, kMaxSpatialNeighbours, 6u);

// Two reservoirs per pixel (docs/resampling.md "Layers"): direct light (NEE at x1; its
// one beam is the light's emission) and indirect light (a path through x1's diffuse lobe,
// up to K beams; the emission of x2 itself is left to the direct layer). A buffer pair
// holds the headers of both layers, direct first, then the indirect beams (K per pixel),
// then the direct beams (one per pixel).
HD_CONST(uint, kLayerDirect, 0u);
HD_CONST(uint, kLayerIndirect, 1u);
HD_CONST(uint, kReservoirLayers, 2u);
// The temporal and spatial passes have a pipeline per layer, the layer compiled in
// (kReservoirLayerConstantId): a pass of the direct layer compiles out the K-beam code,
// one of the indirect layer the light samples' code, which lavapipe would otherwise run
// masked for every pixel. The solve and final passes handle both layers (kLayersBoth).
HD_CONST(uint, kLayersBoth, 2u);
HD_CONST(uint, kReservoirLayerConstantId, 10u);

// What the sample's second vertex x2 is (ReservoirHeader.info bits 0..1).
HD_CONST(uint, kSampleNone, 0u);         // empty reservoir
HD_CONST(uint, kSampleSurface, 1u);      // a surface point (area measure: Jacobian applies)
HD_CONST(uint, kSamplePointLight, 2u);   // a point or spot light; x2 its position, n2 its index
HD_CONST(uint, kSampleDirectional, 3u);  // a directional light; x2 the direction toward it
// info bit 2: x2 scatters roughly (Lambertian or emitter), so its outgoing beams do not
// depend on the direction toward x1 and the sample may move to another receiver.
HD_CONST(uint, kSampleRough, 1u << 2);
// info bit 3: the sample is a light sample (NEE at x1): its one beam is the light's
// emission, which the final pass re-evaluates at the receiver's own wavelengths.
HD_CONST(uint, kSampleLight, 1u << 3);
HD_CONST(uint, kSampleBeamCountShift, 4u);  // bits 4..7: beams stored
HD_CONST(uint, kSampleAgeShift, 8u);        // bits 8..15: frames since the sample was drawn

// Per pixel: the receiver x1 the beams were propagated to and the reservoir's state. 64 B.
struct ReservoirHeader {
    vec3 x1;            // receiver (visible point) the stored beams arrive at
    uint n1;            // its shading normal, octahedral
    vec3 x2;            // the sample's second vertex (or light position / direction)
    uint n2;            // x2's geometric normal, octahedral (punctual lights: light index)
    float W;            // unbiased contribution weight (0: empty)
    float M;            // confidence: candidates this reservoir stands for
    float heroU;        // uniform the sample's wavelengths came from (lib/spectrum.glsl)
    uint info;          // kind | rough | beam count | age, as above
    uint material;      // x1's material, for reuse validation
    float targetValue;  // p̂ at x1 (cached for the merge)
    float depth;        // x1's view depth when it was stored, for reuse validation
    uint x2Triangle;    // surface samples: x2's triangle (GPU order; an area light's: the emitter)
};
HD_CHECK_SIZE(ReservoirHeader, 64);
HD_CHECK_OFFSET(ReservoirHeader, W, 32);

// One beam arriving at x1 along x2 → x1 (before the scatter at x1). 60 B.
struct StoredBeam {
    vec4 s0;              // S0 per wavelength
    uint s123[6];         // (S1, S2, S3) of wavelengths 0..3 in order, two halves per uint
    uint frameFlags;      // tangent angle about the direction (half, radians) | flags << 16
    Coherence coherence;  // D in the stored frame, r from the source
};
HD_CHECK_SIZE(StoredBeam, 60);
HD_CHECK_OFFSET(StoredBeam, coherence, 44);

// StoredBeam flags (frameFlags >> 16).
HD_CONST(uint, kBeamHeroOnly, 1u);  // a dispersive vertex collapsed the beam to the hero

// How a buffer pair lays its reservoirs out (--beam-storage, docs/resampling.md "Beam
// storage"); compiled into every pass that reads or writes them (kBeamStorageConstantId).
//   Full:    per layer a ReservoirHeader, K StoredBeams (indirect) or one (direct).
//   Compact: per pixel one CompactReceiver (both layers share x1), per layer a
//            CompactHeader, K CompactBeams (indirect); a light sample's one beam is
//            rebuilt from the light instead of stored (only its direction and coherence
//            are read).
HD_CONST(uint, kBeamStorageFull, 0u);
HD_CONST(uint, kBeamStorageCompact, 1u);
HD_CONST(uint, kBeamStorageConstantId, 9u);

// The receiver x1 both layers of a pixel share (compact storage). 20 B.
struct CompactReceiver {
    vec3 x1;
    uint n1;        // shading normal, octahedral
    uint material;
};
HD_CHECK_SIZE(CompactReceiver, 20);

// A reservoir's sample and state (compact storage). 24 B. x2 is rebuilt: surface samples
// from their triangle and 16-bit barycentrics (the path buffer's own precision), point
// lights from the light, directions from 16-bit octahedral coordinates; n2 from x2's
// triangle.
struct CompactHeader {
    uint primitive;     // surface: x2's triangle; punctual and environment samples: the light
    uint location;      // surface: packUnorm2x16 barycentrics; directional: packDirection(x2)
    float W;
    float targetValue;
    uint confidenceInfo;  // M as a half (bits 0..15) | ReservoirHeader.info (bits 16..31)
    float heroU;
};
HD_CHECK_SIZE(CompactHeader, 24);
HD_CHECK_OFFSET(CompactHeader, W, 8);

// One beam in the frame of perpendicularTangent(direction) (so no angle is stored). 28 B.
struct CompactBeam {
    uvec2 s0;         // S0 per wavelength: 14-bit mantissas, a shared 7-bit exponent, the hero-only flag
    uint s123[3];     // (S1, S2, S3) / S0 of wavelengths 0..3 in order, snorm8
    uvec2 coherence;  // D11, D22, r as 16-bit log2 (kCoherenceLogSteps); D12 / sqrt(D11 D22) snorm16
};
HD_CHECK_SIZE(CompactBeam, 28);
HD_CHECK_OFFSET(CompactBeam, coherence, 20);

// Compact beams' encodings: mantissa bits of S0; log2 steps per octave and the smallest
// octave of D and r (16 bits: 2^-64 .. 2^64 in steps of 0.14 %).
HD_CONST(uint, kCompactMantissaBits, 14u);
HD_CONST(float, kCoherenceLogSteps, 512.0f);
HD_CONST(float, kCoherenceLogMin, -64.0f);

// Mirror receivers (docs/resampling.md "Mirror receivers"): where x1 is a smooth mirror
// whose reflection outweighs its base, the pixel's receiver is the point x1's mirror sees,
// and x1's own non-delta light is solved per pixel. The solve writes, per pixel, where
// the mirror looks (triangle kInvalidIndex: x1 is the receiver); every later pass reads it.
struct MirrorTexel {
    uint triangle;      // the receiver's triangle (GPU order), or kInvalidIndex
    uint barycentrics;  // packUnorm2x16, as the path buffer keeps a vertex
};
HD_CHECK_SIZE(MirrorTexel, 8);
// Receiver.material and ReservoirHeader.material of a mirror receiver carry this bit, so
// that reuse never mixes it with a visible point of the same material.
HD_CONST(uint, kMirrorReceiverFlag, 1u << 31);

// The final pass resolves mirror pixels in a dispatch of their own: lavapipe would run
// the mirror code masked for every pixel of the image. The solve pass lists each 8×8
// tile (scan order) that holds a mirror pixel once, in a buffer that starts with the
// mirror dispatch's VkDispatchIndirectCommand, then one mark per tile, then the list.
struct MirrorTilesHeader {
    uint groupsX;  // tiles listed
    uint groupsY;  // 1
    uint groupsZ;  // 1
    uint pad0;
};
HD_CHECK_SIZE(MirrorTilesHeader, 16);
// Which pixels a final pipeline resolves (kFinalPixelsConstantId): every pixel but the
// mirror pixels, with the mirror code compiled out; or the mirror pixels of listed tiles.
HD_CONST(uint, kFinalPlainPixels, 0u);
HD_CONST(uint, kFinalMirrorPixels, 1u);
HD_CONST(uint, kFinalPixelKinds, 2u);
HD_CONST(uint, kFinalPixelsConstantId, 11u);

// Which estimator normalizes a merged reservoir (--bias).
HD_CONST(uint, kBiasBiased, 0u);    // 1/M, the paper's
HD_CONST(uint, kBiasUnbiased, 1u);  // 1/Z with visibility (docs/resampling.md)
HD_CONST(uint, kBiasPairwise, 2u);  // spatial: pairwise MIS; temporal: 1/Z

// The spatial pass's combination is compiled in (specialization constant), not branched
// on: lavapipe would run all three.
HD_CONST(uint, kSpatialBiasConstantId, 0u);

// The spatial pass resolves the reservoirs it chooses, as the final pass would (the
// final pass is left the mirror pixels, lib/resolve.glsl), and stores them only where
// something reads them later (kSpatialStoresConstantId): the mirror pixels' for the
// final pass, or every pixel's where they are the next frame's history (--history spatial).
HD_CONST(uint, kSpatialStoresMirrorPixels, 0u);
HD_CONST(uint, kSpatialStoresEveryPixel, 1u);
HD_CONST(uint, kSpatialStoresConstantId, 13u);

// Target function p̂ (--target).
HD_CONST(uint, kTargetIncident, 0u);  // Σ S0 over beams and wavelengths arriving at x1 (the paper's)
HD_CONST(uint, kTargetResponse, 1u);  // luminance after x1's scatter toward the detector

// The final pass resolves the temporal output (current reservoirs) or the spatial one;
// TilePush.resample says which.
HD_CONST(uint, kFinalFromCurrent, 1u);
HD_CONST(uint, kFinalFromSpatial, 2u);

// The bindings every resampling pass (temporal, spatial, final) shares (set 0,
// lib/resample_pass.glsl); the passes that resolve reservoirs (spatial, final) add
// kResolvedRadianceBinding (lib/resolve.glsl); the scene's follow from
// kTemporalSceneBinding, kSpatialSceneBinding and kFinalSceneBinding.
HD_CONST(uint, kResampleFrameBinding, 0u);      // FrameConstants
HD_CONST(uint, kResampleGBufferBinding, 1u);    // GBufferTexel per pixel
HD_CONST(uint, kResampleConstantsBinding, 2u);  // ResampleConstants
HD_CONST(uint, kResampleStatsBinding, 3u);      // FrameStats
HD_CONST(uint, kResolvedRadianceBinding, 4u);   // vec4 per pixel: the resolved RGB (added to)
HD_CONST(uint, kTemporalSceneBinding, 4u);
HD_CONST(uint, kSpatialSceneBinding, 5u);
HD_CONST(uint, kFinalSceneBinding, 5u);

// Per frame, uploaded by the host; bound as a storage buffer by every resampling pass.
struct ResampleConstants {
    uint64_t currentHeaders;  // this frame's reservoirs: solve writes, temporal merges in place
    uint64_t currentBeams;
    uint64_t historyHeaders;  // last frame's final reservoirs (temporal reads)
    uint64_t historyBeams;
    uint64_t spatialHeaders;  // spatial pass output (the history's buffer, read by temporal before)
    uint64_t spatialBeams;
    uint beamsPerPixel;       // K
    uint bias;
    uint target;
    uint historyValid;        // 0 on the first frame or after a reset
    float historyCap;         // M cap of the history, in multiples of the current M
    uint maxAge;              // frames a sample may be reused
    uint neighbours;          // spatial: k of the indirect layer
    float radius_px;          // spatial: disc radius
    float normalThreshold;    // reuse only where n·n' >= this
    float depthThreshold;     // ... and |depth − depth'| <= this × depth
    uint frameIndex;
    uint pixelCount;
    uint directNeighbours;    // spatial: k of the direct layer
    uint splitGlossyX2;       // 1: a path sample keeps x2's diffuse base only (solve.comp splitsAtX2)
    uint64_t mirrorTexels;    // MirrorTexel per pixel (solve writes); 0: no mirror receivers
    uint64_t mirrorTiles;     // MirrorTilesHeader, marks, list (solve writes); 0 with mirrorTexels
};
HD_CHECK_SIZE(ResampleConstants, 120);
HD_CHECK_OFFSET(ResampleConstants, beamsPerPixel, 48);

HD_END_NAMESPACE
#endif
