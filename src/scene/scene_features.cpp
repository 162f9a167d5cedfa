#include "scene/scene_features.hpp"

#include "scene/gpu_scene.hpp"
#include "shared/scene_features.h"

namespace huygens {
namespace {

// The kinds lib/materials/material.glsl pltMaterial can give the material, in its order:
// grating, else glass (transmission > 0), else conductor (metallic >= 0.5), else coated (an
// interface), else diffuse. A metallic-roughness texture scales metallic and roughness by
// texels in [0, 1], so with one the material can be either side of the metallic threshold.
std::uint32_t materialFeatures(const gpu::GpuMaterial& m, const gpu::GpuGrating& grating, bool hasTextures) {
    const bool scaled = hasTextures && m.metallicRoughnessTexture != gpu::kInvalidIndex;
    const bool canConduct = m.metallic >= 0.5f;
    const bool canBeDielectric = m.metallic < 0.5f || scaled;
    const bool transmits = m.transmission > 0.0f;
    const std::uint32_t glossy = m.roughness * m.roughness >= gpu::kGlossyMinAlpha ? gpu::kSceneFeatureGlossy : 0u;
    std::uint32_t features = m.filmFactor > 0.0f ? gpu::kSceneFeatureFilm : 0u;
    // A coat is an interface of its own, glossy when rough (its texture only scales the
    // roughness down), over coated and conductor kinds: a dielectric under one is coated.
    if (m.clearcoat > 0.0f) {
        features |= gpu::kSceneFeatureClearcoat;
        if (canBeDielectric) features |= gpu::kSceneFeatureCoated;
        if (m.clearcoatRoughness * m.clearcoatRoughness >= gpu::kGlossyMinAlpha) features |= gpu::kSceneFeatureGlossy;
        if (hasTextures && m.clearcoatNormalTexture != gpu::kInvalidIndex) features |= gpu::kSceneFeatureNormalMaps;
    }
    if (m.transmission > 0.0f && m.attenuationDistance > 0.0f) features |= gpu::kSceneFeatureVolume;
    if (hasTextures && m.normalTexture != gpu::kInvalidIndex) features |= gpu::kSceneFeatureNormalMaps;
    if (grating.profile != gpu::kGratingProfileNone) {
        features |= gpu::kSceneFeatureGrating;
        if (canConduct) features |= gpu::kSceneFeatureConductor;
        if (canBeDielectric && transmits) features |= gpu::kSceneFeatureTransmission;
        return features;  // smooth: no glossy lobe
    }
    if (transmits) {
        features |= gpu::kSceneFeatureTransmission | glossy;  // rough glass: glossy lobes
        // A transmission texture scales the factor by texels in [0, 1]: where one is 0 the
        // material is what it would be without transmission.
        if (!hasTextures || m.transmissionTexture == gpu::kInvalidIndex) return features;
    }
    const bool interface = canConduct || (canBeDielectric && (m.specular > 0.0f || m.filmFactor > 0.0f));
    if (canConduct) features |= gpu::kSceneFeatureConductor | glossy;
    if (canBeDielectric && (m.specular > 0.0f || m.filmFactor > 0.0f)) features |= gpu::kSceneFeatureCoated | glossy;
    // A roughness texture scales the roughness by texels in [0, 1]: smooth where one is 0.
    const bool canBeMirror = m.roughness * m.roughness <= gpu::kMirrorMaxAlpha || scaled;
    if (interface && canBeMirror && m.clearcoat <= 0.0f) features |= gpu::kSceneFeatureMirrors;
    return features;
}

}  // namespace

std::uint32_t sceneFeatures(const PackedScene& scene) {
    const bool hasTextures = !scene.textures.empty();
    std::uint32_t features = hasTextures ? gpu::kSceneFeatureTextures : 0u;
    for (std::size_t i = 0; i < scene.materials.size(); ++i) {
        features |= materialFeatures(scene.materials[i], scene.materialGratings[i], hasTextures);
        // Every emissive triangle has an emissive material (Scene::finalize), so this
        // covers the emissive table too.
        if (scene.materialSpectra[i].emission.w > 0.0f) features |= gpu::kSceneFeatureAreaLights;
    }
    if (!scene.lights.empty()) features |= gpu::kSceneFeaturePunctualLights;
    if (scene.vertexColors) features |= gpu::kSceneFeatureVertexColors;
    if (scene.environment.info.texelCount > 0) features |= gpu::kSceneFeatureEnvironment;
    return features;
}

}  // namespace huygens
