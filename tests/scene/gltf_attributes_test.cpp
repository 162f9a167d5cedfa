// Vertex attributes beyond POSITION/NORMAL/TEXCOORD_0: TEXCOORD_1, COLOR_0, TANGENT and
// KHR_mesh_quantization's integer forms, as Scene::load reads them and packScene packs
// them (the render side is in tests/passes/vertex_attributes_test.cpp).
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/packing.hpp>

#include "scene/gpu_scene.hpp"
#include "shared/scene_features.h"
#include "support/gltf_test_file.hpp"

using huygens::Scene;
using huygens::Vertex;
using nlohmann::json;
using namespace huygens::gltf_test;
namespace gpu = huygens::gpu;

namespace {

constexpr int kByte = 5120, kUnsignedByte = 5121, kShort = 5122, kUnsignedShort = 5123, kFloat = 5126;

void expectNear(glm::vec4 actual, glm::vec4 expected, float tolerance = 1e-5f) {
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(actual[i], expected[i], tolerance) << "component " << i;
}

using GltfAttributesTest = GltfFileTest;

}  // namespace

TEST_F(GltfAttributesTest, SecondUvSetAndTheTexturesThatAskForIt) {
    GltfBuilder gltf;
    const std::vector<float> uv1 = {0.25f, 0.5f, 0.75f, 0.5f, 0.25f, 1.0f};
    const int second = gltf.addAccessor(uv1, kFloat, 3, "VEC2");
    const std::string png =
        "iVBORw0KGgoAAAANSUhEUgAAAAIAAAABCAYAAAD0In+KAAAAEUlEQVR4nGP4z8Dwn6HhvwMAELoDvkeW"
        "IKAAAAAASUVORK5CYII=";
    gltf.doc["textures"] = {{{"source", 0}}};
    gltf.doc["images"] = {{{"uri", "data:image/png;base64," + png}}};
    gltf.doc["extensionsUsed"] = {"KHR_texture_transform"};
    gltf.doc["materials"] = {
        {{"pbrMetallicRoughness",
          {{"baseColorTexture", {{"index", 0}, {"texCoord", 1}}},
           {"metallicRoughnessTexture",
            {{"index", 0}, {"extensions", {{"KHR_texture_transform", {{"texCoord", 1}}}}}}}}},
         {"emissiveTexture", {{"index", 0}, {"texCoord", 2}}},
         {"emissiveFactor", {1, 1, 1}}}};
    const int positions = gltf.addPositions({0, 0, 0, 1, 0, 0, 0, 1, 0});
    gltf.addNode({{"mesh", gltf.addMesh({{"attributes", {{"POSITION", positions}, {"TEXCOORD_1", second}}},
                                         {"material", 0}})}});
    const Scene scene = loadBuilt(gltf);
    ASSERT_EQ(scene.vertices.size(), 3u);
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(scene.vertices[i].uv1, glm::vec2(uv1[2 * i], uv1[2 * i + 1]));
        EXPECT_EQ(scene.vertices[i].uv, glm::vec2(0.0f));
    }
    const huygens::Material& m = scene.materials[0];
    EXPECT_EQ(m.baseColorTexture.texCoord, 1);
    EXPECT_EQ(m.metallicRoughnessTexture.texCoord, 1);  // the transform's override
    EXPECT_EQ(m.emissiveTexture.texCoord, 0);           // TEXCOORD_2 is not read
    EXPECT_TRUE(hasWarning(scene, "uses TEXCOORD_2; only TEXCOORD_0 and TEXCOORD_1 are loaded"));

    // One image, two GPU slots: the plain one (unused) and the one that reads TEXCOORD_1.
    const huygens::PackedScene packed = huygens::packScene(scene);
    const gpu::GpuMaterial& g = packed.materials[0];
    EXPECT_EQ(g.baseColorTexture, g.metallicRoughnessTexture);
    EXPECT_EQ(packed.textures.at(g.baseColorTexture).flags, gpu::kTextureTexCoord1);
    EXPECT_EQ(packed.textures.at(g.emissiveTexture).flags, 0u);
    EXPECT_EQ(packed.shading[0].uv1Last, scene.vertices[scene.triangles[0].z].uv1);
}

