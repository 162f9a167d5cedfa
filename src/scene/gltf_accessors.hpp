// Internal: bounds-checked reading of glTF accessors. Every function throws InputError
// with one line that starts with `what` (e.g. "mesh 'Box' primitive 0 POSITION") but not
// with the file name: sceneFromModel adds that.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <tiny_gltf.h>
#include <glm/glm.hpp>

namespace huygens::detail {

// Where a validated accessor's elements lie: element i starts at first + i*stride and
// all count elements lie inside their buffer.
struct AccessorData {
    const unsigned char* first = nullptr;
    std::size_t count = 0;
    std::size_t stride = 0;
    int componentType = 0;
    int type = 0;
    bool normalized = false;
};

AccessorData accessorData(const tinygltf::Model& model, int accessorIndex, const std::string& what);

// VEC3 float (POSITION, NORMAL). Values are returned as stored, finite or not.
std::vector<glm::vec3> readVec3Floats(const tinygltf::Model& model, int accessorIndex, const std::string& what);
// VEC2 float, or normalized unsigned byte / short (TEXCOORD_n).
std::vector<glm::vec2> readTexcoords(const tinygltf::Model& model, int accessorIndex, const std::string& what);
// SCALAR unsigned byte / short / int.
std::vector<std::uint32_t> readIndices(const tinygltf::Model& model, int accessorIndex, const std::string& what);

}  // namespace huygens::detail
