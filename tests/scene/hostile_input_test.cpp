// Hostile scene files, generated here (docs/cli.md "Input limits"): each class is refused
// with one line that names the file and the problem in this loader's words (no tinygltf
// wording, no echo of a huge value), or, where docs/cli.md says so, loaded with a warning.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cstring>
#include <fstream>

#include "support/gltf_test_file.hpp"

namespace huygens::gltf_test {
namespace {

class HostileInputTest : public GltfFileTest {
protected:
    // One triangle whose buffer is the external file `uri` (written as tri.bin beside
    // the scene when `writeBuffer`), with `edit` applied to the document.
    fs::path triangle(const std::string& name, const std::string& uri, const std::function<void(json&)>& edit = {}) {
        const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
        std::ofstream(file("tri.bin"), std::ios::binary).write(reinterpret_cast<const char*>(positions), 36);
        json doc = {{"asset", {{"version", "2.0"}}},
                    {"buffers", {{{"byteLength", 36}, {"uri", uri}}}},
                    {"bufferViews", {{{"buffer", 0}, {"byteLength", 36}}}},
                    {"accessors", {{{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}}}},
                    {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}}}}}}}}},
                    {"nodes", {{{"mesh", 0}}}},
                    {"scenes", {{{"nodes", {0}}}}},
                    {"scene", 0}};
        if (edit) edit(doc);
        std::ofstream(file(name)) << doc.dump();
        return file(name);
    }
    // The same triangle with one material (`material` is its JSON).
    fs::path withMaterial(const std::string& name, const json& material) {
        return triangle(name, "tri.bin", [&](json& doc) {
            doc["materials"] = json::array({material});
            doc["meshes"][0]["primitives"][0]["material"] = 0;
        });
    }
};

TEST_F(HostileInputTest, TheTriangleLoads) {
    const Scene scene = Scene::load(triangle("ok.gltf", "tri.bin"));
    EXPECT_EQ(scene.triangles.size(), 1u);
}

TEST_F(HostileInputTest, UrisStayInsideTheScenesFolder) {
    expectLoadFails(triangle("up.gltf", "../../../../../../../../etc/passwd"), "points outside the scene's folder");
    expectLoadFails(triangle("encoded.gltf", "%2e%2e/%2e%2e/%2e%2e/%2e%2e/%2e%2e/%2e%2e/etc/passwd"),
                    "points outside the scene's folder");
    // A symbolic link inside the folder that leads out of it is outside too.
    fs::create_symlink("/etc/passwd", file("link.bin"));
    expectLoadFails(triangle("link.gltf", "link.bin"), "points outside the scene's folder");
    // A file one folder up is readable once the user allows it.
    fs::create_directories(file("sub"));
    std::ofstream(file("sub/up.gltf")) << "";
    const fs::path nested = triangle("sub/up.gltf", "../tri.bin");
    expectLoadFails(nested, "--allow-external-files");
    SceneLoadOptions allow;
    allow.allowExternalFiles = true;
    EXPECT_EQ(Scene::load(nested, allow).triangles.size(), 1u);
}

TEST_F(HostileInputTest, UrisNamingDirectoriesDevicesAndFifosAreRefused) {
    expectLoadFails(triangle("dot.gltf", "."), "names a directory");
    fs::create_directories(file("folder"));
    expectLoadFails(triangle("folder.gltf", "folder"), "names a directory");
    ASSERT_EQ(mkfifo(file("pipe.bin").c_str(), 0600), 0) << std::strerror(errno);
    expectLoadFails(triangle("fifo.gltf", "pipe.bin"), "names a device, FIFO or socket");
    // Devices are outside any scene folder; allowed files still are never devices.
    SceneLoadOptions allow;
    allow.allowExternalFiles = true;
    try {
        Scene::load(triangle("zero.gltf", "../../../../../../../../dev/zero"), allow);
        ADD_FAILURE() << "/dev/zero loaded";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("names a device, FIFO or socket"), std::string::npos) << e.what();
    }
    expectLoadFails(triangle("missing.gltf", "nowhere.bin"), "uri 'nowhere.bin' names no file");
}

TEST_F(HostileInputTest, SceneFilesThatAreNotRegularFilesAreRefused) {
    expectLoadFails("/dev/zero", "not a regular file");
    ASSERT_EQ(mkfifo(file("scene.gltf").c_str(), 0600), 0);
    expectLoadFails(file("scene.gltf"), "not a regular file");
    expectLoadFails(dir_, "is a directory");
}

