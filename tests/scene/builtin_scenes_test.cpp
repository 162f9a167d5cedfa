// Built-in scenes: every one builds through the glTF path, is lit, framed and sized as
// documented, and survives being written out as .gltf and read back.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <tiny_gltf.h>
#include <unistd.h>

#include "huygens/error.hpp"
#include "huygens/scene.hpp"
#include "scene/gltf_model.hpp"

using huygens::Scene;

namespace {

const huygens::Material* materialNamed(const Scene& scene, const std::string& name) {
    for (const huygens::Material& m : scene.materials)
        if (m.name == name) return &m;
    return nullptr;
}

glm::vec3 geometricNormal(const Scene& scene, const glm::uvec3& t) {
    const glm::vec3 a = scene.vertices[t.x].position, b = scene.vertices[t.y].position,
                    c = scene.vertices[t.z].position;
    return glm::normalize(glm::cross(b - a, c - a));
}

// All three corners on one face of the scene's bounding box.
bool onBoundary(const Scene& scene, const glm::uvec3& t) {
    for (int axis = 0; axis < 3; ++axis)
        for (float plane : {scene.bounds.min[axis], scene.bounds.max[axis]}) {
            bool all = true;
            for (int k = 0; k < 3; ++k) all = all && std::abs(scene.vertices[t[k]].position[axis] - plane) < 1e-4f;
            if (all) return true;
        }
    return false;
}

}  // namespace

TEST(BuiltinScenes, DefaultComesFirstAndNamesAreListed) {
    const auto names = Scene::builtinNames();
    ASSERT_FALSE(names.empty());
    EXPECT_EQ(names.front(), Scene::defaultBuiltin());
    EXPECT_NE(std::find(names.begin(), names.end(), "cornell-box-empty"), names.end());
}

TEST(BuiltinScenes, EveryBuiltinBuildsCleanlyWithCameraAndLight) {
    for (const std::string& name : Scene::builtinNames()) {
        SCOPED_TRACE(name);
        const Scene scene = Scene::builtin(name);
        EXPECT_EQ(scene.name, name);
        EXPECT_FALSE(scene.triangles.empty());
        EXPECT_EQ(scene.triangleMaterial.size(), scene.triangles.size());
        EXPECT_TRUE(scene.warnings.empty()) << scene.warnings.front();
        EXPECT_FALSE(scene.cameras.empty());
        EXPECT_FALSE(scene.emissiveTriangles.empty());
        EXPECT_GT(scene.emissivePowerTotal, 0.0f);
    }
}

// The Cornell-box family (everything but the Brewster plate) shares the box's frame.
TEST(BuiltinScenes, CornellFamilyHasFrontCameraLightAndUnitBounds) {
    for (const std::string& name : Scene::builtinNames()) {
        if (name == "brewster") continue;
        SCOPED_TRACE(name);
        const Scene scene = Scene::builtin(name);

        const auto front = std::find_if(scene.cameras.begin(), scene.cameras.end(),
                                        [](const huygens::Camera& c) { return c.name == "front"; });
        ASSERT_NE(front, scene.cameras.end());
        EXPECT_NEAR(front->yfov, 0.69f, 0.02f);
        // In front of the open side, looking in (-Z in camera space is -Z in the world).
        const glm::vec3 eye = glm::vec3(front->worldFromCamera[3]);
        const glm::vec3 forward = -glm::vec3(front->worldFromCamera[2]);
        EXPECT_GT(eye.z, scene.bounds.max.z);
        EXPECT_NEAR(glm::dot(glm::normalize(forward), glm::vec3(0, 0, -1)), 1.0f, 1e-5f);
        EXPECT_NEAR(eye.y, scene.bounds.center().y, 0.05f);

        EXPECT_FALSE(scene.emissiveTriangles.empty());
        EXPECT_GT(scene.emissivePowerTotal, 0.0f);
        const huygens::Material* light = materialNamed(scene, "light");
        ASSERT_NE(light, nullptr);
        EXPECT_NE(light->emissiveStrength, 1.0f);  // KHR_materials_emissive_strength read

        ASSERT_FALSE(scene.bounds.empty());
        const glm::vec3 extent = scene.bounds.extent();
        for (int axis = 0; axis < 3; ++axis) EXPECT_NEAR(extent[axis], 1.0f, 0.05f);
        EXPECT_NEAR(scene.bounds.min.y, 0.0f, 1e-6f);  // floor at y = 0
    }
}

TEST(BuiltinScenes, CornellWallsFaceInwardsAndLightFacesDown) {
    const Scene scene = Scene::builtin("cornell-box");
    const glm::vec3 inside(0.0f, 0.5f, 0.0f);
    int redCount = 0, greenCount = 0, lightCount = 0, boundaryCount = 0;
    for (std::size_t i = 0; i < scene.triangles.size(); ++i) {
        const glm::uvec3 t = scene.triangles[i];
        const glm::vec3 normal = geometricNormal(scene, t);
        // Counter-clockwise winding agrees with the stored normals.
        EXPECT_GT(glm::dot(normal, scene.vertices[t.x].normal), 0.99f) << "triangle " << i;
        const std::string& material = scene.materials[scene.triangleMaterial[i]].name;
        if (material == "red") {
            ++redCount;
            EXPECT_NEAR(normal.x, 1.0f, 1e-5f);
        } else if (material == "green") {
            ++greenCount;
            EXPECT_NEAR(normal.x, -1.0f, 1e-5f);
        } else if (material == "light") {
            ++lightCount;
            EXPECT_NEAR(normal.y, -1.0f, 1e-5f);
        }
        // Triangles on the box's boundary (walls, floor, ceiling) see its middle.
        if (onBoundary(scene, t)) {
            EXPECT_GT(glm::dot(normal, inside - scene.vertices[t.x].position), 0.0f) << "triangle " << i;
            ++boundaryCount;
        }
    }
    EXPECT_EQ(redCount, 2);
    EXPECT_EQ(greenCount, 2);
    EXPECT_EQ(lightCount, 2);
    EXPECT_EQ(boundaryCount, 5 * 2);  // the five walls
    // Walls, floor, ceiling, light: 6 quads; two blocks of 5 faces each.
    EXPECT_EQ(scene.triangles.size(), (6u + 10u) * 2u);
    EXPECT_EQ(Scene::builtin("cornell-box-empty").triangles.size(), 6u * 2u);
}

