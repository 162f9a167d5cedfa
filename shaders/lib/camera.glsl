// Camera rays (pinhole or orthographic) and reprojection, from FrameConstants.
#ifndef HUYGENS_CAMERA_GLSL
#define HUYGENS_CAMERA_GLSL
#include "shared/frame_layout.h"
#include "lib/bvh.glsl"

// filmPoint in pixels, (0,0) the top-left corner of the image.
Ray cameraRay(FrameConstants frame, vec2 filmPoint) {
    vec2 ndc = 2.0 * filmPoint / vec2(frame.dispatch.imageSize) - 1.0;
    vec2 film = vec2(ndc.x, -ndc.y) * frame.filmHalfExtent;
    Ray ray;
    if (frame.projection == kProjectionOrthographic) {
        // Parallel rays along −Z from the camera's plane.
        ray.origin = (frame.worldFromCamera * vec4(film, 0.0, 1.0)).xyz;
        ray.direction = -normalize(frame.worldFromCamera[2].xyz);
    } else {
        ray.origin = frame.worldFromCamera[3].xyz;
        ray.direction = mat3(frame.worldFromCamera) * normalize(vec3(film, -1.0));
    }
    return ray;
}

// Where the camera ray that sees `seen` starts: the pinhole, or for an orthographic
// camera the foot of `seen` on the camera's plane. The passes take x1's viewer from it and
// measure x1's light there.
vec3 cameraEye(FrameConstants frame, vec3 seen) {
    vec3 pinhole = frame.worldFromCamera[3].xyz;
    if (frame.projection != kProjectionOrthographic) return pinhole;
    vec3 back = normalize(frame.worldFromCamera[2].xyz);
    return seen + back * dot(pinhole - seen, back);
}

// Pixel position of a world point in the previous frame (may lie outside the image).
vec2 previousPixel(FrameConstants frame, vec3 world) {
    vec4 clip = frame.prevWorldToClip * vec4(world, 1.0);
    vec2 ndc = clip.xy / clip.w;
    return (vec2(ndc.x, -ndc.y) * 0.5 + 0.5) * vec2(frame.dispatch.imageSize);
}
#endif
