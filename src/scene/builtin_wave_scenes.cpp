// Built-in scenes that each show one wave-optical effect (issue #3): thin-film
// iridescence under a small and a large source, a diffraction grating throwing coloured
// orders, and a dielectric seen at Brewster's angle for the detector polarizer.
#include <cmath>

#include <glm/gtc/constants.hpp>

#include "scene/builtin_scenes.hpp"
#include "scene/gltf_builder.hpp"

namespace huygens::detail {
namespace {

using Object = tinygltf::Value::Object;

// A smooth dielectric with a soap-film-like coating (KHR_materials_iridescence). The
// dark base keeps the film's reflection the dominant colour.
int addThinFilmMaterial(tinygltf::Model& model, const std::string& name) {
    const int index = addDielectricMaterial(model, name, {0.02, 0.02, 0.02}, 0.02);
    setMaterialExtension(model, index, "KHR_materials_ior", Object{{"ior", tinygltf::Value(1.5)}});
    setMaterialExtension(model, index, "KHR_materials_iridescence",
                         Object{{"iridescenceFactor", tinygltf::Value(1.0)},
                                {"iridescenceIor", tinygltf::Value(1.33)},
                                {"iridescenceThicknessMinimum", tinygltf::Value(250.0)},
                                {"iridescenceThicknessMaximum", tinygltf::Value(450.0)}});
    return index;
}

// A silvered sinusoidal phase grating, CD-like pitch; phase 1.84 rad maximises J1².
// Schema: docs/physics.md ("glTF extras schema").
int addGratingMaterial(tinygltf::Model& model, const std::string& name) {
    const int index = addDielectricMaterial(model, name, {0.95, 0.95, 0.95}, 0.0);
    tinygltf::Material& material = model.materials[std::size_t(index)];
    material.pbrMetallicRoughness.metallicFactor = 1.0;
    material.extras = tinygltf::Value(Object{
        {"huygens", tinygltf::Value(Object{
                        {"grating", tinygltf::Value(Object{{"pitch_um", tinygltf::Value(1.6)},
                                                           {"profile", tinygltf::Value(std::string("sinusoidal"))},
                                                           {"phase_rad", tinygltf::Value(1.84)},
                                                           {"orders", tinygltf::Value(3)},
                                                           {"orientation_deg", tinygltf::Value(0.0)}})}})}});
    return index;
}

// A flat horizontal plate (top face only) centred at `center`.
MeshData plateMesh(float halfX, float halfZ) {
    MeshData mesh;
    mesh.addQuad({{{-halfX, 0, -halfZ}, {halfX, 0, -halfZ}, {halfX, 0, halfZ}, {-halfX, 0, halfZ}}}, {0, 1, 0});
    return mesh;
}

// A square emitter of side `side`, centred at `center`, facing `normal`.
int addPanelLight(tinygltf::Model& model, const std::string& name, const glm::vec3& center, const glm::vec3& normal,
                  float side, int material) {
    const glm::vec3 n = glm::normalize(normal);
    const glm::vec3 helper = std::abs(n.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
    const glm::vec3 u = 0.5f * side * glm::normalize(glm::cross(helper, n));
    const glm::vec3 v = 0.5f * side * glm::normalize(glm::cross(n, u));
    MeshData quad;
    quad.addQuad({{center - u - v, center + u - v, center + u + v, center - u + v}}, n);
    return addMeshNode(model, name, addMesh(model, name, quad, material));
}

// Cornell box walls (no blocks, no light), the camera, and a ceiling light of `side`
// whose strength keeps the emitted power of the classic 0.24 x 0.19 panel at strength 15.
std::vector<int> cornellShell(tinygltf::Model& model, float lightSide) {
    const CornellMaterials materials = addCornellMaterials(model);
    const double strength = 15.0 * (0.24 * 0.19) / (double(lightSide) * lightSide);
    const int light = addEmissiveMaterial(model, "light", {0.78, 0.78, 0.78}, {1.0, 1.0, 1.0}, strength);
    std::vector<int> nodes = addCornellWalls(model, materials);
    nodes.push_back(addPanelLight(model, "light", {0.0f, 0.995f, 0.0f}, {0, -1, 0}, lightSide, light));
    nodes.push_back(addCameraNode(model, "front", {0.0, 0.5, 1.94}, 0.686));
    return nodes;
}

// An iridescent sphere in the Cornell box. A small (6 cm) light is spatially coherent
// over the film's shear and shows fringes; the large (90 cm) one washes them out.
tinygltf::Model thinFilmSphere(float lightSide) {
    tinygltf::Model model;
    std::vector<int> nodes = cornellShell(model, lightSide);
    const int film = addThinFilmMaterial(model, "soap-film");
    const int sphere = addMesh(model, "sphere", sphereMesh(0.22f, 48), film);
    nodes.push_back(addMeshNode(model, "sphere", sphere, {0.0, 0.22, 0.0}));
    finishScene(model, "thin-film-sphere", nodes);
    return model;
}

// A grating plate on the floor of the box, lit by a small light near the front of the
// ceiling: the specular order lands on the back wall with the coloured orders ±1, ±2
// spread vertically above and below it (grooves along x, grating vector along z).
tinygltf::Model gratingPlate() {
    tinygltf::Model model;
    std::vector<int> nodes = cornellShell(model, 0.06f);
    const int grating = addGratingMaterial(model, "grating");
    const int plate = addMesh(model, "grating-plate", plateMesh(0.2f, 0.15f), grating);
    nodes.push_back(addMeshNode(model, "grating-plate", plate, {0.0, 0.002, 0.05}));
    finishScene(model, "grating", nodes);
    return model;
}

// A black glass plate (n = 1.5) and a light panel placed so that the camera sees the
// light's mirror image at Brewster's angle atan(1.5) = 56.31° from the plate's normal.
// The reflection is s-polarized there: a polarizer along the plane of incidence blocks it.
tinygltf::Model brewsterPlate() {
    tinygltf::Model model;
    const double brewster = std::atan(1.5);
    const glm::dvec3 center{0.0, 0.0, 0.0};
    const double distance = 1.2;
    const glm::dvec3 toCamera{0.0, std::cos(brewster), std::sin(brewster)};
    const glm::dvec3 toLight{0.0, std::cos(brewster), -std::sin(brewster)};

    const int ground = addDiffuseMaterial(model, "ground", {0.3, 0.3, 0.3});
    const int glass = addDielectricMaterial(model, "black-glass", {0.0, 0.0, 0.0}, 0.0);
    setMaterialExtension(model, glass, "KHR_materials_ior", Object{{"ior", tinygltf::Value(1.5)}});
    const int light = addEmissiveMaterial(model, "light", {0.0, 0.0, 0.0}, {1.0, 1.0, 1.0}, 20.0);

    std::vector<int> nodes;
    nodes.push_back(
        addMeshNode(model, "ground", addMesh(model, "ground", plateMesh(3.0f, 3.0f), ground), {0.0, -0.01, 0.0}));
    nodes.push_back(addMeshNode(model, "glass", addMesh(model, "glass", plateMesh(0.3f, 0.3f), glass)));
    const glm::dvec3 lightCenter = center + distance * toLight;
    nodes.push_back(addPanelLight(model, "light", glm::vec3(lightCenter), glm::vec3(-toLight), 0.25f, light));
    nodes.push_back(addLookAtCameraNode(model, "brewster", center + distance * toCamera, center, 0.5));
    finishScene(model, "brewster", nodes);
    return model;
}

// The default scene: thin film and grating together in the Cornell box under a small
// light — an iridescent sphere on the left, a grating plate on the floor to the right.
tinygltf::Model showcase() {
    tinygltf::Model model;
    std::vector<int> nodes = cornellShell(model, 0.08f);
    const int film = addThinFilmMaterial(model, "soap-film");
    nodes.push_back(
        addMeshNode(model, "sphere", addMesh(model, "sphere", sphereMesh(0.18f, 48), film), {-0.2, 0.18, -0.1}));
    const int grating = addGratingMaterial(model, "grating");
    nodes.push_back(addMeshNode(model, "grating-plate",
                                addMesh(model, "grating-plate", plateMesh(0.16f, 0.16f), grating),
                                {0.22, 0.002, 0.12}));
    finishScene(model, "wave-optics", nodes);
    return model;
}

// Glossy surfaces and geometric discontinuities (the resampling suite's third scene): the
// Cornell box with a glossy white floor, a rough gold tall block and a glossy red short
// block, turned so that their edges cut across the image, under a 22 cm light. Every
// receiver but the walls has a GGX lobe, and the blocks' glossy reflections in the floor
// end at their edges.
tinygltf::Model glossyBlocks() {
    tinygltf::Model model;
    std::vector<int> nodes = cornellShell(model, 0.22f);
    const int floor = addDielectricMaterial(model, "glossy-floor", {0.55, 0.55, 0.55}, 0.3);
    nodes.push_back(addMeshNode(model, "glossy-floor", addMesh(model, "glossy-floor", plateMesh(0.5f, 0.5f), floor),
                                {0.0, 0.001, 0.0}));
    const int gold = addDielectricMaterial(model, "rough-gold", {1.0, 0.78, 0.34}, 0.35);
    model.materials[std::size_t(gold)].pbrMetallicRoughness.metallicFactor = 1.0;
    model.materials[std::size_t(gold)].extras =
        tinygltf::Value(Object{{"huygens", tinygltf::Value(Object{{"metal", tinygltf::Value(std::string("gold"))}})}});
    const int tall = addMesh(model, "tall-block", blockMesh(0.28f, 0.6f, 0.28f), gold);
    nodes.push_back(addMeshNode(model, "tall-block", tall, {-0.17, 0.001, -0.15}, 0.35));
    const int red = addDielectricMaterial(model, "glossy-red", {0.6, 0.08, 0.05}, 0.2);
    const int low = addMesh(model, "short-block", blockMesh(0.28f, 0.28f, 0.28f), red);
    nodes.push_back(addMeshNode(model, "short-block", low, {0.19, 0.001, 0.14}, -0.4));
    finishScene(model, "glossy-blocks", nodes);
    return model;
}

}  // namespace

tinygltf::Model glossyBlocksScene() { return glossyBlocks(); }
tinygltf::Model showcaseScene() { return showcase(); }
tinygltf::Model thinFilmSphereSmallLight() { return thinFilmSphere(0.06f); }
tinygltf::Model thinFilmSphereLargeLight() { return thinFilmSphere(0.9f); }
tinygltf::Model gratingScene() { return gratingPlate(); }
tinygltf::Model brewsterScene() { return brewsterPlate(); }

}  // namespace huygens::detail
