// The host's pipeline layouts against the kernels' SPIR-V (vk/shader_interface.hpp): the
// reflection reads every pass's bindings as shared/*_layout.h names them, and a layout
// that differs from its kernel in a binding's id, kind or count, or in the push-constant
// size, is refused at pipeline creation.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "shared/dispatch.h"
#include "shared/frame_layout.h"
#include "shared/plt_layout.h"
#include "shared/probe_layout.h"
#include "shared/resample_layout.h"
#include "shared/scene_layout.h"
#include "shared/test_layout.h"
#include "support/gpu_test.hpp"
#include "vk/buffer.hpp"
#include "vk/pipeline.hpp"
#include "vk/shader_interface.hpp"

namespace huygens {
namespace {

using vk::DescriptorKind;

// What a scene pass must declare: its own bindings (storage buffers) then the scene's.
void expectScenePass(const std::string& shader, std::uint32_t ownBindings, std::uint32_t sceneBinding,
                     std::uint32_t pushBytes) {
    SCOPED_TRACE(shader);
    const vk::ShaderInterface kernel = vk::reflectShader(shader, vk::embeddedSpirv(shader));
    ASSERT_EQ(kernel.bindings.size(), ownBindings + gpu::kSceneBindingCount);
    for (const vk::DeclaredBinding& b : kernel.bindings) {
        EXPECT_EQ(b.set, 0u);
        const bool texel =
            b.binding == sceneBinding + gpu::kSceneTriangleTexels || b.binding == sceneBinding + gpu::kSceneNodeTexels;
        EXPECT_EQ(b.kind, texel ? DescriptorKind::TexelBuffer : DescriptorKind::StorageBuffer) << b.name;
    }
    EXPECT_EQ(kernel.bindings.back().binding, sceneBinding + gpu::kSceneBindingCount - 1);
    EXPECT_EQ(kernel.pushConstantBytes, pushBytes);
    EXPECT_FALSE(kernel.localSizeIsSpecialized);
    EXPECT_EQ(kernel.localSize[0], gpu::kTileSize);
    EXPECT_EQ(kernel.localSize[1], gpu::kTileSize);
}

TEST(ShaderInterface, ReflectsEveryPassAsItsLayoutNamesIt) {
    expectScenePass("gbuffer", 4, gpu::kGBufferSceneBinding, sizeof(gpu::SamplePush));
    expectScenePass("accumulate", 5, gpu::kAccumulateSceneBinding, sizeof(gpu::SamplePush));
    expectScenePass("sample", 6, gpu::kSampleSceneBinding, sizeof(gpu::TilePush));
    expectScenePass("solve", 7, gpu::kSolveSceneBinding, sizeof(gpu::TilePush));
    expectScenePass("temporal", 4, gpu::kTemporalSceneBinding, sizeof(gpu::TilePush));
    expectScenePass("spatial", 5, gpu::kSpatialSceneBinding, sizeof(gpu::TilePush));
    expectScenePass("final", 5, gpu::kFinalSceneBinding, sizeof(gpu::TilePush));
}

TEST(ShaderInterface, ReadsASpecializedWorkgroupSize) {
    const vk::ShaderInterface trace = vk::reflectShader("bvh_trace", vk::embeddedSpirv("bvh_trace"));
    EXPECT_TRUE(trace.localSizeIsSpecialized);
    const vk::ShaderInterface probe = vk::reflectShader("optics_probe", vk::embeddedSpirv("optics_probe"));
    EXPECT_FALSE(probe.localSizeIsSpecialized);
    EXPECT_EQ(probe.localSize[0], gpu::kProbeWorkgroupSize);
}

TEST(ShaderInterface, RefusesWordsThatAreNotSpirv) {
    const std::uint32_t words[] = {0x12345678u, 1u, 2u, 3u, 4u, 5u};
    EXPECT_THROW(vk::reflectShader("garbage", words), std::logic_error);
}

class PipelineInterfaceTest : public testing::GpuTest {
protected:
    // The message of the logic_error that creating the pipeline throws ("" if none).
    std::string refusal(const vk::PipelineDesc& desc) {
        try {
            vk::ComputePipeline pipeline(context(), desc);
        } catch (const std::logic_error& e) {
            return e.what();
        }
        return "";
    }
};

TEST_F(PipelineInterfaceTest, MatchingLayoutIsAccepted) {
    EXPECT_EQ(refusal({"loop_counter", {{gpu::kLoopCounterBinding}}, sizeof(gpu::LoopPush)}), "");
}

TEST_F(PipelineInterfaceTest, AWrongBindingIdIsRefused) {
    const std::string message = refusal({"loop_counter", {{gpu::kLoopCounterBinding + 1}}, sizeof(gpu::LoopPush)});
    EXPECT_NE(message.find("binding 0 (Counter) is declared by the kernel but not by the host"), std::string::npos)
        << message;
    EXPECT_NE(message.find("binding 1 is laid out by the host but not declared by the kernel"), std::string::npos)
        << message;
}

TEST_F(PipelineInterfaceTest, AWrongKindIsRefused) {
    const std::string message = refusal(
        {"loop_counter", {{gpu::kLoopCounterBinding, nullptr, DescriptorKind::TexelBuffer}}, sizeof(gpu::LoopPush)});
    EXPECT_NE(message.find("is a storage buffer in the kernel, a uniform texel buffer on the host"), std::string::npos)
        << message;
}

TEST_F(PipelineInterfaceTest, AMissingOrExtraBindingIsRefused) {
    EXPECT_NE(refusal({"loop_counter", {}, sizeof(gpu::LoopPush)}).find("not by the host"), std::string::npos);
    EXPECT_NE(refusal({"loop_counter", {{gpu::kLoopCounterBinding}, {7}}, sizeof(gpu::LoopPush)}).find("binding 7"),
              std::string::npos);
}

TEST_F(PipelineInterfaceTest, AWrongPushConstantSizeIsRefused) {
    const std::string message = refusal({"loop_counter", {{gpu::kLoopCounterBinding}}, 8});
    EXPECT_NE(message.find("push constants are 16 bytes in the kernel, 8 on the host"), std::string::npos) << message;
}

TEST_F(PipelineInterfaceTest, ScenePassesAgreeWithTheirKernels) {
    // Two scene buffers swapped in kind (triangles declared as storage) are caught too.
    std::vector<vk::Binding> layout;
    for (std::uint32_t id = 0; id < gpu::kGBufferSceneBinding; ++id) layout.push_back({id});
    for (std::uint32_t i = 0; i < gpu::kSceneBindingCount; ++i) layout.push_back({gpu::kGBufferSceneBinding + i});
    const std::string message = refusal({"gbuffer", layout, sizeof(gpu::SamplePush)});
    EXPECT_NE(message.find("binding " + std::to_string(gpu::kGBufferSceneBinding + gpu::kSceneTriangleTexels) +
                           " (triangleTexels) is a uniform texel buffer in the kernel"),
              std::string::npos)
        << message;
}

TEST_F(PipelineInterfaceTest, BindingChecksIdsAndKinds) {
    vk::Buffer counter(context(), "counter", 8);
    vk::ComputePipeline pipeline(context(), {"loop_counter", {{gpu::kLoopCounterBinding}}, sizeof(gpu::LoopPush)});
    EXPECT_NO_THROW(pipeline.bind({{gpu::kLoopCounterBinding, &counter}}));
    EXPECT_THROW(pipeline.bind({{gpu::kLoopCounterBinding + 1, &counter}}), std::logic_error);
    EXPECT_THROW(pipeline.bind({{gpu::kLoopCounterBinding, &counter, DescriptorKind::TexelBuffer}}), std::logic_error);
    EXPECT_THROW(pipeline.bind({{gpu::kLoopCounterBinding, nullptr}}), std::logic_error);
}

}  // namespace
}  // namespace huygens
