// Base fixture of every test that touches Vulkan: validation layers on, and any
// validation message fails the test.
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "engine_impl.hpp"
#include "huygens/engine.hpp"
#include "huygens/renderer.hpp"

namespace huygens::testing {

class GpuTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        EngineOptions options;
        options.validation = Validation::On;
        engine_ = std::make_unique<Engine>(options);
    }
    static void TearDownTestSuite() { engine_.reset(); }
    void SetUp() override { messagesBefore_ = engine_->validationMessages().size(); }
    void TearDown() override {
        const auto messages = engine_->validationMessages();
        for (std::size_t i = messagesBefore_; i < messages.size(); ++i) ADD_FAILURE() << "validation: " << messages[i];
    }
    Engine& engine() { return *engine_; }
    // A square PLT render of `size` pixels at `spp` samples.
    static RenderOptions pltOptions(int size, int spp, std::uint32_t seed = 0) {
        RenderOptions options;
        options.width = size;
        options.height = size;
        options.samplesPerPixel = spp;
        options.seed = seed;
        options.mode = Mode::Plt;
        return options;
    }
    // The g-buffer alone (preview mode), rays through pixel centres, with these AOVs.
    static RenderOptions gbufferOptions(int size, std::vector<Aov> aovs) {
        RenderOptions options;
        options.width = size;
        options.height = size;
        options.mode = Mode::Preview;
        options.jitter = RenderOptions::Jitter::Off;
        options.aovs = std::move(aovs);
        return options;
    }
    vk::Context& context() { return contextOf(*engine_); }
    // One frame of `scene`, with no invalid beams: the mean RGB of the whole image.
    glm::dvec3 renderMeanRgb(const Scene& scene, const RenderOptions& options) {
        Renderer renderer(*engine_, scene, options);
        renderer.renderFrame();
        EXPECT_EQ(renderer.statistics().invalidBeams, 0u);
        const Image image = renderer.image();
        const std::vector<float>& rgba = image.layers[0].pixels;
        glm::dvec3 sum(0.0);
        for (std::size_t i = 0; i + 3 < rgba.size(); i += 4) sum += glm::dvec3(rgba[i], rgba[i + 1], rgba[i + 2]);
        return sum / double(std::max<std::size_t>(rgba.size() / 4, 1));
    }

private:
    static inline std::unique_ptr<Engine> engine_;
    std::size_t messagesBefore_ = 0;
};

}  // namespace huygens::testing
