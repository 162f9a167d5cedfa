// Internal: glTF materials and the textures they use, and tinygltf values as JSON.
// Functions throw InputError without the file name (sceneFromModel adds it).
#pragma once
#include <cstdint>
#include <string>

#include <tiny_gltf.h>
#include <nlohmann/json.hpp>

#include "huygens/scene.hpp"

namespace huygens::detail {

// Appends one Material per model.materials entry (same order, so glTF material indices
// stay valid) and decodes every image those materials reference into scene.textures.
// An image that is missing or cannot be decoded gives a warning and an invalid
// TextureRef, not an error.
// `hostBytesLeft`: the host budget (SceneLoadOptions::hostByteBudget) left; each decoded
// texture takes its bytes from it, and one that would not fit is left out with a warning.
void convertMaterials(const tinygltf::Model& model, Scene& scene, std::uintmax_t& hostBytesLeft);

// The material for primitives without one: white, roughness 1 and metallic 0. glTF's
// own default has metallic 1, which renders as a grey conductor, not as "no material".
Material defaultMaterial();

// A tinygltf value (a material's extras) as JSON.
nlohmann::json toJson(const tinygltf::Value& value);

// A tinygltf error or warning text (several lines) as one trimmed line.
std::string oneLine(const std::string& text);

}  // namespace huygens::detail
