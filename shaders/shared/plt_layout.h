// Physical Light Transport: what the sample pass records per path vertex and what the
// solve pass reads (issue #3). The sample pass works on one tile of pixels at a time, so
// the vertex buffer is tile pixels x kMaxPathVertices x 36 bytes at any resolution.
#ifndef HUYGENS_PLT_LAYOUT_H
#define HUYGENS_PLT_LAYOUT_H
#include "host_device.h"
#include "scene_layout.h"

HD_BEGIN_NAMESPACE

// Vertices after the visible point x1 that a path may record (x2 .. x_{1+k}).
HD_CONST(uint, kMaxPathVertices, 8u);
// Vertices (x1, x2, ...) at which the solve pass also connects to the area lights
// through a grating plane's orders, two rays each (lib/grating_connection.glsl).
HD_CONST(uint, kGratingConnectionVertices, 2u);
// Rays one sample or solve invocation may trace: one per vertex including x1, plus the
// grating connections' two. Each ray may take up to 2 x kTraversalBudget loop trips
// (steps plus culled pops), and lavapipe ends an invocation after 65,535 trips in
// total: 13 x 2 x 2048 plus the carry loops fit.
HD_CONST(uint, kMaxRaysPerInvocation, kMaxPathVertices + 1u + 2u * kGratingConnectionVertices);

// sample.comp's bindings (set 0); the scene's follow from kSampleSceneBinding.
HD_CONST(uint, kSampleFrameBinding, 0u);     // FrameConstants
HD_CONST(uint, kSampleGBufferBinding, 1u);   // GBufferTexel per pixel
HD_CONST(uint, kSampleVerticesBinding, 2u);  // PathVertex, kPathSlots per tile pixel (written)
HD_CONST(uint, kSampleCountsBinding, 3u);    // vertices recorded per tile pixel (written)
HD_CONST(uint, kSampleStatsBinding, 4u);     // FrameStats
HD_CONST(uint, kSampleRadianceBinding, 5u);  // vec4 per pixel: plt's x1 direct light (written)
HD_CONST(uint, kSampleSceneBinding, 6u);
// sample.comp's specialization constant: 1 (plt) measures x1's direct light — its
// emission and NEE — into the radiance the solve adds its paths to; 0 (resampling) leaves
// it to the solve's candidates.
HD_CONST(uint, kSampleMeasuresX1ConstantId, 0u);

// solve.comp's bindings; the scene's follow from kSolveSceneBinding.
HD_CONST(uint, kSolveFrameBinding, 0u);
HD_CONST(uint, kSolveGBufferBinding, 1u);
HD_CONST(uint, kSolveVerticesBinding, 2u);
HD_CONST(uint, kSolveCountsBinding, 3u);
HD_CONST(uint, kSolveStatsBinding, 4u);
HD_CONST(uint, kSolveRadianceBinding, 5u);  // vec4 per pixel: this round's RGB (written)
HD_CONST(uint, kSolveResampleBinding, 6u);  // ResampleConstants (read in resampling frames)
HD_CONST(uint, kSolveSceneBinding, 7u);
// solve.comp's specialization constant: 1 builds the resampling variant (stores
// candidate reservoirs), 0 the plt-only one.
HD_CONST(uint, kSolveResamplingConstantId, 0u);
// The passes that measure at the detector (solve, final): 1 when RenderOptions::polarizer
// is set (lib/detector.glsl).
HD_CONST(uint, kDetectorPolarizerConstantId, 12u);

// Lobe kinds a vertex's outgoing direction was sampled from.
HD_CONST(uint, kLobeDiffuse, 0u);
HD_CONST(uint, kLobeGlossyReflection, 1u);
HD_CONST(uint, kLobeSpecularReflection, 2u);   // delta
HD_CONST(uint, kLobeSpecularTransmission, 3u); // delta
HD_CONST(uint, kLobeGratingOrder, 4u);         // delta, dispersive
HD_CONST(uint, kLobeGlossyTransmission, 5u);
HD_CONST(uint, kLobeGratingTransmission, 6u);  // delta, dispersive: an order through a glass grating
HD_CONST(uint, kLobeCoatReflection, 7u);       // delta: the clear coat's mirror, about its own normal

// PathVertex.lobe bits: kind (bits 0-7) | grating order + kLobeOrderBias (bits 8-15) |
// flags (bits 16-19). Packed and read by lib/materials/lobe.glsl, nowhere else.
HD_CONST(uint, kLobeKindMask, 0xffu);
HD_CONST(uint, kLobeOrderShift, 8u);
HD_CONST(uint, kLobeOrderMask, 0xffu);  // after the shift
HD_CONST(int, kLobeOrderBias, 128);
HD_CONST(uint, kVertexDelta, 1u << 16);          // sampled lobe is a delta: pdf is a probability
HD_CONST(uint, kVertexDispersive, 1u << 17);     // collapse to the hero wavelength here
HD_CONST(uint, kVertexNextIsEmitter, 1u << 18);  // the sampled ray hit an emitter
HD_CONST(uint, kVertexLast, 1u << 19);           // path ends after this vertex
HD_CONST(uint, kVertexNextIsEnvironment, 1u << 20);  // the sampled ray left the scene (environment light)

// One scattering vertex of a backward path: 36 bytes. The position and normals are
// rebuilt from the triangle and barycentrics, exactly as the intersection found them.
struct PathVertex {
    uint triangle;      // GPU order
    uint barycentrics;  // packUnorm2x16(u, v)
    uint direction;     // octahedral packSnorm2x16: the sampled direction to the next vertex
    float pdf;          // solid-angle pdf of that direction (a probability for delta lobes)
    uint lobe;          // kind | order | flags, as above
    float survival;     // Russian-roulette probability of continuing past this vertex
    // The non-delta lobes' shares of the hero's lobe choice, which the sample pass drew
    // the lobe with and every pdf the solve takes at this vertex needs
    // (lib/materials/materials.glsl recordedLobeChoice): computed once, not again there.
    vec3 lobeShares;
};
HD_CHECK_OFFSET(PathVertex, lobeShares, 24);
HD_CHECK_SIZE(PathVertex, 36);

// Path-vertex slots per tile pixel: x1 and up to kMaxPathVertices after it.
HD_CONST(uint, kPathSlots, kMaxPathVertices + 1u);

// Which pixels a tile covers, pushed per dispatch.
struct TilePush {
    uvec2 origin;          // first pixel of the tile
    uvec2 size;            // tile size in pixels (clipped at the image edge)
    uint sampleIndex;      // the round counted over every frame: picks the random numbers
    uint sampleCount;      // rounds in this frame
    uint maxDepth;         // --max-depth: vertices after x1, <= kMaxPathVertices
    uint emissiveCount;    // emissive triangles (area lights)
    uint lightCount;       // punctual lights
    uint polarizer;        // 1: a linear polarizer is in front of the detector
    float polarizerAngle_rad;
    float polarizerStrength;
    uint resample;         // 1: solve stores the beams arriving at x1 in reservoirs (issue #4)
    uint gratingPlanes;    // grating planes the solve pass connects through (0: none, or turned off)
    uint pad1, pad2;
};
HD_CHECK_SIZE(TilePush, 64);

HD_END_NAMESPACE
#endif
