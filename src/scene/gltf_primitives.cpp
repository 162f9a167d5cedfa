#include "scene/gltf_primitives.hpp"

#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "huygens/error.hpp"
#include "scene/gltf_accessors.hpp"
#include "scene/gltf_error.hpp"

namespace huygens::detail {
namespace {

bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

int attribute(const tinygltf::Primitive& primitive, const char* name) {
    auto it = primitive.attributes.find(name);
    return it == primitive.attributes.end() ? -1 : it->second;
}

// The primitive's data as stored, validated and in its own vertex numbering. Empty
// optional attributes: absent.
struct LocalPrimitive {
    std::vector<glm::vec4> positions;
    std::vector<glm::vec4> normals;   // empty: generate
    std::vector<glm::vec4> tangents;  // empty: the shaders' UV frame
    std::vector<glm::vec4> uvs;       // empty: all zero
    std::vector<glm::vec4> uvs1;
    std::vector<glm::vec4> colors;    // empty: white
    std::vector<glm::uvec3> triangles;
};

// An optional attribute with as many elements as POSITION, or empty.
std::vector<glm::vec4> optionalAttribute(const tinygltf::Model& model, const tinygltf::Primitive& primitive,
                                         const char* name, VertexAttribute kind, std::size_t vertexCount,
                                         const std::string& what) {
    const int accessor = attribute(primitive, name);
    if (accessor < 0) return {};
    std::vector<glm::vec4> values = readAttribute(model, accessor, kind, what + " " + name);
    if (values.size() != vertexCount)
        fail(what, std::string(name) + " has " + std::to_string(values.size()) + " elements but POSITION has " +
                       std::to_string(vertexCount));
    return values;
}

// Triangles as index triples, following glTF's rules for each mode.
std::vector<glm::uvec3> assembleTriangles(const std::vector<std::uint32_t>& indices, int mode,
                                          const std::string& what) {
    std::vector<glm::uvec3> triangles;
    const std::size_t n = indices.size();
    if (mode == TINYGLTF_MODE_TRIANGLES) {
        if (n % 3 != 0) fail(what, "has " + std::to_string(n) + " vertices/indices, not a multiple of 3");
        for (std::size_t i = 0; i < n; i += 3) triangles.emplace_back(indices[i], indices[i + 1], indices[i + 2]);
    } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
        for (std::size_t i = 0; i + 2 < n; ++i) {  // odd triangles are reversed
            if (i % 2 == 0)
                triangles.emplace_back(indices[i], indices[i + 1], indices[i + 2]);
            else
                triangles.emplace_back(indices[i], indices[i + 2], indices[i + 1]);
        }
    } else {  // TINYGLTF_MODE_TRIANGLE_FAN
        for (std::size_t i = 0; i + 2 < n; ++i) triangles.emplace_back(indices[i + 1], indices[i + 2], indices[0]);
    }
    return triangles;
}

LocalPrimitive readPrimitive(const tinygltf::Model& model, const tinygltf::Primitive& primitive, int mode,
                             const std::string& what) {
    LocalPrimitive local;
    const int positionAccessor = attribute(primitive, "POSITION");
    if (positionAccessor < 0) fail(what, "has no POSITION attribute");
    local.positions = readAttribute(model, positionAccessor, VertexAttribute::Position, what + " POSITION");
    const std::size_t vertexCount = local.positions.size();
    for (std::size_t i = 0; i < vertexCount; ++i)
        if (!finite(glm::dvec3(local.positions[i])))
            fail(what + " POSITION", "vertex " + std::to_string(i) + " is not finite");
    local.normals = optionalAttribute(model, primitive, "NORMAL", VertexAttribute::Normal, vertexCount, what);
    local.tangents = optionalAttribute(model, primitive, "TANGENT", VertexAttribute::Tangent, vertexCount, what);
    local.uvs = optionalAttribute(model, primitive, "TEXCOORD_0", VertexAttribute::Texcoord, vertexCount, what);
    local.uvs1 = optionalAttribute(model, primitive, "TEXCOORD_1", VertexAttribute::Texcoord, vertexCount, what);
    local.colors = optionalAttribute(model, primitive, "COLOR_0", VertexAttribute::Color, vertexCount, what);

    std::vector<std::uint32_t> indices;
    if (primitive.indices >= 0) {
        indices = readIndices(model, primitive.indices, what + " indices");
        for (std::size_t i = 0; i < indices.size(); ++i)
            if (indices[i] >= vertexCount)
                fail(what, "index out of range (indices[" + std::to_string(i) + "] = " + std::to_string(indices[i]) +
                               ", " + std::to_string(vertexCount) + " vertices)");
    } else {
        indices.resize(vertexCount);
        for (std::size_t i = 0; i < vertexCount; ++i) indices[i] = std::uint32_t(i);
    }
    local.triangles = assembleTriangles(indices, mode, what);
    return local;
}

}  // namespace

