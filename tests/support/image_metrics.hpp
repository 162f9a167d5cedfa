// Image comparisons shared by the end-to-end tests.
#pragma once
#include <cmath>

#include "huygens/image.hpp"

namespace huygens::testing {

// Relative mean absolute error of the RGB channels of RGBA layers: Σ|x − ref| / Σ ref.
inline double rmae(const ImageLayer& image, const ImageLayer& reference) {
    double error = 0.0, total = 0.0;
    for (std::size_t i = 0; i < reference.pixels.size(); ++i) {
        if (i % 4 == 3) continue;  // alpha
        error += std::abs(image.pixels[i] - reference.pixels[i]);
        total += reference.pixels[i];
    }
    return error / total;
}

}  // namespace huygens::testing
