// A thin film of real index n1 and thickness d between an incident medium n0 (real) and a
// substrate n2 (complex allowed), per wavelength and for s and p separately (same frames
// and sign conventions as fresnel.glsl; docs/physics/optics.md derives everything below).
//
// Coherent (Airy) amplitudes, phases referred to the top interface:
//   β = 2π d n1 cosθ1 / λ,  E = e^{2iβ}
//   r = (r01 + r12 E) / (1 + r01 r12 E),  t = t01 t12 e^{iβ} / (1 + r01 r12 E)
// As a sum of partial waves (r10 = −r01, t01 t10 = 1 − r01²): a0 = r01 and
// am = c x^{m−1} (m ≥ 1) with c = t01 t10 r12 E, x = −r01 r12 E; transmitted bm = t0 x^m,
// t0 = t01 t12 e^{iβ}.
//
// Partial coherence: mu is the beam's mutual coherence between waves one film round trip
// apart (a0 and a1). Waves k round trips apart get mu^|k|: the exact average of the Airy
// result over a Lorentzian spectrum (exponential coherence), so R + T = 1 holds for every
// mu, and every 2×2 coherency stays positive (a physical Mueller matrix):
//   J_uv = Σ_{m,m'} a_m^u (a_m'^v)* mu^|m−m'|,  u, v ∈ {s, p}
// mu = 1 gives |r|², mu = 0 the incoherent sum R01 + T01 T10 R12 / (1 − R01 R12).
#ifndef HUYGENS_THIN_FILM_GLSL
#define HUYGENS_THIN_FILM_GLSL

#include "lib/complex.glsl"
#include "lib/stokes.glsl"
#include "lib/fresnel.glsl"

// Interface coefficients and the film's round-trip factor for one geometry.
struct ThinFilmInterfaces {
    vec2 r01s, r01p, t01s, t01p;  // top interface, from the incident medium
    vec2 r12s, r12p, t12s, t12p;  // bottom interface, from inside the film
    vec2 roundTrip;               // E = e^{2iβ}
    vec2 halfTrip;                // e^{iβ}
    bool filmPropagates;          // false: the wave in the film is evanescent (n0 sinθ0 ≥ n1)
};

ThinFilmInterfaces thinFilmInterfaces(float cosTheta0, float n0, float n1, vec2 n2, float thickness_nm,
                                      float lambda_nm) {
    ThinFilmInterfaces f;
    float c0 = clamp(abs(cosTheta0), kFresnelMinCos, 1.0);
    float tangential = n0 * sqrt(max(0.0, 1.0 - c0 * c0));  // n sinθ, the same in every layer
    vec2 q0 = vec2(n0 * c0, 0.0);
    vec2 q1 = fresnelNormalIndex(vec2(n1, 0.0), tangential);
    vec2 q2 = fresnelNormalIndex(n2, tangential);
    fresnelAmplitudesGeneral(vec2(n0, 0.0), q0, vec2(n1, 0.0), q1, f.r01s, f.r01p, f.t01s, f.t01p);
    fresnelAmplitudesGeneral(vec2(n1, 0.0), q1, n2, q2, f.r12s, f.r12p, f.t12s, f.t12p);
    // β = k0 d q1 (complex when evanescent): e^{iβ} = e^{−Im β} e^{i Re β}.
    vec2 beta = (kOpticsTwoPi * thickness_nm / lambda_nm) * q1;
    f.halfTrip = exp(-beta.y) * cexpi(beta.x);
    f.roundTrip = exp(-2.0 * beta.y) * cexpi(2.0 * beta.x);
    f.filmPropagates = tangential < n1;
    return f;
}

// Airy amplitude for one polarization.
void thinFilmAiry(vec2 r01, vec2 t01, vec2 r12, vec2 t12, vec2 E, vec2 halfE, out vec2 r, out vec2 t) {
    vec2 den = vec2(1.0, 0.0) + cmul(cmul(r01, r12), E);
    r = cdiv(r01 + cmul(r12, E), den);
    t = cdiv(cmul(cmul(t01, t12), halfE), den);
}