void appendPrimitive(const tinygltf::Model& model, const tinygltf::Primitive& primitive, int mode,
                     const std::string& what, const glm::dmat4& world, std::uint32_t material, Scene& scene,
                     PrimitiveTally& tally) {
    LocalPrimitive local = readPrimitive(model, primitive, mode, what);
    const std::size_t vertexCount = local.positions.size();
    const std::size_t base = scene.vertices.size();
    if (base + vertexCount > std::numeric_limits<std::uint32_t>::max())
        fail(what, "the scene has more vertices than 32-bit indices can address");

    // A mirroring transform reverses the winding; flip it back to keep the front face.
    const glm::dmat3 linear(world);
    const bool mirrored = glm::determinant(linear) < 0.0;
    std::vector<glm::vec3> positions(vertexCount);
    for (std::size_t i = 0; i < vertexCount; ++i) {
        const glm::dvec3 p(world * glm::dvec4(glm::dvec3(glm::vec3(local.positions[i])), 1.0));
        if (!finite(p))
            fail(what + " POSITION", "vertex " + std::to_string(i) + " is not finite after the node transform");
        positions[i] = glm::vec3(p);
    }

    // Drop zero-area triangles; sum the others' cross products (length = 2 * area) into
    // area-weighted vertex normals, used where the file has none or a broken one.
    std::vector<glm::dvec3> generated(vertexCount, glm::dvec3(0.0));
    std::vector<glm::uvec3>& triangles = local.triangles;
    std::size_t kept = 0;
    for (glm::uvec3 t : triangles) {
        if (mirrored) std::swap(t.y, t.z);
        const glm::dvec3 a(positions[t.x]), b(positions[t.y]), c(positions[t.z]);
        const glm::dvec3 cross = glm::cross(b - a, c - a);
        const double length2 = glm::dot(cross, cross);
        if (!(length2 > 0.0) || !std::isfinite(length2)) continue;
        for (std::uint32_t v : {t.x, t.y, t.z}) generated[v] += cross;
        triangles[kept++] = t;
    }
    if (kept < triangles.size()) {
        tally.zeroAreaTriangles += triangles.size() - kept;
        ++tally.primitivesWithZeroArea;
    }
    triangles.resize(kept);

    const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(linear));
    // A mirroring transform also mirrors the bitangent against normal × tangent.
    const float bitangentFlip = mirrored ? -1.0f : 1.0f;
    std::size_t replacedNormals = 0, badUvs = 0, badTangents = 0, badColors = 0;
    auto finiteUv = [&](const std::vector<glm::vec4>& uvs, std::size_t i) {
        if (uvs.empty()) return glm::vec2(0.0f);
        const glm::vec2 uv(uvs[i]);
        if (std::isfinite(uv.x) && std::isfinite(uv.y)) return uv;
        ++badUvs;
        return glm::vec2(0.0f);
    };
    for (std::size_t i = 0; i < vertexCount; ++i) {
        Vertex vertex;
        vertex.position = positions[i];
        glm::dvec3 normal(0.0);
        if (!local.normals.empty()) normal = normalMatrix * glm::dvec3(local.normals[i]);
        double length = glm::length(normal);
        if (!(length > 1e-12) || !std::isfinite(length)) {
            if (!local.normals.empty()) ++replacedNormals;
            normal = generated[i];
            length = glm::length(normal);
        }
        // A vertex of dropped triangles only has no normal; it is never shaded.
        vertex.normal =
            (length > 0.0 && std::isfinite(length)) ? glm::vec3(normal / length) : glm::vec3(0.0f, 0.0f, 1.0f);
        vertex.uv = finiteUv(local.uvs, i);
        vertex.uv1 = finiteUv(local.uvs1, i);
        if (!local.tangents.empty()) {
            // Tangents transform with the surface (not as normals do).
            const glm::dvec3 tangent = linear * glm::dvec3(local.tangents[i]);
            const double tangentLength = glm::length(tangent);
            const float sign = local.tangents[i].w;
            if (tangentLength > 1e-12 && std::isfinite(tangentLength) && (sign == 1.0f || sign == -1.0f))
                vertex.tangent = glm::vec4(glm::vec3(tangent / tangentLength), sign * bitangentFlip);
            else
                ++badTangents;  // w = 0: this vertex's triangles use the UV frame
        }
        if (!local.colors.empty()) {
            const glm::vec4 color = local.colors[i];
            if (glm::all(glm::greaterThanEqual(color, glm::vec4(0.0f))) && std::isfinite(color.x + color.y + color.z + color.w))
                vertex.color = color;
            else
                ++badColors;
        }
        scene.vertices.push_back(vertex);
    }
    auto warnIf = [&](std::size_t count, const char* what_) {
        if (count > 0) scene.warnings.push_back(what + ": " + std::to_string(count) + " " + what_);
    };
    warnIf(replacedNormals, "invalid normals replaced by generated ones");
    warnIf(badUvs, "non-finite texture coordinates set to 0");
    warnIf(badTangents, "invalid tangents (zero, non-finite, or w not ±1) replaced by the UV frame");
    warnIf(badColors, "negative or non-finite vertex colours set to white");

    for (const glm::uvec3& t : triangles) {
        scene.triangles.push_back(t + glm::uvec3(std::uint32_t(base)));
        scene.triangleMaterial.push_back(material);
    }
}

}  // namespace huygens::detail
