// What an emissive surface emits at a point: glTF's emissive factor × strength, times the
// emissive texture's (sRGB) texel where the material has one. Needs the scene buffers.
#ifndef HUYGENS_EMISSION_GLSL
#define HUYGENS_EMISSION_GLSL
#include "lib/scene_buffers.glsl"
#include "lib/textures.glsl"
#include "lib/uplift.glsl"

#define hasEmissiveTexture(material) \
    (sceneHas(kSceneFeatureTextures) && materials[material].emissiveTexture != kInvalidIndex)

// Linear RGB: the factor, modulated by the texture.
vec3 emissiveRgb(uint material, vec4 texCoords) {
    vec3 rgb = materials[material].emission;
    if (hasEmissiveTexture(material)) rgb *= sampleTexture(materials[material].emissiveTexture, texCoords, true).rgb;
    return rgb;
}

// As lib/spectrum.glsl emissionSpectrum takes it: coefficients (xyz) and scale (w; 0: dark).
// The factor alone was fitted on the host; factor × texel is a new colour, uplifted per
// texel like spectrum::fitEmission does (scale = 2·max, the shape from the uplift table).
vec4 surfaceEmission(uint material, vec4 texCoords) {
    vec4 fitted = materialSpectra[material].emission;
    if (!hasEmissiveTexture(material) || fitted.w <= 0.0) return fitted;  // the feature test first: see sceneHas
    vec3 rgb = max(emissiveRgb(material, texCoords), vec3(0.0));
    float scale = 2.0 * max(rgb.r, max(rgb.g, rgb.b));
    return scale > 0.0 ? vec4(upliftCoefficients(rgb / scale), scale) : vec4(0.0);
}
#endif
