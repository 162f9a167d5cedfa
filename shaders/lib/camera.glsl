// Pinhole camera rays and reprojection, from FrameConstants.
#ifndef HUYGENS_CAMERA_GLSL
#define HUYGENS_CAMERA_GLSL
#include "shared/frame_layout.h"
#include "lib/bvh.glsl"

// filmPoint in pixels, (0,0) the top-left corner of the image.
Ray cameraRay(FrameConstants frame, vec2 filmPoint) {
    vec2 ndc = 2.0 * filmPoint / vec2(frame.dispatch.imageSize) - 1.0;
    vec3 local = normalize(vec3(ndc.x * frame.tanHalfFov.x, -ndc.y * frame.tanHalfFov.y, -1.0));
    Ray ray;
    ray.origin = frame.worldFromCamera[3].xyz;
    ray.direction = mat3(frame.worldFromCamera) * local;
    return ray;
}

// Pixel position of a world point in the previous frame (may lie outside the image).
vec2 previousPixel(FrameConstants frame, vec3 world) {
    vec4 clip = frame.prevWorldToClip * vec4(world, 1.0);
    vec2 ndc = clip.xy / clip.w;
    return (vec2(ndc.x, -ndc.y) * 0.5 + 0.5) * vec2(frame.dispatch.imageSize);
}
#endif
