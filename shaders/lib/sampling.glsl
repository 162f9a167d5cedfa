// Sampling routines and pdf conversions (docs/physics/spectrum.md, "Sampling").
// Directions are unit vectors in a local frame with the normal along +z unless a
// function says otherwise; pdfs are per steradian, per m² or per slot as named.
#ifndef HUYGENS_SAMPLING_GLSL
#define HUYGENS_SAMPLING_GLSL
#include "lib/constants.glsl"

#include "shared/scene_layout.h"


// ---- directions -----------------------------------------------------------------------

// Cosine-weighted hemisphere (Malley): a uniform disk point r = √u1, φ = 2π u2, lifted
// to z = √(1 − r²). pdf = cos θ / π.
vec3 sampleCosineHemisphere(vec2 u) {
    const float r = sqrt(u.x);
    const float phi = 2.0 * kPi * u.y;
    return vec3(r * cos(phi), r * sin(phi), sqrt(max(0.0, 1.0 - u.x)));
}

float cosineHemispherePdf(float cosTheta) { return max(cosTheta, 0.0) * kInvPi; }

// Uniform sphere: z = 1 − 2 u1 (Archimedes), φ = 2π u2. pdf = 1/(4π).
vec3 sampleUniformSphere(vec2 u) {
    const float z = 1.0 - 2.0 * u.x;
    const float r = sqrt(max(0.0, 1.0 - z * z));
    const float phi = 2.0 * kPi * u.y;
    return vec3(r * cos(phi), r * sin(phi), z);
}

float uniformSpherePdf() { return 0.25 * kInvPi; }

// Uniform upper hemisphere: z = u1, φ = 2π u2. pdf = 1/(2π).
vec3 sampleUniformHemisphere(vec2 u) {
    const float z = u.x;
    const float r = sqrt(max(0.0, 1.0 - z * z));
    const float phi = 2.0 * kPi * u.y;
    return vec3(r * cos(phi), r * sin(phi), z);
}

float uniformHemispherePdf() { return 0.5 * kInvPi; }

// ---- frames ---------------------------------------------------------------------------

// Right-handed orthonormal basis (t, b, n) from a unit n, branchless: Duff et al.,
// "Building an Orthonormal Basis, Revisited", JCGT 6(1) 2017, listing 3. Continuous
// except across n.z = 0's sign change; exact for n = ±z.
void orthonormalBasis(vec3 n, out vec3 t, out vec3 b) {
    const float s = n.z >= 0.0 ? 1.0 : -1.0;
    const float a = -1.0 / (s + n.z);
    const float c = n.x * n.y * a;
    t = vec3(1.0 + s * n.x * n.x * a, s * c, -s * n.x);
    b = vec3(c, s + n.y * n.y * a, -n.y);
}

vec3 localToWorld(vec3 v, vec3 t, vec3 b, vec3 n) { return v.x * t + v.y * b + v.z * n; }
vec3 worldToLocal(vec3 v, vec3 t, vec3 b, vec3 n) { return vec3(dot(v, t), dot(v, b), dot(v, n)); }

// ---- area and discrete choices -------------------------------------------------------

// Area-uniform barycentrics (b0, b1, b2) of a triangle: b0 = 1 − √u1, b1 = u2 √u1.
// The point b0 v0 + b1 v1 + b2 v2 has pdf 1/area per m².
vec3 sampleTriangleBarycentrics(vec2 u) {
    const float su = sqrt(u.x);
    const float b0 = 1.0 - su;
    const float b1 = u.y * su;
    return vec3(b0, b1, 1.0 - b0 - b1);
}

// Alias table (GpuEmissiveTriangle, Vose): step 1 turns u into a slot, chosen with
// probability 1/count, and a fresh uniform from u's remaining bits (24-bit u: fine
// for tables up to ~64k slots; use a second random number beyond).
uint aliasTableSlot(float u, uint count, out float uRemapped) {
    const float scaled = u * float(count);
    const uint slot = min(uint(scaled), count - 1u);
    uRemapped = clamp(scaled - float(slot), 0.0, 1.0);
    return slot;
}

// Step 2: keep the slot with its probability, else take its alias. The caller reads the
// chosen entry: table[chosen].triangle and table[chosen].pdf (= power / total power).
uint aliasTableChoose(GpuEmissiveTriangle entry, uint slot, float uRemapped) {
    return uRemapped < entry.probability ? slot : entry.alias;
}

// ---- pdf measure conversions ---------------------------------------------------------

// p_ω = p_A · d² / |cos θ_light|, θ_light between the light's normal and the ray.
// 0 for an edge-on light: the sample carries no radiance, the caller skips it.
float areaToSolidAnglePdf(float pdfArea, float distance_m, float cosThetaLight) {
    const float c = abs(cosThetaLight);
    return c > 0.0 ? pdfArea * distance_m * distance_m / c : 0.0;
}

// p_A = p_ω · |cos θ_light| / d².
float solidAngleToAreaPdf(float pdfSolidAngle, float distance_m, float cosThetaLight) {
    return pdfSolidAngle * abs(cosThetaLight) / (distance_m * distance_m);
}

// A density over (θ, φ) to one per steradian: dω = sin θ dθ dφ, so p_ω = p_θφ / sin θ.
float sphericalToSolidAnglePdf(float pdfThetaPhi, float sinTheta) {
    return sinTheta > 0.0 ? pdfThetaPhi / sinTheta : 0.0;
}

#endif
