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
#include "scene/builtin_scenes.hpp"
#include "scene/gltf_builder.hpp"
#include "scene/gltf_model.hpp"

namespace huygens {
namespace {

using namespace detail;

// The Cornell box scaled to one unit: x in [-0.5, 0.5] (red wall at -x, green at +x),
// floor at y = 0, ceiling at y = 1, back wall at z = -0.5, open towards +z where the
// camera stands. Reflectances are the usual linear RGB approximations of the measured
// spectra; walls face inwards.
tinygltf::Model cornellBox(bool withBlocks) {
    tinygltf::Model model;
    const CornellMaterials materials = addCornellMaterials(model);
    // Radiance 15 over about 4.5 % of the ceiling lights the box about as brightly as
    // the original measurement setup.
    const int light = addEmissiveMaterial(model, "light", {0.78, 0.78, 0.78}, {1.0, 1.0, 1.0}, 15.0);
    std::vector<int> nodes = addCornellWalls(model, materials);
    auto addWall = [&](const std::string& name, const std::array<glm::vec3, 4>& corners, const glm::vec3& inward,
                       int material) {
        MeshData quad;
        quad.addQuad(corners, inward);
        nodes.push_back(addMeshNode(model, name, addMesh(model, name, quad, material)));
    };
    const int white = materials.white;

    // The light: 0.24 x 0.19 (the original's 130 x 105 mm in a 556 mm box), a little
    // below the ceiling so that the two never coincide, emitting downwards.
    constexpr float lx = 0.12f, lz = 0.095f, ly = 0.995f;
    addWall("light", {{{-lx, ly, -lz}, {lx, ly, -lz}, {lx, ly, lz}, {-lx, ly, lz}}}, {0, -1, 0}, light);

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

    finishScene(model, withBlocks ? "cornell-box" : "cornell-box-empty", nodes);
    return model;
}

struct BuiltinEntry {
    const char* name;
    tinygltf::Model (*build)();
};

// The first entry is Scene::defaultBuiltin().
const std::array<BuiltinEntry, 8> kBuiltins{{
    {"wave-optics", showcaseScene},
    {"cornell-box", [] { return cornellBox(true); }},
    {"cornell-box-empty", [] { return cornellBox(false); }},
    {"thin-film-sphere", thinFilmSphereSmallLight},
    {"thin-film-sphere-large-light", thinFilmSphereLargeLight},
    {"grating", gratingScene},
    {"brewster", brewsterScene},
    {"glossy-blocks", glossyBlocksScene},
}};

std::string knownNames() {
    std::string list;
    for (const BuiltinEntry& entry : kBuiltins) list += (list.empty() ? "" : ", ") + std::string(entry.name);
    return list;
}

}  // namespace

CornellMaterials detail::addCornellMaterials(tinygltf::Model& model) {
    return {addDiffuseMaterial(model, "white", {0.73, 0.73, 0.73}),
            addDiffuseMaterial(model, "red", {0.63, 0.065, 0.05}),
            addDiffuseMaterial(model, "green", {0.14, 0.45, 0.091})};
}

std::vector<int> detail::addCornellWalls(tinygltf::Model& model, const CornellMaterials& materials) {
    constexpr float h = 0.5f;  // half width
    std::vector<int> nodes;
    auto addWall = [&](const std::string& name, const std::array<glm::vec3, 4>& corners, const glm::vec3& inward,
                       int material) {
        MeshData quad;
        quad.addQuad(corners, inward);
        nodes.push_back(addMeshNode(model, name, addMesh(model, name, quad, material)));
    };
    addWall("floor", {{{-h, 0, -h}, {h, 0, -h}, {h, 0, h}, {-h, 0, h}}}, {0, 1, 0}, materials.white);
    addWall("ceiling", {{{-h, 1, -h}, {h, 1, -h}, {h, 1, h}, {-h, 1, h}}}, {0, -1, 0}, materials.white);
    addWall("back-wall", {{{-h, 0, -h}, {h, 0, -h}, {h, 1, -h}, {-h, 1, -h}}}, {0, 0, 1}, materials.white);
    addWall("left-wall", {{{-h, 0, -h}, {-h, 0, h}, {-h, 1, h}, {-h, 1, -h}}}, {1, 0, 0}, materials.red);
    addWall("right-wall", {{{h, 0, -h}, {h, 0, h}, {h, 1, h}, {h, 1, -h}}}, {-1, 0, 0}, materials.green);
    return nodes;
}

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

Scene Scene::builtin(const std::string& name) { return detail::sceneFromModel(detail::builtinModel(name), name); }

std::vector<std::string> Scene::builtinNames() {
    std::vector<std::string> names;
    for (const BuiltinEntry& entry : kBuiltins) names.emplace_back(entry.name);
    return names;
}

}  // namespace huygens
