// Scene::load on the assimp glTF corpus (broken files must fail with one-line errors),
// on small files written here, and on scenes made elsewhere (HUYGENS_SHARED_SCENES_DIR,
// when present); Scene::finalize, framingCamera and selectCamera on scenes built in code.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <sys/stat.h>
#include <unistd.h>
#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "huygens/error.hpp"
#include "huygens/image.hpp"
#include "huygens/scene.hpp"
#include "scene/gltf_schema.hpp"
#include "support/gltf_test_file.hpp"

namespace fs = std::filesystem;
using huygens::InputError;
using huygens::Scene;
using nlohmann::json;
using namespace huygens::gltf_test;

namespace {

const fs::path kCorpus = "/usr/share/assimp/models/glTF2";

std::optional<fs::path> sharedScenes() {
    if (const char* fromEnvironment = std::getenv("HUYGENS_SHARED_SCENES")) return fs::path(fromEnvironment);
#ifdef HUYGENS_SHARED_SCENES_DIR
    return fs::path(HUYGENS_SHARED_SCENES_DIR);
#else
    return std::nullopt;
#endif
}

#define SKIP_WITHOUT_CORPUS() \
    if (!fs::is_directory(kCorpus)) GTEST_SKIP() << kCorpus << " not present (Debian package assimp-testmodels)"

#define SKIP_WITHOUT_SHARED(dir)     \
    const auto dir = sharedScenes(); \
    if (!dir || !fs::is_directory(*dir)) GTEST_SKIP() << "../shared not present"

glm::vec3 geometricNormal(const Scene& scene, std::size_t triangle) {
    const glm::uvec3 t = scene.triangles[triangle];
    const glm::vec3 a = scene.vertices[t.x].position, b = scene.vertices[t.y].position,
                    c = scene.vertices[t.z].position;
    return glm::normalize(glm::cross(b - a, c - a));
}

// One triangle in the z = 0 plane facing +Z, with `material` (if any) as material 0.
GltfBuilder triangleWithMaterial(const std::optional<json>& material) {
    GltfBuilder gltf;
    const int positions = gltf.addPositions({0, 0, 0, 1, 0, 0, 0, 1, 0});
    json primitive = {{"attributes", {{"POSITION", positions}}}};
    if (material) {
        gltf.doc["materials"].push_back(*material);
        primitive["material"] = 0;
    }
    gltf.addNode({{"mesh", gltf.addMesh(primitive, "Tri")}});
    return gltf;
}

}  // namespace

// ---- the assimp corpus ----------------------------------------------------------------

TEST(GltfCorpus, BrokenFilesFailWithOneLineNamingTheFile) {
    SKIP_WITHOUT_CORPUS();
    const std::map<std::string, std::string> mustFail = {
        {"MissingBin/BoxTextured.gltf", "BoxTextured0.bin"},
        {"IndexOutOfRange/IndexOutOfRange.gltf", "index out of range"},
        {"IndexOutOfRange/AllIndicesOutOfRange.gltf", "index out of range"},
        {"wrongTypes/badArray.gltf", "meshes[0].primitives must be an array"},
        {"wrongTypes/badExtension.gltf", "KHR_texture_transform must be an object"},
        {"wrongTypes/badNumber.gltf", "normalTexture"},
        {"wrongTypes/badObject.gltf", "pbrMetallicRoughness must be an object"},
        {"wrongTypes/badString.gltf", "scenes[0].name must be a string"},
        {"wrongTypes/badUint.gltf", "baseColorTexture.index must be a non-negative integer"},
        {"IncorrectVertexArrays/Cube.gltf", "TruncatedCube"},
        {"SchemaFailures/sceneWrongType.gltf", "scene must be a non-negative integer"},
        {"RecursiveNodes/RecursiveNodes.gltf", "recursive"},
        {"TestNoRootNode/NoScene.gltf", "scene 0 does not exist"},
        {"TestNoRootNode/SceneWithoutNodes.gltf", "no triangle geometry"},
        {"BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb", "not finite"},
        {"draco/2CylinderEngine.gltf", "requires extension KHR_draco_mesh_compression"},
        {"BoxTextured-glTF-techniqueWebGL/BoxTextured.gltf", "requires extension KHR_technique_webgl"},
    };
    for (const auto& [file, expected] : mustFail) {
        SCOPED_TRACE(file);
        expectLoadFails(kCorpus / file, expected);
    }
}

TEST(GltfCorpus, PrimitiveModes) {
    SKIP_WITHOUT_CORPUS();
    const fs::path dir = kCorpus / "glTF-Asset-Generator/Mesh_PrimitiveMode";
    // Points and lines only: nothing to render.
    for (const char* file : {"00", "01", "02", "03", "07", "08", "09", "10"}) {
        SCOPED_TRACE(file);
        expectLoadFails(dir / ("Mesh_PrimitiveMode_" + std::string(file) + ".gltf"), "no triangle geometry");
    }
    // Triangles, strips and fans, indexed or not: the same front-facing unit square.
    for (const char* file : {"04", "05", "06", "11", "12", "13", "14", "15"}) {
        SCOPED_TRACE(file);
        const Scene scene = Scene::load(dir / ("Mesh_PrimitiveMode_" + std::string(file) + ".gltf"));
        ASSERT_EQ(scene.triangles.size(), 2u);
        for (std::size_t t = 0; t < 2; ++t) EXPECT_GT(geometricNormal(scene, t).z, 0.99f);
        EXPECT_NEAR(scene.bounds.extent().x, 1.0f, 1e-6f);
        EXPECT_NEAR(scene.bounds.extent().y, 1.0f, 1e-6f);
    }
}

TEST(GltfCorpus, BoxTexturedInAllThreeContainers) {
    SKIP_WITHOUT_CORPUS();
    std::vector<Scene> scenes;
    for (const char* file : {"BoxTextured-glTF/BoxTextured.gltf", "BoxTextured-glTF-Binary/BoxTextured.glb",
                             "BoxTextured-glTF-Embedded/BoxTextured.gltf"}) {
        SCOPED_TRACE(file);
        scenes.push_back(Scene::load(kCorpus / file));
        const Scene& scene = scenes.back();
        EXPECT_EQ(scene.name, "BoxTextured" + fs::path(file).extension().string());
        EXPECT_EQ(scene.vertices.size(), 24u);
        EXPECT_EQ(scene.triangles.size(), 12u);
        EXPECT_EQ(scene.triangleMaterial.size(), 12u);
        ASSERT_EQ(scene.materials.size(), 1u);
        ASSERT_EQ(scene.textures.size(), 1u);
        const huygens::Material& material = scene.materials[0];
        EXPECT_EQ(material.baseColorTexture.index, 0);
        EXPECT_FLOAT_EQ(material.metallicFactor, 0.0f);
        const huygens::Texture& texture = scene.textures[0];
        EXPECT_EQ(texture.width, 211);
        EXPECT_EQ(texture.height, 211);
        ASSERT_EQ(texture.rgba8.size(), 211u * 211u * 4u);
        std::set<std::uint8_t> reds;
        for (std::size_t i = 0; i < texture.rgba8.size(); i += 4) reds.insert(texture.rgba8[i]);
        EXPECT_GT(reds.size(), 10u) << "the logo is not one flat colour";
        for (const auto& v : scene.vertices) EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-5f);
        EXPECT_NEAR(scene.bounds.extent().x, 1.0f, 1e-5f);
    }
    EXPECT_EQ(scenes[0].textures[0].rgba8, scenes[1].textures[0].rgba8);
    EXPECT_EQ(scenes[0].textures[0].rgba8, scenes[2].textures[0].rgba8);
}

