// The scene's feature bitmask (shared/scene_features.h) as a specialization constant.
// Unspecialized (probe shaders, or RenderOptions::specializeShaders off) every feature
// is on.
#ifndef HUYGENS_SCENE_FEATURES_GLSL
#define HUYGENS_SCENE_FEATURES_GLSL
#include "shared/scene_features.h"

layout(constant_id = kSceneFeaturesConstantId) const uint kSceneFeatures = kSceneFeaturesAll;

// A macro, not a function: each test is then a specialization-constant expression where
// it is written, and the host's pruning (src/vk/spirv_pruning.hpp) removes the branches it
// decides without inlining anything. The predicates built on it (lib/materials/) are
// macros for the same reason. Write the feature test first in a condition: SPIRV-Tools
// folds `false && x` and branches on constants, not `x && false` nor `false || x`. A
// macro's argument is evaluated at each use: pass a variable, not a call.
#define sceneHas(feature) ((kSceneFeatures & (feature)) != 0u)
#endif