TEST_F(GltfAttributesTest, VertexColoursInEveryAllowedForm) {
    struct Case {
        const char* name;
        int componentType;
        const char* type;
        std::vector<float> floats;
        std::vector<std::uint8_t> bytes;
        std::vector<std::uint16_t> shorts;
        glm::vec4 first;  // vertex 0 as decoded
    };
    const Case cases[] = {
        {"float VEC3", kFloat, "VEC3", {0.5f, 0.25f, 1.0f, 1, 1, 1, 1, 1, 1}, {}, {}, {0.5f, 0.25f, 1.0f, 1.0f}},
        {"ubyte VEC4", kUnsignedByte, "VEC4", {}, {255, 51, 0, 102, 0, 0, 0, 0, 0, 0, 0, 0}, {},
         {1.0f, 0.2f, 0.0f, 0.4f}},
        {"ushort VEC3", kUnsignedShort, "VEC3", {}, {}, {65535, 0, 13107, 0, 0, 0, 0, 0, 0, 0, 0, 0},
         {1.0f, 0.0f, 0.2f, 1.0f}},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        GltfBuilder gltf;
        int colors = 0;
        if (!c.floats.empty()) colors = gltf.addAccessor(c.floats, c.componentType, 3, c.type);
        if (!c.bytes.empty()) colors = gltf.addAccessor(c.bytes, c.componentType, 3, c.type);
        if (!c.shorts.empty()) colors = gltf.addAccessor(c.shorts, c.componentType, 3, c.type);
        if (c.componentType != kFloat) gltf.doc["accessors"][colors]["normalized"] = true;
        const int positions = gltf.addPositions({0, 0, 0, 1, 0, 0, 0, 1, 0});
        gltf.addNode({{"mesh", gltf.addMesh({{"attributes", {{"POSITION", positions}, {"COLOR_0", colors}}}})}});
        const Scene scene = loadBuilt(gltf);
        expectNear(scene.vertices[0].color, c.first);
        EXPECT_TRUE(scene.warnings.empty()) << scene.warnings.front();
        const huygens::PackedScene packed = huygens::packScene(scene);
        EXPECT_TRUE(packed.features & gpu::kSceneFeatureVertexColors);
    }
}

TEST_F(GltfAttributesTest, WhiteOrAbsentColoursLeaveTheFeatureOff) {
    GltfBuilder gltf;
    const int positions = gltf.addPositions({0, 0, 0, 1, 0, 0, 0, 1, 0});
    gltf.addNode({{"mesh", gltf.addMesh({{"attributes", {{"POSITION", positions}}}})}});
    const Scene scene = loadBuilt(gltf);
    EXPECT_EQ(scene.vertices[0].color, glm::vec4(1.0f));
    EXPECT_FALSE(huygens::packScene(scene).features & gpu::kSceneFeatureVertexColors);
}

TEST_F(GltfAttributesTest, BadColoursAreRefusedOrReplaced) {
    {  // signed bytes are not a colour form
        GltfBuilder gltf;
        const int colors = gltf.addAccessor(std::vector<std::int8_t>(12, 1), kByte, 3, "VEC4");
        gltf.doc["accessors"][colors]["normalized"] = true;
        const int positions = gltf.addPositions({0, 0, 0, 1, 0, 0, 0, 1, 0});
        gltf.addNode({{"mesh", gltf.addMesh({{"attributes", {{"POSITION", positions}, {"COLOR_0", colors}}}}, "C")}});
        gltf.write(file("byte.gltf"));
        expectLoadFails(file("byte.gltf"),
                        "mesh 'C' primitive 0 COLOR_0: accessor must be float or normalized unsigned byte/short, not "
                        "normalized byte");
    }
    {  // a negative colour: white, with a warning
        GltfBuilder gltf;
        const int colors = gltf.addAccessor(std::vector<float>{-1, 0, 0, 1, 1, 1, 1, 1, 1}, kFloat, 3, "VEC3");
        const int positions = gltf.addPositions({0, 0, 0, 1, 0, 0, 0, 1, 0});
        gltf.addNode({{"mesh", gltf.addMesh({{"attributes", {{"POSITION", positions}, {"COLOR_0", colors}}}})}});
        const Scene scene = loadBuilt(gltf);
        EXPECT_EQ(scene.vertices[0].color, glm::vec4(1.0f));
        EXPECT_TRUE(hasWarning(scene, "1 negative or non-finite vertex colours set to white"));
    }
}

