#version 460
// Test kernel for lib/frames.glsl, lib/coherence.glsl and lib/grating.glsl: one invocation
// per row of shared/coherence_probe.h, which says what each function id reads and writes.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_scalar_block_layout : require

#include "shared/coherence_probe.h"
#include "shared/probe_layout.h"
#include "lib/grating.glsl"

layout(local_size_x = kProbeWorkgroupSize) in;
layout(set = 0, binding = kProbeRowsBinding, scalar) readonly buffer Rows { CoherenceProbeRow rows[]; };
layout(set = 0, binding = kProbeResultsBinding, scalar) writeonly buffer Results { CoherenceProbeResult results[]; };
layout(push_constant, scalar) uniform Push { CoherenceProbePush push; };

float value[kCoherenceProbeValues];

void putVec3(int at, vec3 v) {
    value[at] = v.x;
    value[at + 1] = v.y;
    value[at + 2] = v.z;
}

void putCoherence(Coherence c) {
    putVec3(0, c.D);
    value[3] = c.distance_m;
}

Coherence rowCoherence(CoherenceProbeRow row) {
    Coherence c;
    c.D = row.coherence.xyz;
    c.distance_m = row.coherence.w;
    return c;
}

BeamFrame frameOf(vec3 direction, vec3 tangent) {
    BeamFrame f;
    f.direction = direction;
    f.tangent = tangent;
    return f;
}

void runFrames(CoherenceProbeRow row) {
    if (row.function == kProbeBeamFrame) {
        BeamFrame f = beamFrame(row.a.xyz);
        putVec3(0, f.tangent);
        putVec3(3, frameBitangent(f));
    } else if (row.function == kProbeFrameRotationAngle) {
        value[0] = frameRotationAngle(row.a.xyz, row.b.xyz, row.c.xyz);
    } else if (row.function == kProbeRotateBeamFrame) {
        putVec3(0, rotateBeamFrame(frameOf(row.a.xyz, row.b.xyz), row.c.x).tangent);
    } else if (row.function == kProbeInterfaceFrames) {
        BeamFrame incident = interfaceIncidentFrame(row.a.xyz, row.b.xyz, row.c.xyz);
        putVec3(0, incident.tangent);
        putVec3(3, interfaceOutgoingFrame(row.d.xyz, incident.tangent).tangent);
    }
}

void runCoherence(CoherenceProbeRow row) {
    Coherence c = rowCoherence(row);
    if (row.function == kProbeAreaSource) {
        putCoherence(coherenceFromAreaSource(row.a.x));
    } else if (row.function == kProbeDistantSource) {
        putCoherence(coherenceFromDistantSource(row.a.x));
    } else if (row.function == kProbePointSource) {
        putCoherence(coherenceFromPointSource());
    } else if (row.function == kProbePropagate) {
        putCoherence(propagate(c, row.a.x));
    } else if (row.function == kProbeRotateCoherence) {
        putCoherence(rotateFrame(c, row.a.x));
    } else if (row.function == kProbeRoughScatter) {
        putCoherence(roughScatter(c, row.a.x));
    } else if (row.function == kProbeTransferCoherence) {
        putCoherence(transferCoherence(c, frameOf(row.a.xyz, row.b.xyz), frameOf(row.c.xyz, row.d.xyz), row.e.xyz));
    } else if (row.function == kProbeMutualCoherence) {
        value[0] = mutualCoherence(c, row.a.x, row.a.yz);
    } else if (row.function == kProbeCoherenceArea) {
        value[0] = coherenceArea_m2(c, row.a.x);
    } else if (row.function == kProbeThinFilmCoherence) {
        value[0] = thinFilmMutualCoherence(c, row.a.x, row.a.y, row.a.z, row.a.w, row.b.x);
    }
}

void runGrating(CoherenceProbeRow row) {
    if (row.function == kProbeGratingVector) {
        putVec3(0, gratingVector(row.a.xyz, row.b.xyz, row.grating.orientation_rad));
    } else if (row.function == kProbeOrderDirection) {
        vec3 outgoing;
        bool found = gratingOrderDirection(row.a.xyz, row.b.xyz, row.c.xyz, row.order, row.a.w,
                                           row.grating.pitch_um, row.b.w, row.c.w, row.d.x != 0.0, outgoing);
        putVec3(0, outgoing);
        value[3] = found ? 1.0 : 0.0;
    } else if (row.function == kProbeReflectionWeights || row.function == kProbeSampleOrder) {
        float weight[kGratingSlots];
        gratingReflectionWeights(row.grating, row.a.xyz, row.b.xyz, row.c.xyz, row.a.w, row.b.w, row.d.x, weight);
        if (row.function == kProbeReflectionWeights) {
            for (int s = 0; s < kGratingSlots; ++s) value[s] = weight[s];
        } else {
            float pmf;
            value[0] = float(sampleGratingOrder(weight, row.d.y, pmf));
            value[1] = pmf;
        }
    } else if (row.function == kProbeCoherenceWeight) {
        value[0] = gratingCoherenceWeight(rowCoherence(row), row.a.x, row.grating.pitch_um, row.b.xyz,
                                          frameOf(row.c.xyz, row.d.xyz));
    }
}

void main() {
    uint index = gl_GlobalInvocationID.x;
    if (index >= push.rowCount) return;
    for (int i = 0; i < int(kCoherenceProbeValues); ++i) value[i] = 0.0;
    CoherenceProbeRow row = rows[index];
    if (row.function <= kProbeInterfaceFrames) runFrames(row);
    else if (row.function <= kProbeThinFilmCoherence) runCoherence(row);
    else runGrating(row);
    for (int i = 0; i < int(kCoherenceProbeValues); ++i) results[index].value[i] = value[i];
}
