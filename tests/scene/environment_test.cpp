// Environment maps on the host: reading .hdr and .exr, the one-line errors, the size
// limit, and the texel table the GPU samples (pdf, alias table, uplifted emission).
#include <gtest/gtest.h>
#include <stb_image_write.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>

#include "huygens/error.hpp"
#include "huygens/image.hpp"
#include "huygens/scene.hpp"
#include "scene/environment_table.hpp"
#include "spectrum/spectrum.hpp"
#include "support/scratch_directory.hpp"

namespace huygens {
namespace {

class EnvironmentFileTest : public ::testing::Test {
protected:
    std::filesystem::path path(const std::string& name) const { return dir_ / name; }

    // A w x h map whose texel (u, v) is (u, v, 1) / 8, written as Radiance HDR.
    std::filesystem::path writeHdr(const std::string& name, int w, int h) const {
        std::vector<float> rgb;
        for (int v = 0; v < h; ++v)
            for (int u = 0; u < w; ++u) rgb.insert(rgb.end(), {u / 8.0f, v / 8.0f, 1.0f / 8.0f});
        const auto file = path(name);
        EXPECT_NE(stbi_write_hdr(file.c_str(), w, h, 3, rgb.data()), 0);
        return file;
    }
    std::string errorOf(const std::filesystem::path& file) const {
        try {
            Environment::load(file);
        } catch (const InputError& e) {
            EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "one line";
            return e.what();
        }
        return "";
    }

private:
    testing::ScratchDirectory dir_{"huygens-env"};
};

TEST_F(EnvironmentFileTest, HdrTexelsArriveInRowOrder) {
    const Environment env = Environment::load(writeHdr("map.hdr", 8, 4));
    EXPECT_EQ(env.width, 8);
    EXPECT_EQ(env.height, 4);
    EXPECT_EQ(env.name, "map.hdr");
    // RGBE keeps 8 bits of mantissa: within 1%.
    const glm::vec3 texel = env.radiance[2 * 8 + 5];
    EXPECT_NEAR(texel.r, 5.0f / 8.0f, 0.01f);
    EXPECT_NEAR(texel.g, 2.0f / 8.0f, 0.01f);
    EXPECT_NEAR(texel.b, 1.0f / 8.0f, 0.01f);
}

TEST_F(EnvironmentFileTest, ExrTexelsArriveExactly) {
    Image image;
    image.width = 4;
    image.height = 2;
    image.layers.push_back({{"R", "G", "B"}, {}});
    for (int i = 0; i < 8; ++i) image.layers[0].pixels.insert(image.layers[0].pixels.end(), {float(i), 0.5f, 100.0f});
    writeExr(path("map.exr"), image, ImageMetadata{});
    const Environment env = Environment::load(path("map.exr"));
    ASSERT_EQ(env.radiance.size(), 8u);
    EXPECT_EQ(env.radiance[5], glm::vec3(5.0f, 0.5f, 100.0f));
}

TEST_F(EnvironmentFileTest, LargeMapsAreHalvedUntilTheyFit) {
    const Environment env = Environment::load(writeHdr("big.hdr", 4096, 2048));
    EXPECT_EQ(env.width, Environment::kMaxWidth);
    EXPECT_EQ(env.height, Environment::kMaxHeight);
    // Texel (u, v) averages source texels 2u, 2u + 1: red (2u + 0.5) / 8.
    EXPECT_NEAR(env.radiance[3].r, 6.5f / 8.0f, 0.02f);
}

TEST_F(EnvironmentFileTest, BadFilesAreRefusedInOneLine) {
    EXPECT_NE(errorOf(path("missing.hdr")).find("does not exist"), std::string::npos);
    EXPECT_NE(errorOf(writeHdr("tall.hdr", 4, 8)).find("not an equirectangular"), std::string::npos);
    std::ofstream(path("junk.hdr")) << "not an image";
    EXPECT_NE(errorOf(path("junk.hdr")).find("cannot read HDR"), std::string::npos);
    std::ofstream(path("junk.exr")) << "not an image";
    EXPECT_NE(errorOf(path("junk.exr")).find("cannot read EXR"), std::string::npos);
    std::ofstream(path("map.png")) << "x";
    EXPECT_NE(errorOf(path("map.png")).find("expected .exr or .hdr"), std::string::npos);
    std::filesystem::create_directories(path("dir.hdr"));
    EXPECT_NE(errorOf(path("dir.hdr")).find("not a regular file"), std::string::npos);

    Image image;
    image.width = 2;
    image.height = 1;
    image.layers.push_back({{"R", "G", "B"}, {1.0f, 1.0f, 1.0f, std::nanf(""), 0.0f, 0.0f}});
    writeExr(path("nan.exr"), image, ImageMetadata{});
    EXPECT_NE(errorOf(path("nan.exr")).find("non-finite or negative"), std::string::npos);
}

TEST(EnvironmentTest, ValidateNamesTheField) {
    Environment env = Environment::constant(glm::vec3(1.0f));
    env.intensity = -1.0f;
    EXPECT_THROW(env.validate(), InputError);
    env.intensity = 1.0f;
    env.rotation_deg = std::numeric_limits<float>::infinity();
    try {
        env.validate();
        ADD_FAILURE() << "an infinite rotation was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("rotation_deg"), std::string::npos) << e.what();
    }
}

// The table's texel probabilities are luminance × sin θ normalized, the alias table
// yields them, and pdfScale turns them into a solid-angle density that integrates to 1.
TEST(EnvironmentTableTest, TexelsAreSampledByLuminanceTimesSolidAngle) {
    Environment env;
    env.name = "ramp";
    env.width = 16;
    env.height = 8;
    for (int v = 0; v < env.height; ++v)
        for (int u = 0; u < env.width; ++u) env.radiance.push_back(glm::vec3(0.1f + u, 1.0f, 0.5f));
    const PackedEnvironment packed = packEnvironment(&env);
    ASSERT_EQ(packed.info.texelCount, 128u);
    double total = 0.0, integral = 0.0;
    std::vector<double> expected(128);
    for (int i = 0; i < 128; ++i) {
        const int v = i / 16;
        const double sinTheta = std::sin(std::numbers::pi * (v + 0.5) / 8.0);
        expected[i] = spectrum::rgbLuminance(glm::dvec3(env.radiance[i])) * sinTheta;
        total += expected[i];
    }
    for (int i = 0; i < 128; ++i) {
        EXPECT_NEAR(packed.texels[i].pdf, expected[i] / total, 1e-6);
        // ∫ p(ω) dω over the texel: p_texel · scale / sin θ × (2π/w)(π/h) sin θ.
        integral +=
            packed.texels[i].pdf * packed.info.pdfScale * (2.0 * std::numbers::pi / 16) * (std::numbers::pi / 8);
    }
    EXPECT_NEAR(integral, 1.0, 1e-5);
    // Sampling through the alias table as lib/environment.glsl does.
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    std::vector<double> counts(128, 0.0);
    constexpr int kDraws = 200000;
    for (int n = 0; n < kDraws; ++n) {
        const std::uint32_t slot = std::min<std::uint32_t>(std::uint32_t(uniform(rng) * 128), 127);
        const gpu::GpuEnvironmentTexel& entry = packed.texels[slot];
        counts[uniform(rng) < entry.probability ? slot : entry.alias] += 1.0 / kDraws;
    }
    for (int i = 0; i < 128; ++i) EXPECT_NEAR(counts[i], expected[i] / total, 0.003) << "texel " << i;
}

TEST(EnvironmentTableTest, TexelEmissionIsTheUpliftedRadiance) {
    Environment env = Environment::constant(glm::vec3(2.0f, 1.0f, 0.5f));
    env.intensity = 3.0f;
    const PackedEnvironment packed = packEnvironment(&env);
    // Scale 2·max of radiance × intensity; the spectrum's colour back to RGB is the texel's.
    EXPECT_FLOAT_EQ(packed.texels[0].emission.w, 12.0f);
    const glm::dvec3 rgb = spectrum::spectrumToRgb(
        [&](double lambda) { return spectrum::emissionSpectrum(packed.texels[0].emission, lambda); });
    EXPECT_NEAR(rgb.r / 6.0, 1.0, 0.03);
    EXPECT_NEAR(rgb.g / 3.0, 1.0, 0.03);
    EXPECT_NEAR(rgb.b / 1.5, 1.0, 0.03);
}

TEST(EnvironmentTableTest, NoEnvironmentOrABlackOneIsNone) {
    EXPECT_EQ(packEnvironment(nullptr).info.texelCount, 0u);
    EXPECT_EQ(packEnvironment(nullptr).texels.size(), 1u);  // the buffer still exists
    const Environment black = Environment::constant(glm::vec3(0.0f));
    EXPECT_EQ(packEnvironment(&black).info.texelCount, 0u);
}

TEST(EnvironmentTest, StudioIsBrighterAboveThanBelow) {
    const Environment studio = Environment::studio();
    studio.validate();
    const glm::vec3 zenith = studio.radiance[studio.width / 2];
    const glm::vec3 nadir = studio.radiance[std::size_t(studio.height - 1) * studio.width + studio.width / 2];
    EXPECT_GT(zenith.g, 2.0f * nadir.g);
}

}  // namespace
}  // namespace huygens
