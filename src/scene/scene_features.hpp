// The material and light features a packed scene has (shared/scene_features.h): the
// specialization that compiles out of every scene pass the code no material of the scene
// can reach. Conservative: a bit is set wherever the shader could take that code.
#pragma once
#include <cstdint>

namespace huygens {

struct PackedScene;

std::uint32_t sceneFeatures(const PackedScene& scene);

}  // namespace huygens
