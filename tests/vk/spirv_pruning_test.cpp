// Pruned kernels (src/vk/spirv_pruning.hpp): the code of a feature the scene lacks is
// gone, what the constants leave on stays, the result is valid SPIR-V, and the cache
// answers with what it kept. The images they render: RendererTest.PrunedKernels....
#include <gtest/gtest.h>

#include <spirv-tools/libspirv.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "shared/plt_layout.h"
#include "shared/scene_features.h"
#include "support/scratch_directory.hpp"
#include "vk/spirv_pruning.hpp"

namespace huygens {
namespace {

std::vector<vk::SpecializationConstant> features(std::uint32_t mask) { return {{gpu::kSceneFeaturesConstantId, mask}}; }
// The solve of plt (0) or of the resampling modes (1), for a scene of these features.
std::vector<vk::SpecializationConstant> solve(std::uint32_t resampling, std::uint32_t mask) {
    return {{gpu::kSolveResamplingConstantId, resampling}, {gpu::kSceneFeaturesConstantId, mask}};
}

// The functions the shaders name, as OpName gives them: "name(parameter types".
bool hasFunction(const std::string& text, const char* name) {
    return text.find('"' + std::string(name) + '(') != std::string::npos;
}
const char* const kFeatureFunctions[] = {
    "gratingConnectionBeam", "sampleEnvironment", "glassApplyGlossy", "coatedApplyGlossy",
    "punctualFalloff",       "sampleTexture",     "metalIndex"};

std::string disassembly(const std::vector<std::uint32_t>& words) {
    spvtools::SpirvTools tools(SPV_ENV_VULKAN_1_2);
    std::string text;
    EXPECT_TRUE(tools.Disassemble(words, &text, SPV_BINARY_TO_TEXT_OPTION_NO_HEADER));
    return text;
}

bool valid(const std::vector<std::uint32_t>& words) {
    spvtools::SpirvTools tools(SPV_ENV_VULKAN_1_2);
    std::string message;
    tools.SetMessageConsumer(
        [&](spv_message_level_t, const char*, const spv_position_t&, const char* m) { message = m; });
    spvtools::ValidatorOptions options;
    options.SetScalarBlockLayout(true);  // the shaders' GL_EXT_scalar_block_layout
    const bool ok = tools.Validate(words.data(), words.size(), options);
    EXPECT_TRUE(ok) << message;
    return ok;
}

// A Cornell box has area lights and Lambertian walls only.
constexpr std::uint32_t kAreaLightsOnly = gpu::kSceneFeatureAreaLights;

TEST(SpirvPruning, RemovesTheCodeOfTheFeaturesASceneLacks) {
    const auto whole = vk::embeddedSpirv("solve");
    const std::vector<std::uint32_t> pruned = vk::prunedSpirv(whole, solve(0, kAreaLightsOnly));
    EXPECT_TRUE(valid(pruned));
    // Measured: 145 KB of 483 KB.
    EXPECT_LT(pruned.size(), whole.size() * 4 / 10) << pruned.size() * 4 << " of " << whole.size_bytes() << " bytes";
    const std::string text = disassembly(pruned);
    EXPECT_TRUE(hasFunction(text, "sampleAreaLightPoint"));
    for (const char* absent : kFeatureFunctions) EXPECT_FALSE(hasFunction(text, absent)) << absent;
    EXPECT_EQ(text.find("OpSpecConstant"), std::string::npos) << "every constant frozen";
    // Mirror receivers (resampling only) need smooth interfaces.
    EXPECT_FALSE(hasFunction(disassembly(vk::prunedSpirv(whole, solve(1, kAreaLightsOnly))), "traceMirror"));
}

TEST(SpirvPruning, KeepsTheCodeTheConstantsLeaveOn) {
    const auto whole = vk::embeddedSpirv("solve");
    const std::vector<std::uint32_t> pruned = vk::prunedSpirv(whole, solve(0, gpu::kSceneFeaturesAll));
    EXPECT_TRUE(valid(pruned));
    const std::string text = disassembly(pruned);
    for (const char* present : kFeatureFunctions) EXPECT_TRUE(hasFunction(text, present)) << present;
    EXPECT_FALSE(hasFunction(text, "traceMirror")) << "plt has no mirror receivers";
    EXPECT_TRUE(hasFunction(disassembly(vk::prunedSpirv(whole, solve(1, gpu::kSceneFeaturesAll))), "traceMirror"));
}

class SpirvPruningCache : public ::testing::Test {
protected:
    // The cache makes its directory: start without one.
    void SetUp() override { std::filesystem::remove_all(directory_); }
    std::vector<std::filesystem::path> files() const {
        std::vector<std::filesystem::path> found;
        if (std::filesystem::exists(directory_))
            for (const auto& entry : std::filesystem::directory_iterator(directory_)) found.push_back(entry.path());
        return found;
    }
    testing::ScratchDirectory scratch_{"huygens-spirv-cache"};
    std::filesystem::path directory_ = scratch_ / "cache";
};

TEST_F(SpirvPruningCache, AnswersWithTheModuleItKept) {
    const auto whole = vk::embeddedSpirv("gbuffer");
    const std::vector<std::uint32_t> expected = vk::prunedSpirv(whole, features(kAreaLightsOnly));
    EXPECT_EQ(vk::cachedPrunedSpirv(whole, features(kAreaLightsOnly), directory_), expected);
    ASSERT_EQ(files().size(), 1u) << "one module, no temporary left";
    EXPECT_EQ(files()[0].extension(), ".spv");
    EXPECT_EQ(std::filesystem::file_size(files()[0]), expected.size() * sizeof(std::uint32_t));
    EXPECT_EQ(vk::cachedPrunedSpirv(whole, features(kAreaLightsOnly), directory_), expected);
    // Another specialization is another module.
    vk::cachedPrunedSpirv(whole, features(gpu::kSceneFeaturesAll), directory_);
    EXPECT_EQ(files().size(), 2u);
}

TEST_F(SpirvPruningCache, ReplacesAFileThatIsNotSpirv) {
    const auto whole = vk::embeddedSpirv("gbuffer");
    const std::vector<std::uint32_t> expected = vk::prunedSpirv(whole, features(kAreaLightsOnly));
    vk::cachedPrunedSpirv(whole, features(kAreaLightsOnly), directory_);
    ASSERT_EQ(files().size(), 1u);
    std::ofstream(files()[0], std::ios::trunc) << "not a module, and not a multiple of four bytes";
    EXPECT_EQ(vk::cachedPrunedSpirv(whole, features(kAreaLightsOnly), directory_), expected);
    EXPECT_EQ(std::filesystem::file_size(files()[0]), expected.size() * sizeof(std::uint32_t));
}

TEST_F(SpirvPruningCache, WorksWhereTheDirectoryCannotBeMade) {
    std::filesystem::create_directories(directory_);
    const std::filesystem::path file = directory_ / "a file";
    std::ofstream(file) << "in the way";
    const auto whole = vk::embeddedSpirv("gbuffer");
    EXPECT_EQ(vk::cachedPrunedSpirv(whole, features(kAreaLightsOnly), file / "cache"),
              vk::prunedSpirv(whole, features(kAreaLightsOnly)));
}

TEST_F(SpirvPruningCache, KeepsTheMostRecentlyUsedModules) {
    const auto whole = vk::embeddedSpirv("gbuffer");
    const auto keep = [&](std::uint32_t mask) { vk::cachedPrunedSpirv(whole, features(mask), directory_, 2); };
    keep(gpu::kSceneFeatureAreaLights);
    keep(gpu::kSceneFeatureTextures);
    keep(gpu::kSceneFeatureAreaLights);  // used again: now the newest
    keep(gpu::kSceneFeatureNormalMaps);  // the third: the least recently used goes
    ASSERT_EQ(files().size(), 2u);
    // The area-light module is still there: asking for it again writes nothing new.
    const auto before = files();
    keep(gpu::kSceneFeatureAreaLights);
    auto after = files();
    std::sort(after.begin(), after.end());
    auto expected = before;
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(after, expected);
}

}  // namespace
}  // namespace huygens