TEST(GltfCorpus, OtherGoodFilesLoad) {
    SKIP_WITHOUT_CORPUS();
    struct Expected {
        const char* file;
        std::size_t minTriangles;
        const char* warning;  // nullptr: none in particular
    };
    const Expected files[] = {
        {"2CylinderEngine-glTF-Binary/2CylinderEngine.glb", 100000, "zero-area triangles"},
        {"BoxBadNormals-glTF-Binary/BoxBadNormals.glb", 12, "invalid normals replaced"},
        {"BoxTexcoords-glTF/boxTexcoords.gltf", 12, nullptr},  // TEXCOORD_1: read (GltfCorpus.SecondUvSet)
        {"BoxTextured-glTF-pbrSpecularGlossiness/BoxTextured.gltf", 12,
         "KHR_materials_pbrSpecularGlossiness is not supported"},
        {"ClearCoat-glTF/ClearCoatTest.gltf", 1000, nullptr},  // KHR_materials_clearcoat: read
        {"glTF-Sample-Models/AnimatedMorphCube-glTF/AnimatedMorphCube.gltf", 12, "morph targets ignored"},
        {"issue_3269/texcoord_crash.gltf", 10, nullptr},
        {"simple_skin/simple_skin.gltf", 8, "skin ignored"},
        {"textureTransform/TextureTransformTest.gltf", 24, nullptr},  // KHR_texture_transform: read
    };
    for (const Expected& expected : files) {
        SCOPED_TRACE(expected.file);
        const Scene scene = Scene::load(kCorpus / expected.file);
        EXPECT_GE(scene.triangles.size(), expected.minTriangles);
        EXPECT_EQ(scene.triangleMaterial.size(), scene.triangles.size());
        EXPECT_FALSE(scene.materials.empty());
        EXPECT_FALSE(scene.bounds.empty());
        for (const auto& warning : scene.warnings) EXPECT_EQ(warning.find('\n'), std::string::npos);
        if (expected.warning) {
            EXPECT_TRUE(hasWarning(scene, expected.warning)) << expected.warning;
        }
        for (const auto& t : scene.triangles)
            for (std::uint32_t v : {t.x, t.y, t.z}) ASSERT_LT(v, scene.vertices.size());
    }
}

TEST(GltfCorpus, SecondUvSet) {
    SKIP_WITHOUT_CORPUS();
    const Scene scene = Scene::load(kCorpus / "BoxTexcoords-glTF/boxTexcoords.gltf");
    EXPECT_EQ(scene.materials[0].baseColorTexture.texCoord, 0);
    EXPECT_EQ(scene.materials[0].metallicRoughnessTexture.texCoord, 1);
    bool differ = false;  // the file's two sets are not copies of each other
    for (const huygens::Vertex& v : scene.vertices) differ = differ || v.uv != v.uv1;
    EXPECT_TRUE(differ);
    EXPECT_TRUE(scene.warnings.empty()) << scene.warnings.front();
}

TEST(GltfCorpus, CamerasWithoutDefaultScene) {
    SKIP_WITHOUT_CORPUS();
    const Scene scene = Scene::load(kCorpus / "cameras/Cameras.gltf");
    EXPECT_EQ(scene.triangles.size(), 2u);
    ASSERT_EQ(scene.materials.size(), 1u);  // the default material
    EXPECT_FLOAT_EQ(scene.materials[0].metallicFactor, 0.0f);
    ASSERT_EQ(scene.cameras.size(), 2u);
    EXPECT_TRUE(scene.warnings.empty()) << scene.warnings.front();
    const huygens::Camera& orthographic = scene.cameras[1];
    EXPECT_EQ(orthographic.projection, huygens::Projection::Orthographic);
    EXPECT_FLOAT_EQ(orthographic.ymag, 1.0f);
    EXPECT_FLOAT_EQ(orthographic.aspectRatio, 1.0f);
    EXPECT_FLOAT_EQ(orthographic.znear, 0.01f);
    EXPECT_FLOAT_EQ(orthographic.zfar, 100.0f);
    const huygens::Camera& camera = scene.cameras[0];
    EXPECT_EQ(camera.projection, huygens::Projection::Perspective);
    EXPECT_EQ(camera.name, "camera 0");
    EXPECT_FLOAT_EQ(camera.yfov, 0.7f);
    EXPECT_FLOAT_EQ(camera.aspectRatio, 1.0f);
    EXPECT_FLOAT_EQ(camera.znear, 0.01f);
    EXPECT_FLOAT_EQ(camera.zfar, 100.0f);
    EXPECT_NEAR(camera.worldFromCamera[3].x, 0.5f, 1e-6f);
    EXPECT_NEAR(camera.worldFromCamera[3].z, 3.0f, 1e-6f);
    EXPECT_EQ(scene.selectCamera(std::nullopt, 1.0f).name, "camera 0");
    EXPECT_EQ(scene.selectCamera("0", 1.0f).name, "camera 0");
}

TEST_F(GltfFileTest, InvalidOrthographicCamerasAreSkipped) {
    GltfBuilder gltf = triangleWithMaterial(std::nullopt);
    gltf.doc["cameras"] = {
        {{"type", "orthographic"}, {"orthographic", {{"xmag", 2.0}, {"ymag", 0.0}, {"znear", 0.0}, {"zfar", 10.0}}}},
        {{"type", "orthographic"}, {"orthographic", {{"xmag", 1.0}, {"ymag", 1.0}, {"znear", 5.0}, {"zfar", 1.0}}}},
        {{"name", "wide"},
         {"type", "orthographic"},
         {"orthographic", {{"xmag", 3.0}, {"ymag", 1.5}, {"znear", 0.0}, {"zfar", 10.0}}}}};
    for (int c = 0; c < 3; ++c) gltf.addNode({{"camera", c}, {"translation", {0, 0, 2}}});
    const Scene scene = loadBuilt(gltf);
    ASSERT_EQ(scene.cameras.size(), 1u);
    EXPECT_EQ(scene.cameras[0].name, "wide");
    EXPECT_FLOAT_EQ(scene.cameras[0].ymag, 1.5f);
    EXPECT_FLOAT_EQ(scene.cameras[0].aspectRatio, 2.0f);
    EXPECT_TRUE(hasWarning(scene, "camera 0: invalid orthographic parameters, skipped"));
    EXPECT_TRUE(hasWarning(scene, "camera 1: invalid orthographic parameters, skipped"));
}

