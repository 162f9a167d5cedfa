// Complex refractive indices of conductors per wavelength: tabulated metals
// (shared/materials_constants.h) and the glTF metallic base-colour mapping.
#ifndef HUYGENS_METALS_GLSL
#define HUYGENS_METALS_GLSL
#extension GL_EXT_control_flow_attributes : require

#include "shared/materials_constants.h"
#include "lib/complex.glsl"

// n + iκ of a named metal (kMetalGold, …) at the vacuum wavelength lambda_nm, linear in λ
// between table rows, held constant beyond the first and last row. An unknown id reads
// as the last metal. Every table entry is picked by a select over all rows, never by
// indexing a table with a varying value (lavapipe would copy the table into scratch
// memory at each such index: lib/spectrum.glsl illuminantD65).
vec2 metalIndex(uint metal, float lambda_nm) {
    uint m = min(metal, kMetalCount - 1u);
    uint first = kMetalTableFirst[0], rows = kMetalTableRows[0];
    [[unroll]] for (uint id = 1u; id < kMetalCount; ++id) {
        first = m == id ? kMetalTableFirst[id] : first;
        rows = m == id ? kMetalTableRows[id] : rows;
    }
    uint last = first + rows - 1u;
    // Row i: the last with λ_i < λ (first if none) before the last row, so that
    // λ_i ≤ λ ≤ λ_{i+1} inside the table; beyond its ends the clamped weight holds the
    // first or last row.
    float lambda = lambda_nm;
    float l0 = 0.0, l1 = 1.0;
    vec2 below = vec2(0.0), above = vec2(0.0);
    [[unroll]] for (uint row = 0u; row + 1u < kMetalTableSize; ++row) {
        bool bracket = row == first || (row > first && row < last && lambda > kMetalTableLambda_nm[row]);
        l0 = bracket ? kMetalTableLambda_nm[row] : l0;
        l1 = bracket ? kMetalTableLambda_nm[row + 1u] : l1;
        below = bracket ? vec2(kMetalTableN[row], kMetalTableK[row]) : below;
        above = bracket ? vec2(kMetalTableN[row + 1u], kMetalTableK[row + 1u]) : above;
    }
    float w = clamp((lambda - l0) / (l1 - l0), 0.0, 1.0);
    return mix(below, above, w);
}

// Normal-incidence reflectance of a conductor from vacuum/air (n1 = 1):
// R = ((n − 1)² + κ²) / ((n + 1)² + κ²).
float conductorNormalReflectance(vec2 n) {
    float k2 = n.y * n.y;
    return ((n.x - 1.0) * (n.x - 1.0) + k2) / ((n.x + 1.0) * (n.x + 1.0) + k2);
}

// Wavelengths (nm) that stand for the linear Rec.709 channels of a base colour.
const float kBaseColorBlue_nm = 465.0;
const float kBaseColorGreen_nm = 550.0;
const float kBaseColorRed_nm = 610.0;

// Normal-incidence reflectance spectrum of a glTF metallic base colour (linear RGB):
// piecewise linear through (465 nm, b), (550 nm, g), (610 nm, r), constant outside.
float baseColorReflectance(vec3 baseColor, float lambda_nm) {
    if (lambda_nm <= kBaseColorGreen_nm) {
        float w = clamp((lambda_nm - kBaseColorBlue_nm) / (kBaseColorGreen_nm - kBaseColorBlue_nm), 0.0, 1.0);
        return mix(baseColor.b, baseColor.g, w);
    }
    float w = clamp((lambda_nm - kBaseColorGreen_nm) / (kBaseColorRed_nm - kBaseColorGreen_nm), 0.0, 1.0);
    return mix(baseColor.g, baseColor.r, w);
}

// Reflectances above this are clamped: R → 1 needs κ → ∞.
const float kConductorMaxReflectance = 0.9999;

// A complex index with normal-incidence reflectance R: n = 1 and κ = 2 √(R / (1 − R)),
// the solution of R = κ² / (4 + κ²) (the formula above with n = 1). n = 1 admits every
// R in [0, 1) and keeps κ monotonic in R.
vec2 conductorIndexFromReflectance(float reflectance) {
    float R = clamp(reflectance, 0.0, kConductorMaxReflectance);
    return vec2(1.0, 2.0 * sqrt(R / (1.0 - R)));
}

// The conductor index of a glTF metallic base colour at lambda_nm.
vec2 conductorIndexFromBaseColor(vec3 baseColor, float lambda_nm) {
    return conductorIndexFromReflectance(baseColorReflectance(baseColor, lambda_nm));
}

#endif
