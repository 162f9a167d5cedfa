#include "scene/gltf_builder.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "huygens/scene.hpp"

namespace huygens::detail {
namespace {

constexpr const char* kEmissiveStrengthExtension = "KHR_materials_emissive_strength";

}  // namespace

void MeshData::addQuad(const std::array<glm::vec3, 4>& corners, const glm::vec3& normal) {
    const auto first = static_cast<std::uint32_t>(positions.size());
    for (const glm::vec3& corner : corners) {
        positions.push_back(corner);
        normals.push_back(glm::normalize(normal));
    }
    const glm::vec3 geometric = glm::cross(corners[1] - corners[0], corners[2] - corners[0]);
    if (glm::dot(geometric, normal) >= 0.0f)
        indices.insert(indices.end(), {first, first + 1, first + 2, first, first + 2, first + 3});
    else
        indices.insert(indices.end(), {first, first + 2, first + 1, first, first + 3, first + 2});
}

MeshData blockMesh(float width, float height, float depth) {
    const float x = 0.5f * width, z = 0.5f * depth, y = height;
    MeshData mesh;
    mesh.addQuad({{{-x, y, -z}, {x, y, -z}, {x, y, z}, {-x, y, z}}}, {0, 1, 0});     // top
    mesh.addQuad({{{-x, 0, z}, {x, 0, z}, {x, y, z}, {-x, y, z}}}, {0, 0, 1});       // front
    mesh.addQuad({{{-x, 0, -z}, {x, 0, -z}, {x, y, -z}, {-x, y, -z}}}, {0, 0, -1});  // back
    mesh.addQuad({{{-x, 0, -z}, {-x, 0, z}, {-x, y, z}, {-x, y, -z}}}, {-1, 0, 0});  // left
    mesh.addQuad({{{x, 0, -z}, {x, 0, z}, {x, y, z}, {x, y, -z}}}, {1, 0, 0});       // right
    return mesh;
}

namespace {

// Appends raw bytes to the model's single buffer (4-byte aligned) and returns the index
// of a new buffer view over them.
int addBufferView(tinygltf::Model& model, const void* data, std::size_t byteCount, int target) {
    if (model.buffers.empty()) model.buffers.emplace_back();
    std::vector<unsigned char>& bytes = model.buffers[0].data;
    bytes.resize((bytes.size() + 3) & ~std::size_t(3), 0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = bytes.size();
    view.byteLength = byteCount;
    view.target = target;
    bytes.resize(bytes.size() + byteCount);
    std::memcpy(bytes.data() + view.byteOffset, data, byteCount);
    model.bufferViews.push_back(view);
    return static_cast<int>(model.bufferViews.size() - 1);
}

int addVec3Accessor(tinygltf::Model& model, const std::vector<glm::vec3>& values, bool withBounds) {
    tinygltf::Accessor accessor;
    accessor.bufferView =
        addBufferView(model, values.data(), values.size() * sizeof(glm::vec3), TINYGLTF_TARGET_ARRAY_BUFFER);
    accessor.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    accessor.type = TINYGLTF_TYPE_VEC3;
    accessor.count = values.size();
    if (withBounds) {  // glTF requires min/max on POSITION
        Bounds bounds;
        for (const glm::vec3& v : values) bounds.extend(v);
        accessor.minValues = {bounds.min.x, bounds.min.y, bounds.min.z};
        accessor.maxValues = {bounds.max.x, bounds.max.y, bounds.max.z};
    }
    model.accessors.push_back(accessor);
    return static_cast<int>(model.accessors.size() - 1);
}

int addIndexAccessor(tinygltf::Model& model, const std::vector<std::uint32_t>& indices) {
    tinygltf::Accessor accessor;
    accessor.bufferView = addBufferView(model, indices.data(), indices.size() * sizeof(std::uint32_t),
                                        TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    accessor.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    accessor.type = TINYGLTF_TYPE_SCALAR;
    accessor.count = indices.size();
    model.accessors.push_back(accessor);
    return static_cast<int>(model.accessors.size() - 1);
}

}  // namespace

int addMesh(tinygltf::Model& model, const std::string& name, const MeshData& data, int material) {
    tinygltf::Primitive primitive;
    primitive.attributes["POSITION"] = addVec3Accessor(model, data.positions, true);
    primitive.attributes["NORMAL"] = addVec3Accessor(model, data.normals, false);
    primitive.indices = addIndexAccessor(model, data.indices);
    primitive.material = material;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    tinygltf::Mesh mesh;
    mesh.name = name;
    mesh.primitives.push_back(primitive);
    model.meshes.push_back(mesh);
    return static_cast<int>(model.meshes.size() - 1);
}

int addDielectricMaterial(tinygltf::Model& model, const std::string& name, const glm::dvec3& albedo, double roughness) {
    tinygltf::Material material;
    material.name = name;
    material.pbrMetallicRoughness.baseColorFactor = {albedo.r, albedo.g, albedo.b, 1.0};
    material.pbrMetallicRoughness.metallicFactor = 0.0;
    material.pbrMetallicRoughness.roughnessFactor = roughness;
    material.emissiveFactor = {0.0, 0.0, 0.0};
    model.materials.push_back(material);
    return static_cast<int>(model.materials.size() - 1);
}

int addDiffuseMaterial(tinygltf::Model& model, const std::string& name, const glm::dvec3& albedo) {
    const int index = addDielectricMaterial(model, name, albedo, 1.0);
    setMaterialExtension(model, index, "KHR_materials_specular", {{"specularFactor", tinygltf::Value(0.0)}});
    return index;
}

int addEmissiveMaterial(tinygltf::Model& model, const std::string& name, const glm::dvec3& albedo,
                        const glm::dvec3& emissiveFactor, double strength) {
    const int index = addDiffuseMaterial(model, name, albedo);
    tinygltf::Material& material = model.materials[index];
    material.emissiveFactor = {emissiveFactor.r, emissiveFactor.g, emissiveFactor.b};
    if (strength != 1.0)
        setMaterialExtension(model, index, kEmissiveStrengthExtension,
                             {{"emissiveStrength", tinygltf::Value(strength)}});
    return index;
}

void setMaterialExtension(tinygltf::Model& model, int material, const std::string& name,
                          tinygltf::Value::Object value) {
    model.materials.at(std::size_t(material)).extensions[name] = tinygltf::Value(std::move(value));
    if (std::find(model.extensionsUsed.begin(), model.extensionsUsed.end(), name) == model.extensionsUsed.end())
        model.extensionsUsed.push_back(name);
}

int addMeshNode(tinygltf::Model& model, const std::string& name, int mesh, const glm::dvec3& translation,
                double yawRadians) {
    tinygltf::Node node;
    node.name = name;
    node.mesh = mesh;
    if (translation != glm::dvec3(0.0)) node.translation = {translation.x, translation.y, translation.z};
    if (yawRadians != 0.0)  // quaternion (x, y, z, w) about +Y
        node.rotation = {0.0, std::sin(0.5 * yawRadians), 0.0, std::cos(0.5 * yawRadians)};
    model.nodes.push_back(node);
    return static_cast<int>(model.nodes.size() - 1);
}

int addCameraNode(tinygltf::Model& model, const std::string& name, const glm::dvec3& position, double yfov) {
    tinygltf::Camera camera;
    camera.name = name;
    camera.type = "perspective";
    camera.perspective.yfov = yfov;
    camera.perspective.znear = 0.01;
    camera.perspective.zfar = 100.0;  // always serialised by tinygltf, and 0 is invalid glTF
    model.cameras.push_back(camera);
    tinygltf::Node node;
    node.name = name;
    node.camera = static_cast<int>(model.cameras.size() - 1);
    node.translation = {position.x, position.y, position.z};
    model.nodes.push_back(node);
    return static_cast<int>(model.nodes.size() - 1);
}

int addMeshNodeRotated(tinygltf::Model& model, const std::string& name, int mesh, const glm::dvec3& translation,
                       const glm::dvec4& rotationXyzw) {
    const int index = addMeshNode(model, name, mesh, translation);
    model.nodes[std::size_t(index)].rotation = {rotationXyzw.x, rotationXyzw.y, rotationXyzw.z, rotationXyzw.w};
    return index;
}

int addLookAtCameraNode(tinygltf::Model& model, const std::string& name, const glm::dvec3& position,
                        const glm::dvec3& target, double yfov) {
    const int index = addCameraNode(model, name, position, yfov);
    // The camera's rotation takes its -Z onto the viewing direction.
    const glm::dmat4 view = glm::lookAt(position, target, glm::dvec3(0.0, 1.0, 0.0));
    const glm::dquat rotation = glm::quat_cast(glm::transpose(glm::dmat3(view)));
    model.nodes[std::size_t(index)].rotation = {rotation.x, rotation.y, rotation.z, rotation.w};
    return index;
}

MeshData sphereMesh(float radius, int rings) {
    MeshData mesh;
    const int segments = 2 * rings;
    for (int ring = 0; ring <= rings; ++ring) {
        const float theta = glm::pi<float>() * float(ring) / float(rings);
        for (int segment = 0; segment <= segments; ++segment) {
            const float phi = glm::two_pi<float>() * float(segment) / float(segments);
            const glm::vec3 n{std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi)};
            mesh.positions.push_back(radius * n);
            mesh.normals.push_back(n);
        }
    }
    // Counter-clockwise seen from outside; the pole bands get one triangle per segment
    // (the other would have zero area).
    for (int ring = 0; ring < rings; ++ring)
        for (int segment = 0; segment < segments; ++segment) {
            const auto a = std::uint32_t(ring * (segments + 1) + segment), b = a + 1;
            const auto c = a + std::uint32_t(segments + 1), d = c + 1;
            if (ring != 0) mesh.indices.insert(mesh.indices.end(), {a, c, b});
            if (ring != rings - 1) mesh.indices.insert(mesh.indices.end(), {b, c, d});
        }
    return mesh;
}

void finishScene(tinygltf::Model& model, const std::string& name, const std::vector<int>& nodes) {
    tinygltf::Scene scene;
    scene.name = name;
    scene.nodes = nodes;
    model.scenes.push_back(scene);
    model.defaultScene = 0;
}

}  // namespace huygens::detail
