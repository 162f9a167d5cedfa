// The scene's feature bitmask (shared/scene_features.h) as a specialization constant.
// Unspecialized (probe shaders, or RenderOptions::specializeShaders off) every feature
// is on.
#ifndef HUYGENS_SCENE_FEATURES_GLSL
#define HUYGENS_SCENE_FEATURES_GLSL
#include "shared/scene_features.h"

layout(constant_id = kSceneFeaturesConstantId) const uint kSceneFeatures = kSceneFeaturesAll;

bool sceneHas(uint feature) { return (kSceneFeatures & feature) != 0u; }
#endif
