// Internal: a structural check of glTF JSON before tinygltf sees it. tinygltf quietly
// skips properties of the wrong type (a "name" that is a number, "primitives" that is
// an object, a texture index of -1), which would load a silently different scene.
#pragma once
#include <cstddef>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace huygens::detail {

// Checks the types of the glTF 2.0 core properties (and that each extension is an
// object). Returns "" when the document is fine, else one line such as
// "materials[0].pbrMetallicRoughness must be an object".
std::string checkGltfSchema(const nlohmann::json& document);

// Deepest nesting of arrays and objects in JSON text, counted in one pass without
// recursion (brackets inside strings do not count), so that a hostile file cannot
// overflow a recursive parser's stack.
std::size_t jsonNestingDepth(std::string_view text);

// Nesting a glTF file may have: the core schema needs about 8; extras get the rest.
inline constexpr std::size_t kMaxJsonNesting = 128;

}  // namespace huygens::detail