TEST_F(GltfAttributesTest, TangentsTurnWithTheNodeAndMirroringFlipsTheirSign) {
    // Tangent +x (w = +1) at every vertex; the node turns +x into +y (90° about +z).
    const std::vector<float> tangents = {1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1};
    for (bool mirrored : {false, true}) {
        SCOPED_TRACE(mirrored ? "mirrored" : "turned");
        GltfBuilder gltf;
        const int tangent = gltf.addAccessor(tangents, kFloat, 3, "VEC4");
        const int positions = gltf.addPositions({0, 0, 0, 1, 0, 0, 0, 1, 0});
        json node = {{"mesh", gltf.addMesh({{"attributes", {{"POSITION", positions}, {"TANGENT", tangent}}}})}};
        if (mirrored)
            node["scale"] = {-1.0, 1.0, 1.0};
        else
            node["rotation"] = {0.0, 0.0, 0.70710678, 0.70710678};
        gltf.addNode(node);
        const Scene scene = loadBuilt(gltf);
        for (const Vertex& v : scene.vertices) {
            if (mirrored)
                expectNear(v.tangent, {-1, 0, 0, -1});
            else
                expectNear(v.tangent, {0, 1, 0, 1});
        }
        const huygens::PackedScene packed = huygens::packScene(scene);
        const std::uint32_t flags = packed.shading[0].flags;
        EXPECT_TRUE(flags & gpu::kShadingHasTangents);
        const std::uint32_t allFlipped = 7u << gpu::kShadingBitangentFlippedShift;
        EXPECT_EQ(flags & allFlipped, mirrored ? allFlipped : 0u);
    }
}

TEST_F(GltfAttributesTest, BadTangentsFallBackToTheUvFrame) {
    GltfBuilder gltf;
    const int tangent = gltf.addAccessor(std::vector<float>{1, 0, 0, 0.5f, 0, 0, 0, 1, 1, 0, 0, 1}, kFloat, 3, "VEC4");
    const int positions = gltf.addPositions({0, 0, 0, 1, 0, 0, 0, 1, 0});
    gltf.addNode({{"mesh", gltf.addMesh({{"attributes", {{"POSITION", positions}, {"TANGENT", tangent}}}})}});
    const Scene scene = loadBuilt(gltf);
    EXPECT_EQ(scene.vertices[0].tangent.w, 0.0f);  // w 0.5
    EXPECT_EQ(scene.vertices[1].tangent.w, 0.0f);  // zero length
    EXPECT_EQ(scene.vertices[2].tangent.w, 1.0f);
    EXPECT_TRUE(hasWarning(scene, "2 invalid tangents"));
    EXPECT_FALSE(huygens::packScene(scene).shading[0].flags & gpu::kShadingHasTangents);
}

// KHR_mesh_quantization: integer positions under a dequantizing node scale, normalized
// byte normals and tangents, signed normalized short texture coordinates.
TEST_F(GltfAttributesTest, QuantizedAttributesDecodeAsTheExtensionDefines) {
    GltfBuilder gltf;
    gltf.doc["extensionsUsed"] = {"KHR_mesh_quantization"};
    gltf.doc["extensionsRequired"] = {"KHR_mesh_quantization"};
    const int positions = gltf.addAccessor(std::vector<std::int16_t>{0, 0, 0, 1000, 0, 0, 0, 1000, 0}, kShort, 3, "VEC3");
    const int normals = gltf.addAccessor(std::vector<std::int8_t>{0, 0, 127, 0, 0, 127, 0, 0, 127}, kByte, 3, "VEC3");
    const int tangents =
        gltf.addAccessor(std::vector<std::int8_t>{127, 0, 0, 127, 127, 0, 0, 127, 127, 0, 0, -128}, kByte, 3, "VEC4");
    const int uvs = gltf.addAccessor(std::vector<std::int16_t>{0, 0, 32767, 0, -32768, 16384}, kShort, 3, "VEC2");
    for (int a : {normals, tangents, uvs}) gltf.doc["accessors"][a]["normalized"] = true;
    gltf.addNode({{"mesh", gltf.addMesh({{"attributes",
                                          {{"POSITION", positions},
                                           {"NORMAL", normals},
                                           {"TANGENT", tangents},
                                           {"TEXCOORD_0", uvs}}}})},
                  {"scale", {0.001, 0.001, 0.001}}});
    const Scene scene = loadBuilt(gltf);
    ASSERT_EQ(scene.triangles.size(), 1u);
    EXPECT_TRUE(scene.warnings.empty()) << scene.warnings.front();
    expectNear(glm::vec4(scene.vertices[1].position, 1), {1, 0, 0, 1});
    expectNear(glm::vec4(scene.vertices[2].position, 1), {0, 1, 0, 1});
    expectNear(glm::vec4(scene.vertices[0].normal, 1), {0, 0, 1, 1});
    expectNear(scene.vertices[2].tangent, {1, 0, 0, -1});  // -128 decodes to -1 (clamped)
    EXPECT_EQ(scene.vertices[1].uv, glm::vec2(1.0f, 0.0f));
    EXPECT_EQ(scene.vertices[2].uv, glm::vec2(-1.0f, 16384.0f / 32767.0f));
}

