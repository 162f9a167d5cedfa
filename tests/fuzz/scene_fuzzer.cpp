// libFuzzer target: glTF and GLB bytes through Scene::parse, the path Scene::load takes
// after reading a file (docs/cli.md "Input limits"). Refusals are InputErrors; anything
// else that escapes (another exception, a crash, a leak, undefined behaviour under
// UBSan, a timeout) is a finding. External URIs resolve in an empty folder of its own.
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

#include "huygens/error.hpp"
#include "huygens/scene.hpp"

namespace {
const std::filesystem::path& emptyFolder() {
    static const std::filesystem::path folder = [] {
        std::filesystem::path path =
            std::filesystem::temp_directory_path() / ("huygens-fuzz-" + std::to_string(::getpid()));
        std::filesystem::create_directories(path);
        return path;
    }();
    return folder;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::vector<unsigned char> bytes(data, data + size);
    huygens::SceneLoadOptions options;
    options.hostByteBudget = 256u << 20;  // inside the fuzzer's RSS limit
    try {
        const huygens::Scene scene = huygens::Scene::parse(bytes, "fuzz.gltf", emptyFolder(), options);
        (void)scene;
    } catch (const huygens::InputError&) {
        // a refusal in one line: what hostile input must get
    }
    return 0;
}
