// A named metal in a glTF material's extras, read into Material::metal, for conductors
// whose complex index should come from measured optical constants instead of the
// base-colour mapping:
//   "extras": {"huygens": {"metal": "gold"}}     (gold, silver, copper, aluminium)
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "huygens/scene.hpp"

namespace huygens {

// std::nullopt when none is declared. Throws InputError naming the material for an
// unknown metal or a wrong type.
std::optional<Metal> parseMetalExtras(const nlohmann::json& extras, const std::string& materialName);

// The metal's id in the GPU's table (shared/materials_constants.h).
std::uint32_t gpuMetalId(Metal metal);

}  // namespace huygens