void thinFilmAmplitudes(float cosTheta0, float n0, float n1, vec2 n2, float thickness_nm, float lambda_nm,
                        out vec2 rs, out vec2 rp, out vec2 ts, out vec2 tp) {
    ThinFilmInterfaces f = thinFilmInterfaces(cosTheta0, n0, n1, n2, thickness_nm, lambda_nm);
    thinFilmAiry(f.r01s, f.t01s, f.r12s, f.t12s, f.roundTrip, f.halfTrip, rs, ts);
    thinFilmAiry(f.r01p, f.t01p, f.r12p, f.t12p, f.roundTrip, f.halfTrip, rp, tp);
}

// Σ_{m,m' ≥ 0} cu xu^m (cv xv^m')* mu^|m−m'|
//   = cu cv* / (1 − xu xv*) · [1 + mu xu / (1 − mu xu) + mu xv* / (1 − mu xv*)]
// (the diagonal m = m' plus the two geometric tails m > m', m < m'); |x| < 1.
vec2 thinFilmGeometricCoherency(vec2 cu, vec2 xu, vec2 cv, vec2 xv, float mu) {
    vec2 one = vec2(1.0, 0.0);
    vec2 xvc = cconj(xv);
    vec2 tails = one + cdiv(mu * xu, one - mu * xu) + cdiv(mu * xvc, one - mu * xvc);
    return cmul(cdiv(cmul(cu, cconj(cv)), one - cmul(xu, xvc)), tails);
}

// Partial waves of one polarization (see the header): a0 = r01, am = c x^{m−1}.
struct ThinFilmSeries {
    vec2 r01;
    vec2 c;
    vec2 x;
    vec2 t0;  // first transmitted wave; bm = t0 x^m
};

ThinFilmSeries thinFilmSeries(vec2 r01, vec2 r12, vec2 t01, vec2 t12, vec2 E, vec2 halfE) {
    ThinFilmSeries w;
    w.r01 = r01;
    w.c = cmul(cmul(vec2(1.0, 0.0) - csquare(r01), r12), E);  // t01 t10 = 1 − r01²
    w.x = -cmul(cmul(r01, r12), E);                            // r10 r12 E, r10 = −r01
    w.t0 = cmul(cmul(t01, t12), halfE);
    return w;
}

// Reflected coherency J_uv (module header) of the partial-wave series u and v.
vec2 thinFilmReflectedCoherency(ThinFilmSeries u, ThinFilmSeries v, float mu) {
    vec2 one = vec2(1.0, 0.0);
    vec2 direct = cmul(u.r01, cconj(v.r01));
    // a0 with the later waves: Σ_{m≥1} am^u a0^v* mu^m and its mirror.
    vec2 cross0 = cdiv(mu * cmul(cconj(v.r01), u.c), one - mu * u.x) +
                  cdiv(mu * cmul(u.r01, cconj(v.c)), one - mu * cconj(v.x));
    return direct + cross0 + thinFilmGeometricCoherency(u.c, u.x, v.c, v.x, mu);
}

// Mueller matrix from the coherencies Jss, Jpp (real) and Jsp:
// A = (Jss + Jpp)/2, B = (Jpp − Jss)/2, C + iS = Jsp (muellerFromAmplitudes for one wave).
mat4 thinFilmMuellerFromCoherency(float Jss, float Jpp, vec2 Jsp) {
    float A = 0.5 * (Jss + Jpp);
    float B = 0.5 * (Jpp - Jss);
    return muellerFromRows(vec4(A, B, 0.0, 0.0), vec4(B, A, 0.0, 0.0), vec4(0.0, 0.0, Jsp.x, Jsp.y),
                           vec4(0.0, 0.0, -Jsp.y, Jsp.x));
}