TEST_F(HostileInputTest, TheHostBudgetIsCheckedBeforeReading) {
    SceneLoadOptions tight;
    tight.hostByteBudget = 64;  // the scene file alone is larger
    try {
        Scene::load(triangle("big.gltf", "tri.bin"), tight);
        ADD_FAILURE() << "loaded over budget";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("at most 0 MiB"), std::string::npos) << e.what();
    }
    const fs::path scene = triangle("fits.gltf", "tri.bin");
    tight.hostByteBudget = fs::file_size(scene) + 10;  // the 36-byte buffer file does not fit
    try {
        Scene::load(scene, tight);
        ADD_FAILURE() << "loaded over budget";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("uri 'tri.bin' is 1 MiB; the scene's files may take"), std::string::npos)
            << e.what();
    }
}

// A PNG whose header declares 20000 x 10000 pixels (800 MB decoded; stb_image itself
// refuses only past 1 GiB) is left out before the decoder allocates anything.
TEST_F(HostileInputTest, HugeDeclaredTexturesAreLeftOutBeforeDecoding) {
    std::vector<unsigned char> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0, 0, 13, 'I', 'H', 'D', 'R'};
    for (int side : {20000, 10000})
        for (int shift : {24, 16, 8, 0}) png.push_back(static_cast<unsigned char>((side >> shift) & 0xff));
    png.insert(png.end(), {8, 6, 0, 0, 0, 0, 0, 0, 0});  // 8-bit RGBA, then a CRC no decoder gets to
    const Scene scene = Scene::load(triangle("huge.gltf", "tri.bin", [&](json& doc) {
        doc["images"] = json::array({{{"uri", "data:image/png;base64," + base64(png)}}});
        doc["textures"] = json::array({{{"source", 0}}});
        doc["materials"] = json::array({{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}});
        doc["meshes"][0]["primitives"][0]["material"] = 0;
    }));
    EXPECT_TRUE(scene.textures.empty());
    EXPECT_TRUE(hasWarning(scene, "image 0 is 20000x10000, larger than the largest texture (16384 a side)"));

    // Within the side limit, a texture still takes its decoded bytes from the host budget.
    png.assign(png.begin(), png.begin() + 16);
    for (int side : {4000, 4000})
        for (int shift : {24, 16, 8, 0}) png.push_back(static_cast<unsigned char>((side >> shift) & 0xff));
    png.insert(png.end(), {8, 6, 0, 0, 0, 0, 0, 0, 0});
    SceneLoadOptions budget;
    budget.hostByteBudget = 64u << 20;  // 4000 x 4000 x 8 B = 122 MiB
    const Scene tight = Scene::load(
        triangle(
            "budget.gltf", "tri.bin",
            [&](json& doc) {
                doc["images"] = json::array({{{"uri", "data:image/png;base64," + base64(png)}}});
                doc["textures"] = json::array({{{"source", 0}}});
                doc["materials"] = json::array({{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}});
                doc["meshes"][0]["primitives"][0]["material"] = 0;
            }),
        budget);
    EXPECT_TRUE(tight.textures.empty());
    EXPECT_TRUE(hasWarning(tight, "image 0 (4000x4000) needs 122 MiB; the host budget leaves"));
}

// A small file can share one mesh among millions of node instances (a graph that doubles
// at every level): the triangles are counted against the host budget before they are
// built, and the node visits are bounded.
TEST_F(HostileInputTest, NodeGraphsThatExpandPastTheBudgetAreRefused) {
    auto doubling = [&](const std::string& name, int levels, bool withMesh) {
        return triangle(name, "tri.bin", [&](json& doc) {
            doc["nodes"] = json::array();
            for (int level = 0; level < levels; ++level)  // node i has node i + 1 twice as its child
                doc["nodes"].push_back({{"children", {level + 1, level + 1}}});
            doc["nodes"].push_back(withMesh ? json{{"mesh", 0}} : json::object());
            doc["scenes"] = json::array({{{"nodes", {0}}}});
        });
    };
    SceneLoadOptions budget;
    budget.hostByteBudget = 64u << 20;
    try {
        Scene::load(doubling("mesh.gltf", 20, true), budget);  // 2^20 triangles
        ADD_FAILURE() << "loaded";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("triangles (mesh instances counted)"), std::string::npos) << e.what();
    }
    expectLoadFails(doubling("empty.gltf", 40, false), "node graph expands to more than 1000000 node instances");
    EXPECT_EQ(Scene::load(doubling("small.gltf", 4, true), budget).triangles.size(), 16u);  // 2^4 instances
}

