// The environment light (include/huygens/scene.hpp Environment; docs/physics.md
// "Environment light"): radiance from infinitely far along a direction, one texel of an
// equirectangular map each, sampled by the texels' alias table (∝ luminance × sin θ,
// uniform within the texel in (φ, θ)), so p(ω) = p_texel · width · height / (2π² sin θ).
#ifndef HUYGENS_ENVIRONMENT_GLSL
#define HUYGENS_ENVIRONMENT_GLSL
#include "lib/coherence.glsl"
#include "lib/constants.glsl"
#include "lib/sampling.glsl"
#include "lib/scene_buffers.glsl"

#define hasEnvironment() (sceneHas(kSceneFeatureEnvironment) && environmentInfo.texelCount > 0u)

// The map's (u, v) in [0, 1)² of a world direction: v = θ / π, θ from +Y; u = φ / 2π +
// 1/2, φ about +Y from −Z toward +X less the map's rotation, so the map's centre looks
// along −Z.
vec2 environmentUv(vec3 d) {
    float theta = acos(clamp(d.y, -1.0, 1.0));
    float u = (atan(d.x, -d.z) - environmentInfo.rotation_rad) / (2.0 * kPi) + 0.5;
    return vec2(u - floor(u), theta / kPi);
}
vec3 environmentDirection(float phi, float theta) {
    phi += environmentInfo.rotation_rad;
    float s = sin(theta);
    return vec3(s * sin(phi), cos(theta), -s * cos(phi));
}

uint environmentTexelAt(vec3 d) {
    vec2 uv = environmentUv(d);
    uint column = min(uint(uv.x * float(environmentInfo.width)), environmentInfo.width - 1u);
    uint row = min(uint(uv.y * float(environmentInfo.height)), environmentInfo.height - 1u);
    return row * environmentInfo.width + column;
}

// The radiance arriving from direction d (toward the light), as lib/spectrum.glsl
// emissionSpectrum takes it.
vec4 environmentEmission(vec3 d) { return environmentTexels[environmentTexelAt(d)].emission; }

// That radiance's RGB (spectrum::emissionRgb on the host): what the camera sees of it
// along d, without colour noise.
vec3 environmentRgb(vec3 d) { return environmentTexels[environmentTexelAt(d)].rgb; }

// Solid-angle pdf of sampleEnvironment having drawn the direction d.
float environmentPdf(vec3 d) {
    float sinTheta = sqrt(max(1.0 - d.y * d.y, 0.0));
    if (sinTheta <= 0.0) return 0.0;
    return environmentTexels[environmentTexelAt(d)].pdf * environmentInfo.pdfScale / sinTheta;
}

// A direction toward the environment from four uniforms: a slot of the alias table
// (u.x), keep it or take its alias (u.y: a fresh number, the table has up to 2M slots),
// a point of the texel (u.zw). pdf: its solid-angle pdf (0 at the poles).
vec3 sampleEnvironment(vec4 u, out float pdf) {
    float unused;
    uint slot = aliasTableSlot(u.x, environmentInfo.texelCount, unused);
    GpuEnvironmentTexel entry = environmentTexels[slot];
    uint texel = u.y < entry.probability ? slot : entry.alias;
    uint row = texel / environmentInfo.width;
    uint column = texel - row * environmentInfo.width;
    float phi = ((float(column) + u.z) / float(environmentInfo.width) - 0.5) * 2.0 * kPi;
    float theta = (float(row) + u.w) / float(environmentInfo.height) * kPi;
    float sinTheta = sin(theta);
    pdf = sinTheta > 0.0 ? environmentTexels[texel].pdf * environmentInfo.pdfScale / sinTheta : 0.0;
    return environmentDirection(phi, theta);
}

// The coherence of the environment's light arriving from d: a distant source whose
// angular extent is the region the sampler spreads over there, Ω = 1 / p(ω) (a bright
// small region: its own solid angle; a uniform sky: about the whole sphere),
// docs/physics.md "Environment light".
Coherence environmentCoherence(float pdf) {
    return coherenceFromDistantSource(pdf > 0.0 ? min(1.0 / pdf, 4.0 * kPi) : 4.0 * kPi);
}
#endif
