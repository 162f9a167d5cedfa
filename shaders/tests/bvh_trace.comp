#version 460
// Test kernel: traces a table of rays with lib/bvh.glsl (closest or any hit).
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_scalar_block_layout : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require

#include "shared/test_layout.h"
#define SCENE_BINDING kTraceSceneBinding
#include "lib/bvh.glsl"

// Workgroup size is a specialization constant, set by the host.
layout(local_size_x_id = kTraceWorkgroupSizeConstantId) in;
layout(set = 0, binding = kTraceRaysBinding, scalar) readonly buffer Rays { TraceRay rays[]; };
layout(set = 0, binding = kTraceResultsBinding, scalar) writeonly buffer Results { TraceResult results[]; };
layout(push_constant, scalar) uniform Push { TracePush push; };

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= push.rayCount) return;
    TraceRay r = rays[i];
    Ray ray;
    ray.origin = r.origin;
    ray.direction = r.direction;
    TraceResult result;
    result.steps = 0u;
    if (r.anyHit != 0u) {
        bool truncated;
        bool blocked = traceAny(ray, r.tMax, truncated);
        result.t = blocked ? 1.0 : 0.0;
        result.triangle = blocked ? 0u : kInvalidIndex;
        result.truncated = truncated ? 1u : 0u;
    } else {
        Hit hit = traceClosest(ray, r.tMax);
        result.t = hit.t;
        result.triangle = hit.triangle;
        result.truncated = hit.truncated ? 1u : 0u;
        result.steps = hit.steps;
    }
    results[i] = result;
}
