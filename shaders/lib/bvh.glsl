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
    uint steps;  // node visits + triangle tests, for statistics
};

// Entry distance of the ray into the box, or +inf when it misses within [0, tMax].
// originScaled = origin * invDirection, so each slab is one fused multiply-add.
float boxEntry(vec3 boxMin, vec3 boxMax, vec3 originScaled, vec3 invDirection, float tMax) {
    vec3 t0 = fma(boxMin, invDirection, -originScaled);
    vec3 t1 = fma(boxMax, invDirection, -originScaled);
    vec3 tNear = min(t0, t1);
    vec3 tFar = max(t0, t1);
    float enter = max(max(tNear.x, tNear.y), max(tNear.z, 0.0));
    float leave = min(min(tFar.x, tFar.y), min(tFar.z, tMax));
    return enter <= leave ? enter : 1.0 / 0.0;
}

// Möller–Trumbore; double-sided. Updates hit when closer than hit.t. Branch-free until
// the end: SIMD lanes (lavapipe runs 8 rays per instruction) gain nothing from early outs.
bool intersectTriangle(GpuTriangle tri, Ray ray, inout Hit hit) {
    vec3 p = cross(ray.direction, tri.edge2);
    float det = dot(tri.edge1, p);
    float invDet = 1.0 / det;
    vec3 s = ray.origin - tri.v0;
    float u = dot(s, p) * invDet;
    vec3 q = cross(s, tri.edge1);
    float v = dot(ray.direction, q) * invDet;
    float t = dot(tri.edge2, q) * invDet;
    bool inside = abs(det) >= 1e-20 && u >= 0.0 && v >= 0.0 && u + v <= 1.0 && t > 0.0 && t < hit.t;
    if (!inside) return false;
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
    hit.steps = 0u;
    // Axis-parallel rays: a tiny non-zero component keeps 0 * inf NaNs out of the slabs.
    vec3 safeDirection = mix(ray.direction, vec3(1e-30), lessThan(abs(ray.direction), vec3(1e-30)));
    vec3 invDirection = 1.0 / safeDirection;
    vec3 originScaled = ray.origin * invDirection;

    // Deferred children: (index | count << kBvhIndexBits, entry distance bits); count > 0 marks a leaf.
    uvec2 stack[kBvhMaxDepth];
    uint stackSize = 0u;
    uvec2 child = uvec2(0u, 0u);  // (index, count) to process next; starts at the root
    const uvec2 none = uvec2(kInvalidIndex, 0u);
    // One trip: open a node, or test a leaf's triangles, then pop if nothing is next.
    // Few branches and no nested loops: lavapipe runs 8 rays per instruction under
    // masks, so every branch costs all lanes. The budget counts node visits and triangle
    // tests (lavapipe's cap counts every trip).
    uint spent = 0u;
    while (spent < kTraversalBudget) {
        if (child.y == 0u && child.x != kInvalidIndex) {
            ++spent;
            GpuBvhNode n = loadNode(child.x);
            float t0 = n.index0 == kInvalidIndex ? 1.0 / 0.0 : boxEntry(n.min0, n.max0, originScaled, invDirection, hit.t);
            float t1 = n.index1 == kInvalidIndex ? 1.0 / 0.0 : boxEntry(n.min1, n.max1, originScaled, invDirection, hit.t);
            bool hit0 = !isinf(t0);
            bool hit1 = !isinf(t1);
            bool nearIs0 = hit0 && (!hit1 || t0 <= t1);
            uvec2 nearChild = nearIs0 ? uvec2(n.index0, n.count0) : uvec2(n.index1, n.count1);
            uvec2 farChild = nearIs0 ? uvec2(n.index1, n.count1) : uvec2(n.index0, n.count0);
            if (hit0 && hit1) stack[stackSize++] = uvec2(farChild.x | (farChild.y << kBvhIndexBits), floatBitsToUint(nearIs0 ? t1 : t0));
            child = (hit0 || hit1) ? nearChild : none;
            if (child.x != kInvalidIndex) continue;
        } else if (child.y > 0u) {
            for (uint k = 0u; k < child.y; ++k) {
                if (intersectTriangle(loadTriangle(child.x + k), ray, hit)) {
                    hit.triangle = child.x + k;
                    if (anyHit) {
                        hit.steps = spent + k + 1u;
                        return hit;
                    }
                }
            }
            spent += child.y;
        }
        if (stackSize == 0u) {
            hit.steps = spent;
            return hit;
        }
        uvec2 entry = stack[--stackSize];
        // Skip a deferred child that lies behind the closest hit found since.
        child = uintBitsToFloat(entry.y) <= hit.t ? uvec2(entry.x & ((1u << kBvhIndexBits) - 1u), entry.x >> kBvhIndexBits) : none;
    }
    hit.truncated = true;
    hit.steps = spent;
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
