// Layout of shaders/tests/coherence_probe.comp: one invocation per row, `function`
// selects the library call (frames, coherence, grating), tests/physics/coherence_test.cpp
// fills the inputs and compares the outputs with its own evaluation.
#ifndef HUYGENS_COHERENCE_PROBE_H
#define HUYGENS_COHERENCE_PROBE_H
#include "host_device.h"
#include "beam_coherence.h"
#include "grating_layout.h"

HD_BEGIN_NAMESPACE

// Function ids; the comment says what the row's fields mean → what value[] holds.
HD_CONST(uint, kProbeBeamFrame, 0u);              // a.xyz dir → [0..2] tangent, [3..5] bitangent
HD_CONST(uint, kProbeFrameRotationAngle, 1u);     // a dir, b from, c to → [0] ψ
HD_CONST(uint, kProbeRotateBeamFrame, 2u);        // a dir, b tangent, c.x ψ → [0..2] tangent
HD_CONST(uint, kProbeInterfaceFrames, 3u);        // a ωi, b n, c beam tangent, d ωo → [0..2] s, [3..5] outgoing tangent
HD_CONST(uint, kProbeAreaSource, 4u);             // a.x area → [0..3] coherence
HD_CONST(uint, kProbeDistantSource, 5u);          // a.x Ω → [0..3]
HD_CONST(uint, kProbePointSource, 6u);            // → [0..3]
HD_CONST(uint, kProbePropagate, 7u);              // coherence, a.x distance → [0..3]
HD_CONST(uint, kProbeRotateCoherence, 8u);        // coherence, a.x ψ → [0..3]
HD_CONST(uint, kProbeRoughScatter, 9u);           // coherence, a.x cos θo → [0..3]
HD_CONST(uint, kProbeTransferCoherence, 10u);     // coherence, a ωi, b ti, c ωo, d to, e n → [0..3]
HD_CONST(uint, kProbeMutualCoherence, 11u);       // coherence, a.x λ, a.yz v → [0]
HD_CONST(uint, kProbeCoherenceArea, 12u);         // coherence, a.x λ → [0]
HD_CONST(uint, kProbeThinFilmCoherence, 13u);     // coherence, a (λ, cos θ0, n0, n1), b.x d → [0]
HD_CONST(uint, kProbeGratingVector, 17u);         // a n, b t, grating.orientation → [0..2] ĝ
HD_CONST(uint, kProbeOrderDirection, 18u);        // order, a (ωi, λ), b (n, ni), c (ĝ, no), d.x transmit, grating.pitch → [0..2] ωo, [3] found
HD_CONST(uint, kProbeReflectionWeights, 19u);     // grating, a (ωi, λ), b (n, ni), c ĝ, d.x w → [0..20] weights
HD_CONST(uint, kProbeCoherenceWeight, 20u);       // coherence, a.x λ, grating.pitch, b ĝ, c ωi, d ti → [0]
HD_CONST(uint, kProbeSampleOrder, 21u);           // as ReflectionWeights, d.y u → [0] m, [1] pmf

HD_CONST(uint, kCoherenceProbeValues, 24u);

struct CoherenceProbeRow {
    uint function;
    int order;
    uint pad0;
    uint pad1;
    vec4 coherence;  // D11, D12, D22, distance_m
    vec4 a;
    vec4 b;
    vec4 c;
    vec4 d;
    vec4 e;
    GpuGrating grating;
};
HD_CHECK_SIZE(CoherenceProbeRow, 224);
HD_CHECK_OFFSET(CoherenceProbeRow, grating, 112);

struct CoherenceProbeResult {
    float value[24];
};
HD_CHECK_SIZE(CoherenceProbeResult, 96);

struct CoherenceProbePush {
    uint rowCount;
    uint pad0;
    uint pad1;
    uint pad2;
};
HD_CHECK_SIZE(CoherenceProbePush, 16);

HD_END_NAMESPACE
#endif
