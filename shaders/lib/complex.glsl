// Complex numbers as vec2: x = real part, y = imaginary part.
//
// Time convention of the whole optics library: fields go as exp(i(k·r − ωt)), so a
// complex index n + iκ with κ > 0 absorbs and a path of optical length L adds the phase
// exp(+i 2π L / λ). See docs/physics/optics.md.
#ifndef HUYGENS_COMPLEX_GLSL
#define HUYGENS_COMPLEX_GLSL
#include "lib/constants.glsl"

const float kOpticsTwoPi = 6.28318530717958647692;

vec2 complexFromReal(float x) { return vec2(x, 0.0); }

// (a + ib)(c + id) = (ac − bd) + i(ad + bc)
vec2 cmul(vec2 a, vec2 b) { return vec2(a.x * b.x - a.y * b.y, a.x * b.y + a.y * b.x); }

vec2 cconj(vec2 a) { return vec2(a.x, -a.y); }

// |a|²
float cabs2(vec2 a) { return dot(a, a); }

float cabs(vec2 a) { return length(a); }

// a / b = a b* / |b|²
vec2 cdiv(vec2 a, vec2 b) { return cmul(a, cconj(b)) / cabs2(b); }

vec2 cinv(vec2 a) { return cconj(a) / cabs2(a); }

vec2 csquare(vec2 a) { return cmul(a, a); }

// Principal square root: Re ≥ 0, and Im has the sign of Im(z). A negative real z (also
// with Im = −0) gives +i√|z|, the evanescent branch Fresnel needs under total internal
// reflection (the wave decays away from the interface).
// Only the component without cancellation comes from √((|z| ± Re z)/2); the other is
// Im z / (2 × that one), so a metal's small Re √(n² − sin²θ) keeps its digits.
vec2 csqrt(vec2 z) {
    float r = length(z);
    if (r == 0.0) return vec2(0.0);
    if (z.x >= 0.0) {
        float re = sqrt(0.5 * (r + z.x));
        return vec2(re, z.y / (2.0 * re));
    }
    float im = sqrt(0.5 * (r - z.x));
    if (z.y < 0.0) im = -im;
    return vec2(z.y / (2.0 * im), im);
}

// e^{i phase} = cos(phase) + i sin(phase). The phase is first reduced to [−π, π]:
// Vulkan only bounds sin/cos errors inside that range, and thin films reach tens of rad.
vec2 cexpi(float phase_rad) {
    float reduced = phase_rad - kOpticsTwoPi * floor(phase_rad / kOpticsTwoPi + 0.5);
    return vec2(cos(reduced), sin(reduced));
}

// e^{z} for complex z = e^{Re z} e^{i Im z}
vec2 cexp(vec2 z) { return exp(z.x) * cexpi(z.y); }

#endif
