// A point on a triangle, rebuilt from (triangle, barycentrics) the same way for the
// g-buffer, the sample pass and the solve pass.
#ifndef HUYGENS_SURFACE_GLSL
#define HUYGENS_SURFACE_GLSL
#include "lib/scene_buffers.glsl"
#include "lib/textures.glsl"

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

// glTF's tangent-space normal map (+x along ∂P/∂u, +y "up" in the image, +z the
// interpolated normal n): the tangent frame comes from the triangle's positions and UVs
// (the derivative frame; files' TANGENT attributes are not read). glTF's v runs down the
// image, so the map's +y is −∂P/∂v. Returns n where the UVs are degenerate, or where the
// mapped normal would face below the geometric surface.
vec3 normalMapped(vec3 n, vec3 geometricNormal, GpuTriangle tri, vec2 uv0, vec2 uv1, vec2 uv2, uint texture,
                  float scale, vec2 uv) {
    vec2 du1 = uv1 - uv0, du2 = uv2 - uv0;
    float det = du1.x * du2.y - du2.x * du1.y;
    if (abs(det) < 1e-12) return n;
    vec3 dPdu = (tri.edge1 * du2.y - tri.edge2 * du1.y) / det;
    vec3 dPdv = (tri.edge2 * du1.x - tri.edge1 * du2.x) / det;
    vec3 t = dPdu - n * dot(n, dPdu);
    if (dot(t, t) < 1e-20) return n;
    t = normalize(t);
    vec3 b = cross(n, t);
    if (dot(b, dPdv) > 0.0) b = -b;  // along −∂P/∂v
    vec3 c = sampleTexture(texture, uv, false).xyz * 2.0 - 1.0;
    vec3 mapped = t * (c.x * scale) + b * (c.y * scale) + n * c.z;
    if (dot(mapped, mapped) < 1e-12) return n;
    mapped = normalize(mapped);
    return dot(mapped, geometricNormal) > 1e-3 ? mapped : n;
}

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
    vec2 uv0 = vec2(sh.normalU0.w, sh.v012.x), uv1 = vec2(sh.normalU1.w, sh.v012.y), uv2 = vec2(sh.normalU2.w, sh.v012.z);
    p.uv = w0 * uv0 + barycentrics.x * uv1 + barycentrics.y * uv2;
    if (sceneHas(kSceneFeatureNormalMaps)) {
        uint normalTexture = materials[tri.material].normalTexture;
        if (normalTexture != kInvalidIndex)
            p.shadingNormal = normalMapped(p.shadingNormal, p.geometricNormal, tri, uv0, uv1, uv2, normalTexture,
                                           materials[tri.material].normalScale, p.uv);
    }
    p.material = tri.material;
    p.triangle = triangleIndex;
    p.flags = tri.flags;
    p.barycentrics = barycentrics;
    return p;
}

// The barycentrics (of vertices 1 and 2, as surfaceAt takes them) of a point on the
// triangle: how a stored light point (a reservoir's x2) finds its texture coordinates.
vec2 barycentricsOf(uint triangleIndex, vec3 point) {
    GpuTriangle tri = loadTriangle(triangleIndex);
    vec3 d = point - tri.v0;
    float e11 = dot(tri.edge1, tri.edge1), e12 = dot(tri.edge1, tri.edge2), e22 = dot(tri.edge2, tri.edge2);
    float d1 = dot(d, tri.edge1), d2 = dot(d, tri.edge2);
    float det = e11 * e22 - e12 * e12;
    return det > 0.0 ? vec2(e22 * d1 - e12 * d2, e11 * d2 - e12 * d1) / det : vec2(0.0);
}

float triangleArea(uint triangleIndex) {
    GpuTriangle tri = loadTriangle(triangleIndex);
    return 0.5 * length(cross(tri.edge1, tri.edge2));
}

// Octahedral encoding of unit vectors in 32 bits (2 x snorm16).
vec2 octWrap(vec2 v) { return (1.0 - abs(v.yx)) * vec2(v.x >= 0.0 ? 1.0 : -1.0, v.y >= 0.0 ? 1.0 : -1.0); }
vec2 octEncode(vec3 d) {
    d /= abs(d.x) + abs(d.y) + abs(d.z);
    return d.z >= 0.0 ? d.xy : octWrap(d.xy);
}
vec3 octDecode(vec2 e) {
    vec3 d = vec3(e, 1.0 - abs(e.x) - abs(e.y));
    if (d.z < 0.0) d.xy = octWrap(d.xy);
    return normalize(d);
}
uint packDirection(vec3 d) { return packSnorm2x16(octEncode(d)); }
vec3 unpackDirection(uint bits) { return octDecode(unpackSnorm2x16(bits)); }
#endif
