// What a glTF material becomes at a surface point: its kind, the parameters every kind's
// code reads (PltMaterial, filled by pltMaterial), and which lobes the kind has. The
// kinds' own code is in the files beside this one; lib/materials/materials.glsl is the
// one dispatch over them (docs/architecture.md "How to add a material").
#ifndef HUYGENS_MATERIALS_MATERIAL_GLSL
#define HUYGENS_MATERIALS_MATERIAL_GLSL
#include "lib/emission.glsl"
#include "lib/grating.glsl"
#include "lib/microfacet.glsl"
#include "lib/scene_buffers.glsl"
#include "lib/spectrum.glsl"
#include "lib/surface.glsl"
#include "lib/textures.glsl"
#include "lib/uplift.glsl"
#include "lib/materials/lobe.glsl"

const uint kMaterialDiffuse = 0u;
const uint kMaterialCoated = 1u;
const uint kMaterialConductor = 2u;
const uint kMaterialGlass = 3u;
const uint kMaterialGrating = 4u;
// kGlossyMinAlpha (shared/scene_features.h): the GGX α below which the glossy lobe is
// folded into the mirror (roughness < 0.1): a lobe narrower than ~0.6° cannot be told
// from a mirror at image resolution, and sampling it against area lights would only make
// fireflies (docs/physics.md "Rough interfaces").

struct PltMaterial {
    uint kind;
    vec3 reflectance;      // sigmoid coefficients of the base colour
    vec3 baseColor;        // linear RGB factor x texture (conductor index mapping)
    float ior;
    float dispersion;      // KHR_materials_dispersion: 20 / Abbe number (glass)
    float transmission;    // KHR_materials_transmission factor × texture: glass's refracted share
    float specularWeight;  // KHR_materials_specular: scales a dielectric's interface
    float alpha;           // GGX α of the glossy lobe; 0: the interface is a mirror
    float heightRms_nm;    // RMS height behind the coherent fraction (0: smooth)
    float coat;            // KHR_materials_clearcoat factor × texture (0: no coat; coated and conductor only)
    float coatAlpha;       // the coat's GGX α; 0: a mirror
    float coatHeightRms_nm;
    vec3 coatNormal;       // the coat's normal, on the geometric front's side (SurfacePoint)
    float filmFactor;
    float filmIor;
    float filmThickness_nm;
    vec4 emission;         // lib/spectrum.glsl emissionSpectrum coefficients; w = 0: none
    bool conductorBase;    // grating: on a conductor (else on the dielectric)
    bool gratingTransmits; // grating on glass (KHR_materials_transmission): transmitted orders too
    uint metal;            // named metal (extras) or kInvalidIndex: the base-colour mapping
    uint gratingMaterial;  // gratings: where its GpuGrating is (materialGratings), read at use
    vec3 gratingVector;    // ĝ in world space
    // Whether the side the shading normal is turned to (the viewer's) is the geometric
    // front: which side of glass is air. Set by whoever knows the viewer (pltMaterial
    // cannot): the solve's path vertices and materialSample; true otherwise (resampling
    // receivers, which are never glass).
    bool viewerInFront;
};

// The kinds, each false by constant where the scene lacks the feature (shared/
// scene_features.h): the compiler drops the code behind them. Macros, as every predicate
// here: a specialization-constant test at each call site (lib/scene_features.glsl).
#define isGrating(m) (sceneHas(kSceneFeatureGrating) && (m).kind == kMaterialGrating)
#define isGlass(m) (sceneHas(kSceneFeatureTransmission) && (m).kind == kMaterialGlass)
#define isConductor(m) (sceneHas(kSceneFeatureConductor) && (m).kind == kMaterialConductor)
#define isCoated(m) (sceneHas(kSceneFeatureCoated) && (m).kind == kMaterialCoated)
#define hasFilm(m) (sceneHas(kSceneFeatureFilm) && (m).filmFactor > 0.0)

// ĝ on a surface of normal n: at orientation 0, world +x projected onto the surface (+z
// where the surface faces ±x), the same on every triangle of a plate, whatever its
// meshing (not the TANGENT attribute, whose frame can turn from triangle to triangle).
vec3 surfaceGratingVector(vec3 n, float orientation_rad) {
    vec3 axis = abs(n.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 0.0, 1.0);
    return gratingVector(n, axis, orientation_rad);
}

