#version 460
// PLT sample pass (backward): from each pixel's visible point x1 (g-buffer), a path at
// the hero wavelength with importance-sampled lobes and Russian roulette, recorded as
// PathVertex records for the solve pass. One tile of pixels per dispatch. In plt it also
// measures x1's direct light (lib/vertex_light.glsl), which the solve adds its paths to:
// the two kernels, each about half of what a pixel's light takes, are translated side by
// side at start-up (docs/performance.md "Start-up").
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_scalar_block_layout : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#extension GL_EXT_control_flow_attributes : require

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
layout(set = 0, binding = kSampleRadianceBinding, scalar) writeonly buffer RadianceBuffer { vec4 radiance[]; };
layout(push_constant, scalar) uniform Push { TilePush tile; };
#include "lib/vertex_light.glsl"

layout(constant_id = kSampleMeasuresX1ConstantId) const uint kSampleMeasuresX1 = 0u;
const bool kMeasuresX1 = kSampleMeasuresX1 != 0u;

void main() {
    uvec2 pixel;
    uint slot;
    if (!tilePixel(tile, pixel, slot)) return;
    uint pixelIndex = pixel.y * frame.dispatch.imageSize.x + pixel.x;
    GBufferTexel g = gbuffer[pixelIndex];
    if (g.material == kInvalidIndex) {
        vertexCounts[slot] = 0u;
        if (kMeasuresX1) radiance[pixelIndex] = vec4(hasEnvironment() ? environmentSeen(pixelIndex) : vec3(0.0), 0.0);
        return;
    }
    RandomStream rng = pathStream(pixel, tile.sampleIndex, frame.seed);
    sampleWavelengthsU = nextRandom(rng);
    wavelengths = sampleWavelengths(sampleWavelengthsU);
    float hero_nm = wavelengths.lambda_nm.x;

    SurfacePoint p = surfaceAt(g.triangle, g.barycentrics);
    vec3 toViewer = normalize(cameraEye(frame, p.position) - p.position);
    float throughput = 1.0;
    uint count = 0u;
    VertexData x1;  // kept from the first trip, for x1's direct light after the loop
    for (uint depth = 0u; depth <= tile.maxDepth; ++depth) {
        PathVertex v;
        v.triangle = p.triangle;
        v.barycentrics = packedBarycentrics(p);
        v.direction = 0u;
        v.pdf = 0.0;
        v.lobe = kVertexLast;
        v.survival = 1.0;
        bool viewerInFront = dot(p.geometricNormal, toViewer) > 0.0;
        vec3 n = viewerInFront ? p.shadingNormal : -p.shadingNormal;
        PltMaterial m = pltMaterial(p);
        m.viewerInFront = viewerInFront;
        // The last vertex's too: the solve's NEE there weighs its lobes' pdf.
        MaterialLobeChoice lobes = materialLobeChoice(m, n, toViewer, hero_nm);
        v.lobeShares = recordedLobeChoice(m, lobes);
        if (kMeasuresX1 && depth == 0u) x1 = vertexData(p, toViewer, m, lobes, 0u, 1.0);
        count = depth + 1u;
        if (depth == tile.maxDepth) {
            vertices[slot * kPathSlots + depth] = v;
            break;
        }
        vec3 u = vec3(nextRandom(rng), nextRandom(rng), nextRandom(rng));
        LobeSample ls = materialSample(m, lobes, n, toViewer, hero_nm, u);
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
    if (kMeasuresX1) radiance[pixelIndex] = vec4(x1DirectLight(x1, pixel), 1.0);
}
