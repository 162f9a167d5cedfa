// Internal: the builders of the built-in scenes, registered in builtin_scenes.cpp.
#pragma once
#include <tiny_gltf.h>

namespace huygens::detail {

tinygltf::Model showcaseScene();
tinygltf::Model thinFilmSphereSmallLight();
tinygltf::Model thinFilmSphereLargeLight();
tinygltf::Model gratingScene();
tinygltf::Model brewsterScene();

}  // namespace huygens::detail
