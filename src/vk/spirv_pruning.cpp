#include "vk/spirv_pruning.hpp"

#include <spirv-tools/libspirv.h>
#include <unistd.h>
#include <spirv-tools/optimizer.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <system_error>
#include <unordered_map>

#include "huygens/error.hpp"

namespace huygens::vk {

namespace {

// Changes whenever the passes below do, so that the cache never answers with another
// list's output.
constexpr const char* kPassList = "freeze fold (mem2reg ccp dead-branches dead-functions adce) x2";

void registerPasses(spvtools::Optimizer& optimizer, std::span<const SpecializationConstant> constants) {
    std::unordered_map<std::uint32_t, std::vector<std::uint32_t>> values;
    for (const SpecializationConstant& c : constants) values[c.id] = {c.value};
    optimizer.RegisterPass(spvtools::CreateSetSpecConstantDefaultValuePass(values));
    optimizer.RegisterPass(spvtools::CreateFreezeSpecConstantValuePass());
    optimizer.RegisterPass(spvtools::CreateFoldSpecConstantOpAndCompositePass());
    // Twice: a branch removed can make the value of another condition constant.
    for (int round = 0; round < 2; ++round) {
        // Locals into SSA values, so that a condition kept in a variable folds too.
        optimizer.RegisterPass(spvtools::CreateLocalSingleBlockLoadStoreElimPass());
        optimizer.RegisterPass(spvtools::CreateLocalSingleStoreElimPass());
        optimizer.RegisterPass(spvtools::CreateSSARewritePass());
        // Constant propagation without the simplification pass: that reassociates
        // floating-point arithmetic, and the pruned kernel must compute what the whole
        // one does, bit for bit.
        optimizer.RegisterPass(spvtools::CreateCCPPass());
        optimizer.RegisterPass(spvtools::CreateDeadBranchElimPass());
        optimizer.RegisterPass(spvtools::CreateEliminateDeadFunctionsPass());
        optimizer.RegisterPass(spvtools::CreateAggressiveDCEPass());
    }
}

// FNV-1a, 64 bits: a cache file name, not a security boundary.
struct Fnv1a {
    std::uint64_t state = 14695981039346656037ull;
    void add(const void* data, std::size_t bytes) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (std::size_t i = 0; i < bytes; ++i) state = (state ^ p[i]) * 1099511628211ull;
    }
};

std::string cacheKey(std::span<const std::uint32_t> words, std::span<const SpecializationConstant> constants) {
    Fnv1a hash;
    hash.add(words.data(), words.size_bytes());
    for (const SpecializationConstant& c : constants) {
        hash.add(&c.id, sizeof c.id);
        hash.add(&c.value, sizeof c.value);
    }
    const std::string tools = spvSoftwareVersionString();
    hash.add(tools.data(), tools.size());
    hash.add(kPassList, std::char_traits<char>::length(kPassList));
    char name[17];
    std::snprintf(name, sizeof name, "%016llx", static_cast<unsigned long long>(hash.state));
    return name;
}

// A whole module read back, or nothing where the file is missing or not SPIR-V.
std::optional<std::vector<std::uint32_t>> readModule(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary | std::ios::ate);
    if (!in) return std::nullopt;
    const std::streamoff bytes = in.tellg();
    if (bytes < 20 || bytes % 4 != 0) return std::nullopt;
    std::vector<std::uint32_t> words(static_cast<std::size_t>(bytes) / 4);
    in.seekg(0);
    if (!in.read(reinterpret_cast<char*>(words.data()), bytes) || words[0] != 0x07230203u) return std::nullopt;
    return words;
}

// Written beside its final name and renamed, so that a reader never sees half a module.
void writeModule(const std::filesystem::path& directory, const std::string& name,
                 const std::vector<std::uint32_t>& words) {
    std::error_code error;
    std::filesystem::create_directories(directory, error);
    if (error) return;
    const std::filesystem::path temporary = directory / (name + "." + std::to_string(::getpid()) + ".tmp");
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        if (!out) return;
        out.write(reinterpret_cast<const char*>(words.data()),
                  static_cast<std::streamsize>(words.size() * sizeof(std::uint32_t)));
        if (!out) {
            out.close();
            std::filesystem::remove(temporary, error);
            return;
        }
    }
    std::filesystem::rename(temporary, directory / (name + ".spv"), error);
    if (error) std::filesystem::remove(temporary, error);
}

// Removes the least recently used modules beyond `keep`.
void trimCache(const std::filesystem::path& directory, std::size_t keep) {
    std::error_code error;
    std::vector<std::pair<std::filesystem::file_time_type, std::filesystem::path>> modules;
    for (const auto& entry : std::filesystem::directory_iterator(directory, error))
        if (entry.path().extension() == ".spv") modules.emplace_back(entry.last_write_time(error), entry.path());
    if (error || modules.size() <= keep) return;
    std::sort(modules.begin(), modules.end());
    for (std::size_t i = 0; i + keep < modules.size(); ++i) std::filesystem::remove(modules[i].second, error);
}

}  // namespace

std::vector<std::uint32_t> prunedSpirv(std::span<const std::uint32_t> words,
                                       std::span<const SpecializationConstant> constants) {
    spvtools::Optimizer optimizer(SPV_ENV_VULKAN_1_2);
    std::string diagnostics;
    optimizer.SetMessageConsumer([&](spv_message_level_t level, const char*, const spv_position_t&, const char* text) {
        if (level <= SPV_MSG_ERROR && diagnostics.empty()) diagnostics = text;
    });
    registerPasses(optimizer, constants);
    spvtools::OptimizerOptions options;
    options.set_run_validator(false);  // the validation layer checks what the driver gets
    std::vector<std::uint32_t> pruned;
    if (!optimizer.Run(words.data(), words.size(), &pruned, options))
        throw Error("pruning a kernel's SPIR-V failed: " +
                    (diagnostics.empty() ? "SPIRV-Tools gave no reason" : diagnostics));
    return pruned;
}

std::vector<std::uint32_t> cachedPrunedSpirv(std::span<const std::uint32_t> words,
                                             std::span<const SpecializationConstant> constants,
                                             const std::optional<std::filesystem::path>& directory,
                                             std::size_t maxModules) {
    if (!directory) return prunedSpirv(words, constants);
    const std::string name = cacheKey(words, constants);
    const std::filesystem::path file = *directory / (name + ".spv");
    if (auto kept = readModule(file)) {
        std::error_code error;
        std::filesystem::last_write_time(file, std::filesystem::file_time_type::clock::now(), error);
        return *kept;
    }
    std::vector<std::uint32_t> pruned = prunedSpirv(words, constants);
    writeModule(*directory, name, pruned);
    trimCache(*directory, maxModules);
    return pruned;
}

std::optional<std::filesystem::path> prunedSpirvCacheDirectory() {
    auto set = [](const char* variable) -> const char* {
        const char* value = std::getenv(variable);
        return value && *value ? value : nullptr;
    };
    if (const char* own = set("HUYGENS_SHADER_CACHE_DIR")) return std::filesystem::path(own);
    if (const char* xdg = set("XDG_CACHE_HOME")) return std::filesystem::path(xdg) / "huygens" / "spirv";
    if (const char* home = set("HOME")) return std::filesystem::path(home) / ".cache" / "huygens" / "spirv";
    return std::nullopt;
}

}  // namespace huygens::vk
