// Layouts of the test kernels in shaders/tests/ (used by tests/ only).
#ifndef HUYGENS_TEST_LAYOUT_H
#define HUYGENS_TEST_LAYOUT_H
#include "host_device.h"

HD_BEGIN_NAMESPACE

// bvh_trace.comp: rays in, results out, the scene from kTraceSceneBinding; its
// workgroup size is specialization constant kTraceWorkgroupSizeConstantId.
HD_CONST(uint, kTraceRaysBinding, 0u);
HD_CONST(uint, kTraceResultsBinding, 1u);
HD_CONST(uint, kTraceSceneBinding, 2u);
HD_CONST(uint, kTraceWorkgroupSizeConstantId, 0u);

// loop_counter.comp and big_buffer.comp: one storage buffer each.
HD_CONST(uint, kLoopCounterBinding, 0u);
HD_CONST(uint, kBigBufferMismatchesBinding, 0u);
HD_CONST(uint, kBigBufferWorkgroupSize, 64u);

struct TraceRay {
    vec3 origin;
    float tMax;
    vec3 direction;
    uint anyHit;  // 1: any-hit query, 0: closest hit
};
HD_CHECK_SIZE(TraceRay, 32);

struct TraceResult {
    float t;
    uint triangle;  // GPU order; kInvalidIndex on a miss
    uint truncated;
    uint steps;     // node visits + triangle tests (closest-hit queries)
};
HD_CHECK_SIZE(TraceResult, 16);

struct TracePush {
    uint rayCount;
    uint pad0;
    uint pad1;
    uint pad2;
};
HD_CHECK_SIZE(TracePush, 16);

struct LoopPush {
    uint iterations;
    uint pad0;
    uint pad1;
    uint pad2;
};
HD_CHECK_SIZE(LoopPush, 16);

struct BigBufferPush {
    uint64_t address;      // device address of the large buffer
    uint wordCount;        // 32-bit words in it
    uint mode;             // 0: write the pattern, 1: verify it
    uint pattern;
    uint pad0;
};
HD_CHECK_SIZE(BigBufferPush, 24);
HD_CHECK_OFFSET(BigBufferPush, wordCount, 8);

HD_CONST(uint, kBigBufferWordsPerInvocation, 64u);

HD_END_NAMESPACE
#endif
