// Every scene we ship in scenes/ loads through the file loader without warnings.
#include <gtest/gtest.h>

#include <filesystem>

#include "huygens/scene.hpp"

namespace huygens {
namespace {

TEST(SceneFiles, EveryShippedSceneLoadsCleanly) {
    int count = 0;
    for (const auto& entry : std::filesystem::directory_iterator(HUYGENS_SCENES_DIR)) {
        if (entry.path().extension() != ".gltf" && entry.path().extension() != ".glb") continue;
        ++count;
        const Scene scene = Scene::load(entry.path());
        EXPECT_FALSE(scene.triangles.empty()) << entry.path();
        EXPECT_TRUE(scene.warnings.empty()) << entry.path() << ": " << scene.warnings.front();
        EXPECT_FALSE(scene.emissiveTriangles.empty()) << entry.path() << " has no light";
    }
    EXPECT_GE(count, 1) << "no scenes in " << HUYGENS_SCENES_DIR;
}

TEST(SceneFiles, DefaultSceneMatchesItsFile) {
    const Scene builtin = Scene::builtin(Scene::defaultBuiltin());
    const Scene file = Scene::load(std::filesystem::path(HUYGENS_SCENES_DIR) / (Scene::defaultBuiltin() + ".gltf"));
    EXPECT_EQ(builtin.triangles.size(), file.triangles.size());
    EXPECT_EQ(builtin.materials.size(), file.materials.size());
    EXPECT_EQ(builtin.cameras.size(), file.cameras.size());
}

}  // namespace
}  // namespace huygens
