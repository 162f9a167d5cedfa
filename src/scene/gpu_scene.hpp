// The scene uploaded to the device: BVH-ordered triangles, shading attributes, nodes,
// materials, packed textures, the emissive alias table and punctual lights.
#pragma once
#include <cstdint>
#include <vector>

#include "huygens/scene.hpp"
#include "scene/bvh.hpp"
#include "scene/environment_table.hpp"
#include "shared/grating_layout.h"
#include "shared/scene_layout.h"
#include "vk/buffer.hpp"
#include "vk/pipeline.hpp"

namespace huygens {

namespace vk {
class Context;
}

// Host-side packing, separate from the upload so tests can check it without a device.
struct PackedScene {
    std::vector<gpu::GpuTriangle> triangles;
    std::vector<gpu::GpuTriangleShading> shading;
    std::vector<gpu::GpuBvhNode> nodes;
    std::vector<gpu::GpuMaterial> materials;
    std::vector<gpu::GpuMaterialSpectrum> materialSpectra;
    std::vector<gpu::GpuGrating> materialGratings;    // profile none where there is no grating
    std::vector<gpu::GpuGratingPlane> gratingPlanes;  // scene/grating_planes.hpp
    std::vector<gpu::GpuTexture> textures;
    std::vector<std::uint32_t> texels;
    std::vector<gpu::GpuEmissiveTriangle> emissive;
    std::vector<gpu::GpuPunctualLight> lights;
    PackedEnvironment environment;
    std::uint32_t bvhDepth = 0;
    double bvhBuildSeconds = 0.0;  // host time of buildBvh
    bool vertexColors = false;   // a COLOR_0 other than white
    std::uint32_t features = 0;  // shared/scene_features.h bits (scene_features.cpp)
};
// The environment light is the scene's, else defaultEnvironment (the renderer's default
// lighting of a scene that brings none), else none.
PackedScene packScene(const Scene& scene, const Environment* defaultEnvironment = nullptr);

class GpuScene {
public:
    // specialize: the passes get the scene's feature mask (features()); else every
    // feature, so one pipeline serves every scene.
    GpuScene(vk::Context& context, const Scene& scene, const Environment* defaultEnvironment = nullptr,
             bool specialize = true);

    // The scene's bindings for a pass whose scene bindings start at `firstBinding` (its
    // k<Pass>SceneBinding): ids firstBinding + kScene* (shared/scene_layout.h), as
    // lib/scene_buffers.glsl declares them.
    std::vector<vk::Binding> bindings(std::uint32_t firstBinding) const;
    const vk::Buffer* emissiveBuffer() const { return &emissive_; }  // GpuEmissiveTriangle
    const vk::Buffer* lightBuffer() const { return &lights_; }       // GpuPunctualLight
    const vk::Buffer* spectrumBuffer() const { return &spectra_; }   // GpuMaterialSpectrum
    std::uint32_t triangleCount() const { return triangleCount_; }
    std::uint32_t nodeCount() const { return nodeCount_; }
    std::uint32_t materialCount() const { return materialCount_; }
    std::uint32_t textureCount() const { return textureCount_; }
    std::uint32_t emissiveCount() const { return emissiveCount_; }
    std::uint32_t lightCount() const { return lightCount_; }
    bool hasEnvironment() const { return hasEnvironment_; }
    std::uint32_t gratingPlaneCount() const { return gratingPlaneCount_; }
    std::uint32_t bvhDepth() const { return bvhDepth_; }
    double bvhBuildSeconds() const { return bvhBuildSeconds_; }
    // The specialization constant of every scene pass (shared/scene_features.h).
    std::uint32_t features() const { return features_; }

private:
    vk::Buffer triangles_, shading_, nodes_, materials_, textures_, texels_, emissive_, lights_, spectra_, gratings_,
        gratingPlanes_;
    vk::Buffer uplift_;       // shared/uplift_table.h
    vk::Buffer environment_;  // GpuEnvironmentInfo, then its texels
    std::uint32_t triangleCount_ = 0, nodeCount_ = 0, materialCount_ = 0, textureCount_ = 0;
    std::uint32_t emissiveCount_ = 0, lightCount_ = 0, gratingPlaneCount_ = 0, bvhDepth_ = 0, features_ = 0;
    bool hasEnvironment_ = false;
    double bvhBuildSeconds_ = 0.0;
};

}  // namespace huygens
