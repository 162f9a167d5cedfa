// Internal: a structural check of glTF JSON before tinygltf sees it. tinygltf quietly
// skips properties of the wrong type (a "name" that is a number, "primitives" that is
// an object, a texture index of -1), which would load a silently different scene.
#pragma once
#include <string>

#include <nlohmann/json.hpp>

namespace huygens::detail {

// Checks the types of the glTF 2.0 core properties (and that each extension is an
// object). Returns "" when the document is fine, else one line such as
// "materials[0].pbrMetallicRoughness must be an object".
std::string checkGltfSchema(const nlohmann::json& document);

}  // namespace huygens::detail
