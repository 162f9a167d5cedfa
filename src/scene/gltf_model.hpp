// Internal: the step shared by file loading and built-in scenes, from a parsed
// tinygltf model to our flattened Scene.
#pragma once
#include <filesystem>
#include <string>

#include <tiny_gltf.h>

#include "huygens/scene.hpp"

namespace huygens::detail {

// Converts a parsed glTF model. `name` goes into Scene::name and into every error
// message. Throws InputError (one line) on malformed content.
Scene sceneFromModel(const tinygltf::Model& model, const std::string& name);

// The glTF model of a built-in scene (also written to scenes/ by the scene generator).
tinygltf::Model builtinModel(const std::string& name);

}  // namespace huygens::detail