TEST_F(GltfAttributesTest, FormsNoRuleAllowsAreRefused) {
    struct Case {
        const char* attribute;
        int componentType;
        bool normalized;
        const char* type;
        const char* expected;
    };
    const Case cases[] = {
        {"NORMAL", kByte, false, "VEC3", "NORMAL: accessor must be float or normalized byte/short, not byte"},
        {"NORMAL", kUnsignedByte, true, "VEC3",
         "NORMAL: accessor must be float or normalized byte/short, not normalized unsigned byte"},
        {"TANGENT", kShort, true, "VEC3", "TANGENT: accessor must be VEC4, not VEC3"},
        {"TEXCOORD_0", kFloat, true, "VEC2", "TEXCOORD_0: accessor must be float or (byte/short, normalized or not), "
                                             "not normalized float"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.expected);
        GltfBuilder gltf;
        const int components = std::string(c.type) == "VEC2" ? 2 : std::string(c.type) == "VEC3" ? 3 : 4;
        int accessor = 0;
        if (c.componentType == kFloat)
            accessor = gltf.addAccessor(std::vector<float>(3 * components, 0.5f), c.componentType, 3, c.type);
        else if (c.componentType == kShort)
            accessor = gltf.addAccessor(std::vector<std::int16_t>(3 * components, 1), c.componentType, 3, c.type);
        else
            accessor = gltf.addAccessor(std::vector<std::uint8_t>(4 * components, 1), c.componentType, 3, c.type);
        if (c.normalized) gltf.doc["accessors"][accessor]["normalized"] = true;
        const int positions = gltf.addPositions({0, 0, 0, 1, 0, 0, 0, 1, 0});
        gltf.addNode({{"mesh", gltf.addMesh({{"attributes", {{"POSITION", positions}, {c.attribute, accessor}}}}, "F")}});
        gltf.write(file("form.gltf"));
        expectLoadFails(file("form.gltf"), std::string("mesh 'F' primitive 0 ") + c.expected);
    }
}

// ---- KHR_materials_clearcoat and KHR_materials_volume ---------------------------------

