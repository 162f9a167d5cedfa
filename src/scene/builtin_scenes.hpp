// Internal: the builders of the built-in scenes, registered in builtin_scenes.cpp.
#pragma once
#include <vector>

#include <tiny_gltf.h>

namespace huygens::detail {

// The Cornell box's diffuse materials and its five walls (x in [-0.5, 0.5], floor y = 0,
// ceiling y = 1, back wall z = -0.5, open toward +z), shared by every box scene.
struct CornellMaterials {
    int white, red, green;
};
CornellMaterials addCornellMaterials(tinygltf::Model& model);
std::vector<int> addCornellWalls(tinygltf::Model& model, const CornellMaterials& materials);

tinygltf::Model showcaseScene();
tinygltf::Model thinFilmSphereSmallLight();
tinygltf::Model thinFilmSphereLargeLight();
tinygltf::Model gratingScene();
tinygltf::Model brewsterScene();
tinygltf::Model glossyBlocksScene();  // GGX lobes and geometric edges (resampling suite)

}  // namespace huygens::detail
