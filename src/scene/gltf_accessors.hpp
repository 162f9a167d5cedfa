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

// The vertex attributes we read, each with glTF's accessor rules (gltf_accessors.cpp).
enum class VertexAttribute { Position, Normal, Tangent, Texcoord, Color };
// Every element as four floats, decoded (normalized integers to [0, 1] or [-1, 1],
// others by value); components the accessor lacks are 0, and w is 1 (a colour's alpha).
// Values are returned as stored, finite or not.
std::vector<glm::vec4> readAttribute(const tinygltf::Model& model, int accessorIndex, VertexAttribute attribute,
                                     const std::string& what);
// SCALAR unsigned byte / short / int.
std::vector<std::uint32_t> readIndices(const tinygltf::Model& model, int accessorIndex, const std::string& what);

}  // namespace huygens::detail
