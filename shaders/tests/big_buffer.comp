#version 460
// Test kernel: writes or verifies a pattern over a buffer larger than
// maxStorageBufferRange, reached through its device address.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_scalar_block_layout : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#extension GL_EXT_buffer_reference : require
#include "shared/test_layout.h"

layout(buffer_reference, scalar, buffer_reference_align = 4) buffer Words { uint word[]; };

layout(local_size_x = kBigBufferWorkgroupSize) in;
layout(set = 0, binding = kBigBufferMismatchesBinding, scalar) buffer Mismatches { uint mismatches; };
layout(push_constant, scalar) uniform Push { BigBufferPush push; };

void main() {
    uint64_t first = uint64_t(gl_GlobalInvocationID.x) * kBigBufferWordsPerInvocation;
    for (uint k = 0u; k < kBigBufferWordsPerInvocation; ++k) {
        uint64_t index = first + k;
        if (index >= push.wordCount) return;
        // Address arithmetic in 64 bits: byte offsets above 4 GiB stay correct too.
        Words words = Words(push.address + index * 4ul);
        uint expected = uint(index) ^ push.pattern;
        if (push.mode == 0u) words.word[0] = expected;
        else if (words.word[0] != expected) atomicAdd(mismatches, 1u);
    }
}
