// Small glTF files written by tests: a JSON document with one embedded (data URI)
// buffer, a fixture giving each test its own temporary folder, and load-failure checks.
#pragma once
#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>
#include <nlohmann/json.hpp>

#include "huygens/error.hpp"
#include "huygens/scene.hpp"

namespace huygens::gltf_test {

namespace fs = std::filesystem;
using nlohmann::json;

// Loading `path` must throw an InputError whose message is one line that names the
// file and contains `expected`.
inline void expectLoadFails(const fs::path& path, const std::string& expected) {
    try {
        huygens::Scene::load(path);
        ADD_FAILURE() << path << " loaded but must fail";
    } catch (const huygens::InputError& error) {
        const std::string message = error.what();
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
        EXPECT_NE(message.find(path.filename().string()), std::string::npos) << message;
        EXPECT_NE(message.find(expected), std::string::npos) << "expected '" << expected << "' in: " << message;
    } catch (const std::exception& other) {
        ADD_FAILURE() << path << " threw a non-InputError: " << other.what();
    }
}

inline bool hasWarning(const huygens::Scene& scene, const std::string& text) {
    for (const auto& warning : scene.warnings)
        if (warning.find(text) != std::string::npos) return true;
    return false;
}

inline std::string base64(const std::vector<unsigned char>& bytes) {
    static const char alphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const std::uint32_t n = std::uint32_t(bytes[i]) << 16 |
                                (i + 1 < bytes.size() ? std::uint32_t(bytes[i + 1]) << 8 : 0) |
                                (i + 2 < bytes.size() ? std::uint32_t(bytes[i + 2]) : 0);
        out += alphabet[n >> 18 & 63];
        out += alphabet[n >> 12 & 63];
        out += i + 1 < bytes.size() ? alphabet[n >> 6 & 63] : '=';
        out += i + 2 < bytes.size() ? alphabet[n & 63] : '=';
    }
    return out;
}

class GltfBuilder {
public:
    json doc = {{"asset", {{"version", "2.0"}}}};

    template <typename T>
    int addAccessor(const std::vector<T>& values, int componentType, std::size_t count, const char* type) {
        while (buffer_.size() % 4) buffer_.push_back(0);
        const std::size_t offset = buffer_.size();
        const auto* bytes = reinterpret_cast<const unsigned char*>(values.data());
        buffer_.insert(buffer_.end(), bytes, bytes + values.size() * sizeof(T));
        doc["bufferViews"].push_back(
            {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", values.size() * sizeof(T)}});
        doc["accessors"].push_back({{"bufferView", doc["bufferViews"].size() - 1},
                                    {"componentType", componentType},
                                    {"count", count},
                                    {"type", type}});
        return int(doc["accessors"].size() - 1);
    }
    int addPositions(const std::vector<float>& xyz) { return addAccessor(xyz, 5126, xyz.size() / 3, "VEC3"); }
    // A mesh of one primitive; returns the mesh index.
    int addMesh(const json& primitive, const std::string& name = "") {
        json mesh = {{"primitives", json::array({primitive})}};
        if (!name.empty()) mesh["name"] = name;
        doc["meshes"].push_back(mesh);
        return int(doc["meshes"].size() - 1);
    }
    int addNode(const json& node) {
        doc["nodes"].push_back(node);
        const int index = int(doc["nodes"].size() - 1);
        return index;
    }
    // withScene: add a scene listing every node, unless the document has scenes.
    void write(const fs::path& path, bool withScene = true) {
        if (withScene && !doc.contains("scenes")) {
            json roots = json::array();
            for (std::size_t i = 0; i < doc["nodes"].size(); ++i) roots.push_back(i);
            doc["scenes"] = json::array({{{"nodes", roots}}});
            doc["scene"] = 0;
        }
        doc["buffers"] = json::array(
            {{{"byteLength", buffer_.size()}, {"uri", "data:application/octet-stream;base64," + base64(buffer_)}}});
        std::ofstream(path) << doc.dump(2);
    }

private:
    std::vector<unsigned char> buffer_;
};

class GltfFileTest : public ::testing::Test {
protected:
    void SetUp() override {
        static std::atomic<int> counter{0};
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::temp_directory_path() /
               ("huygens-gltf-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + "-" + info->name());
        fs::create_directories(dir_);
    }
    void TearDown() override {
        std::error_code ignored;
        fs::remove_all(dir_, ignored);
    }
    fs::path file(const std::string& name) const { return dir_ / name; }
    huygens::Scene loadBuilt(GltfBuilder& gltf, const std::string& name = "scene.gltf") {
        gltf.write(file(name));
        return huygens::Scene::load(file(name));
    }

    fs::path dir_;
};


}  // namespace huygens::gltf_test
