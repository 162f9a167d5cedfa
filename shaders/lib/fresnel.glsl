// Fresnel amplitude coefficients of a planar interface and their Mueller matrices.
//
// Frame (docs/physics/optics.md): s is the unit normal to the plane of incidence, shared
// by the incident, reflected and transmitted waves (fresnelSDirection); each wave's p
// direction is p = s × k (fresnelPDirection), so (p, s, k) is right-handed for every
// wave. The Stokes frame of a Fresnel event has its tangent along p: +S1 = p-polarized.
// Amplitudes are ratios of the field components along these per-wave p and s vectors:
//   q = n cos θ (complex under TIR or absorption), qt = √(n2² − n1² sin²θi)
//   rs = (n1 cosθi − qt) / (n1 cosθi + qt)             ts = 2 n1 cosθi / (n1 cosθi + qt)
//   rp = (n2² cosθi − n1 qt) / (n2² cosθi + n1 qt)     tp = 2 n1 n2 cosθi / (n2² cosθi + n1 qt)
// i.e. rp = (n2 cosθi − n1 cosθt)/(n2 cosθi + n1 cosθt) (Born & Wolf's sign), which gives
// rp = −rs at normal incidence: a mirror turns right- into left-circular (C = −R).
#ifndef HUYGENS_FRESNEL_GLSL
#define HUYGENS_FRESNEL_GLSL

#include "lib/complex.glsl"
#include "lib/stokes.glsl"

// Normal component of the wave vector in medium n (units of k0): n cosθ = √(n² − t²),
// t = n1 sinθ1 the conserved tangential component. The principal root picks the wave
// that decays into the medium (Im ≥ 0): evanescent under TIR, damped in a metal.
vec2 fresnelNormalIndex(vec2 n, float tangential) {
    return csqrt(csquare(n) - vec2(tangential * tangential, 0.0));
}

// Interface a → b with complex indices na, nb and normal indices qa = na cosθa,
// qb = nb cosθb (fresnelNormalIndex). Used directly by thin films.
void fresnelAmplitudesGeneral(vec2 na, vec2 qa, vec2 nb, vec2 qb, out vec2 rs, out vec2 rp, out vec2 ts,
                              out vec2 tp) {
    vec2 sDen = qa + qb;
    rs = cdiv(qa - qb, sDen);
    ts = cdiv(2.0 * qa, sDen);
    vec2 nb2qa = cmul(csquare(nb), qa);
    vec2 na2qb = cmul(csquare(na), qb);
    vec2 pDen = nb2qa + na2qb;
    rp = cdiv(nb2qa - na2qb, pDen);
    tp = cdiv(2.0 * cmul(cmul(na, nb), qa), pDen);
}

// Clamp that keeps grazing incidence finite (cos θi = 0 would divide by zero below).
const float kFresnelMinCos = 1e-6;

// From a medium of real index n1 into n2 = n + iκ (κ > 0 absorbs), cosThetaI = cos θi in
// (0, 1] on the incident side.
void fresnelAmplitudes(float cosThetaI, float n1, vec2 n2, out vec2 rs, out vec2 rp, out vec2 ts, out vec2 tp) {
    float c = clamp(abs(cosThetaI), kFresnelMinCos, 1.0);
    float tangential = n1 * sqrt(max(0.0, 1.0 - c * c));
    fresnelAmplitudesGeneral(vec2(n1, 0.0), vec2(n1 * c, 0.0), n2, fresnelNormalIndex(n2, tangential), rs, rp,
                             ts, tp);
}

// Fraction of the incident power (flux through the interface) carried away by the
// transmitted s and p waves per |t|²: the normal Poynting components give
//   Ts = Re(qt) |ts|² / (n1 cosθi),  Tp = Re(n2* cosθt) |tp|² / (n1 cosθi),
// with n2* cosθt = n2* qt / n2; both are n2 cosθt / (n1 cosθi) for a dielectric, 0 under TIR.
vec2 fresnelTransmissionFactors(float cosThetaI, float n1, vec2 n2) {
    float c = clamp(abs(cosThetaI), kFresnelMinCos, 1.0);
    vec2 qt = fresnelNormalIndex(n2, n1 * sqrt(max(0.0, 1.0 - c * c)));
    float etaS = qt.x / (n1 * c);
    float etaP = cdiv(cmul(cconj(n2), qt), n2).x / (n1 * c);
    return max(vec2(etaS, etaP), vec2(0.0));
}

// Mueller matrix of the reflection, Stokes frames with tangent p_in → p_r.
mat4 fresnelReflectionMueller(float cosThetaI, float n1, vec2 n2) {
    vec2 rs, rp, ts, tp;
    fresnelAmplitudes(cosThetaI, n1, n2, rs, rp, ts, tp);
    return muellerFromAmplitudes(rs, rp);
}

// Mueller matrix of the transmission (frames p_in → p_t), scaled by the power factors so
// that the transmitted S0 is the transmitted power: for a dielectric R + T = 1 for every
// input polarization. A radiance-carrying path must add the (n2/n1)² radiance factor.
mat4 fresnelTransmissionMueller(float cosThetaI, float n1, vec2 n2) {
    vec2 rs, rp, ts, tp;
    fresnelAmplitudes(cosThetaI, n1, n2, rs, rp, ts, tp);
    vec2 eta = fresnelTransmissionFactors(cosThetaI, n1, n2);
    return muellerFromAmplitudes(ts * sqrt(eta.x), tp * sqrt(eta.y));
}

// (Rs + Rp) / 2: reflectance for unpolarized light.
float fresnelReflectanceUnpolarized(float cosThetaI, float n1, vec2 n2) {
    vec2 rs, rp, ts, tp;
    fresnelAmplitudes(cosThetaI, n1, n2, rs, rp, ts, tp);
    return 0.5 * (cabs2(rs) + cabs2(rp));
}

// Brewster angle θB = atan(n2 / n1) (rad) between real indices: Rp = 0 there.
float brewsterAngle(float n1, float n2) { return atan(n2, n1); }

// s direction for incidence along kIn on a surface with normal `normal` (either side):
// normalize(normal × kIn); at normal incidence any unit vector ⊥ kIn.
vec3 fresnelSDirection(vec3 normal, vec3 kIn) {
    vec3 s = cross(normal, kIn);
    float len2 = dot(s, s);
    if (len2 > 1e-12) return s * inversesqrt(len2);
    vec3 helper = abs(kIn.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0);
    return normalize(cross(kIn, helper));
}

// p direction (Stokes tangent) of a wave travelling along k: p = s × k.
vec3 fresnelPDirection(vec3 s, vec3 k) { return cross(s, k); }

#endif
