// BVH traversal over the four-child nodes of shared/scene_layout.h: closest hit and any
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

// A packed child reference (GpuBvhNode.child) as (index, count).
uvec2 unpackChild(uint packed) { return uvec2(packed & ((1u << kBvhIndexBits) - 1u), packed >> kBvhIndexBits); }

// Orders components a and b of the node's (t, c) pairs by distance.
#define BVH_ORDER(a, b)                       \
    {                                         \
        bool swapped = t.b < t.a;             \
        float ta = t.a;                       \
        uint ca = c.a;                        \
        t.a = swapped ? t.b : t.a;            \
        c.a = swapped ? c.b : c.a;            \
        t.b = swapped ? ta : t.b;             \
        c.b = swapped ? ca : c.b;             \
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
    uvec2 stack[kBvhStackSize];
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
            // The four children's slabs at once (originScaled = origin * invDirection).
            vec4 x0 = fma(n.minX, vec4(invDirection.x), vec4(-originScaled.x));
            vec4 x1 = fma(n.maxX, vec4(invDirection.x), vec4(-originScaled.x));
            vec4 y0 = fma(n.minY, vec4(invDirection.y), vec4(-originScaled.y));
            vec4 y1 = fma(n.maxY, vec4(invDirection.y), vec4(-originScaled.y));
            vec4 z0 = fma(n.minZ, vec4(invDirection.z), vec4(-originScaled.z));
            vec4 z1 = fma(n.maxZ, vec4(invDirection.z), vec4(-originScaled.z));
            vec4 enter = max(max(min(x0, x1), min(y0, y1)), max(min(z0, z1), vec4(0.0)));
            vec4 leave = min(min(max(x0, x1), max(y0, y1)), min(max(z0, z1), vec4(hit.t)));
            vec4 t = mix(vec4(1.0 / 0.0), enter, lessThanEqual(enter, leave));
            t = mix(vec4(1.0 / 0.0), t, notEqual(n.child, uvec4(kInvalidIndex)));
            uvec4 c = n.child;
            // Nearest first: a sorting network over the (t, child) pairs. Any hit will do
            // for a shadow ray, whose children are visited in the node's order.
            if (!anyHit) {
                BVH_ORDER(x, y) BVH_ORDER(z, w) BVH_ORDER(x, z) BVH_ORDER(y, w) BVH_ORDER(y, z)
            }
            // The farther hits are deferred, the farthest first, so the nearest of them is
            // popped next.
            if (!isinf(t.w)) stack[stackSize++] = uvec2(c.w, floatBitsToUint(t.w));
            if (!isinf(t.z)) stack[stackSize++] = uvec2(c.z, floatBitsToUint(t.z));
            if (!isinf(t.y)) stack[stackSize++] = uvec2(c.y, floatBitsToUint(t.y));
            child = isinf(t.x) ? none : unpackChild(c.x);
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
        child = uintBitsToFloat(entry.y) <= hit.t ? unpackChild(entry.x) : none;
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
