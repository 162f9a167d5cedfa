#version 460
// PLT sample pass (backward): from each pixel's visible point x1 (g-buffer), a path at
// the hero wavelength with importance-sampled lobes and Russian roulette, recorded as
// PathVertex records for the solve pass. One tile of pixels per dispatch.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_scalar_block_layout : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require

#define SCENE_BINDING kSampleSceneBinding
#include "shared/frame_layout.h"
#include "shared/plt_layout.h"
#include "lib/camera.glsl"
#include "lib/plt_path.glsl"

layout(local_size_x = kTileSize, local_size_y = kTileSize) in;

layout(set = 0, binding = kSampleFrameBinding, scalar) readonly buffer FrameBuffer { FrameConstants frame; };
layout(set = 0, binding = kSampleGBufferBinding, scalar) readonly buffer GBuffer { GBufferTexel gbuffer[]; };
layout(set = 0, binding = kSampleVerticesBinding, scalar) writeonly buffer VertexBuffer { PathVertex vertices[]; };
layout(set = 0, binding = kSampleCountsBinding, scalar) writeonly buffer CountBuffer { uint vertexCounts[]; };
layout(set = 0, binding = kSampleStatsBinding, scalar) buffer StatsBuffer { FrameStats stats; };
layout(push_constant, scalar) uniform Push { TilePush tile; };

void main() {
    uvec2 pixel;
    uint slot;
    if (!tilePixel(tile, pixel, slot)) return;
    GBufferTexel g = gbuffer[pixel.y * frame.dispatch.imageSize.x + pixel.x];
    if (g.material == kInvalidIndex) {
        vertexCounts[slot] = 0u;
        return;
    }
    RandomStream rng = pathStream(pixel, tile.sampleIndex, frame.seed);
    float hero_nm = sampleWavelengths(nextRandom(rng)).lambda_nm.x;

    SurfacePoint p = surfaceAt(g.triangle, g.barycentrics);
    vec3 toViewer = normalize(cameraEye(frame, p.position) - p.position);
    float throughput = 1.0;
    uint count = 0u;
    for (uint depth = 0u; depth <= tile.maxDepth; ++depth) {
        PathVertex v;
        v.triangle = p.triangle;
        v.barycentrics = packedBarycentrics(p);
        v.direction = 0u;
        v.pdf = 0.0;
        v.lobe = kVertexLast;
        v.survival = 1.0;
        count = depth + 1u;
        if (depth == tile.maxDepth) {
            vertices[slot * kPathSlots + depth] = v;
            break;
        }
        bool viewerInFront = dot(p.geometricNormal, toViewer) > 0.0;
        vec3 n = viewerInFront ? p.shadingNormal : -p.shadingNormal;
        PltMaterial m = pltMaterial(p);
        vec3 u = vec3(nextRandom(rng), nextRandom(rng), nextRandom(rng));
        LobeSample ls = materialSample(m, n, toViewer, viewerInFront, hero_nm, u);
        // Russian roulette from the third vertex on, on the hero's throughput estimate.
        float survival = depth >= 2u ? clamp(throughput * ls.weight, 0.05, 1.0) : 1.0;
        bool transmits = lobeTransmits(ls.lobe);
        vec3 side = leavingSide(p, viewerInFront, transmits);
        if (ls.pdf <= 0.0 || dot(ls.direction, side) <= 0.0 || nextRandom(rng) >= survival) {
            vertices[slot * kPathSlots + depth] = v;  // absorbed: the path ends here
            break;
        }
        v.direction = packDirection(ls.direction);
        v.pdf = ls.pdf;
        v.lobe = ls.lobe;
        v.survival = survival;
        Hit hit = traceNext(p.position, side, ls.direction);
        if (hit.truncated) atomicAdd(stats.truncatedRays, 1u);
        if (hit.triangle == kInvalidIndex) {
            v.lobe |= kVertexLast | (hasEnvironment() ? kVertexNextIsEnvironment : 0u);  // escaped
            vertices[slot * kPathSlots + depth] = v;
            break;
        }
        SurfacePoint next = surfaceAt(hit.triangle, vec2(hit.u, hit.v));
        if (sceneHas(kSceneFeatureAreaLights) && materialSpectra[next.material].emission.w > 0.0 &&
            dot(next.geometricNormal, -ls.direction) > 0.0)
            v.lobe |= kVertexNextIsEmitter;
        vertices[slot * kPathSlots + depth] = v;
        throughput *= ls.weight / survival;
        p = next;
        toViewer = -ls.direction;
    }
    vertexCounts[slot] = count;
}