TEST(BuiltinScenes, UnknownNameIsOneLineInputErrorListingKnownOnes) {
    try {
        Scene::builtin("no-such-scene");
        FAIL() << "no exception";
    } catch (const huygens::InputError& e) {
        const std::string message = e.what();
        EXPECT_EQ(message.find('\n'), std::string::npos);
        EXPECT_NE(message.find("'no-such-scene'"), std::string::npos) << message;
        EXPECT_NE(message.find("cornell-box"), std::string::npos) << message;
    }
    EXPECT_THROW(huygens::detail::builtinModel("no-such-scene"), huygens::InputError);
}

TEST(BuiltinScenes, ModelsDeclareExtensionsAndSurviveAGltfRoundTrip) {
    const std::filesystem::path directory =
        std::filesystem::temp_directory_path() / ("huygens-scenegen-test-" + std::to_string(::getpid()));
    std::filesystem::create_directories(directory);
    for (const std::string& name : Scene::builtinNames()) {
        SCOPED_TRACE(name);
        const tinygltf::Model model = huygens::detail::builtinModel(name);
        EXPECT_EQ(model.asset.version, "2.0");
        EXPECT_EQ(model.asset.generator, "huygens scenegen");
        EXPECT_NE(
            std::find(model.extensionsUsed.begin(), model.extensionsUsed.end(), "KHR_materials_emissive_strength"),
            model.extensionsUsed.end());

        tinygltf::TinyGLTF gltf;
        const std::string path = (directory / (name + ".gltf")).string();
        ASSERT_TRUE(gltf.WriteGltfSceneToFile(&model, path, true, true, true, false));
        tinygltf::Model reread;
        std::string error, warning;
        ASSERT_TRUE(gltf.LoadASCIIFromFile(&reread, &error, &warning, path)) << error;
        EXPECT_TRUE(warning.empty()) << warning;

        const Scene original = huygens::detail::sceneFromModel(model, name);
        const Scene fromFile = huygens::detail::sceneFromModel(reread, name);
        EXPECT_EQ(fromFile.triangles.size(), original.triangles.size());
        EXPECT_EQ(fromFile.cameras.size(), original.cameras.size());
        EXPECT_EQ(fromFile.materials.size(), original.materials.size());
    }
    std::filesystem::remove_all(directory);
}

TEST(BuiltinScenes, WaveScenesCarryTheirOptics) {
    const Scene film = Scene::builtin("thin-film-sphere");
    const huygens::Material* soap = materialNamed(film, "soap-film");
    ASSERT_NE(soap, nullptr);
    EXPECT_FLOAT_EQ(soap->thinFilm.factor, 1.0f);
    EXPECT_FLOAT_EQ(soap->thinFilm.ior, 1.33f);
    EXPECT_FLOAT_EQ(soap->thinFilm.thicknessMax_nm, 450.0f);
    // The two thin-film scenes differ in the light's size, not its power.
    const Scene large = Scene::builtin("thin-film-sphere-large-light");
    EXPECT_NEAR(large.emissivePowerTotal / film.emissivePowerTotal, 1.0f, 1e-3f);

    const Scene gratingScene = Scene::builtin("grating");  // kept alive: the pointer is into it
    const huygens::Material* grating = materialNamed(gratingScene, "grating");
    ASSERT_NE(grating, nullptr);
    ASSERT_TRUE(grating->grating.has_value());
    EXPECT_FLOAT_EQ(grating->grating->pitch_um, 1.6f);
    EXPECT_FLOAT_EQ(grating->metallicFactor, 1.0f);
}

TEST(BuiltinScenes, BrewsterCameraSeesTheLightsMirrorImageAtBrewstersAngle) {
    const Scene scene = Scene::builtin("brewster");
    ASSERT_EQ(scene.cameras.size(), 1u);
    const glm::vec3 eye = glm::vec3(scene.cameras[0].worldFromCamera[3]);
    const glm::vec3 forward = -glm::normalize(glm::vec3(scene.cameras[0].worldFromCamera[2]));
    EXPECT_NEAR(glm::length(glm::cross(forward, -glm::normalize(eye))), 0.0f, 1e-4f)
        << "camera looks at the plate centre";
    const float incidence = std::acos(glm::normalize(eye).y);
    EXPECT_NEAR(incidence, std::atan(1.5f), 1e-4f);
    // The light's centre is the mirror image of the camera in the plate.
    glm::vec3 lightCenter(0.0f);
    int lightVertices = 0;
    for (std::size_t i = 0; i < scene.triangles.size(); ++i) {
        if (!scene.materials[scene.triangleMaterial[i]].isEmissive()) continue;
        for (int k = 0; k < 3; ++k) lightCenter += scene.vertices[scene.triangles[i][k]].position, ++lightVertices;
    }
    lightCenter /= float(lightVertices);
    EXPECT_NEAR(lightCenter.y, eye.y, 1e-3f);
    EXPECT_NEAR(lightCenter.z, -eye.z, 1e-3f);
}
