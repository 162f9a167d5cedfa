// Vose's alias tables: O(1) sampling of a discrete distribution (emissive triangles by
// power, environment texels by luminance x sin θ).
#pragma once
#include <vector>

#include "huygens/scene.hpp"

namespace huygens {

// Slot i keeps i with probability[i], else yields alias[i]; every slot is picked with
// probability 1/n, so entry i comes out with weights[i] / total (total = Σ weights > 0).
std::vector<AliasSlot> buildAliasTable(const std::vector<double>& weights, double total);

}  // namespace huygens