TEST_F(HostileInputTest, DeepNestingIsRefusedWithoutRecursion) {
    std::ofstream(file("deep.gltf")) << R"({"asset": {"version": "2.0"}, "extras": )" << std::string(100000, '[')
                                     << std::string(100000, ']') << "}";
    expectLoadFails(file("deep.gltf"), "JSON nests 100001 levels deep");
}

TEST_F(HostileInputTest, HugeBadValuesAreQuotedShort) {
    const fs::path scene = triangle("b64.gltf", "data:application/octet-stream;base64," + std::string(4 << 20, '!'));
    try {
        Scene::load(scene);
        ADD_FAILURE() << "loaded";
    } catch (const InputError& e) {
        EXPECT_LT(std::strlen(e.what()), 600u);
        EXPECT_NE(std::string(e.what()).find("data: URI is not valid base64"), std::string::npos) << e.what();
    }
    const std::string longName(100000, 'x');
    try {
        Scene::load(triangle("long.gltf", longName + ".bin"));
        ADD_FAILURE() << "loaded";
    } catch (const InputError& e) {
        EXPECT_LT(std::strlen(e.what()), 600u);
        EXPECT_NE(std::string(e.what()).find("uri 'xxxxxxxx"), std::string::npos) << e.what();
    }
}

TEST_F(HostileInputTest, BrokenGlbContainersAreRefusedInOurWords) {
    auto glb = [&](const std::string& name, std::string json, std::uint32_t binLength, bool binType = true) {
        while (json.size() % 4) json += ' ';
        std::string bytes = "glTF";
        auto u32 = [&](std::uint32_t v) { bytes.append(reinterpret_cast<const char*>(&v), 4); };
        const std::uint32_t length = 12 + 8 + std::uint32_t(json.size()) + (binLength ? 8 + binLength : 0);
        u32(2), u32(length), u32(std::uint32_t(json.size())), bytes += "JSON", bytes += json;
        if (binLength)
            u32(binLength), bytes += binType ? std::string("BIN\0", 4) : "XXXX", bytes += std::string(binLength, '\0');
        std::ofstream(file(name), std::ios::binary) << bytes;
        return file(name);
    };
    const std::string zeroBuffer = R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":0}]})";
    expectLoadFails(glb("zero.glb", zeroBuffer, 36), "buffers[0].byteLength must be at least 1");
    const std::string noBin = R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":36}]})";
    expectLoadFails(glb("nobin.glb", noBin, 0), "needs the BIN chunk");
    expectLoadFails(glb("short.glb", noBin, 8), "byteLength is larger than the BIN chunk");
    expectLoadFails(glb("odd.glb", noBin, 37), "BIN chunk's length 37 is not a multiple of 4");
    expectLoadFails(glb("type.glb", noBin, 36, false), "the second chunk is not BIN");
}

TEST_F(HostileInputTest, VersionsModesAndCountsOutsideTheSchemaAreRefused) {
    expectLoadFails(triangle("v3.gltf", "tri.bin", [](json& d) { d["asset"]["version"] = "3.0"; }),
                    "asset.version '3.0': only glTF 2.x files are read");
    expectLoadFails(triangle("min.gltf", "tri.bin", [](json& d) { d["asset"]["minVersion"] = "2.1"; }),
                    "asset.minVersion '2.1'");
    expectLoadFails(triangle("mode.gltf", "tri.bin", [](json& d) { d["meshes"][0]["primitives"][0]["mode"] = -1; }),
                    "mode must be in 0..6 (not -1)");
    expectLoadFails(triangle("count.gltf", "tri.bin", [](json& d) { d["accessors"][0]["count"] = 0; }),
                    "accessors[0].count must be at least 1");
    expectLoadFails(triangle("stride.gltf", "tri.bin", [](json& d) { d["bufferViews"][0]["byteStride"] = 2; }),
                    "byteStride must be in 4..252");
}

