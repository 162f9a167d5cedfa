#version 460
// G-buffer pass: one camera ray per pixel and dispatch round; writes the visible point
// x1 (position, normals, material, depth, previous-frame pixel) and the albedo.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_scalar_block_layout : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require

#define SCENE_BINDING kGBufferSceneBinding
#include "shared/frame_layout.h"
#include "lib/dispatch.glsl"
#include "lib/random.glsl"
#include "lib/camera.glsl"
#include "lib/textures.glsl"
#include "lib/surface.glsl"

layout(local_size_x = kTileSize, local_size_y = kTileSize) in;

layout(set = 0, binding = kGBufferFrameBinding, scalar) readonly buffer FrameBuffer { FrameConstants frame; };
layout(set = 0, binding = kGBufferOutputBinding, scalar) writeonly buffer GBuffer { GBufferTexel gbuffer[]; };
layout(set = 0, binding = kGBufferAlbedoBinding, scalar) writeonly buffer AlbedoBuffer { vec4 albedo[]; };
layout(set = 0, binding = kGBufferStatsBinding, scalar) buffer StatsBuffer { FrameStats stats; };
layout(push_constant, scalar) uniform Push { SamplePush push; };

void main() {
    uvec2 pixel;
    if (!tilePixel(frame.dispatch, pixel)) return;
    uint index = pixel.y * frame.dispatch.imageSize.x + pixel.x;

    RandomStream rng = randomStream(pixel, push.randomIndex, frame.seed);
    vec2 jitter = push.jitter != 0u ? vec2(nextRandom(rng), nextRandom(rng)) : vec2(0.5);
    Ray ray = cameraRay(frame, vec2(pixel) + jitter);
    Hit hit = traceClosest(ray, 1.0 / 0.0);
    if (hit.truncated) atomicAdd(stats.truncatedRays, 1u);

    GBufferTexel texel;
    texel.position = vec3(0.0);
    texel.depth = 0.0;
    texel.shadingNormal = vec3(0.0);
    texel.material = kInvalidIndex;
    texel.geometricNormal = vec3(0.0);
    texel.triangle = kInvalidIndex;
    texel.prevPixel = vec2(pixel) + 0.5;
    texel.barycentrics = octEncode(ray.direction);  // what the solve pass sees of the environment
    vec4 surfaceAlbedo = vec4(0.0);

    if (hit.triangle != kInvalidIndex) {
        SurfacePoint surface = surfaceAt(hit.triangle, vec2(hit.u, hit.v));
        // The g-buffer's normals face the camera (the side the path continues from).
        bool backFacing = dot(surface.geometricNormal, ray.direction) > 0.0;
        texel.position = surface.position;
        vec3 forward = -frame.worldFromCamera[2].xyz;
        texel.depth = dot(texel.position - ray.origin, normalize(forward));
        texel.shadingNormal = backFacing ? -surface.shadingNormal : surface.shadingNormal;
        texel.material = surface.material;
        texel.geometricNormal = backFacing ? -surface.geometricNormal : surface.geometricNormal;
        texel.triangle = hit.triangle;
        texel.prevPixel = previousPixel(frame, texel.position);
        texel.barycentrics = vec2(hit.u, hit.v);
        uint materialIndex = surface.material;

        GpuMaterial material = materials[materialIndex];
        surfaceAlbedo = material.baseColor * vec4(surface.color, 1.0);
        if (sceneHas(kSceneFeatureTextures) && material.baseColorTexture != kInvalidIndex)
            surfaceAlbedo *= sampleTexture(material.baseColorTexture, surface.texCoords, true);
    }
    gbuffer[index] = texel;
    albedo[index] = surfaceAlbedo;
}
