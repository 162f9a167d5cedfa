#include "scene/metal_extras.hpp"

#include <nlohmann/json.hpp>

#include "huygens/error.hpp"
#include "shared/materials_constants.h"

namespace huygens {

std::optional<Metal> parseMetalExtras(const nlohmann::json& extras, const std::string& materialName) {
    if (!extras.is_object()) return std::nullopt;
    const auto huygens = extras.find("huygens");
    if (huygens == extras.end() || !huygens->is_object()) return std::nullopt;
    const auto metal = huygens->find("metal");
    if (metal == huygens->end()) return std::nullopt;
    const std::string where = "material \"" + materialName + "\": extras huygens.metal";
    if (!metal->is_string()) throw InputError(where + " must be a string");
    const std::string name = metal->get<std::string>();
    if (name == "gold") return Metal::Gold;
    if (name == "silver") return Metal::Silver;
    if (name == "copper") return Metal::Copper;
    if (name == "aluminium" || name == "aluminum") return Metal::Aluminium;
    throw InputError(where + " '" + name.substr(0, 32) + "' is unknown; known: gold, silver, copper, aluminium");
}

std::uint32_t gpuMetalId(Metal metal) {
    switch (metal) {
        case Metal::Gold:
            return gpu::kMetalGold;
        case Metal::Silver:
            return gpu::kMetalSilver;
        case Metal::Copper:
            return gpu::kMetalCopper;
        case Metal::Aluminium:
            return gpu::kMetalAluminium;
    }
    throw std::logic_error("unknown Metal");
}

}  // namespace huygens
