// Bilinear lookups in the hand-packed texel buffer (lib/scene_buffers.glsl); glTF's
// default sampler: repeat wrap, linear filter.
#ifndef HUYGENS_TEXTURES_GLSL
#define HUYGENS_TEXTURES_GLSL
#include "lib/scene_buffers.glsl"

vec4 srgbToLinear(vec4 c) {
    vec3 lo = c.rgb / 12.92;
    vec3 hi = pow((c.rgb + 0.055) / 1.055, vec3(2.4));
    return vec4(mix(lo, hi, step(vec3(0.04045), c.rgb)), c.a);
}

vec4 fetchTexel(GpuTexture tex, ivec2 xy) {
    ivec2 size = ivec2(tex.width, tex.height);
    xy = ((xy % size) + size) % size;  // repeat, also for negative coordinates
    return unpackUnorm4x8(texels[tex.firstTexel + uint(xy.y) * tex.width + uint(xy.x)]);
}

// texCoords: TEXCOORD_0 (xy) and TEXCOORD_1 (zw); the slot says which it reads.
// srgb: decode each texel before filtering (base colour, emissive).
vec4 sampleTexture(uint index, vec4 texCoords, bool srgb) {
    GpuTexture tex = textures[index];
    vec2 uv = (tex.flags & kTextureTexCoord1) != 0u ? texCoords.zw : texCoords.xy;
    uv = vec2(dot(tex.uRow, vec3(uv, 1.0)), dot(tex.vRow, vec3(uv, 1.0)));  // KHR_texture_transform
    vec2 p = uv * vec2(tex.width, tex.height) - 0.5;
    ivec2 base = ivec2(floor(p));
    vec2 f = p - vec2(base);
    vec4 c00 = fetchTexel(tex, base);
    vec4 c10 = fetchTexel(tex, base + ivec2(1, 0));
    vec4 c01 = fetchTexel(tex, base + ivec2(0, 1));
    vec4 c11 = fetchTexel(tex, base + ivec2(1, 1));
    if (srgb) {
        c00 = srgbToLinear(c00);
        c10 = srgbToLinear(c10);
        c01 = srgbToLinear(c01);
        c11 = srgbToLinear(c11);
    }
    return mix(mix(c00, c10, f.x), mix(c01, c11, f.x), f.y);
}
#endif
