// A named metal declared in a glTF material's extras, for conductors whose complex index
// should come from measured optical constants instead of the base-colour mapping:
//   "extras": {"huygens": {"metal": "gold"}}     (gold, silver, copper, aluminium)
#pragma once
#include <cstdint>
#include <optional>

#include "huygens/scene.hpp"

namespace huygens {

// The metal id (shared/materials_constants.h), std::nullopt when none is declared.
// Throws InputError naming the material for an unknown metal or a wrong type.
std::optional<std::uint32_t> parseMetalExtras(const Material& material);

}  // namespace huygens
