// Internal: one glTF mesh primitive to world-space vertices and triangles.
//
// Policy on bad geometry: positions that are not finite (in the file or after the node
// transform) are corrupt data and an InputError; zero-area triangles are valid glTF but
// useless to a ray tracer (no normal, never hit) and are dropped and counted; invalid
// normals are replaced by generated ones, with a warning.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

#include <tiny_gltf.h>
#include <glm/glm.hpp>

#include "huygens/scene.hpp"

namespace huygens::detail {

struct PrimitiveTally {
    std::size_t zeroAreaTriangles = 0;
    std::size_t primitivesWithZeroArea = 0;
};

// Appends the primitive (mode triangles, strip or fan) to scene.vertices / triangles /
// triangleMaterial with material index `material`. Throws InputError starting with
// `what` ("mesh 'Box' primitive 0") on malformed data.
void appendPrimitive(const tinygltf::Model& model, const tinygltf::Primitive& primitive, int mode,
                     const std::string& what, const glm::dmat4& world, std::uint32_t material, Scene& scene,
                     PrimitiveTally& tally);

}  // namespace huygens::detail
