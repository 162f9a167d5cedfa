// Counter-based random numbers: a PCG hash of (pixel, sample, dimension, seed), so every
// pass can regenerate the same stream without storing state.
#ifndef HUYGENS_RANDOM_GLSL
#define HUYGENS_RANDOM_GLSL

uint pcgHash(uint v) {
    uint state = v * 747796405u + 2891336453u;
    uint word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
    return (word >> 22u) ^ word;
}

struct RandomStream {
    uint key;
    uint counter;
};

RandomStream randomStream(uvec2 pixel, uint sampleIndex, uint seed) {
    RandomStream s;
    s.key = pcgHash(pcgHash(pcgHash(pixel.x ^ pcgHash(seed)) ^ pixel.y) ^ sampleIndex);
    s.counter = 0u;
    return s;
}

// Uniform in [0, 1).
float nextRandom(inout RandomStream s) {
    uint bits = pcgHash(s.key ^ pcgHash(s.counter++));
    return float(bits >> 8u) * (1.0 / 16777216.0);
}
#endif