// Reflection Mueller matrix (frames p_in → p_r) for mutual coherence mu in [0, 1]. An
// evanescent film has no optical path delay between its partial waves, so it is always
// coherent (mu = 1), as is mu ≥ 1.
mat4 thinFilmReflectionMueller(float cosTheta0, float n0, float n1, vec2 n2, float thickness_nm, float lambda_nm,
                               float mu) {
    ThinFilmInterfaces f = thinFilmInterfaces(cosTheta0, n0, n1, n2, thickness_nm, lambda_nm);
    float m = clamp(mu, 0.0, 1.0);
    if (!f.filmPropagates || m >= 1.0) {
        vec2 rs, rp, ts, tp;
        thinFilmAiry(f.r01s, f.t01s, f.r12s, f.t12s, f.roundTrip, f.halfTrip, rs, ts);
        thinFilmAiry(f.r01p, f.t01p, f.r12p, f.t12p, f.roundTrip, f.halfTrip, rp, tp);
        return muellerFromAmplitudes(rs, rp);
    }
    ThinFilmSeries s = thinFilmSeries(f.r01s, f.r12s, f.t01s, f.t12s, f.roundTrip, f.halfTrip);
    ThinFilmSeries p = thinFilmSeries(f.r01p, f.r12p, f.t01p, f.t12p, f.roundTrip, f.halfTrip);
    return thinFilmMuellerFromCoherency(thinFilmReflectedCoherency(s, s, m).x, thinFilmReflectedCoherency(p, p, m).x,
                                        thinFilmReflectedCoherency(s, p, m));
}

// Transmission Mueller matrix into the substrate (frames p_in → p_t), scaled to power as
// fresnelTransmissionMueller (the film drops out of the flux factors), so R + T = 1 for a
// lossless film on a dielectric at every mu.
// Unpolarized reflectance of the film with no interference (μ = 0): per polarization
// |r01|² + |c|² / (1 − |x|²) — the Mueller matrix's M00 at μ = 0, the incoherent sum
// R01 + T01² R12 / (1 − R01 R12) for a propagating film — without the Mueller algebra.
float thinFilmReflectanceIncoherent(float cosTheta0, float n0, float n1, vec2 n2, float thickness_nm,
                                    float lambda_nm) {
    ThinFilmInterfaces f = thinFilmInterfaces(cosTheta0, n0, n1, n2, thickness_nm, lambda_nm);
    ThinFilmSeries s = thinFilmSeries(f.r01s, f.r12s, f.t01s, f.t12s, f.roundTrip, f.halfTrip);
    ThinFilmSeries p = thinFilmSeries(f.r01p, f.r12p, f.t01p, f.t12p, f.roundTrip, f.halfTrip);
    float Rs = cabs2(s.r01) + cabs2(s.c) / max(1.0 - cabs2(s.x), 1e-12);
    float Rp = cabs2(p.r01) + cabs2(p.c) / max(1.0 - cabs2(p.x), 1e-12);
    return 0.5 * (Rs + Rp);
}

mat4 thinFilmTransmissionMueller(float cosTheta0, float n0, float n1, vec2 n2, float thickness_nm, float lambda_nm,
                                 float mu) {
    ThinFilmInterfaces f = thinFilmInterfaces(cosTheta0, n0, n1, n2, thickness_nm, lambda_nm);
    vec2 eta = fresnelTransmissionFactors(cosTheta0, n0, n2);
    float m = clamp(mu, 0.0, 1.0);
    if (!f.filmPropagates || m >= 1.0) {
        vec2 rs, rp, ts, tp;
        thinFilmAiry(f.r01s, f.t01s, f.r12s, f.t12s, f.roundTrip, f.halfTrip, rs, ts);
        thinFilmAiry(f.r01p, f.t01p, f.r12p, f.t12p, f.roundTrip, f.halfTrip, rp, tp);
        return muellerFromAmplitudes(ts * sqrt(eta.x), tp * sqrt(eta.y));
    }
    ThinFilmSeries s = thinFilmSeries(f.r01s, f.r12s, f.t01s, f.t12s, f.roundTrip, f.halfTrip);
    ThinFilmSeries p = thinFilmSeries(f.r01p, f.r12p, f.t01p, f.t12p, f.roundTrip, f.halfTrip);
    float Jss = thinFilmGeometricCoherency(s.t0, s.x, s.t0, s.x, m).x * eta.x;
    float Jpp = thinFilmGeometricCoherency(p.t0, p.x, p.t0, p.x, m).x * eta.y;
    vec2 Jsp = thinFilmGeometricCoherency(s.t0, s.x, p.t0, p.x, m) * sqrt(eta.x * eta.y);
    return thinFilmMuellerFromCoherency(Jss, Jpp, Jsp);
}

#endif
