// huygens-scenegen OUTDIR [--glb]: writes every built-in scene as OUTDIR/<name>.gltf
// (embedded buffers), and with --glb also as OUTDIR/<name>.glb, so the scenes authored in
// code can be inspected or used by other tools (the loader fuzzer's seed corpus).
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>

#include <tiny_gltf.h>

#include "huygens/scene.hpp"
#include "scene/gltf_model.hpp"

int main(int argc, char** argv) {
    const bool glb = argc == 3 && std::string(argv[2]) == "--glb";
    if (argc != 2 && !glb) {
        std::cerr << "usage: huygens-scenegen OUTDIR [--glb]\n";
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
            for (const bool binary : {false, true}) {
                if (binary && !glb) continue;
                const std::filesystem::path path = outputDirectory / (name + (binary ? ".glb" : ".gltf"));
                if (!writer.WriteGltfSceneToFile(&model, path.string(), /*embedImages=*/true,
                                                 /*embedBuffers=*/true, /*prettyPrint=*/!binary,
                                                 /*writeBinary=*/binary)) {
                    std::cerr << "huygens-scenegen: " << path.string() << ": cannot write file\n";
                    return 1;
                }
                std::cout << path.string() << "\n";
            }
        }
    } catch (const std::exception& e) {
        std::cerr << "huygens-scenegen: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
