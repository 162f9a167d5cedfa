// KHR_lights_punctual point and spot lights: the geometric factor of the intensity
// arriving at a point (spot cone x inverse square). Directional lights have none.
#ifndef HUYGENS_PUNCTUAL_LIGHTS_GLSL
#define HUYGENS_PUNCTUAL_LIGHTS_GLSL
#include "lib/scene_buffers.glsl"

const uint kPunctualDirectional = 2u;
const uint kPunctualSpot = 1u;

float punctualFalloff(GpuPunctualLight l, vec3 x) {
    vec3 toLight = l.position - x;
    float d2 = dot(toLight, toLight);
    float spot = 1.0;
    if (l.type == kPunctualSpot) {
        float cosAngle = dot(normalize(l.direction), -toLight * inversesqrt(max(d2, 1e-30)));
        spot = clamp((cosAngle - l.cosOuter) / max(l.cosInner - l.cosOuter, 1e-4), 0.0, 1.0);
        spot *= spot;
    }
    return spot / max(d2, 1e-30);
}
#endif