PltMaterial pltMaterial(SurfacePoint p) {
    GpuMaterial g = materials[p.material];
    GpuMaterialSpectrum spectrum = materialSpectra[p.material];
    PltMaterial m;
    vec4 base = g.baseColor;
    m.reflectance = spectrum.reflectance;  // fitted on the host for the factor alone
    bool textured = sceneHas(kSceneFeatureTextures) && g.baseColorTexture != kInvalidIndex;
    if (textured) base *= sampleTexture(g.baseColorTexture, p.texCoords, true);
    // COLOR_0 multiplies the base colour (glTF); white leaves the host's fit in place, so
    // a pipeline with the feature renders uncoloured surfaces as one without it does.
    bool coloured = sceneHas(kSceneFeatureVertexColors) && p.color != vec3(1.0);
    base.rgb *= p.color;
    // factor × texel × colour is a new colour: uplifted per point through the table.
    if (textured || coloured) m.reflectance = upliftCoefficients(base.rgb);
    m.baseColor = base.rgb;
    m.ior = g.ior;
    m.dispersion = g.dispersion;
    m.specularWeight = clamp(g.specular, 0.0, 1.0);
    // glTF's metallic-roughness texture: roughness in green, metalness in blue (linear).
    float roughness = g.roughness;
    float metallic = g.metallic;
    if (sceneHas(kSceneFeatureTextures) && g.metallicRoughnessTexture != kInvalidIndex) {
        vec4 texel = sampleTexture(g.metallicRoughnessTexture, p.texCoords, false);
        roughness *= texel.g;
        metallic *= texel.b;
    }
    float alpha = roughness * roughness;
    m.alpha = sceneHas(kSceneFeatureGlossy) && alpha >= kGlossyMinAlpha ? alpha : 0.0;
    m.heightRms_nm = m.alpha > 0.0 ? roughnessToHeightRms_nm(roughness) : 0.0;
    // KHR_materials_clearcoat: factor × red, roughness × green (linear).
    m.coat = sceneHas(kSceneFeatureClearcoat) ? g.clearcoat : 0.0;
    float coatRoughness = g.clearcoatRoughness;
    if (sceneHas(kSceneFeatureClearcoat) && sceneHas(kSceneFeatureTextures)) {
        if (g.clearcoatTexture != kInvalidIndex) m.coat *= sampleTexture(g.clearcoatTexture, p.texCoords, false).r;
        if (g.clearcoatRoughnessTexture != kInvalidIndex)
            coatRoughness *= sampleTexture(g.clearcoatRoughnessTexture, p.texCoords, false).g;
    }
    float coatAlpha = coatRoughness * coatRoughness;
    m.coatAlpha = sceneHas(kSceneFeatureGlossy) && coatAlpha >= kGlossyMinAlpha ? coatAlpha : 0.0;
    m.coatHeightRms_nm = m.coatAlpha > 0.0 ? roughnessToHeightRms_nm(coatRoughness) : 0.0;
    m.coatNormal = p.coatNormal;
    // KHR_materials_iridescence: the factor times the texture's red channel; the thickness
    // from minimum to maximum by the thickness texture's green channel (the maximum
    // without one).
    m.filmFactor = sceneHas(kSceneFeatureFilm) ? g.filmFactor : 0.0;
    if (sceneHas(kSceneFeatureTextures) && g.filmTexture != kInvalidIndex)
        m.filmFactor *= sampleTexture(g.filmTexture, p.texCoords, false).r;
    m.filmIor = g.filmIor;
    m.filmThickness_nm = g.filmThicknessMax_nm;
    if (sceneHas(kSceneFeatureTextures) && g.filmThicknessTexture != kInvalidIndex)
        m.filmThickness_nm = mix(g.filmThicknessMin_nm, g.filmThicknessMax_nm,
                                 sampleTexture(g.filmThicknessTexture, p.texCoords, false).g);
    m.emission = sceneHas(kSceneFeatureAreaLights) ? surfaceEmission(p.material, p.texCoords) : vec4(0.0);
    GpuGrating grating = materialGratings[p.material];
    m.gratingMaterial = p.material;
    m.conductorBase = sceneHas(kSceneFeatureConductor) && metallic >= 0.5;
    // KHR_materials_transmission: the factor times the texture's red channel (linear).
    m.transmission = sceneHas(kSceneFeatureTransmission) ? g.transmission : 0.0;
    if (sceneHas(kSceneFeatureTransmission) && sceneHas(kSceneFeatureTextures) &&
        g.transmissionTexture != kInvalidIndex)
        m.transmission *= sampleTexture(g.transmissionTexture, p.texCoords, false).r;
    m.gratingTransmits = sceneHas(kSceneFeatureTransmission) && !m.conductorBase && m.transmission > 0.0;
    m.metal = g.metal;
    m.viewerInFront = true;
    m.gratingVector = surfaceGratingVector(p.shadingNormal, grating.orientation_rad);
    if (sceneHas(kSceneFeatureGrating) && grating.profile != kGratingProfileNone) m.kind = kMaterialGrating;
    else if (sceneHas(kSceneFeatureTransmission) && m.transmission > 0.0) m.kind = kMaterialGlass;
    else if (m.conductorBase) m.kind = kMaterialConductor;
    else if (sceneHas(kSceneFeatureCoated) && (m.specularWeight > 0.0 || m.filmFactor > 0.0 || m.coat > 0.0))
        m.kind = kMaterialCoated;
    else m.kind = kMaterialDiffuse;
    // The coat is layered over coated and conductor kinds only (docs/physics.md "Clear coat").
    if (m.kind != kMaterialCoated && m.kind != kMaterialConductor) m.coat = 0.0;
    // Smooth surfaces: gratings have no glossy lobe yet.
    if (isGrating(m) || m.kind == kMaterialDiffuse) m.alpha = 0.0;
    return m;
}

