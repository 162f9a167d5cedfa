#include "scene/alias_table.hpp"

#include <cstdint>

namespace huygens {

std::vector<AliasSlot> buildAliasTable(const std::vector<double>& weights, double total) {
    const std::size_t n = weights.size();
    std::vector<AliasSlot> table(n);
    std::vector<double> scaled(n);
    std::vector<std::uint32_t> small, large;
    for (std::size_t i = 0; i < n; ++i) {
        scaled[i] = weights[i] * double(n) / total;
        (scaled[i] < 1.0 ? small : large).push_back(std::uint32_t(i));
    }
    while (!small.empty() && !large.empty()) {
        const std::uint32_t less = small.back();
        small.pop_back();
        const std::uint32_t more = large.back();
        table[less].probability = float(scaled[less]);
        table[less].alias = more;
        scaled[more] = (scaled[more] + scaled[less]) - 1.0;
        if (scaled[more] < 1.0) {
            large.pop_back();
            small.push_back(more);
        }
    }
    // What is left has scaled weight 1 up to rounding: keep it always.
    for (std::uint32_t i : large) table[i] = {1.0f, i};
    for (std::uint32_t i : small) table[i] = {1.0f, i};
    return table;
}

}  // namespace huygens
