// Which material and light features a scene has: one bitmask, specialization constant
// kSceneFeaturesConstantId of every scene pass (lib/scene_features.glsl), computed on the
// host from the packed scene (src/scene/scene_features.cpp). A feature the scene lacks
// is a constant false in the shader, so its code is compiled out: lavapipe runs both
// sides of every branch under a mask, so code a scene never takes still costs its time
// (docs/performance.md "Scene specialization").
#ifndef HUYGENS_SCENE_FEATURES_H
#define HUYGENS_SCENE_FEATURES_H
#include "host_device.h"

HD_BEGIN_NAMESPACE

// Specialization constant ids 0..7 are the passes' own; the scene's bitmask comes after.
HD_CONST(uint, kSceneFeaturesConstantId, 8u);

HD_CONST(uint, kSceneFeatureFilm, 1u << 0);          // KHR_materials_iridescence
HD_CONST(uint, kSceneFeatureGrating, 1u << 1);       // a grating in a material's extras
HD_CONST(uint, kSceneFeatureTransmission, 1u << 2);  // glass, or a grating on glass
HD_CONST(uint, kSceneFeatureConductor, 1u << 3);     // metallic >= 0.5 somewhere
HD_CONST(uint, kSceneFeatureCoated, 1u << 4);        // a dielectric interface over the diffuse base
HD_CONST(uint, kSceneFeatureGlossy, 1u << 5);        // a rough interface (GGX lobe)
HD_CONST(uint, kSceneFeatureTextures, 1u << 6);      // any texture
HD_CONST(uint, kSceneFeatureAreaLights, 1u << 7);    // emissive triangles
HD_CONST(uint, kSceneFeaturePunctualLights, 1u << 8);  // KHR_lights_punctual (or the default light)
HD_CONST(uint, kSceneFeatureNormalMaps, 1u << 9);    // a material's normalTexture
HD_CONST(uint, kSceneFeatureEnvironment, 1u << 10);  // an environment light (a file's, --env, or the default)
HD_CONST(uint, kSceneFeatureVertexColors, 1u << 11);  // COLOR_0 other than white
HD_CONST(uint, kSceneFeatureClearcoat, 1u << 12);  // KHR_materials_clearcoat on a material
HD_CONST(uint, kSceneFeatureVolume, 1u << 13);     // KHR_materials_volume absorption in glass
// A coated or conductor interface without a clear coat, not glass or a grating, smooth or
// with GGX α at most kMirrorMaxAlpha: x1 there may be a mirror receiver's mirror
// (lib/mirror_receiver.glsl).
HD_CONST(uint, kSceneFeatureMirrors, 1u << 14);
HD_CONST(uint, kSceneFeaturesAll, 0x7fffu);

// GGX α below which a rough interface is a mirror (lib/materials/material.glsl): the host
// needs it to tell whether a scene has a glossy lobe.
HD_CONST(float, kGlossyMinAlpha, 0.01f);
// The roughest interface whose coherent mirror may outweigh its glossy lobe and base
// (α = roughness²: roughness ~0.14, an RMS height of 100 nm).
HD_CONST(float, kMirrorMaxAlpha, 0.02f);

HD_END_NAMESPACE

#endif
