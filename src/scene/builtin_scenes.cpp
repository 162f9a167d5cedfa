// Scenes authored in code as glTF models: the single source of truth for our own test
// scenes. The renderer loads them through the same path as files (sceneFromModel), and
// huygens-scenegen writes the very same models out as .gltf.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "huygens/error.hpp"
#include "huygens/scene.hpp"
#include "scene/gltf_model.hpp"

namespace huygens {
namespace {

constexpr const char* kEmissiveStrengthExtension = "KHR_materials_emissive_strength";

// Triangle soup with per-vertex normals, built quad by quad.
struct MeshData {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<std::uint32_t> indices;

    // Adds a flat quad facing `normal`; the corners go around the quad in either
    // direction and the winding is chosen so that the front face (counter-clockwise,
    // as glTF defines it) is the side `normal` points to.
    void addQuad(const std::array<glm::vec3, 4>& corners, const glm::vec3& normal) {
        const auto first = static_cast<std::uint32_t>(positions.size());
        for (const glm::vec3& corner : corners) {
            positions.push_back(corner);
            normals.push_back(glm::normalize(normal));
        }
        const glm::vec3 geometric =
            glm::cross(corners[1] - corners[0], corners[2] - corners[0]);
        if (glm::dot(geometric, normal) >= 0.0f)
            indices.insert(indices.end(),
                           {first, first + 1, first + 2, first, first + 2, first + 3});
        else
            indices.insert(indices.end(),
                           {first, first + 2, first + 1, first, first + 3, first + 2});
    }
};

// An axis-aligned block standing on y = 0, centred on the y axis: four sides and a top
// with outward normals (the bottom rests on the floor and is never seen).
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

int addVec3Accessor(tinygltf::Model& model, const std::vector<glm::vec3>& values,
                    bool withBounds) {
    tinygltf::Accessor accessor;
    accessor.bufferView = addBufferView(model, values.data(), values.size() * sizeof(glm::vec3),
                                        TINYGLTF_TARGET_ARRAY_BUFFER);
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
    accessor.bufferView =
        addBufferView(model, indices.data(), indices.size() * sizeof(std::uint32_t),
                      TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    accessor.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    accessor.type = TINYGLTF_TYPE_SCALAR;
    accessor.count = indices.size();
    model.accessors.push_back(accessor);
    return static_cast<int>(model.accessors.size() - 1);
}

int addMesh(tinygltf::Model& model, const std::string& name, const MeshData& data,
            int material) {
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

// A rough dielectric (metallic 0, roughness 1): the Cornell box surfaces are diffuse.
int addDiffuseMaterial(tinygltf::Model& model, const std::string& name, const glm::dvec3& albedo) {
    tinygltf::Material material;
    material.name = name;
    material.pbrMetallicRoughness.baseColorFactor = {albedo.r, albedo.g, albedo.b, 1.0};
    material.pbrMetallicRoughness.metallicFactor = 0.0;
    material.pbrMetallicRoughness.roughnessFactor = 1.0;
    material.emissiveFactor = {0.0, 0.0, 0.0};
    model.materials.push_back(material);
    return static_cast<int>(model.materials.size() - 1);
}

// glTF clamps emissiveFactor to [0,1]; brighter emitters need the strength extension.
int addEmissiveMaterial(tinygltf::Model& model, const std::string& name, const glm::dvec3& albedo,
                        const glm::dvec3& emissiveFactor, double strength) {
    const int index = addDiffuseMaterial(model, name, albedo);
    tinygltf::Material& material = model.materials[index];
    material.emissiveFactor = {emissiveFactor.r, emissiveFactor.g, emissiveFactor.b};
    if (strength != 1.0) {
        material.extensions[kEmissiveStrengthExtension] = tinygltf::Value(
            tinygltf::Value::Object{{"emissiveStrength", tinygltf::Value(strength)}});
        if (std::find(model.extensionsUsed.begin(), model.extensionsUsed.end(),
                      kEmissiveStrengthExtension) == model.extensionsUsed.end())
            model.extensionsUsed.push_back(kEmissiveStrengthExtension);
    }
    return index;
}

// A node placing a mesh, optionally turned about the vertical axis. Returns its index.
int addMeshNode(tinygltf::Model& model, const std::string& name, int mesh,
                const glm::dvec3& translation = glm::dvec3(0.0), double yawRadians = 0.0) {
    tinygltf::Node node;
    node.name = name;
    node.mesh = mesh;
    if (translation != glm::dvec3(0.0))
        node.translation = {translation.x, translation.y, translation.z};
    if (yawRadians != 0.0)  // quaternion (x, y, z, w) about +Y
        node.rotation = {0.0, std::sin(0.5 * yawRadians), 0.0, std::cos(0.5 * yawRadians)};
    model.nodes.push_back(node);
    return static_cast<int>(model.nodes.size() - 1);
}

// A perspective camera at `position` looking down -Z (the glTF camera's own axis).
int addCameraNode(tinygltf::Model& model, const std::string& name, const glm::dvec3& position,
                  double yfov) {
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

// The Cornell box scaled to one unit: x in [-0.5, 0.5] (red wall at -x, green at +x),
// floor at y = 0, ceiling at y = 1, back wall at z = -0.5, open towards +z where the
// camera stands. Reflectances are the usual linear RGB approximations of the measured
// spectra; walls face inwards.
tinygltf::Model cornellBox(bool withBlocks) {
    tinygltf::Model model;
    const int white = addDiffuseMaterial(model, "white", {0.73, 0.73, 0.73});
    const int red = addDiffuseMaterial(model, "red", {0.63, 0.065, 0.05});
    const int green = addDiffuseMaterial(model, "green", {0.14, 0.45, 0.091});
    // Radiance 15 over about 4.5 % of the ceiling lights the box about as brightly as
    // the original measurement setup.
    const int light = addEmissiveMaterial(model, "light", {0.78, 0.78, 0.78},
                                          {1.0, 1.0, 1.0}, 15.0);

    constexpr float h = 0.5f;  // half width
    std::vector<int> nodes;
    auto addWall = [&](const std::string& name, const std::array<glm::vec3, 4>& corners,
                       const glm::vec3& inward, int material) {
        MeshData quad;
        quad.addQuad(corners, inward);
        nodes.push_back(addMeshNode(model, name, addMesh(model, name, quad, material)));
    };
    addWall("floor", {{{-h, 0, -h}, {h, 0, -h}, {h, 0, h}, {-h, 0, h}}}, {0, 1, 0}, white);
    addWall("ceiling", {{{-h, 1, -h}, {h, 1, -h}, {h, 1, h}, {-h, 1, h}}}, {0, -1, 0}, white);
    addWall("back-wall", {{{-h, 0, -h}, {h, 0, -h}, {h, 1, -h}, {-h, 1, -h}}}, {0, 0, 1}, white);
    addWall("left-wall", {{{-h, 0, -h}, {-h, 0, h}, {-h, 1, h}, {-h, 1, -h}}}, {1, 0, 0}, red);
    addWall("right-wall", {{{h, 0, -h}, {h, 0, h}, {h, 1, h}, {h, 1, -h}}}, {-1, 0, 0}, green);

    // The light: 0.24 x 0.19 (the original's 130 x 105 mm in a 556 mm box), a little
    // below the ceiling so that the two never coincide, emitting downwards.
    constexpr float lx = 0.12f, lz = 0.095f, ly = 0.995f;
    addWall("light", {{{-lx, ly, -lz}, {lx, ly, -lz}, {lx, ly, lz}, {-lx, ly, lz}}}, {0, -1, 0},
            light);

    if (withBlocks) {
        // The short block front right, the tall one back left, each turned ~17 degrees.
        const int shortMesh = addMesh(model, "short-block", blockMesh(0.3f, 0.3f, 0.3f), white);
        nodes.push_back(addMeshNode(model, "short-block", shortMesh, {0.19, 0.0, 0.15}, -0.29));
        const int tallMesh = addMesh(model, "tall-block", blockMesh(0.3f, 0.6f, 0.3f), white);
        nodes.push_back(addMeshNode(model, "tall-block", tallMesh, {-0.17, 0.0, -0.17}, 0.29));
    }

    // Cornell's 39.3 degree vertical field of view; at z = 1.94 the front opening just
    // fills the frame.
    nodes.push_back(addCameraNode(model, "front", {0.0, 0.5, 1.94}, 0.686));

    tinygltf::Scene scene;
    scene.name = withBlocks ? "cornell-box" : "cornell-box-empty";
    scene.nodes = nodes;
    model.scenes.push_back(scene);
    model.defaultScene = 0;
    return model;
}

struct BuiltinEntry {
    const char* name;
    tinygltf::Model (*build)();
};

// The first entry is Scene::defaultBuiltin().
const std::array<BuiltinEntry, 2> kBuiltins{{
    {"cornell-box", [] { return cornellBox(true); }},
    {"cornell-box-empty", [] { return cornellBox(false); }},
}};

std::string knownNames() {
    std::string list;
    for (const BuiltinEntry& entry : kBuiltins)
        list += (list.empty() ? "" : ", ") + std::string(entry.name);
    return list;
}

}  // namespace

tinygltf::Model detail::builtinModel(const std::string& name) {
    for (const BuiltinEntry& entry : kBuiltins) {
        if (name != entry.name) continue;
        tinygltf::Model model = entry.build();
        model.asset.version = "2.0";
        model.asset.generator = "huygens scenegen";
        return model;
    }
    throw InputError("unknown built-in scene '" + name + "'; known: " + knownNames());
}

Scene Scene::builtin(const std::string& name) {
    return detail::sceneFromModel(detail::builtinModel(name), name);
}

std::vector<std::string> Scene::builtinNames() {
    std::vector<std::string> names;
    for (const BuiltinEntry& entry : kBuiltins) names.emplace_back(entry.name);
    return names;
}

}  // namespace huygens
