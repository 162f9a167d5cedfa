// BVH traversal over the two-child nodes of shared/scene_layout.h: closest hit and any
// hit. Bounded: a short stack (the build caps the depth) and kTraversalBudget loop steps;
// a ray that runs out reports truncated = true instead of a silently wrong answer.
#ifndef HUYGENS_BVH_GLSL
#define HUYGENS_BVH_GLSL
#include "lib/scene_buffers.glsl"

struct Ray {
    vec3 origin;
    vec3 direction;  // need not be unit length; t is in units of |direction|
};

struct Hit {
    float t;
    float u;  // barycentric weight of vertex 1
    float v;  // barycentric weight of vertex 2
    uint triangle;  // kInvalidIndex on a miss
    bool truncated;
};

// Entry distance of the ray into the box, or +inf when it misses within [0, tMax].
float boxEntry(vec3 boxMin, vec3 boxMax, vec3 origin, vec3 invDirection, float tMax) {
    vec3 t0 = (boxMin - origin) * invDirection;
    vec3 t1 = (boxMax - origin) * invDirection;
    vec3 tNear = min(t0, t1);
    vec3 tFar = max(t0, t1);
    float enter = max(max(tNear.x, tNear.y), max(tNear.z, 0.0));
    float leave = min(min(tFar.x, tFar.y), min(tFar.z, tMax));
    // NaNs from 0 * inf (ray in a slab plane) must not make a box unhittable.
    return enter <= leave ? enter : 1.0 / 0.0;
}

// Möller–Trumbore; double-sided. Updates hit when closer than hit.t.
bool intersectTriangle(GpuTriangle tri, Ray ray, inout Hit hit) {
    vec3 p = cross(ray.direction, tri.edge2);
    float det = dot(tri.edge1, p);
    if (abs(det) < 1e-20) return false;
    float invDet = 1.0 / det;
    vec3 s = ray.origin - tri.v0;
    float u = dot(s, p) * invDet;
    if (u < 0.0 || u > 1.0) return false;
    vec3 q = cross(s, tri.edge1);
    float v = dot(ray.direction, q) * invDet;
    if (v < 0.0 || u + v > 1.0) return false;
    float t = dot(tri.edge2, q) * invDet;
    if (t <= 0.0 || t >= hit.t) return false;
    hit.t = t;
    hit.u = u;
    hit.v = v;
    return true;
}

Hit traverse(Ray ray, float tMax, bool anyHit) {
    Hit hit;
    hit.t = tMax;
    hit.u = 0.0;
    hit.v = 0.0;
    hit.triangle = kInvalidIndex;
    hit.truncated = false;
    vec3 invDirection = 1.0 / ray.direction;

    // Deferred children: (index, count, entry distance bits); count > 0 marks a leaf.
    uvec3 stack[kBvhMaxDepth];
    uint stackSize = 0u;
    uvec2 child = uvec2(0u, 0u);  // (index, count) being processed; starts at the root
    // The budget counts node visits and triangle tests: lavapipe's cap counts every trip.
    uint spent = 0u;
    while (spent < kTraversalBudget) {
        // Descend through internal nodes until this ray holds a leaf (or nothing).
        while (child.y == 0u && child.x != kInvalidIndex && spent < kTraversalBudget) {
            ++spent;
            GpuBvhNode n = bvhNodes[child.x];
            float t0 = n.index0 == kInvalidIndex ? 1.0 / 0.0 : boxEntry(n.min0, n.max0, ray.origin, invDirection, hit.t);
            float t1 = n.index1 == kInvalidIndex ? 1.0 / 0.0 : boxEntry(n.min1, n.max1, ray.origin, invDirection, hit.t);
            bool hit0 = !isinf(t0);
            bool hit1 = !isinf(t1);
            bool nearIs0 = hit0 && (!hit1 || t0 <= t1);
            if (hit0 && hit1) {
                uvec2 farChild = nearIs0 ? uvec2(n.index1, n.count1) : uvec2(n.index0, n.count0);
                stack[stackSize++] = uvec3(farChild, floatBitsToUint(nearIs0 ? t1 : t0));
            }
            if (hit0 || hit1) {
                child = nearIs0 ? uvec2(n.index0, n.count0) : uvec2(n.index1, n.count1);
            } else {
                child = uvec2(kInvalidIndex, 0u);
                // Pop until an entry that is still in front of the closest hit.
                while (stackSize > 0u) {
                    uvec3 entry = stack[--stackSize];
                    if (uintBitsToFloat(entry.z) <= hit.t) {
                        child = entry.xy;
                        break;
                    }
                }
            }
        }
        if (child.x == kInvalidIndex) return hit;
        // Test the leaf's triangles.
        for (uint k = 0u; k < child.y; ++k) {
            if (intersectTriangle(triangles[child.x + k], ray, hit)) {
                hit.triangle = child.x + k;
                if (anyHit) return hit;
            }
        }
        spent += child.y;
        child = uvec2(kInvalidIndex, 0u);
        while (stackSize > 0u) {
            uvec3 entry = stack[--stackSize];
            if (uintBitsToFloat(entry.z) <= hit.t) {
                child = entry.xy;
                break;
            }
        }
        if (child.x == kInvalidIndex) return hit;
    }
    hit.truncated = true;
    return hit;
}

Hit traceClosest(Ray ray, float tMax) { return traverse(ray, tMax, false); }
// True when anything blocks the segment (0, tMax) of the ray.
bool traceAny(Ray ray, float tMax, out bool truncated) {
    Hit hit = traverse(ray, tMax, true);
    truncated = hit.truncated;
    return hit.triangle != kInvalidIndex;
}
#endif
