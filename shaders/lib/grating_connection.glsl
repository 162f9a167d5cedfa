// Grating connections (docs/physics.md "Grating connections"): next-event estimation
// through a delta lobe. From a surface point x and a light point y, the point g of a
// grating plane where order m reflects y's light to x is the solution of the grating
// equation on the plane; the solve pass turns that into a light path x ← g ← y with a
// solid-angle pdf at x, MIS-weighted against x's BSDF having sampled the direction and
// g's order. Without it a small light's caustic through a grating is found only when a
// BSDF sample happens to hit the light (scenes/references/README.md, "grating").
#ifndef HUYGENS_GRATING_CONNECTION_GLSL
#define HUYGENS_GRATING_CONNECTION_GLSL
#include "lib/materials/materials.glsl"

const int kGratingNewtonSteps = 12;  // it converges in 4–6 from the mirror point

// Whether p lies on grating plane `index` as its triangles do: its material, its oriented
// normal, its offset, and a shading normal equal to the normal (so the orders leave as the
// plane's equation says). Looser than src/scene/grating_planes.cpp's grouping.
bool onGratingPlane(SurfacePoint p, uint index) {
    GpuGratingPlane plane = gratingPlanes[index];
    float scale = 1.0 + max(max(abs(p.position.x), abs(p.position.y)), abs(p.position.z));
    return p.material == plane.material && dot(p.geometricNormal, plane.normal) > 1.0 - 1e-5 &&
           dot(p.shadingNormal, plane.normal) > 1.0 - 1e-5 &&
           abs(dot(p.position - plane.point, plane.normal)) < 1e-4 * scale;
}

// The first of `planeCount` planes p lies on, or kInvalidIndex.
uint gratingPlaneOf(SurfacePoint p, uint planeCount) {
    for (uint k = 0u; k < planeCount; ++k)
        if (onGratingPlane(p, k)) return k;
    return kInvalidIndex;
}

// How a connection picks its order (slot m + 10), before it knows the point (so the
// choice cannot depend on the incident angle): half by the profile's efficiencies over
// the traced orders, half uniformly over them, so that weak orders and the specular
// order (which partial coherence feeds) are aimed at too.
void connectionOrderProbabilities(GpuGrating g, out float p[kGratingSlots]) {
    p = g.efficiency;
    int maxOrder = min(int(g.maxOrder), kGratingMaxOrder);
    float total = 0.0;
    for (int s = 0; s < kGratingSlots; ++s) {
        if (abs(s - kGratingMaxOrder) > maxOrder) p[s] = 0.0;
        total += p[s];
    }
    float even = 1.0 / float(2 * maxOrder + 1);
    for (int s = 0; s < kGratingSlots; ++s)
        p[s] = abs(s - kGratingMaxOrder) > maxOrder ? 0.0 : 0.5 * even + (total > 0.0 ? 0.5 * p[s] / total : 0.5 * even);
}

