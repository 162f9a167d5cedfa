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
    vec3 coatNormal;       // the clear coat's: interpolated, or its own normal map's (same side)
    vec4 texCoords;        // TEXCOORD_0 (xy) and TEXCOORD_1 (zw): what sampleTexture takes
    vec3 color;            // COLOR_0 (white without one, or without kSceneFeatureVertexColors)
    uint material;
    uint triangle;
    uint flags;            // GpuTriangle flags
    vec2 barycentrics;     // what surfaceAt was given
};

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

// glTF's tangent-space normal map (+x along ∂P/∂u, +y "up" in the image, +z the
// interpolated normal n). The tangent frame is the file's TANGENT attribute where the
// triangle has one (bitangent w · n × t, as glTF defines it), else it comes from the
// triangle's positions and UVs (the derivative frame). glTF's v runs down the image, so
// the map's +y is −∂P/∂v. Returns n where the frame is degenerate, or where the mapped
// normal would face below the geometric surface.
bool derivativeFrame(GpuTriangle tri, vec2 uv0, vec2 uv1, vec2 uv2, vec3 n, out vec3 t, out vec3 b) {
    vec2 du1 = uv1 - uv0, du2 = uv2 - uv0;
    float det = du1.x * du2.y - du2.x * du1.y;
    if (abs(det) < 1e-12) return false;
    vec3 dPdu = (tri.edge1 * du2.y - tri.edge2 * du1.y) / det;
    vec3 dPdv = (tri.edge2 * du1.x - tri.edge1 * du2.x) / det;
    t = dPdu - n * dot(n, dPdu);
    if (dot(t, t) < 1e-20) return false;
    t = normalize(t);
    b = cross(n, t);
    if (dot(b, dPdv) > 0.0) b = -b;  // along −∂P/∂v
    return true;
}

// The interpolated TANGENT, made orthogonal to n. normalFlipped: n was turned to the
// geometric side; the bitangent takes the stored normal, so that w · n × t keeps the
// file's handedness on either side (as the derivative frame does).
bool attributeFrame(GpuTriangleShading sh, vec3 weights, vec3 n, bool normalFlipped, out vec3 t, out vec3 b) {
    vec3 tangent = weights.x * unpackDirection(sh.tangent0) + weights.y * unpackDirection(sh.tangent1) +
                   weights.z * unpackDirection(sh.tangent2);
    t = tangent - n * dot(n, tangent);
    if (dot(t, t) < 1e-20) return false;
    t = normalize(t);
    // The sign of the nearest vertex: w is constant over a well-formed triangle.
    uint nearest = weights.x >= weights.y && weights.x >= weights.z ? 0u : (weights.y >= weights.z ? 1u : 2u);
    float w = (sh.flags & (1u << (kShadingBitangentFlippedShift + nearest))) != 0u ? -1.0 : 1.0;
    b = w * cross(normalFlipped ? -n : n, t);
    return true;
}

vec3 normalMapped(vec3 n, vec3 geometricNormal, bool normalFlipped, GpuTriangle tri, GpuTriangleShading sh,
                  vec3 weights, vec2 uv0, vec2 uv1, vec2 uv2, uint texture, float scale, vec4 texCoords) {
    vec3 t, b;
    bool framed = (sh.flags & kShadingHasTangents) != 0u ? attributeFrame(sh, weights, n, normalFlipped, t, b)
                                                         : derivativeFrame(tri, uv0, uv1, uv2, n, t, b);
    if (!framed) return n;
    vec3 c = sampleTexture(texture, texCoords, false).xyz * 2.0 - 1.0;
    vec3 mapped = t * (c.x * scale) + b * (c.y * scale) + n * c.z;
    if (dot(mapped, mapped) < 1e-12) return n;
    mapped = normalize(mapped);
    return dot(mapped, geometricNormal) > 1e-3 ? mapped : n;
}

vec3 unpackColor(uint rg, uint ba) { return vec3(unpackHalf2x16(rg), unpackHalf2x16(ba).x); }

// The point of a triangle at barycentrics (u, v) of vertices 1 and 2, and its normal
// from the winding: what surfaceAt and the reservoirs' stored x2 rebuild alike.
vec3 trianglePoint(GpuTriangle tri, vec2 barycentrics) {
    return tri.v0 + barycentrics.x * tri.edge1 + barycentrics.y * tri.edge2;
}
vec3 triangleNormal(GpuTriangle tri) { return normalize(cross(tri.edge1, tri.edge2)); }

// u, v: the barycentric weights of vertices 1 and 2.
SurfacePoint surfaceAt(uint triangleIndex, vec2 barycentrics) {
    GpuTriangle tri = loadTriangle(triangleIndex);
    GpuTriangleShading sh = triangleShading[triangleIndex];
    float w0 = 1.0 - barycentrics.x - barycentrics.y;
    SurfacePoint p;
    p.position = trianglePoint(tri, barycentrics);
    p.geometricNormal = triangleNormal(tri);
    vec3 weights = vec3(w0, barycentrics);
    vec3 shading = w0 * sh.normalU0.xyz + barycentrics.x * sh.normalU1.xyz + barycentrics.y * sh.normalU2.xyz;
    shading = dot(shading, shading) > 0.0 ? normalize(shading) : p.geometricNormal;
    bool flipped = dot(shading, p.geometricNormal) < 0.0;
    p.shadingNormal = flipped ? -shading : shading;
    vec2 uv0 = vec2(sh.normalU0.w, sh.v012.x), uv1 = vec2(sh.normalU1.w, sh.v012.y), uv2 = vec2(sh.normalU2.w, sh.v012.z);
    p.texCoords.xy = w0 * uv0 + barycentrics.x * uv1 + barycentrics.y * uv2;
    p.texCoords.zw = w0 * sh.uv1First.xy + barycentrics.x * sh.uv1First.zw + barycentrics.y * sh.uv1Last;
    p.color = vec3(1.0);  // exactly: lib/materials/material.glsl tells coloured points by it
    if (sceneHas(kSceneFeatureVertexColors) && (sh.flags & kShadingHasColors) != 0u)
        p.color = w0 * unpackColor(sh.colorRg0, sh.colorBa0) + barycentrics.x * unpackColor(sh.colorRg1, sh.colorBa1) +
                  barycentrics.y * unpackColor(sh.colorRg2, sh.colorBa2);
    // KHR_materials_clearcoat: without a map of its own the coat keeps the interpolated
    // normal, not the base's mapped one.
    p.coatNormal = p.shadingNormal;
    if (sceneHas(kSceneFeatureNormalMaps)) {
        GpuMaterial material = materials[tri.material];
        vec3 interpolated = p.shadingNormal;
        if (material.normalTexture != kInvalidIndex)
            p.shadingNormal = normalMapped(interpolated, p.geometricNormal, flipped, tri, sh, weights, uv0, uv1, uv2,
                                           material.normalTexture, material.normalScale, p.texCoords);
        if (sceneHas(kSceneFeatureClearcoat) && material.clearcoatNormalTexture != kInvalidIndex)
            p.coatNormal = normalMapped(interpolated, p.geometricNormal, flipped, tri, sh, weights, uv0, uv1, uv2,
                                        material.clearcoatNormalTexture, material.clearcoatNormalScale, p.texCoords);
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

#endif
