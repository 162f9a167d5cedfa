// A 1D diffraction grating on a surface, as the GPU reads it (parsed from a material's glTF
// extras by src/scene/grating_extras.cpp). Model: shaders/lib/grating.glsl and
// docs/physics/coherence_and_gratings.md.
#ifndef HUYGENS_GRATING_LAYOUT_H
#define HUYGENS_GRATING_LAYOUT_H
#include "host_device.h"

HD_BEGIN_NAMESPACE

HD_CONST(uint, kGratingProfileNone, 0u);        // no grating
HD_CONST(uint, kGratingProfileSinusoidal, 1u);  // phase φ0·sin(2πx/Λ): ηm = Jm²(φ0)
HD_CONST(uint, kGratingProfileBinary, 2u);      // phase φ on a fraction `duty` of the period

HD_CONST(uint, kMaxGratingOrder, 10u);    // |m| ≤ 10
HD_CONST(uint, kGratingOrderSlots, 21u);  // m = −10..10, slot m + kMaxGratingOrder

struct GpuGrating {
    float pitch_um;            // Λ, period along the grating vector
    uint profile;              // kGratingProfile*
    uint maxOrder;             // M: orders −M..M are traced (≤ kMaxGratingOrder)
    float orientation_rad;     // ĝ = the surface tangent rotated by this about the normal
    float phaseAmplitude_rad;  // sinusoidal: φ0; binary: the phase step φ
    float duty;                // binary: fraction of the period with the phase step (0..1)
    // The profile's ηm, slot m + kMaxGratingOrder, before truncation and evanescence: a
    // material constant, so the host computes it (src/scene/grating_extras.cpp
    // gratingProfileEfficiencies) instead of every scatter at every wavelength.
    float efficiency[kGratingOrderSlots];
    uint pad0;
};
HD_CHECK_SIZE(GpuGrating, 112);
HD_CHECK_OFFSET(GpuGrating, orientation_rad, 12);
HD_CHECK_OFFSET(GpuGrating, duty, 20);
HD_CHECK_OFFSET(GpuGrating, efficiency, 24);

// A plane of grating triangles (one material, one oriented normal): what the solve pass's
// grating connection aims at (shaders/lib/grating_connection.glsl). src/scene/
// grating_planes.cpp groups the scene's reflective grating triangles into at most
// kMaxGratingPlanes of them; triangles of further planes are rendered, not aimed at.
HD_CONST(uint, kMaxGratingPlanes, 8u);

struct GpuGratingPlane {
    vec3 point;     // a vertex of one of its triangles
    uint material;  // the grating's material index
    vec3 normal;    // the triangles' geometric normal (unit, as wound)
    uint pad0;
};
HD_CHECK_SIZE(GpuGratingPlane, 32);
HD_CHECK_OFFSET(GpuGratingPlane, normal, 16);

HD_END_NAMESPACE
#endif
