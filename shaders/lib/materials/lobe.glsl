// The lobe a path vertex's outgoing direction was sampled from, as PathVertex.lobe stores
// it (shared/plt_layout.h): a kind, a grating order and flags in one word; and the sample
// every material kind's `<kind>Sample` returns.
#ifndef HUYGENS_MATERIALS_LOBE_GLSL
#define HUYGENS_MATERIALS_LOBE_GLSL
#include "lib/scene_features.glsl"
#include "shared/plt_layout.h"

uint packLobe(uint kind, int order, uint flags) {
    return kind | (uint(order + kLobeOrderBias) << kLobeOrderShift) | flags;
}
uint lobeKind(uint lobe) { return lobe & kLobeKindMask; }
int lobeOrder(uint lobe) { return int((lobe >> kLobeOrderShift) & kLobeOrderMask) - kLobeOrderBias; }

#define isGratingLobe(lobe) \
    (sceneHas(kSceneFeatureGrating) && (lobeKind(lobe) == kLobeGratingOrder || lobeKind(lobe) == kLobeGratingTransmission))
// Whether a lobe crosses the surface (the next vertex is on the far side).
#define lobeTransmits(lobe)                                                                            \
    (sceneHas(kSceneFeatureTransmission) &&                                                            \
     (lobeKind(lobe) == kLobeSpecularTransmission || lobeKind(lobe) == kLobeGratingTransmission ||    \
      lobeKind(lobe) == kLobeGlossyTransmission))

struct LobeSample {
    vec3 direction;  // leaving the surface (toward the next vertex)
    float pdf;       // solid angle, or a probability for delta lobes
    uint lobe;       // packLobe(kind, order, flags)
    float weight;    // hero f cos / pdf estimate, for Russian roulette
};
#endif
