#version 460
// Test kernel: one invocation runs `iterations` loop trips, each an atomic increment
// (atomics cannot be folded away), so the count shows how many trips really ran.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_scalar_block_layout : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#include "shared/test_layout.h"

layout(local_size_x = 1) in;
layout(set = 0, binding = kLoopCounterBinding, scalar) buffer Counter { uint trips; uint finished; };
layout(push_constant, scalar) uniform Push { LoopPush push; };

void main() {
    for (uint i = 0u; i < push.iterations; ++i) atomicAdd(trips, 1u);
    atomicAdd(finished, 1u);  // reached only if the invocation ran to its end
}
