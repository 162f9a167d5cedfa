// Internal: writing small glTF models in code (the built-in scenes). Every helper
// appends to one tinygltf::Model and returns the index of what it added.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <tiny_gltf.h>
#include <glm/glm.hpp>

namespace huygens::detail {

// Triangle soup with per-vertex normals.
struct MeshData {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<std::uint32_t> indices;

    // Adds a flat quad facing `normal`; the corners go around the quad in either
    // direction and the winding is chosen so that the front face (counter-clockwise,
    // as glTF defines it) is the side `normal` points to.
    void addQuad(const std::array<glm::vec3, 4>& corners, const glm::vec3& normal);
};

// An axis-aligned block standing on y = 0, centred on the y axis: four sides and a top
// with outward normals (the bottom rests on the floor and is never seen).
MeshData blockMesh(float width, float height, float depth);
// A UV sphere of `rings` latitude bands and 2*rings longitude segments, smooth normals.
MeshData sphereMesh(float radius, int rings);

int addMesh(tinygltf::Model& model, const std::string& name, const MeshData& data, int material);
// A dielectric (metallic 0) of the given roughness: a specular coat over a diffuse base.
int addDielectricMaterial(tinygltf::Model& model, const std::string& name, const glm::dvec3& albedo, double roughness);
// A Lambertian surface: a rough dielectric whose specular layer is switched off
// (KHR_materials_specular specularFactor 0), as the Cornell box's walls are.
int addDiffuseMaterial(tinygltf::Model& model, const std::string& name, const glm::dvec3& albedo);
// glTF clamps emissiveFactor to [0,1]; brighter emitters need the strength extension.
int addEmissiveMaterial(tinygltf::Model& model, const std::string& name, const glm::dvec3& albedo,
                        const glm::dvec3& emissiveFactor, double strength);
// Sets extension `name` on a material to `value` and lists it in extensionsUsed.
void setMaterialExtension(tinygltf::Model& model, int material, const std::string& name, tinygltf::Value::Object value);
// A node placing a mesh, optionally turned about the vertical axis (or by a quaternion).
int addMeshNode(tinygltf::Model& model, const std::string& name, int mesh,
                const glm::dvec3& translation = glm::dvec3(0.0), double yawRadians = 0.0);
int addMeshNodeRotated(tinygltf::Model& model, const std::string& name, int mesh, const glm::dvec3& translation,
                       const glm::dvec4& rotationXyzw);
// A perspective camera at `position` looking down -Z (the glTF camera's own axis), or
// looking at `target` with +Y up.
int addCameraNode(tinygltf::Model& model, const std::string& name, const glm::dvec3& position, double yfov);
int addLookAtCameraNode(tinygltf::Model& model, const std::string& name, const glm::dvec3& position,
                        const glm::dvec3& target, double yfov);
// Wraps the nodes into the model's only scene.
void finishScene(tinygltf::Model& model, const std::string& name, const std::vector<int>& nodes);

}  // namespace huygens::detail
