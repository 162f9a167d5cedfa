#include "spectrum/uplift_table.hpp"

#include <algorithm>
#include <cmath>

#include "shared/uplift_table.h"
#include "spectrum/spectrum.hpp"

namespace huygens::spectrum {

namespace {

constexpr int kN = int(gpu::kUpliftResolution);

double smoothstep(double u) { return u * u * (3.0 - 2.0 * u); }

double zNode(int k) { return smoothstep(smoothstep(double(k) / double(kN - 1))); }

std::size_t nodeOffset(int channel, int zi, int yi, int xi) {
    return gpu::kUpliftCoefficientsOffset + 3 * std::size_t(((channel * kN + zi) * kN + yi) * kN + xi);
}

// The colour at a node: channel i is z, the next two are x·z and y·z.
glm::dvec3 nodeColour(int channel, double z, int yi, int xi) {
    glm::dvec3 rgb(0.0);
    rgb[channel] = z;
    rgb[(channel + 1) % 3] = z * double(xi) / double(kN - 1);
    rgb[(channel + 2) % 3] = z * double(yi) / double(kN - 1);
    return rgb;
}

}  // namespace

std::vector<float> buildUpliftTable() {
    std::vector<float> table(gpu::kUpliftTableFloats, 0.0f);
    for (int k = 0; k < kN; ++k) table[std::size_t(k)] = float(zNode(k));
    // Fits converge from a neighbour's solution; start in the middle of z, where the
    // colours are easiest, and walk to black and to full reflectance from there.
    const int middle = kN / 2;
    for (int channel = 0; channel < 3; ++channel)
        for (int yi = 0; yi < kN; ++yi) {
            glm::dvec3 rowStart(0.0);
            for (int xi = 0; xi < kN; ++xi) {
                auto fitAt = [&](int zi, const glm::dvec3& start) {
                    const glm::dvec3 c(fitReflectance(nodeColour(channel, zNode(zi), yi, xi), start).coefficients);
                    const std::size_t at = nodeOffset(channel, zi, yi, xi);
                    for (int j = 0; j < 3; ++j) table[at + std::size_t(j)] = float(c[j]);
                    return c;
                };
                const glm::dvec3 mid = fitAt(middle, rowStart);
                rowStart = mid;
                glm::dvec3 c = mid;
                for (int zi = middle + 1; zi < kN; ++zi) c = fitAt(zi, c);
                c = mid;
                for (int zi = middle - 1; zi >= 0; --zi) c = fitAt(zi, c);
            }
        }
    return table;
}

glm::vec3 lookupUplift(std::span<const float> table, const glm::vec3& rgbIn) {
    const glm::vec3 rgb = glm::clamp(rgbIn, 0.0f, 1.0f);
    const int channel = rgb.r >= rgb.g && rgb.r >= rgb.b ? 0 : (rgb.g >= rgb.b ? 1 : 2);
    const float z = rgb[channel];
    // z cell: the last node at or below z (binary search over the N nodes).
    int lo = 0, hi = kN - 1;
    while (hi - lo > 1) {
        const int mid = (lo + hi) / 2;
        (table[std::size_t(mid)] <= z ? lo : hi) = mid;
    }
    const float z0 = table[std::size_t(lo)], z1 = table[std::size_t(lo + 1)];
    const float fz = std::clamp((z - z0) / (z1 - z0), 0.0f, 1.0f);
    const float scale = z > 0.0f ? float(kN - 1) / z : 0.0f;
    const float x = rgb[(channel + 1) % 3] * scale, y = rgb[(channel + 2) % 3] * scale;
    const int xi = std::min(int(x), kN - 2), yi = std::min(int(y), kN - 2);
    const float fx = x - float(xi), fy = y - float(yi);
    glm::vec3 result(0.0f);
    for (int corner = 0; corner < 8; ++corner) {
        const int dx = corner & 1, dy = (corner >> 1) & 1, dz = corner >> 2;
        const float w = (dx ? fx : 1.0f - fx) * (dy ? fy : 1.0f - fy) * (dz ? fz : 1.0f - fz);
        const std::size_t at = nodeOffset(channel, lo + dz, yi + dy, xi + dx);
        result += w * glm::vec3(table[at], table[at + 1], table[at + 2]);
    }
    return result;
}

}  // namespace huygens::spectrum