// The point g on the plane (point p0, unit normal n, grating vector ĝ) where light from y
// leaves toward x in the order with c = mλ/Λ: the tangential parts of the unit directions
// a = (g − y)/|g − y| and b = (x − g)/|x − g| obey b_t = a_t + c ĝ. g is the stationary
// point of the optical path |g − x| + |g − y| − c ĝ·g, which is strictly convex on the
// plane, so it is unique: Newton from the mirror point (exact for c = 0), each step capped
// at the larger height. False when x and y are on opposite sides or it did not converge.
bool solveGratingPoint(vec3 x, vec3 y, vec3 p0, vec3 n, vec3 gHat, float c, out vec3 g) {
    vec3 e2 = cross(n, gHat);
    float hx = dot(x - p0, n), hy = dot(y - p0, n);
    g = vec3(0.0);
    if (hx * hy <= 0.0) return false;
    vec3 xs = x - hx * n, ys = y - hy * n;
    g = xs + (ys - xs) * (abs(hx) / (abs(hx) + abs(hy)));
    float cap = max(abs(hx), abs(hy));
    float residual = 1.0;
    for (int k = 0; k <= kGratingNewtonSteps; ++k) {
        vec3 toX = x - g, fromY = g - y;
        float dx = length(toX), dy = length(fromY);
        vec3 b = toX / dx, a = fromY / dy;
        vec3 f = b - a - c * gHat;
        vec2 F = vec2(dot(f, gHat), dot(f, e2));
        residual = length(F);
        if (residual < 1e-6 || k == kGratingNewtonSteps) break;
        // ∂F/∂g = −H on the plane, H = (I − bbᵀ)/dx + (I − aaᵀ)/dy (positive definite).
        float b1 = dot(b, gHat), b2 = dot(b, e2), a1 = dot(a, gHat), a2 = dot(a, e2);
        float s = 1.0 / dx + 1.0 / dy;
        float h11 = s - b1 * b1 / dx - a1 * a1 / dy;
        float h12 = -b1 * b2 / dx - a1 * a2 / dy;
        float h22 = s - b2 * b2 / dx - a2 * a2 / dy;
        float det = h11 * h22 - h12 * h12;
        if (!(det > 0.0)) return false;
        vec2 step = vec2(h22 * F.x - h12 * F.y, h11 * F.y - h12 * F.x) / det;
        float stepLength = length(step);
        if (stepLength > cap) step *= cap / stepLength;
        g += step.x * gHat + step.y * e2;
    }
    return residual < 2e-5;
}

// |dA_y/dω| of the connection: how the light's area element at y maps to the solid angle
// at x of the direction to g (for a mirror, (|x − g| + |g − y|)² / cos θ_y). A ray from x
// turned by δ ⊥ w moves its point on the plane by dx (δ − w (n·δ)/(n·w)); the order keeps
// the tangential shift, do_t = δ_t, so do = δ_t − n (o_t·δ_t)/o_n; the point on the light's
// plane moves by dq = dg + dy do, projected along o onto that plane.
float connectionJacobian(vec3 x, vec3 g, vec3 y, vec3 planeNormal, vec3 lightNormal) {
    vec3 w = g - x, o = y - g;
    float dx = length(w), dy = length(o);
    w /= dx;
    o /= dy;
    vec3 n = dot(w, planeNormal) < 0.0 ? planeNormal : -planeNormal;  // on x's side
    vec3 t1 = normalize(cross(w, abs(w.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0)));
    vec3 t2 = cross(w, t1);
    vec3 oT = o - n * dot(n, o);
    float oN = dot(o, n);
    float oOnLight = dot(lightNormal, o);
    if (oN <= 0.0 || dot(n, w) >= 0.0 || oOnLight == 0.0) return 0.0;
    vec3 moved[2];
    for (int k = 0; k < 2; ++k) {
        vec3 delta = k == 0 ? t1 : t2;
        vec3 dg = dx * (delta - w * (dot(n, delta) / dot(n, w)));
        vec3 deltaT = delta - n * dot(n, delta);
        vec3 dO = deltaT - n * (dot(oT, deltaT) / oN);
        vec3 dq = dg + dy * dO;
        moved[k] = dq - o * (dot(lightNormal, dq) / oOnLight);
    }
    return length(cross(moved[0], moved[1]));
}

// The connection's solid-angle pdf at x of the direction to g: the plane's choice (one of
// planeCount), the order's, the light point's per unit area, times |dA_y/dω|.
float connectionPdf(vec3 x, vec3 g, SurfacePoint light, float lightPdfArea, uint plane, uint planeCount, int order) {
    float orders[kGratingSlots];
    connectionOrderProbabilities(materialGratings[gratingPlanes[plane].material], orders);
    return lightPdfArea * orderSlotValue(orders, order + kGratingMaxOrder) / float(planeCount) *
           connectionJacobian(x, g, light.position, gratingPlanes[plane].normal, light.geometricNormal);
}

#endif