#define hasInterfaceLobes(m) (isCoated(m) || isConductor(m))
// Glass that refracts only part of what enters (transmission < 1) has the Lambertian base
// for the rest, on its front: seen from inside, that share is absorbed.
#define glassHasBase(m) (isGlass(m) && (m).transmission < 1.0 && (m).viewerInFront)
#define hasDiffuseBase(m) ((m).kind == kMaterialDiffuse || isCoated(m) || glassHasBase(m))
// The glossy lobe: the interface's, the clear coat's, or both.
#define hasGlossyLobe(m)                                                                                   \
    (sceneHas(kSceneFeatureGlossy) &&                                                                      \
     ((m).alpha > 0.0 || (sceneHas(kSceneFeatureClearcoat) && (m).coat > 0.0 && (m).coatAlpha > 0.0)) &&  \
     hasInterfaceLobes(m))
// Rough glass: glossy reflection and transmission (lib/materials/glass.glsl).
#define hasGlassGlossy(m) (sceneHas(kSceneFeatureGlossy) && (m).alpha > 0.0 && isGlass(m))
// Whether the BSDF has a non-delta part (diffuse or glossy): what NEE works with.
#define hasNonDeltaLobe(m) (hasDiffuseBase(m) || hasGlossyLobe(m) || hasGlassGlossy(m))
// Whether x1 on this material is a reservoir receiver (docs/resampling.md): non-delta
// reflection. Glass (rough, or with a diffuse base) is solved per pixel as in plt: its
// receivers would need the media of both sides and light from behind.
#define resamplesAt(m) ((hasDiffuseBase(m) || hasGlossyLobe(m)) && !isGlass(m))
// Whether any material of the scene has a delta lobe (mirror, refraction, grating order).
#define sceneHasDeltaLobes() \
    sceneHas(kSceneFeatureGrating | kSceneFeatureTransmission | kSceneFeatureConductor | kSceneFeatureCoated)

// Emitted radiance spectrum leaving the front face (geometric normal side) toward `toViewer`.
vec4 emittedRadiance(PltMaterial m, SurfacePoint p, vec3 toViewer, vec4 lambda_nm) {
    if (m.emission.w <= 0.0 || dot(p.geometricNormal, toViewer) <= 0.0) return vec4(0.0);
    return emissionSpectrum4(m.emission, lambda_nm);
}
#endif
