// Embedding huygens: load a scene, render N frames, read the image back in memory,
// write it. Usage: huygens_embed_example [scene.gltf] [frames] [out.exr]
#include <cstdio>
#include <cstdlib>
#include <string>

#include <huygens/huygens.hpp>

int main(int argc, char** argv) {
    try {
        const huygens::Scene scene = argc > 1 && std::string(argv[1]) != "-"
                                         ? huygens::Scene::load(argv[1])
                                         : huygens::Scene::builtin(huygens::Scene::defaultBuiltin());
        const int frames = argc > 2 ? std::atoi(argv[2]) : 2;
        const std::string output = argc > 3 ? argv[3] : "embedded.exr";

        huygens::Engine engine;  // HUYGENS_VALIDATION=1 turns the validation layers on
        huygens::RenderOptions options;
        options.width = 64;
        options.height = 64;
        options.aovs = {huygens::Aov::Albedo};
        huygens::Renderer renderer(engine, scene, options);
        for (int frame = 0; frame < frames; ++frame) renderer.renderFrame();

        const huygens::Image image = renderer.image();  // in memory: do what you like with it
        double sum = 0.0;
        for (float v : image.layers[0].pixels) sum += v;
        std::printf("%s: %dx%d, %zu layers, mean beauty value %.4f\n", scene.name.c_str(), image.width, image.height,
                    image.layers.size(), sum / image.layers[0].pixels.size());
        huygens::writeExr(output, image, renderer.metadata());
        return engine.validationMessages().empty() ? 0 : 3;
    } catch (const huygens::Error& e) {
        std::fprintf(stderr, "embed_example: %s\n", e.what());
        return 1;
    }
}