TEST_F(GltfAttributesTest, ClearcoatAndVolumeAreRead) {
    GltfBuilder gltf;
    const std::string png =
        "iVBORw0KGgoAAAANSUhEUgAAAAIAAAABCAYAAAD0In+KAAAAEUlEQVR4nGP4z8Dwn6HhvwMAELoDvkeW"
        "IKAAAAAASUVORK5CYII=";
    gltf.doc["textures"] = {{{"source", 0}}};
    gltf.doc["images"] = {{{"uri", "data:image/png;base64," + png}}};
    gltf.doc["extensionsUsed"] = {"KHR_materials_clearcoat", "KHR_materials_volume", "KHR_materials_transmission"};
    gltf.doc["materials"] = {
        {{"name", "Coated"},
         {"pbrMetallicRoughness", {{"metallicFactor", 0.0}}},
         {"extensions",
          {{"KHR_materials_clearcoat",
            {{"clearcoatFactor", 0.8},
             {"clearcoatTexture", {{"index", 0}}},
             {"clearcoatRoughnessFactor", 0.25},
             {"clearcoatRoughnessTexture", {{"index", 0}}},
             {"clearcoatNormalTexture", {{"index", 0}, {"scale", 0.5}}}}}}}},
        {{"name", "Tinted glass"},
         {"extensions",
          {{"KHR_materials_transmission", {{"transmissionFactor", 1.0}}},
           {"KHR_materials_volume",
            {{"thicknessFactor", 0.02}, {"attenuationColor", {0.9, 0.5, 0.2}}, {"attenuationDistance", 0.1}}}}}}};
    const int positions = gltf.addPositions({0, 0, 0, 1, 0, 0, 0, 1, 0});
    gltf.addNode({{"mesh", gltf.addMesh({{"attributes", {{"POSITION", positions}}}, {"material", 0}})}});
    const int more = gltf.addPositions({0, 0, 1, 1, 0, 1, 0, 1, 1});
    gltf.addNode({{"mesh", gltf.addMesh({{"attributes", {{"POSITION", more}}}, {"material", 1}})}});
    const Scene scene = loadBuilt(gltf);
    EXPECT_TRUE(scene.warnings.empty()) << scene.warnings.front();
    const huygens::Clearcoat& coat = scene.materials[0].clearcoat;
    EXPECT_FLOAT_EQ(coat.factor, 0.8f);
    EXPECT_FLOAT_EQ(coat.roughness, 0.25f);
    EXPECT_TRUE(coat.texture.valid() && coat.roughnessTexture.valid() && coat.normalTexture.valid());
    EXPECT_FLOAT_EQ(coat.normalScale, 0.5f);
    const huygens::Volume& volume = scene.materials[1].volume;
    EXPECT_FLOAT_EQ(volume.thicknessFactor, 0.02f);
    EXPECT_EQ(volume.attenuationColor, glm::vec3(0.9f, 0.5f, 0.2f));
    EXPECT_FLOAT_EQ(volume.attenuationDistance, 0.1f);
    EXPECT_TRUE(volume.absorbs());

    const huygens::PackedScene packed = huygens::packScene(scene);
    EXPECT_TRUE(packed.features & gpu::kSceneFeatureClearcoat);
    EXPECT_TRUE(packed.features & gpu::kSceneFeatureCoated);   // the diffuse base became coated
    EXPECT_TRUE(packed.features & gpu::kSceneFeatureGlossy);   // roughness 0.25: α 0.0625
    EXPECT_TRUE(packed.features & gpu::kSceneFeatureVolume);
    EXPECT_FLOAT_EQ(packed.materials[1].attenuationDistance, 0.1f);
    EXPECT_EQ(packed.materials[0].attenuationDistance, 0.0f);
}

TEST_F(GltfAttributesTest, ClearcoatAndVolumeValuesOutOfRangeAreRefused) {
    const struct {
        const char* extension;
        json value;
        const char* expected;
    } cases[] = {
        {"KHR_materials_clearcoat", {{"clearcoatFactor", 1.5}}, "clearcoatFactor must be in [0, 1]"},
        {"KHR_materials_clearcoat", {{"clearcoatRoughnessFactor", -0.1}}, "clearcoatRoughnessFactor must be in [0, 1]"},
        {"KHR_materials_volume", {{"attenuationDistance", 0.0}}, "attenuationDistance must be > 0"},
        {"KHR_materials_volume", {{"attenuationColor", {1.2, 0.5, 0.5}}}, "attenuationColor must lie in [0, 1]"},
        {"KHR_materials_volume", {{"thicknessFactor", -1.0}}, "thicknessFactor must be >= 0"},
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.expected);
        GltfBuilder gltf;
        gltf.doc["materials"] = {{{"name", "M"}, {"extensions", {{c.extension, c.value}}}}};
        const int positions = gltf.addPositions({0, 0, 0, 1, 0, 0, 0, 1, 0});
        gltf.addNode({{"mesh", gltf.addMesh({{"attributes", {{"POSITION", positions}}}, {"material", 0}})}});
        gltf.write(file("bad.gltf"));
        expectLoadFails(file("bad.gltf"), std::string("material 'M': ") + c.extension + " " + c.expected);
    }
}
