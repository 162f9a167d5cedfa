#version 460
// Accumulate pass: folds this round's sample into the per-pixel running means of every
// output layer. The beauty comes from the PLT solve pass (push.beautySource = 1) or, in
// preview mode, from a preview shading (emission plus albedo lit from the camera).
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_scalar_block_layout : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require

#define SCENE_BINDING kAccumulateSceneBinding
#include "shared/frame_layout.h"
#include "lib/camera.glsl"
#include "lib/dispatch.glsl"
#include "lib/emission.glsl"
#include "lib/scene_buffers.glsl"
#include "lib/surface.glsl"

layout(local_size_x = kTileSize, local_size_y = kTileSize) in;

layout(set = 0, binding = kAccumulateFrameBinding, scalar) readonly buffer FrameBuffer { FrameConstants frame; };
layout(set = 0, binding = kAccumulateGBufferBinding, scalar) readonly buffer GBuffer { GBufferTexel gbuffer[]; };
layout(set = 0, binding = kAccumulateAlbedoBinding, scalar) readonly buffer AlbedoBuffer { vec4 albedo[]; };
layout(set = 0, binding = kAccumulateOutputBinding, scalar) buffer AccumBuffer { AccumTexel accum[]; };
layout(set = 0, binding = kAccumulateRadianceBinding, scalar) readonly buffer RadianceBuffer { vec4 radiance[]; };
layout(push_constant, scalar) uniform Push { SamplePush push; };

vec3 previewShading(GBufferTexel g, vec3 surfaceAlbedo) {
    if (g.material == kInvalidIndex) return vec3(0.0);
    vec3 toCamera = normalize(cameraEye(frame, g.position) - g.position);
    float headlight = max(dot(g.shadingNormal, toCamera), 0.0);
    vec4 texCoords = hasEmissiveTexture(g.material) ? surfaceAt(g.triangle, g.barycentrics).texCoords : vec4(0.0);
    return emissiveRgb(g.material, texCoords) + surfaceAlbedo * (0.1 + 0.9 * headlight);
}

void main() {
    uvec2 pixel;
    if (!tilePixel(frame.dispatch, pixel)) return;
    uint index = pixel.y * frame.dispatch.imageSize.x + pixel.x;
    GBufferTexel g = gbuffer[index];
    vec4 a = albedo[index];
    bool covered = g.material != kInvalidIndex;

    AccumTexel sampleValue;
    vec3 beauty = push.beautySource == 1u ? radiance[index].rgb : previewShading(g, a.rgb);
    sampleValue.beauty = vec4(beauty, covered ? 1.0 : 0.0);
    vec2 motion = g.prevPixel - (vec2(pixel) + 0.5);
    sampleValue.albedoDepth = vec4(a.rgb, g.depth);
    sampleValue.normalMotionX = vec4(g.shadingNormal, motion.x);
    sampleValue.positionMotionY = vec4(g.position, motion.y);

    // Running mean: exact for any sample count, no final divide pass needed.
    float weight = 1.0 / float(push.sampleIndex + 1u);
    AccumTexel mean = sampleValue;
    if (push.sampleIndex > 0u) {
        mean = accum[index];  // (a ?: between buffer and local structs miscompiles in glslang 11)
        mean.beauty += (sampleValue.beauty - mean.beauty) * weight;
        mean.albedoDepth += (sampleValue.albedoDepth - mean.albedoDepth) * weight;
        mean.normalMotionX += (sampleValue.normalMotionX - mean.normalMotionX) * weight;
        mean.positionMotionY += (sampleValue.positionMotionY - mean.positionMotionY) * weight;
    }
    accum[index] = mean;
}
