#include "scene/metal_extras.hpp"

#include <nlohmann/json.hpp>

#include "huygens/error.hpp"
#include "shared/materials_constants.h"

namespace huygens {

std::optional<std::uint32_t> parseMetalExtras(const Material& material) {
    if (material.extrasJson.empty()) return std::nullopt;
    const nlohmann::json extras = nlohmann::json::parse(material.extrasJson, nullptr, false);
    if (!extras.is_object()) return std::nullopt;
    const auto huygens = extras.find("huygens");
    if (huygens == extras.end() || !huygens->is_object()) return std::nullopt;
    const auto metal = huygens->find("metal");
    if (metal == huygens->end()) return std::nullopt;
    const std::string where = "material \"" + material.name + "\": extras huygens.metal";
    if (!metal->is_string()) throw InputError(where + " must be a string");
    const std::string name = metal->get<std::string>();
    if (name == "gold") return gpu::kMetalGold;
    if (name == "silver") return gpu::kMetalSilver;
    if (name == "copper") return gpu::kMetalCopper;
    if (name == "aluminium" || name == "aluminum") return gpu::kMetalAluminium;
    throw InputError(where + " '" + name + "' is unknown; known: gold, silver, copper, aluminium");
}

}  // namespace huygens
