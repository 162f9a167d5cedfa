// Internal: the step shared by file loading and built-in scenes, from a parsed
// tinygltf model to our flattened Scene.
#pragma once
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>

#include <tiny_gltf.h>

#include "huygens/scene.hpp"

namespace huygens::detail {

// Converts a parsed glTF model. `name` goes into Scene::name and into every error
// message. Throws InputError (one line) on malformed content, and before building more
// than `hostByteBudget` bytes of triangles (instances counted: a small file can share a
// mesh among millions of nodes) or visiting more than kMaxNodeInstances nodes.
Scene sceneFromModel(const tinygltf::Model& model, const std::string& name,
                     std::uintmax_t hostByteBudget = std::numeric_limits<std::uintmax_t>::max());

// Host bytes one triangle takes while a scene is built and packed for the device: its
// three Vertex copies, indices and material here, and about 256 B more in packScene (the
// device layouts, the BVH build's input and its nodes).
inline constexpr std::uintmax_t kHostBytesPerTriangle =
    3 * sizeof(Vertex) + sizeof(glm::uvec3) + sizeof(std::uint32_t) + 256;
// Node visits in a scene's graph, instances counted (a node shared by two parents is
// visited twice): a graph that doubles at every level would otherwise take forever.
inline constexpr std::uintmax_t kMaxNodeInstances = 1'000'000;

// The glTF model of a built-in scene (also written to scenes/ by the scene generator).
tinygltf::Model builtinModel(const std::string& name);

}  // namespace huygens::detail
