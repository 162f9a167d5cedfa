// The scene feature mask (shared/scene_features.h) that compiles unused material code out
// of the passes: every material kind lib/materials/material.glsl can give a material must keep
// its bits, or the specialized pipeline renders it wrong.
#include <gtest/gtest.h>

#include "huygens/scene.hpp"
#include "scene/gpu_scene.hpp"
#include "scene/scene_features.hpp"
#include "shared/scene_features.h"

namespace huygens {
namespace {

using namespace gpu;

gpu::GpuMaterial dielectric(float specular, float roughness) {
    gpu::GpuMaterial m{};
    m.baseColor = glm::vec4(0.5f, 0.5f, 0.5f, 1.0f);
    m.metallic = 0.0f;
    m.roughness = roughness;
    m.ior = 1.5f;
    m.specular = specular;
    m.baseColorTexture = m.metallicRoughnessTexture = m.emissiveTexture = m.transmissionTexture = kInvalidIndex;
    m.filmTexture = m.filmThicknessTexture = m.normalTexture = m.metal = kInvalidIndex;
    return m;
}

PackedScene withMaterial(const gpu::GpuMaterial& m, const gpu::GpuGrating& grating = {}) {
    PackedScene scene;
    scene.materials.push_back(m);
    scene.materialSpectra.push_back({});
    scene.materialGratings.push_back(grating);
    return scene;
}

gpu::GpuGrating sinusoidalGrating() {
    gpu::GpuGrating g{};
    g.profile = kGratingProfileSinusoidal;
    return g;
}

TEST(SceneFeatures, LambertianOnlyNeedsNoMaterialCode) {
    EXPECT_EQ(sceneFeatures(withMaterial(dielectric(0.0f, 1.0f))), 0u);
}

TEST(SceneFeatures, DielectricInterfaceIsCoatedAndGlossyWhenRough) {
    EXPECT_EQ(sceneFeatures(withMaterial(dielectric(1.0f, 1.0f))), kSceneFeatureCoated | kSceneFeatureGlossy);
    // roughness 0.05: α = 0.0025 < kGlossyMinAlpha, a mirror.
    EXPECT_EQ(sceneFeatures(withMaterial(dielectric(1.0f, 0.05f))), kSceneFeatureCoated | kSceneFeatureMirrors);
    // roughness 0.1: α = 0.01, glossy, but at most kMirrorMaxAlpha: its coherent mirror may
    // still be a mirror receiver's; roughness 0.2 (α = 0.04) is only glossy.
    EXPECT_EQ(sceneFeatures(withMaterial(dielectric(1.0f, 0.1f))),
              kSceneFeatureCoated | kSceneFeatureGlossy | kSceneFeatureMirrors);
    EXPECT_EQ(sceneFeatures(withMaterial(dielectric(1.0f, 0.2f))), kSceneFeatureCoated | kSceneFeatureGlossy);
}

TEST(SceneFeatures, MetalIsAConductorAndATextureCanMakeItADielectric) {
    gpu::GpuMaterial metal = dielectric(1.0f, 0.5f);
    metal.metallic = 1.0f;
    EXPECT_EQ(sceneFeatures(withMaterial(metal)), kSceneFeatureConductor | kSceneFeatureGlossy);
    // The metallic-roughness texture scales metallic by a texel in [0, 1]: either kind.
    metal.metallicRoughnessTexture = 0;
    PackedScene textured = withMaterial(metal);
    textured.textures.push_back({0, 1, 1, 0});
    textured.texels.push_back(0xffffffffu);
    // ... and roughness by one: either smooth or rough.
    EXPECT_EQ(sceneFeatures(textured), kSceneFeatureConductor | kSceneFeatureCoated | kSceneFeatureGlossy |
                                           kSceneFeatureTextures | kSceneFeatureMirrors);
}

TEST(SceneFeatures, GlassTransmitsAndIsGlossyWhenRough) {
    gpu::GpuMaterial glass = dielectric(1.0f, 0.5f);
    glass.transmission = 1.0f;
    EXPECT_EQ(sceneFeatures(withMaterial(glass)), kSceneFeatureTransmission | kSceneFeatureGlossy);
    glass.roughness = 0.05f;  // below kGlossyMinAlpha: smooth
    EXPECT_EQ(sceneFeatures(withMaterial(glass)), kSceneFeatureTransmission);
}

// A transmission texture scales the factor by texels in [0, 1]: where a texel is 0 the
// material is the coated dielectric it would be without transmission.
TEST(SceneFeatures, TransmissionTextureKeepsTheOpaqueKind) {
    gpu::GpuMaterial glass = dielectric(1.0f, 0.05f);
    glass.transmission = 1.0f;
    glass.transmissionTexture = 0;
    PackedScene textured = withMaterial(glass);
    textured.textures.push_back({0, 1, 1, 0});
    EXPECT_EQ(sceneFeatures(textured),
              kSceneFeatureTextures | kSceneFeatureTransmission | kSceneFeatureCoated | kSceneFeatureMirrors);
}

TEST(SceneFeatures, FilmMakesACoatingEvenWithoutSpecular) {
    gpu::GpuMaterial film = dielectric(0.0f, 0.02f);
    film.filmFactor = 1.0f;
    EXPECT_EQ(sceneFeatures(withMaterial(film)), kSceneFeatureFilm | kSceneFeatureCoated | kSceneFeatureMirrors);
}

// Mirror receivers need a smooth interface without a clear coat (lib/mirror_receiver.glsl).
TEST(SceneFeatures, MirrorsAreSmoothUncoatedInterfaces) {
    gpu::GpuMaterial metal = dielectric(1.0f, 0.0f);
    metal.metallic = 1.0f;
    EXPECT_EQ(sceneFeatures(withMaterial(metal)), kSceneFeatureConductor | kSceneFeatureMirrors);
    metal.clearcoat = 1.0f;
    EXPECT_EQ(sceneFeatures(withMaterial(metal)) & kSceneFeatureMirrors, 0u);
    EXPECT_EQ(sceneFeatures(withMaterial(dielectric(0.0f, 0.0f))) & kSceneFeatureMirrors, 0u)
        << "Lambertian: no interface";
    EXPECT_EQ(sceneFeatures(withMaterial(dielectric(1.0f, 0.5f))) & kSceneFeatureMirrors, 0u) << "rough";
}

TEST(SceneFeatures, GratingKeepsItsBaseInterface) {
    gpu::GpuMaterial onMetal = dielectric(1.0f, 0.5f);
    onMetal.metallic = 1.0f;
    EXPECT_EQ(sceneFeatures(withMaterial(onMetal, sinusoidalGrating())), kSceneFeatureGrating | kSceneFeatureConductor);
    gpu::GpuMaterial onGlass = dielectric(1.0f, 0.5f);
    onGlass.transmission = 1.0f;
    EXPECT_EQ(sceneFeatures(withMaterial(onGlass, sinusoidalGrating())),
              kSceneFeatureGrating | kSceneFeatureTransmission);
}

TEST(SceneFeatures, LightsAreFeaturesToo) {
    PackedScene scene = withMaterial(dielectric(0.0f, 1.0f));
    scene.materialSpectra[0].emission = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    EXPECT_EQ(sceneFeatures(scene), kSceneFeatureAreaLights);
    scene.materialSpectra[0].emission = glm::vec4(0.0f);
    scene.lights.push_back({});
    EXPECT_EQ(sceneFeatures(scene), kSceneFeaturePunctualLights);
}

// The built-in scenes each show one effect, so each leaves other code out.
TEST(SceneFeatures, BuiltinScenesLeaveOutWhatTheyDoNotShow) {
    const std::uint32_t grating = packScene(Scene::builtin("grating")).features;
    EXPECT_NE(grating & kSceneFeatureGrating, 0u);
    EXPECT_EQ(grating & (kSceneFeatureFilm | kSceneFeatureTransmission), 0u);
    const std::uint32_t film = packScene(Scene::builtin("thin-film-sphere")).features;
    EXPECT_NE(film & kSceneFeatureFilm, 0u);
    EXPECT_EQ(film & (kSceneFeatureGrating | kSceneFeatureTransmission), 0u);
    const std::uint32_t showcase = packScene(Scene::builtin("wave-optics")).features;
    EXPECT_EQ(showcase & (kSceneFeatureFilm | kSceneFeatureGrating), kSceneFeatureFilm | kSceneFeatureGrating);
}

}  // namespace
}  // namespace huygens