// ---- files that do not get as far as glTF ---------------------------------------------

TEST_F(GltfFileTest, MissingDirectoryBadJsonEmptyAndFakeGlb) {
    expectLoadFails(file("does-not-exist.gltf"), "file not found");
    fs::create_directories(file("folder.gltf"));
    expectLoadFails(file("folder.gltf"), "directory");
    std::ofstream(file("bad.gltf")) << "{\n  \"asset\": {\"version\": \"2.0\"},\n  oops\n}\n";
    expectLoadFails(file("bad.gltf"), "invalid JSON");
    std::ofstream(file("empty.gltf")).flush();
    expectLoadFails(file("empty.gltf"), "empty");
    std::ofstream(file("fake.glb")) << "{\"asset\": {\"version\": \"2.0\"}}";
    expectLoadFails(file("fake.glb"), "magic");
    std::ofstream(file("noasset.gltf")) << "{\"scenes\": []}";
    expectLoadFails(file("noasset.gltf"), "asset is required");
    // A GLB header that promises more bytes than the file has.
    const unsigned char header[20] = {'g', 'l', 'T', 'F', 2, 0, 0, 0, 0xe8, 3, 0, 0, 0, 0, 0, 0, 'J', 'S', 'O', 'N'};
    std::ofstream(file("short.glb"), std::ios::binary).write(reinterpret_cast<const char*>(header), sizeof header);
    expectLoadFails(file("short.glb"), "invalid GLB");
    if (::geteuid() != 0) {  // root reads anything
        std::ofstream(file("locked.gltf")) << "{}";
        fs::permissions(file("locked.gltf"), fs::perms::none);
        expectLoadFails(file("locked.gltf"), "cannot open");
    }
}

// Hostile files: a device or FIFO would be read forever, deep nesting would overflow a
// recursive parser's stack; both are refused before anything is parsed.
TEST_F(GltfFileTest, DevicesFifosAndDeepNestingAreRefused) {
    if (fs::exists("/dev/zero")) expectLoadFails("/dev/zero", "is not a regular file");
    ASSERT_EQ(::mkfifo(file("pipe.gltf").c_str(), 0600), 0);
    expectLoadFails(file("pipe.gltf"), "is not a regular file");

    auto nested = [](int depth) {
        return "{\"asset\": {\"version\": \"2.0\"}, \"extras\": " + std::string(depth, '[') + std::string(depth, ']') +
               "}";
    };
    std::ofstream(file("deep.gltf")) << nested(15000);  // 30 KB
    expectLoadFails(file("deep.gltf"), "JSON nests 15001 levels deep; at most 128");
    // A material's extras 100 levels deep (the file 103) are within the bound.
    json deepExtras = json::array();
    for (int level = 1; level < 100; ++level) deepExtras = json::array({deepExtras});
    GltfBuilder deep = triangleWithMaterial(json{{"name", "Deep"}, {"extras", deepExtras}});
    EXPECT_NO_THROW(loadBuilt(deep));
}

