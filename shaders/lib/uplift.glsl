// RGB → spectrum per texel (shared/uplift_table.h): the sigmoid coefficients of a texture
// colour, interpolated trilinearly from the table fitted at build time. The host's
// spectrum::lookupUplift is the same lookup in C++. Needs `upliftTable[]` declared
// (lib/scene_buffers.glsl).
#ifndef HUYGENS_UPLIFT_GLSL
#define HUYGENS_UPLIFT_GLSL
#include "shared/uplift_table.h"

uint upliftNode(int channel, int zi, int yi, int xi) {
    const int n = int(kUpliftResolution);
    return kUpliftCoefficientsOffset + 3u * uint(((channel * n + zi) * n + yi) * n + xi);
}

vec3 upliftCoefficients(vec3 rgbIn) {
    const vec3 rgb = clamp(rgbIn, 0.0, 1.0);
    const int n = int(kUpliftResolution);
    const int channel = rgb.r >= rgb.g && rgb.r >= rgb.b ? 0 : (rgb.g >= rgb.b ? 1 : 2);
    const float z = rgb[channel];
    // The z cell: the last node at or below z (binary search; 5 halvings for 32 nodes).
    int lo = 0, hi = n - 1;
    for (int step = 0; step < 8 && hi - lo > 1; ++step) {
        const int mid = (lo + hi) / 2;
        if (upliftTable[mid] <= z) lo = mid;
        else hi = mid;
    }
    const float z0 = upliftTable[lo], z1 = upliftTable[lo + 1];
    const float fz = clamp((z - z0) / (z1 - z0), 0.0, 1.0);
    const float scale = z > 0.0 ? float(n - 1) / z : 0.0;
    const float x = rgb[(channel + 1) % 3] * scale, y = rgb[(channel + 2) % 3] * scale;
    const int xi = min(int(x), n - 2), yi = min(int(y), n - 2);
    const float fx = x - float(xi), fy = y - float(yi);
    vec3 result = vec3(0.0);
    for (int corner = 0; corner < 8; ++corner) {
        const int dx = corner & 1, dy = (corner >> 1) & 1, dz = corner >> 2;
        const float w = (dx == 1 ? fx : 1.0 - fx) * (dy == 1 ? fy : 1.0 - fy) * (dz == 1 ? fz : 1.0 - fz);
        const uint at = upliftNode(channel, lo + dz, yi + dy, xi + dx);
        result += w * vec3(upliftTable[at], upliftTable[at + 1u], upliftTable[at + 2u]);
    }
    return result;
}
#endif