TEST_F(HostileInputTest, MeaninglessMaterialValuesAreRefused) {
    const struct {
        json material;
        const char* expected;
    } cases[] = {
        {json::parse(R"({"extensions": {"KHR_materials_ior": {"ior": 1e30}}})"),
         "ior must be a refractive index in [1, 10]"},
        {json::parse(R"({"extensions": {"KHR_materials_ior": {"ior": 0.5}}})"), "(not 0.5)"},
        {json::parse(R"({"emissiveFactor": [1, 1, 1],
                          "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 3.4e38}}})"),
         "too bright to render in float arithmetic"},
        {json::parse(R"({"extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": -1}}})"),
         "emissiveStrength must be >= 0"},
        {json::parse(R"({"emissiveFactor": [-1, 0, 0]})"), "emissiveFactor must be >= 0"},
        {json::parse(R"({"extensions": {"KHR_materials_iridescence": {"iridescenceFactor": 1,
                          "iridescenceThicknessMinimum": 500, "iridescenceThicknessMaximum": 100}}})"),
         "inverted range"},
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.expected);
        expectLoadFails(withMaterial("m.gltf", c.material), c.expected);
    }
}

TEST_F(HostileInputTest, SlightlyOutOfRangeFactorsAreClampedWithAWarning) {
    const Scene scene = Scene::load(withMaterial("clamp.gltf", json::parse(R"({"name": "M",
            "pbrMetallicRoughness": {"baseColorFactor": [1.2, 0.5, 0.5, 1], "roughnessFactor": -0.1},
            "extensions": {"KHR_materials_ior": {"ior": 0}}})")));
    EXPECT_FLOAT_EQ(scene.materials.at(0).baseColorFactor.r, 1.0f);
    EXPECT_FLOAT_EQ(scene.materials.at(0).roughnessFactor, 0.0f);
    EXPECT_FLOAT_EQ(scene.materials.at(0).ior, 1.5f);
    EXPECT_TRUE(hasWarning(scene, "material 'M': baseColorFactor[0] 1.2 lies outside [0, 1], 1 used"));
    EXPECT_TRUE(hasWarning(scene, "material 'M': roughnessFactor -0.1 lies outside [0, 1], 0 used"));
    EXPECT_TRUE(hasWarning(scene, "ior 0 (glTF's full-weight specular) is no refractive index, 1.5 used"));
}

TEST_F(HostileInputTest, MeaninglessLightsAndCamerasAreRefusedOrSkipped) {
    auto withLight = [&](const std::string& name, const json& light) {
        return triangle(name, "tri.bin", [&](json& doc) {
            doc["extensionsUsed"] = {"KHR_lights_punctual"};
            doc["extensions"] = {{"KHR_lights_punctual", {{"lights", json::array({light})}}}};
            doc["nodes"].push_back({{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
            doc["scenes"][0]["nodes"].push_back(1);
        });
    };
    expectLoadFails(withLight("neg.gltf", {{"type", "point"}, {"intensity", -5}}), "intensity must be >= 0 (not -5)");
    expectLoadFails(withLight("col.gltf", {{"type", "point"}, {"color", {-1, 1, 1}}}), "color must be >= 0");
    expectLoadFails(withLight("hot.gltf", {{"type", "directional"}, {"intensity", 1e30}}), "too bright");
    expectLoadFails(
        withLight("cone.gltf", {{"type", "spot"}, {"spot", {{"innerConeAngle", 0.9}, {"outerConeAngle", 0.5}}}}),
        "innerConeAngle must be in [0, outerConeAngle");

    const Scene wide = Scene::load(triangle("fov.gltf", "tri.bin", [](json& doc) {
        doc["cameras"] =
            json::array({{{"type", "perspective"}, {"perspective", {{"yfov", 3.14159}, {"znear", 0.01}}}}});
        doc["nodes"].push_back({{"camera", 0}, {"translation", {0, 0, 3}}});
        doc["scenes"][0]["nodes"].push_back(1);
    }));
    EXPECT_TRUE(wide.cameras.empty());
    EXPECT_TRUE(hasWarning(wide, "invalid perspective parameters, skipped"));

    Scene built = Scene::load(triangle("code.gltf", "tri.bin"));
    Camera camera;
    camera.name = "wide";
    camera.yfov = 3.14159f;
    built.cameras.push_back(camera);
    try {
        built.finalize();
        ADD_FAILURE() << "a 180° camera passed";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("camera \"wide\": yfov must lie in (0, 179°]"), std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace huygens::gltf_test
