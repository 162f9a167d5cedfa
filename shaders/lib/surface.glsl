// A point on a triangle, rebuilt from (triangle, barycentrics) the same way for the
// g-buffer, the sample pass and the solve pass.
#ifndef HUYGENS_SURFACE_GLSL
#define HUYGENS_SURFACE_GLSL
#include "lib/scene_buffers.glsl"

struct SurfacePoint {
    vec3 position;
    vec3 geometricNormal;  // from the winding (front side), unit
    vec3 shadingNormal;    // interpolated, on the same side as geometricNormal
    vec2 uv;
    uint material;
    uint triangle;
    uint flags;            // GpuTriangle flags
    vec2 barycentrics;     // what surfaceAt was given
};

// u, v: the barycentric weights of vertices 1 and 2.
SurfacePoint surfaceAt(uint triangleIndex, vec2 barycentrics) {
    GpuTriangle tri = loadTriangle(triangleIndex);
    GpuTriangleShading sh = triangleShading[triangleIndex];
    float w0 = 1.0 - barycentrics.x - barycentrics.y;
    SurfacePoint p;
    p.position = tri.v0 + barycentrics.x * tri.edge1 + barycentrics.y * tri.edge2;
    p.geometricNormal = normalize(cross(tri.edge1, tri.edge2));
    vec3 shading = w0 * sh.normalU0.xyz + barycentrics.x * sh.normalU1.xyz + barycentrics.y * sh.normalU2.xyz;
    shading = dot(shading, shading) > 0.0 ? normalize(shading) : p.geometricNormal;
    p.shadingNormal = dot(shading, p.geometricNormal) < 0.0 ? -shading : shading;
    p.uv = w0 * vec2(sh.normalU0.w, sh.v012.x) + barycentrics.x * vec2(sh.normalU1.w, sh.v012.y) +
           barycentrics.y * vec2(sh.normalU2.w, sh.v012.z);
    p.material = tri.material;
    p.triangle = triangleIndex;
    p.flags = tri.flags;
    p.barycentrics = barycentrics;
    return p;
}

float triangleArea(uint triangleIndex) {
    GpuTriangle tri = loadTriangle(triangleIndex);
    return 0.5 * length(cross(tri.edge1, tri.edge2));
}

// Octahedral encoding of unit vectors in 32 bits (2 x snorm16).
vec2 octWrap(vec2 v) { return (1.0 - abs(v.yx)) * vec2(v.x >= 0.0 ? 1.0 : -1.0, v.y >= 0.0 ? 1.0 : -1.0); }
uint packDirection(vec3 d) {
    d /= abs(d.x) + abs(d.y) + abs(d.z);
    vec2 e = d.z >= 0.0 ? d.xy : octWrap(d.xy);
    return packSnorm2x16(e);
}
vec3 unpackDirection(uint bits) {
    vec2 e = unpackSnorm2x16(bits);
    vec3 d = vec3(e, 1.0 - abs(e.x) - abs(e.y));
    if (d.z < 0.0) d.xy = octWrap(d.xy);
    return normalize(d);
}
#endif