TEST(JsonNesting, CountsBracketsOutsideStrings) {
    EXPECT_EQ(huygens::detail::jsonNestingDepth(R"({"a": "[[[\"{", "b": [1, [2]]})"), 3u);
    EXPECT_EQ(huygens::detail::jsonNestingDepth("[]"), 1u);
    EXPECT_EQ(huygens::detail::jsonNestingDepth("\"no brackets\""), 0u);
    EXPECT_EQ(huygens::detail::jsonNestingDepth("]]]"), 0u);
}

// ---- materials, lights, cameras and geometry from small written files ----------------

TEST_F(GltfFileTest, IridescenceBothIorSpellingsAndDefaults) {
    GltfBuilder gltf = triangleWithMaterial(json{{"name", "Film"},
                                                 {"extensions",
                                                  {{"KHR_materials_iridescence",
                                                    {{"iridescenceFactor", 0.8},
                                                     {"iridescenceIor", 1.7},
                                                     {"iridescenceThicknessMinimum", 50},
                                                     {"iridescenceThicknessMaximum", 500}}}}}});
    Scene scene = loadBuilt(gltf, "ior.gltf");
    ASSERT_EQ(scene.materials.size(), 1u);
    const huygens::ThinFilm& film = scene.materials[0].thinFilm;
    EXPECT_FLOAT_EQ(film.factor, 0.8f);
    EXPECT_FLOAT_EQ(film.ior, 1.7f);
    EXPECT_FLOAT_EQ(film.thicknessMin_nm, 50.0f);
    EXPECT_FLOAT_EQ(film.thicknessMax_nm, 500.0f);
    EXPECT_FALSE(film.texture.valid());

    GltfBuilder upper = triangleWithMaterial(
        json{{"extensions", {{"KHR_materials_iridescence", {{"iridescenceFactor", 1.0}, {"iridescenceIOR", 1.9}}}}}});
    scene = loadBuilt(upper, "IOR.gltf");
    EXPECT_FLOAT_EQ(scene.materials[0].thinFilm.ior, 1.9f);
    EXPECT_FLOAT_EQ(scene.materials[0].thinFilm.thicknessMin_nm, 100.0f);
    EXPECT_FLOAT_EQ(scene.materials[0].thinFilm.thicknessMax_nm, 400.0f);

    GltfBuilder defaults = triangleWithMaterial(json{{"extensions", {{"KHR_materials_iridescence", json::object()}}}});
    scene = loadBuilt(defaults, "defaults.gltf");
    EXPECT_FLOAT_EQ(scene.materials[0].thinFilm.factor, 0.0f);
    EXPECT_FLOAT_EQ(scene.materials[0].thinFilm.ior, 1.3f);

    GltfBuilder wrong =
        triangleWithMaterial(json{{"extensions", {{"KHR_materials_iridescence", {{"iridescenceIor", "high"}}}}}});
    wrong.write(file("wrong.gltf"));
    expectLoadFails(file("wrong.gltf"), "iridescenceIor must be a number");

    GltfBuilder outOfRange =
        triangleWithMaterial(json{{"extensions", {{"KHR_materials_specular", {{"specularFactor", 1.5}}}}}});
    outOfRange.write(file("specular.gltf"));
    expectLoadFails(file("specular.gltf"), "specularFactor must be in [0, 1]");

    GltfBuilder negative =
        triangleWithMaterial(json{{"extensions", {{"KHR_materials_dispersion", {{"dispersion", -0.5}}}}}});
    negative.write(file("dispersion.gltf"));
    expectLoadFails(file("dispersion.gltf"), "dispersion must be >= 0");
}

TEST_F(GltfFileTest, EveryMaterialField) {
    GltfBuilder gltf = triangleWithMaterial(
        json{{"name", "Glass"},
             {"doubleSided", true},
             {"emissiveFactor", {0.5, 0.25, 0}},
             {"pbrMetallicRoughness",
              {{"baseColorFactor", {0.1, 0.2, 0.3, 0.4}}, {"metallicFactor", 0.25}, {"roughnessFactor", 0.75}}},
             {"extensions",
              {{"KHR_materials_emissive_strength", {{"emissiveStrength", 8}}},
               {"KHR_materials_ior", {{"ior", 1.33}}},
               {"KHR_materials_specular", {{"specularFactor", 0.5}}},
               {"KHR_materials_transmission", {{"transmissionFactor", 0.9}}},
               {"KHR_materials_dispersion", {{"dispersion", 0.33}}}}},
             {"extras",
              {{"tag", "line1\nline2 \"q\""},
               {"n", 1.5},
               {"list", {1, true, "x"}},
               {"huygens", {{"metal", "silver"}, {"grating", {{"pitch_um", 0.8}, {"orders", 2}}}}}}}});
    const Scene scene = loadBuilt(gltf);
    ASSERT_EQ(scene.materials.size(), 1u);
    const huygens::Material& m = scene.materials[0];
    EXPECT_EQ(m.name, "Glass");
    EXPECT_TRUE(m.doubleSided);
    EXPECT_EQ(m.baseColorFactor, glm::vec4(0.1f, 0.2f, 0.3f, 0.4f));
    EXPECT_FLOAT_EQ(m.metallicFactor, 0.25f);
    EXPECT_FLOAT_EQ(m.roughnessFactor, 0.75f);
    EXPECT_EQ(m.emissiveFactor, glm::vec3(0.5f, 0.25f, 0.0f));
    EXPECT_FLOAT_EQ(m.emissiveStrength, 8.0f);
    EXPECT_FLOAT_EQ(m.ior, 1.33f);
    EXPECT_FLOAT_EQ(m.specularFactor, 0.5f);
    EXPECT_FLOAT_EQ(m.transmissionFactor, 0.9f);
    EXPECT_FLOAT_EQ(m.dispersion, 0.33f);
    // Other tools' extras are left alone; ours become typed fields.
    EXPECT_EQ(m.metal, huygens::Metal::Silver);
    ASSERT_TRUE(m.grating.has_value());
    EXPECT_FLOAT_EQ(m.grating->pitch_um, 0.8f);
    EXPECT_EQ(m.grating->orders, 2u);
    // The one triangle (area 1/2) is emissive.
    ASSERT_EQ(scene.emissiveTriangles.size(), 1u);
    const float luminance = 0.2126f * 4.0f + 0.7152f * 2.0f;
    EXPECT_NEAR(scene.emissivePowerTotal, luminance * 0.5f * std::numbers::pi_v<float>, 1e-4f);
}

TEST_F(GltfFileTest, DefaultMaterialAndGeneratedNormals) {
    GltfBuilder gltf = triangleWithMaterial(std::nullopt);
    const Scene scene = loadBuilt(gltf);
    ASSERT_EQ(scene.materials.size(), 1u);
    const huygens::Material& m = scene.materials[0];
    EXPECT_EQ(m.baseColorFactor, glm::vec4(1.0f));
    EXPECT_FLOAT_EQ(m.metallicFactor, 0.0f);
    EXPECT_FLOAT_EQ(m.roughnessFactor, 1.0f);
    EXPECT_FLOAT_EQ(m.specularFactor, 1.0f);  // glTF's default: a specular coat
    EXPECT_EQ(scene.triangleMaterial, std::vector<std::uint32_t>{0});
    for (const auto& v : scene.vertices) EXPECT_NEAR(v.normal.z, 1.0f, 1e-6f);
}

TEST_F(GltfFileTest, MirroringNodeKeepsNormalsAndWindingAgreeing) {
    GltfBuilder gltf;
    const int positions = gltf.addPositions({0, 0, 0, 1, 0, 0, 0, 1, 0});
    const int normals = gltf.addAccessor(std::vector<float>{0, 0, 1, 0, 0, 1, 0, 0, 1}, 5126, 3, "VEC3");
    const int mesh = gltf.addMesh({{"attributes", {{"POSITION", positions}, {"NORMAL", normals}}}});
    gltf.addNode({{"mesh", mesh}, {"scale", {1, 1, -1}}, {"translation", {0, 0, 2}}});
    const Scene scene = loadBuilt(gltf);
    ASSERT_EQ(scene.triangles.size(), 1u);
    EXPECT_NEAR(scene.vertices[0].normal.z, -1.0f, 1e-6f);   // inverse transpose of the scale
    EXPECT_NEAR(geometricNormal(scene, 0).z, -1.0f, 1e-6f);  // winding flipped to match
    EXPECT_NEAR(scene.vertices[0].position.z, 2.0f, 1e-6f);
}

TEST_F(GltfFileTest, UnsupportedModeIsAWarning) {
    GltfBuilder gltf;
    const int positions = gltf.addPositions({0, 0, 0, 1, 0, 0, 0, 1, 0});
    gltf.doc["meshes"].push_back(
        {{"name", "M"},
         {"primitives",
          {{{"attributes", {{"POSITION", positions}}}}, {{"attributes", {{"POSITION", positions}}}, {"mode", 0}}}}});
    gltf.addNode({{"mesh", 0}});
    const Scene scene = loadBuilt(gltf);
    EXPECT_EQ(scene.triangles.size(), 1u);
    EXPECT_TRUE(hasWarning(scene, "mesh 'M' primitive 1: mode 0 not supported, skipped"));
}

TEST_F(GltfFileTest, NodeThatIsItsOwnChild) {
    GltfBuilder gltf = triangleWithMaterial(std::nullopt);
    gltf.doc["nodes"][0]["children"] = {0};
    gltf.write(file("self.gltf"));
    expectLoadFails(file("self.gltf"), "recursive");

    // 0 -> 1 -> 0 without scenes: no node is a root.
    GltfBuilder noScenes = triangleWithMaterial(std::nullopt);
    noScenes.addNode({{"children", {0}}});
    noScenes.doc["nodes"][0]["children"] = {1};
    noScenes.write(file("cycle.gltf"), false);
    expectLoadFails(file("cycle.gltf"), "no root node: it is recursive");
}

TEST_F(GltfFileTest, RootNodesWithoutScenes) {
    GltfBuilder gltf = triangleWithMaterial(std::nullopt);
    gltf.addNode({{"children", {0}}, {"translation", {0, 0, 5}}});  // node 1 is the root
    gltf.write(file("noscene.gltf"), false);
    const Scene scene = Scene::load(file("noscene.gltf"));
    ASSERT_EQ(scene.triangles.size(), 1u);  // once, through its parent
    EXPECT_NEAR(scene.bounds.min.z, 5.0f, 1e-6f);
}

TEST_F(GltfFileTest, PunctualLightsFromNodes) {
    GltfBuilder gltf = triangleWithMaterial(std::nullopt);
    gltf.doc["extensionsUsed"] = {"KHR_lights_punctual"};
    gltf.doc["extensions"]["KHR_lights_punctual"]["lights"] = {
        {{"type", "spot"},
         {"name", "Spot"},
         {"color", {1, 0.5, 0.25}},
         {"intensity", 20},
         {"spot", {{"innerConeAngle", 0.1}, {"outerConeAngle", 0.5}}}},
        {{"type", "directional"}, {"intensity", 3}}};
    const double s = std::sqrt(0.5);  // 90 degrees about +X: local -Z becomes world +Y
    gltf.addNode({{"translation", {1, 2, 3}},
                  {"rotation", {s, 0, 0, s}},
                  {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
    gltf.addNode({{"extensions", {{"KHR_lights_punctual", {{"light", 1}}}}}});
    const Scene scene = loadBuilt(gltf);
    ASSERT_EQ(scene.lights.size(), 2u);
    const huygens::PunctualLight& spot = scene.lights[0];
    EXPECT_EQ(spot.name, "Spot");
    EXPECT_EQ(spot.type, huygens::LightType::Spot);
    EXPECT_EQ(spot.color, glm::vec3(1.0f, 0.5f, 0.25f));
    EXPECT_FLOAT_EQ(spot.intensity, 20.0f);
    EXPECT_FLOAT_EQ(spot.innerConeAngle, 0.1f);
    EXPECT_FLOAT_EQ(spot.outerConeAngle, 0.5f);
    EXPECT_NEAR(glm::distance(spot.position, glm::vec3(1, 2, 3)), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::distance(spot.direction, glm::vec3(0, 1, 0)), 0.0f, 1e-6f);
    EXPECT_EQ(scene.lights[1].type, huygens::LightType::Directional);
    EXPECT_EQ(scene.lights[1].name, "light 1");
    EXPECT_NEAR(glm::distance(scene.lights[1].direction, glm::vec3(0, 0, -1)), 0.0f, 1e-6f);
}

TEST_F(GltfFileTest, ScaledCameraIsOrthonormalized) {
    GltfBuilder gltf = triangleWithMaterial(std::nullopt);
    gltf.doc["cameras"] = {
        {{"type", "perspective"}, {"name", "Main"}, {"perspective", {{"yfov", 0.5}, {"znear", 0.1}}}}};
    gltf.addNode({{"camera", 0}, {"scale", {2, 3, 4}}, {"translation", {0, 0, 10}}});
    const Scene scene = loadBuilt(gltf);
    ASSERT_EQ(scene.cameras.size(), 1u);
    const glm::mat4& m = scene.cameras[0].worldFromCamera;
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(glm::length(glm::vec3(m[i])), 1.0f, 1e-6f);
    EXPECT_NEAR(glm::determinant(glm::mat3(m)), 1.0f, 1e-6f);
    EXPECT_EQ(glm::vec3(m[3]), glm::vec3(0, 0, 10));
    EXPECT_FLOAT_EQ(scene.cameras[0].zfar, 0.0f);  // infinite
    EXPECT_EQ(scene.selectCamera("Main", 1.0f).name, "Main");
}

TEST_F(GltfFileTest, ExtensionTexturesDecodedOnceEachAsRgba8) {
    // 2x1 PNGs: RGBA8 (255,0,0,255) (0,128,255,64); 16-bit grey 0x1234 0xABCD.
    const std::string rgba8Png =
        "iVBORw0KGgoAAAANSUhEUgAAAAIAAAABCAYAAAD0In+KAAAAEUlEQVR4nGP4z8Dwn6HhvwMAELoDvkeW"
        "IKAAAAAASUVORK5CYII=";
    const std::string grey16Png =
        "iVBORw0KGgoAAAANSUhEUgAAAAIAAAABEAAAAACB2fwVAAAADUlEQVR4nGMQMll9FgADDAG/brnG"
        "XQAAAABJRU5ErkJggg==";
    GltfBuilder gltf =
        triangleWithMaterial(json{{"extensions",
                                   {{"KHR_materials_iridescence",
                                     {{"iridescenceFactor", 1},
                                      {"iridescenceTexture", {{"index", 0}}},
                                      {"iridescenceThicknessTexture", {{"index", 1}}}}},
                                    {"KHR_materials_transmission", {{"transmissionTexture", {{"index", 2}}}}}}}});
    gltf.doc["textures"] = {{{"source", 0}}, {{"source", 1}}, {{"source", 0}}};
    gltf.doc["images"] = {{{"name", "colour"}, {"uri", "data:image/png;base64," + rgba8Png}},
                          {{"name", "thickness"}, {"uri", "data:image/png;base64," + grey16Png}},
                          {{"name", "unused"}, {"uri", "data:image/png;base64," + rgba8Png}}};
    const Scene scene = loadBuilt(gltf);
    ASSERT_EQ(scene.textures.size(), 2u);  // texture 2 shares image 0; image 2 is unused
    const huygens::Material& m = scene.materials[0];
    EXPECT_EQ(m.thinFilm.texture.index, 0);
    EXPECT_EQ(m.transmissionTexture.index, 0);
    EXPECT_EQ(m.thinFilm.thicknessTexture.index, 1);
    EXPECT_EQ(scene.textures[0].name, "colour");
    EXPECT_EQ(scene.textures[0].rgba8, (std::vector<std::uint8_t>{255, 0, 0, 255, 0, 128, 255, 64}));
    EXPECT_EQ(scene.textures[1].width, 2);
    EXPECT_EQ(scene.textures[1].height, 1);
    EXPECT_EQ(scene.textures[1].rgba8,  // high byte, grey expanded, opaque
              (std::vector<std::uint8_t>{0x12, 0x12, 0x12, 255, 0xAB, 0xAB, 0xAB, 255}));
}

// KHR_texture_transform on a core and on an extension textureInfo: offset, rotation,
// scale and the texCoord override; absent, the identity; a malformed one is an error
// naming the slot; a file that requires the extension loads.
TEST_F(GltfFileTest, TextureTransformIsRead) {
    const std::string rgba8Png =
        "iVBORw0KGgoAAAANSUhEUgAAAAIAAAABCAYAAAD0In+KAAAAEUlEQVR4nGP4z8Dwn6HhvwMAELoDvkeW"
        "IKAAAAAASUVORK5CYII=";
    const json transform = {{"KHR_texture_transform", {{"offset", {0.5, -1}}, {"rotation", 1.5}, {"scale", {2, 3}}}}};
    json material;
    material["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 0}, {"extensions", transform}};
    material["emissiveTexture"] = {{"index", 0}};
    material["extensions"]["KHR_materials_transmission"]["transmissionTexture"] = {
        {"index", 0}, {"extensions", {{"KHR_texture_transform", {{"texCoord", 1}}}}}};
    GltfBuilder gltf = triangleWithMaterial(material);
    gltf.doc["textures"] = {{{"source", 0}}};
    gltf.doc["images"] = {{{"uri", "data:image/png;base64," + rgba8Png}}};
    gltf.doc["extensionsUsed"] = {"KHR_texture_transform", "KHR_materials_transmission"};
    gltf.doc["extensionsRequired"] = {"KHR_texture_transform"};
    const Scene scene = loadBuilt(gltf);
    const huygens::Material& m = scene.materials[0];
    EXPECT_EQ(m.baseColorTexture.transform.offset, glm::vec2(0.5f, -1.0f));
    EXPECT_FLOAT_EQ(m.baseColorTexture.transform.rotation, 1.5f);
    EXPECT_EQ(m.baseColorTexture.transform.scale, glm::vec2(2.0f, 3.0f));
    EXPECT_TRUE(m.emissiveTexture.transform.identity());
    EXPECT_EQ(m.transmissionTexture.texCoord, 1);
    EXPECT_TRUE(m.transmissionTexture.transform.identity());

    GltfBuilder bad = gltf;
    bad.doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["extensions"]["KHR_texture_transform"]
           ["scale"] = {1};
    try {
        loadBuilt(bad, "bad.gltf");
        ADD_FAILURE() << "a one-number scale was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("baseColorTexture KHR_texture_transform.scale"), std::string::npos)
            << e.what();
    }
}

TEST_F(GltfFileTest, NormalTextureAndItsScale) {
    const std::string rgba8Png =
        "iVBORw0KGgoAAAANSUhEUgAAAAIAAAABCAYAAAD0In+KAAAAEUlEQVR4nGP4z8Dwn6HhvwMAELoDvkeW"
        "IKAAAAAASUVORK5CYII=";
    GltfBuilder gltf = triangleWithMaterial(json{{"normalTexture", {{"index", 0}, {"scale", 0.5}}}});
    gltf.doc["textures"] = {{{"source", 0}}};
    gltf.doc["images"] = {{{"name", "normals"}, {"uri", "data:image/png;base64," + rgba8Png}}};
    const Scene scene = loadBuilt(gltf);
    EXPECT_EQ(scene.materials[0].normalTexture.index, 0);
    EXPECT_FLOAT_EQ(scene.materials[0].normalScale, 0.5f);
    // Without "scale", glTF's default 1.
    GltfBuilder plain = triangleWithMaterial(json{{"normalTexture", {{"index", 0}}}});
    plain.doc["textures"] = gltf.doc["textures"];
    plain.doc["images"] = gltf.doc["images"];
    EXPECT_FLOAT_EQ(loadBuilt(plain).materials[0].normalScale, 1.0f);
}

TEST_F(GltfFileTest, EmissiveTextureWithItsFactorAndStrength) {
    const std::string rgba8Png =
        "iVBORw0KGgoAAAANSUhEUgAAAAIAAAABCAYAAAD0In+KAAAAEUlEQVR4nGP4z8Dwn6HhvwMAELoDvkeW"
        "IKAAAAAASUVORK5CYII=";
    GltfBuilder gltf =
        triangleWithMaterial(json{{"emissiveFactor", {1.0, 0.5, 0.25}},
                                  {"emissiveTexture", {{"index", 0}}},
                                  {"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", 4.0}}}}}});
    gltf.doc["extensionsUsed"] = {"KHR_materials_emissive_strength"};
    gltf.doc["textures"] = {{{"source", 0}}};
    gltf.doc["images"] = {{{"name", "glow"}, {"uri", "data:image/png;base64," + rgba8Png}}};
    const Scene scene = loadBuilt(gltf);
    EXPECT_EQ(scene.materials[0].emissiveTexture.index, 0);
    EXPECT_EQ(scene.materials[0].emission(), glm::vec3(4.0f, 2.0f, 1.0f));
    EXPECT_EQ(scene.textures[0].width, 2);
}

TEST_F(GltfFileTest, TransmissionTextureIsLoaded) {
    const std::string rgba8Png =
        "iVBORw0KGgoAAAANSUhEUgAAAAIAAAABCAYAAAD0In+KAAAAEUlEQVR4nGP4z8Dwn6HhvwMAELoDvkeW"
        "IKAAAAAASUVORK5CYII=";
    GltfBuilder gltf = triangleWithMaterial(json{
        {"name", "Frosted"},
        {"extensions",
         {{"KHR_materials_transmission", {{"transmissionFactor", 1.0}, {"transmissionTexture", {{"index", 0}}}}}}}});
    gltf.doc["extensionsUsed"] = {"KHR_materials_transmission"};
    gltf.doc["textures"] = {{{"source", 0}}};
    gltf.doc["images"] = {{{"name", "mask"}, {"uri", "data:image/png;base64," + rgba8Png}}};
    const Scene scene = loadBuilt(gltf);
    EXPECT_EQ(scene.materials[0].transmissionTexture.index, 0);
    EXPECT_TRUE(scene.warnings.empty()) << scene.warnings.front();
}

TEST_F(GltfFileTest, MissingImageIsAWarningNotAFailure) {
    GltfBuilder gltf = triangleWithMaterial(
        json{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}, {"emissiveTexture", {{"index", 1}}}});
    gltf.doc["textures"] = {{{"source", 0}}, {{"source", 2}}};
    gltf.doc["images"] = {{{"uri", "nowhere.png"}},
                          {{"uri", "unused.png"}},
                          {{"name", "garbage"}, {"uri", "data:image/png;base64,AAECAwQFBgc="}}};
    const Scene scene = loadBuilt(gltf);
    EXPECT_FALSE(scene.materials[0].baseColorTexture.valid());
    EXPECT_FALSE(scene.materials[0].emissiveTexture.valid());
    EXPECT_TRUE(scene.textures.empty());
    EXPECT_TRUE(hasWarning(scene, "image 0 'nowhere.png' could not be read"));
    EXPECT_TRUE(hasWarning(scene, "image 2 'garbage' could not be decoded"));
}

TEST_F(GltfFileTest, MalformedAccessorsAreErrors) {
    {  // POSITION must be float or a KHR_mesh_quantization 8/16-bit integer
        GltfBuilder gltf;
        const int positions = gltf.addAccessor(std::vector<std::uint32_t>(9, 1), 5125, 3, "VEC3");
        gltf.addNode({{"mesh", gltf.addMesh({{"attributes", {{"POSITION", positions}}}}, "Q")}});
        gltf.write(file("uint.gltf"));
        expectLoadFails(file("uint.gltf"),
                        "mesh 'Q' primitive 0 POSITION: accessor must be float or (byte/short, normalized or not), "
                        "not unsigned int");
    }
    {  // more elements than the bufferView holds
        GltfBuilder gltf;
        const int positions = gltf.addPositions({0, 0, 0, 1, 0, 0, 0, 1, 0});
        gltf.doc["accessors"][positions]["count"] = 6;
        gltf.addNode({{"mesh", gltf.addMesh({{"attributes", {{"POSITION", positions}}}})}});
        gltf.write(file("overrun.gltf"));
        expectLoadFails(file("overrun.gltf"), "does not fit in bufferView 0");
    }
    {  // sparse accessors are rejected
        GltfBuilder gltf;
        const int positions = gltf.addPositions({0, 0, 0, 1, 0, 0, 0, 1, 0});
        gltf.doc["accessors"][positions]["sparse"] = {
            {"count", 1}, {"indices", {{"bufferView", 0}, {"componentType", 5125}}}, {"values", {{"bufferView", 0}}}};
        gltf.addNode({{"mesh", gltf.addMesh({{"attributes", {{"POSITION", positions}}}})}});
        gltf.write(file("sparse.gltf"));
        expectLoadFails(file("sparse.gltf"), "sparse");
    }
    {  // accessor index out of range
        GltfBuilder gltf;
        gltf.addPositions({0, 0, 0, 1, 0, 0, 0, 1, 0});
        gltf.addNode({{"mesh", gltf.addMesh({{"attributes", {{"POSITION", 7}}}})}});
        gltf.write(file("noaccessor.gltf"));
        expectLoadFails(file("noaccessor.gltf"), "accessor 7");
    }
}

// ---- scenes made elsewhere (HUYGENS_SHARED_SCENES_DIR, when present) -----------------

// GlamVelvetSofa requires KHR_texture_transform: it loads, with its transforms.
TEST(GltfSharedScenes, SofaThatRequiresTextureTransformLoads) {
    SKIP_WITHOUT_SHARED(dir);
    const Scene scene = Scene::load(*dir / "GlamVelvetSofa/glTF/GlamVelvetSofa.gltf");
    EXPECT_FALSE(scene.triangles.empty());
    EXPECT_FALSE(scene.lights.empty());
    bool transformed = false;
    for (const huygens::Material& m : scene.materials)
        for (const huygens::TextureRef* ref : {&m.baseColorTexture, &m.normalTexture, &m.metallicRoughnessTexture})
            transformed = transformed || (ref->valid() && !ref->transform.identity());
    EXPECT_TRUE(transformed);
}

TEST(GltfSharedScenes, CornellBoxHasStrongEmitters) {
    SKIP_WITHOUT_SHARED(dir);
    const Scene scene = Scene::load(*dir / "CornellBox_bevy/CornellBox.glb");
    EXPECT_EQ(scene.materials.size(), 5u);
    EXPECT_TRUE(scene.cameras.empty());
    EXPECT_TRUE(scene.lights.empty());
    const huygens::Material& light = scene.materials[0];
    EXPECT_EQ(light.name, "Emitter_Light_temp");
    EXPECT_FLOAT_EQ(light.emissiveStrength, 100.0f);
    EXPECT_EQ(light.emission(), glm::vec3(100.0f));
    ASSERT_FALSE(scene.emissiveTriangles.empty());
    EXPECT_EQ(scene.emissiveAlias.size(), scene.emissiveTriangles.size());
    for (const auto& e : scene.emissiveTriangles) EXPECT_EQ(scene.triangleMaterial[e.triangle], 0u);
    EXPECT_GT(scene.emissivePowerTotal, 0.0f);
}

TEST(GltfSharedScenes, IridescenceMetallicSpheres) {
    SKIP_WITHOUT_SHARED(dir);
    const Scene scene = Scene::load(*dir / "IridescenceMetallicSpheres/glTF/IridescenceMetallicSpheres.gltf");
    ASSERT_EQ(scene.materials.size(), 344u);
    // The file spells the key iridescenceIor; material 1 has 1.17 and a 100 nm maximum.
    const huygens::ThinFilm& film = scene.materials[1].thinFilm;
    EXPECT_FLOAT_EQ(film.factor, 1.0f);
    EXPECT_FLOAT_EQ(film.ior, 1.17f);
    EXPECT_FLOAT_EQ(film.thicknessMax_nm, 100.0f);
    EXPECT_FLOAT_EQ(scene.materials[1].metallicFactor, 1.0f);  // glTF default kept
    EXPECT_FLOAT_EQ(scene.materials[1].roughnessFactor, 0.1f);
    std::set<float> iors;
    for (const auto& m : scene.materials)
        if (m.thinFilm.factor > 0.0f) iors.insert(m.thinFilm.ior);
    EXPECT_GT(iors.size(), 5u);
    EXPECT_FLOAT_EQ(*iors.begin(), 1.0f);
    EXPECT_GT(scene.triangles.size(), 500000u);
    EXPECT_EQ(scene.textures.size(), 1u);
}

// ---- finalize, framingCamera, selectCamera on scenes built in code -------------------

namespace {

// n separate triangles; triangle i has legs of length i+1 and material i % materials.
Scene emissiveScene(const std::vector<glm::vec3>& emissions, std::size_t triangles) {
    Scene scene;
    for (const glm::vec3& e : emissions) {
        huygens::Material m;
        m.emissiveFactor = e;
        m.emissiveStrength = 2.0f;
        scene.materials.push_back(m);
    }
    for (std::size_t i = 0; i < triangles; ++i) {
        const float size = float(i + 1);
        const auto base = std::uint32_t(scene.vertices.size());
        for (glm::vec3 p : {glm::vec3(0, 0, float(i)), glm::vec3(size, 0, float(i)), glm::vec3(0, size, float(i))})
            scene.vertices.push_back({p, {0, 0, 1}, {0, 0}});
        scene.triangles.push_back({base, base + 1, base + 2});
        scene.triangleMaterial.push_back(std::uint32_t(i % emissions.size()));
    }
    scene.finalize();
    return scene;
}

}  // namespace

TEST(SceneFinalize, AliasTableReproducesPowerProportions) {
    const Scene scene = emissiveScene({{1, 1, 1}, {0, 0, 0}, {0.5f, 0.1f, 3}, {10, 0, 0}, {0, 0.01f, 0}}, 23);
    // Material 1 is black: its triangles are not emitters.
    std::size_t expectedEmitters = 0;
    for (std::size_t i = 0; i < 23; ++i) expectedEmitters += (i % 5 != 1);
    ASSERT_EQ(scene.emissiveTriangles.size(), expectedEmitters);
    ASSERT_EQ(scene.emissiveAlias.size(), expectedEmitters);

    double total = 0.0;
    for (const auto& e : scene.emissiveTriangles) {
        const huygens::Material& m = scene.materials[scene.triangleMaterial[e.triangle]];
        const glm::vec3 emission = m.emission();
        const double luminance = 0.2126 * emission.r + 0.7152 * emission.g + 0.0722 * emission.b;
        const double size = double(e.triangle + 1);
        EXPECT_NEAR(e.power, luminance * 0.5 * size * size * std::numbers::pi, 1e-4 * e.power);
        total += e.power;
    }
    EXPECT_NEAR(scene.emissivePowerTotal, total, 1e-5 * total);

    // Exact probability of each slot's entry: (own keep + others' aliases) / n.
    const std::size_t n = scene.emissiveAlias.size();
    std::vector<double> probability(n, 0.0);
    for (std::size_t slot = 0; slot < n; ++slot) {
        const huygens::AliasSlot& s = scene.emissiveAlias[slot];
        ASSERT_GE(s.probability, 0.0f);
        ASSERT_LE(s.probability, 1.0f);
        ASSERT_LT(s.alias, n);
        probability[slot] += s.probability / double(n);
        probability[s.alias] += (1.0 - s.probability) / double(n);
    }
    for (std::size_t i = 0; i < n; ++i)
        EXPECT_NEAR(probability[i], scene.emissiveTriangles[i].power / total, 1e-5) << i;
}

// An emissive texture scales a triangle's share of the light choice by its mean luminance
// over the triangle's UVs, never below 1/100 (a choice probability of 0 where it emits
// would be a bias): a white, a mid-grey (sRGB 188: linear 0.5) and a black triangle.
TEST(SceneFinalize, EmissiveTextureWeighsTheLightChoice) {
    Scene scene = emissiveScene({{1, 1, 1}}, 3);
    scene.materials[0].emissiveTexture.index = 0;
    huygens::Texture texture;
    texture.width = 3;
    texture.height = 1;
    texture.rgba8 = {255, 255, 255, 255, 188, 188, 188, 255, 0, 0, 0, 255};
    scene.textures.push_back(texture);
    // Each triangle maps to a tiny patch at its own texel's centre.
    for (std::size_t i = 0; i < 3; ++i)
        for (std::uint32_t v = 0; v < 3; ++v) scene.vertices[scene.triangles[i][v]].uv = {(i + 0.5f) / 3.0f, 0.5f};
    scene.finalize();
    ASSERT_EQ(scene.emissiveTriangles.size(), 3u);
    // emissiveScene: strength 2, legs i + 1.
    auto untextured = [](std::size_t i) { return 2.0 * 0.5 * double(i + 1) * double(i + 1) * std::numbers::pi; };
    const double grey = std::pow((188.0 / 255.0 + 0.055) / 1.055, 2.4);
    const double expected[] = {1.0, grey, 0.01};
    for (std::size_t i = 0; i < 3; ++i)
        EXPECT_NEAR(scene.emissiveTriangles[i].power, expected[i] * untextured(scene.emissiveTriangles[i].triangle),
                    1e-4 * untextured(i))
            << i;
}

TEST(SceneFinalize, NoEmittersAndRepeatedFinalize) {
    Scene scene = emissiveScene({{0, 0, 0}}, 3);
    EXPECT_TRUE(scene.emissiveTriangles.empty());
    EXPECT_TRUE(scene.emissiveAlias.empty());
    EXPECT_EQ(scene.emissivePowerTotal, 0.0f);
    scene.materials[0].emissiveFactor = glm::vec3(1.0f);
    scene.finalize();
    scene.finalize();  // idempotent
    EXPECT_EQ(scene.emissiveTriangles.size(), 3u);
    EXPECT_EQ(scene.bounds.min, glm::vec3(0, 0, 0));
    EXPECT_EQ(scene.bounds.max, glm::vec3(3, 3, 2));
}

TEST(SceneCameras, FramingCameraSeesEveryBoundsCorner) {
    Scene scene = emissiveScene({{0, 0, 0}}, 1);
    scene.bounds.min = glm::vec3(-3, 1, -20);
    scene.bounds.max = glm::vec3(5, 2, 7);
    for (float aspect : {0.25f, 1.0f, 16.0f / 9.0f, 4.0f}) {
        SCOPED_TRACE(aspect);
        const huygens::Camera camera = scene.framingCamera(aspect);
        EXPECT_NEAR(camera.yfov, 40.0f * std::numbers::pi_v<float> / 180.0f, 1e-6f);
        EXPECT_GT(camera.znear, 0.0f);
        const glm::mat4 cameraFromWorld = glm::inverse(camera.worldFromCamera);
        const float tanHalf = std::tan(0.5f * camera.yfov);
        for (int corner = 0; corner < 8; ++corner) {
            const glm::vec3 p((corner & 1) ? scene.bounds.max.x : scene.bounds.min.x,
                              (corner & 2) ? scene.bounds.max.y : scene.bounds.min.y,
                              (corner & 4) ? scene.bounds.max.z : scene.bounds.min.z);
            const glm::vec3 q = glm::vec3(cameraFromWorld * glm::vec4(p, 1.0f));
            const float depth = -q.z;
            EXPECT_GT(depth, camera.znear);
            EXPECT_LT(depth, camera.zfar);
            EXPECT_LE(std::abs(q.y) / depth, tanHalf * (1 + 1e-5f));
            EXPECT_LE(std::abs(q.x) / depth, tanHalf * aspect * (1 + 1e-5f));
        }
    }
}

TEST(SceneCameras, SelectCameraByNameIndexAndErrors) {
    Scene scene = emissiveScene({{0, 0, 0}}, 1);
    try {
        scene.selectCamera("front", 1.0f);
        ADD_FAILURE() << "no cameras: must throw";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "unknown camera 'front'; the scene has no cameras");
    }
    EXPECT_EQ(scene.selectCamera(std::nullopt, 1.5f).name, scene.framingCamera(1.5f).name);

    huygens::Camera a, b, one;
    a.name = "a";
    b.name = "b";
    one.name = "1";
    scene.cameras = {a, b, one};
    EXPECT_EQ(scene.selectCamera(std::nullopt, 1.0f).name, "a");
    EXPECT_EQ(scene.selectCamera("b", 1.0f).name, "b");
    EXPECT_EQ(scene.selectCamera("2", 1.0f).name, "1");
    EXPECT_EQ(scene.selectCamera("1", 1.0f).name, "1");  // a name wins over an index
    try {
        scene.selectCamera("7", 1.0f);
        ADD_FAILURE() << "must throw";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "unknown camera '7'; the scene has: a, b, 1");
    }
    EXPECT_THROW(scene.selectCamera("", 1.0f), InputError);
    EXPECT_THROW(scene.selectCamera("-1", 1.0f), InputError);
}

TEST(ImageFind, ByFirstChannelName) {
    huygens::Image image;
    image.layers.push_back({{"R", "G", "B", "A"}, {}});
    image.layers.push_back({{"albedo.R", "albedo.G", "albedo.B"}, {}});
    image.layers.push_back({{}, {}});
    EXPECT_EQ(image.find("R"), &image.layers[0]);
    EXPECT_EQ(image.find("albedo.R"), &image.layers[1]);
    EXPECT_EQ(image.find("G"), nullptr);
    EXPECT_EQ(image.find("depth.Z"), nullptr);
}
