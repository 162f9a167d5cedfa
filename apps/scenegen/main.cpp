// huygens-scenegen OUTDIR: writes every built-in scene as OUTDIR/<name>.gltf (embedded
// buffers), so the scenes authored in code can be inspected or used by other tools.
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>

#include <tiny_gltf.h>

#include "huygens/scene.hpp"
#include "scene/gltf_model.hpp"

int main(int argc, char** argv) {
    if (argc != 2) {
        std::cerr << "usage: huygens-scenegen OUTDIR\n";
        return 1;
    }
    const std::filesystem::path outputDirectory = argv[1];
    try {
        std::error_code ec;
        std::filesystem::create_directories(outputDirectory, ec);
        if (!std::filesystem::is_directory(outputDirectory)) {
            std::cerr << "huygens-scenegen: " << outputDirectory.string() << ": cannot create directory"
                      << (ec ? ": " + ec.message() : std::string()) << "\n";
            return 1;
        }
        tinygltf::TinyGLTF writer;
        for (const std::string& name : huygens::Scene::builtinNames()) {
            const tinygltf::Model model = huygens::detail::builtinModel(name);
            const std::filesystem::path path = outputDirectory / (name + ".gltf");
            if (!writer.WriteGltfSceneToFile(&model, path.string(), /*embedImages=*/true,
                                             /*embedBuffers=*/true, /*prettyPrint=*/true,
                                             /*writeBinary=*/false)) {
                std::cerr << "huygens-scenegen: " << path.string() << ": cannot write file\n";
                return 1;
            }
            std::cout << path.string() << "\n";
        }
    } catch (const std::exception& e) {
        std::cerr << "huygens-scenegen: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
