// KHR_materials_volume: Beer–Lambert absorption inside glass (docs/physics.md "Volume
// absorption"). A path segment that runs inside a glass object (solve.comp
// propagateSegment) keeps T(λ)^(length / attenuationDistance) of its light, T the
// uplifted attenuation colour: absorption coefficient −ln T(λ) / attenuationDistance.
#ifndef HUYGENS_MATERIALS_VOLUME_GLSL
#define HUYGENS_MATERIALS_VOLUME_GLSL
#include "lib/scene_buffers.glsl"
#include "lib/spectrum.glsl"

#define absorbs(material) (sceneHas(kSceneFeatureVolume) && materials[material].attenuationDistance > 0.0)

vec4 volumeTransmittance(uint material, float length_m, vec4 lambda_nm) {
    if (!absorbs(material)) return vec4(1.0);
    vec4 colour = sigmoidPolynomial4(materialSpectra[material].attenuation, lambda_nm);
    return exp(log(max(colour, vec4(1e-6))) * (length_m / materials[material].attenuationDistance));
}
#endif
