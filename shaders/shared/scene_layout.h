// Scene buffers as the GPU reads them. Triangles are stored in BVH leaf order.
#ifndef HUYGENS_SCENE_LAYOUT_H
#define HUYGENS_SCENE_LAYOUT_H
#include "host_device.h"

HD_BEGIN_NAMESPACE

HD_CONST(uint, kInvalidIndex, 0xffffffffu);
HD_CONST(uint, kBvhMaxDepth, 48u);       // depth cap of the two-child build tree
HD_CONST(uint, kBvhWidth, 4u);           // children per node (GpuBvhNode)
// Deferred children the traversal can hold: the build checks its tree against it.
HD_CONST(uint, kBvhStackSize, 64u);
HD_CONST(uint, kBvhMaxLeafSize, 8u);     // SAH may stop splitting below this
// The traversal stack packs a child as index | count << kBvhIndexBits.
HD_CONST(uint, kBvhIndexBits, 27u);      // at most 134M triangles and nodes
HD_CONST(uint, kBvhMaxLeafCount, 31u);   // what the 5 remaining bits can hold
// Loop budget of one ray (node visits + triangle tests). A ray that runs out is counted
// as truncated, never silently shortened. Far below lavapipe's 65,535 total loop cap.
HD_CONST(uint, kTraversalBudget, 2048u);

// The scene's buffers in set 0, relative to a pass's first scene binding (its
// k<Pass>SceneBinding): declared once in lib/scene_buffers.glsl, bound by GpuScene.
// Triangles and nodes are uniform texel buffers (RGBA32UI), the rest storage buffers.
HD_CONST(uint, kSceneTriangleTexels, 0u);   // GpuTriangle, 3 texels each
HD_CONST(uint, kSceneShading, 1u);          // GpuTriangleShading
HD_CONST(uint, kSceneNodeTexels, 2u);       // GpuBvhNode, kBvhNodeTexels texels each
HD_CONST(uint, kSceneMaterials, 3u);        // GpuMaterial
HD_CONST(uint, kSceneTextures, 4u);         // GpuTexture
HD_CONST(uint, kSceneTexels, 5u);           // packed RGBA8 texels
HD_CONST(uint, kSceneMaterialSpectra, 6u);  // GpuMaterialSpectrum
HD_CONST(uint, kSceneEmissive, 7u);         // GpuEmissiveTriangle alias table
HD_CONST(uint, kScenePunctualLights, 8u);   // GpuPunctualLight
HD_CONST(uint, kSceneGratings, 9u);         // GpuGrating per material
HD_CONST(uint, kSceneUpliftTable, 10u);     // shared/uplift_table.h
HD_CONST(uint, kSceneGratingPlanes, 11u);   // GpuGratingPlane
HD_CONST(uint, kSceneEnvironment, 12u);     // GpuEnvironmentInfo, then GpuEnvironmentTexel[]
HD_CONST(uint, kSceneBindingCount, 13u);

// Geometry for intersection: 48 bytes.
struct GpuTriangle {
    vec3 v0;
    uint material;
    vec3 edge1;          // v1 - v0
    uint sourceIndex;    // index in Scene::triangles
    vec3 edge2;          // v2 - v0
    uint flags;          // kTriangleDoubleSided, ...
};
HD_CHECK_SIZE(GpuTriangle, 48);
HD_CHECK_OFFSET(GpuTriangle, edge1, 16);
HD_CHECK_OFFSET(GpuTriangle, edge2, 32);

HD_CONST(uint, kTriangleDoubleSided, 1u);
HD_CONST(uint, kTriangleEmissive, 2u);            // in the emissive table, at slot flags >> 8
HD_CONST(uint, kTriangleEmissiveSlotShift, 8u);

// Shading attributes, same order as GpuTriangle: 128 bytes. Vertex i's TEXCOORD_0 is
// (normalUi.w, v012[i]), its TEXCOORD_1 (uv1[2i], uv1[2i+1]); colours are linear RGBA as
// two packHalf2x16 words (rg, ba); tangents are packDirection words (lib/surface.glsl)
// with the bitangent signs in flags.
struct GpuTriangleShading {
    vec4 normalU0;  // vertex 0 normal (xyz), u (w)
    vec4 normalU1;
    vec4 normalU2;
    vec3 v012;      // v of the three vertices
    uint flags;     // kShadingHasTangents, 1 << (kShadingBitangentFlippedShift + i), kShadingHasColors
    vec4 uv1First;  // TEXCOORD_1 of vertices 0 and 1
    vec2 uv1Last;   // TEXCOORD_1 of vertex 2
    uint tangent0;
    uint tangent1;
    uint tangent2;
    uint colorRg0;
    uint colorRg1;
    uint colorRg2;
    uint colorBa0;
    uint colorBa1;
    uint colorBa2;
    uint pad0;
};
HD_CHECK_SIZE(GpuTriangleShading, 128);
HD_CHECK_OFFSET(GpuTriangleShading, flags, 60);
HD_CHECK_OFFSET(GpuTriangleShading, uv1Last, 80);
HD_CHECK_OFFSET(GpuTriangleShading, tangent0, 88);
HD_CHECK_OFFSET(GpuTriangleShading, colorRg0, 100);
HD_CHECK_OFFSET(GpuTriangleShading, colorBa0, 112);

HD_CONST(uint, kShadingHasTangents, 1u);          // all three vertices carry TANGENT
HD_CONST(uint, kShadingHasColors, 1u << 4);       // a vertex's COLOR_0 is not white
HD_CONST(uint, kShadingBitangentFlippedShift, 1u);  // bit 1 + i: vertex i's w is −1

// Four-child node holding every child's box, by axis (minX[k] is child k's), so that one
// fetch and one slab test of vec4s decide which children to visit: half the loop trips
// of a two-child tree. child[k] packs index | count << kBvhIndexBits: an inner node
// when count == 0, a leaf of `count` triangles from `index` when count > 0, absent when
// kInvalidIndex (its box is never tested).
struct GpuBvhNode {
    vec4 minX;
    vec4 minY;
    vec4 minZ;
    vec4 maxX;
    vec4 maxY;
    vec4 maxZ;
    uvec4 child;
};
HD_CHECK_SIZE(GpuBvhNode, 112);
HD_CHECK_OFFSET(GpuBvhNode, child, 96);
HD_CONST(uint, kBvhNodeTexels, 7u);  // RGBA32UI texels of one node

// Every material parameter the passes read: 144 bytes. Texture fields index GpuTexture
// entries or are kInvalidIndex.
struct GpuMaterial {
    vec4 baseColor;          // linear RGBA factor
    vec3 emission;           // emissive factor * strength
    uint baseColorTexture;
    float metallic;
    float roughness;
    float ior;
    float transmission;
    uint metallicRoughnessTexture;
    uint emissiveTexture;
    uint transmissionTexture;
    uint flags;
    float filmFactor;        // KHR_materials_iridescence
    float filmIor;
    float filmThicknessMin_nm;
    float filmThicknessMax_nm;
    uint filmTexture;
    uint filmThicknessTexture;
    uint normalTexture;
    uint metal;              // named metal (shared/materials_constants.h) or kInvalidIndex
    float specular;          // KHR_materials_specular specularFactor (dielectrics)
    float dispersion;        // KHR_materials_dispersion: 20 / Abbe number (glass; 0: none)
    float normalScale;       // normalTexture.scale: the map's x and y are scaled by it
    float clearcoat;         // KHR_materials_clearcoat factor (0: no coat)
    float clearcoatRoughness;
    uint clearcoatTexture;           // factor multiplier, red
    uint clearcoatRoughnessTexture;  // roughness multiplier, green
    uint clearcoatNormalTexture;
    float clearcoatNormalScale;
    float attenuationDistance;       // KHR_materials_volume; 0: no absorption
    uint pad0;
    uint pad1;
};
HD_CHECK_SIZE(GpuMaterial, 144);
HD_CHECK_OFFSET(GpuMaterial, clearcoat, 108);
HD_CHECK_OFFSET(GpuMaterial, metallic, 32);
HD_CHECK_OFFSET(GpuMaterial, filmFactor, 64);

// A material's colours as spectra (RGB → spectrum uplift, src/spectrum): 48 bytes.
// Reflectance ρ(λ) = sigmoidPolynomial(reflectance, λ); emission
// L(λ) = emissionSpectrum(emission, λ) (lib/spectrum.glsl); the volume's attenuation
// colour T(λ) = sigmoidPolynomial(attenuation, λ), whose absorption coefficient is
// −ln T(λ) / GpuMaterial::attenuationDistance.
struct GpuMaterialSpectrum {
    vec3 reflectance;    // base colour factor's sigmoid-polynomial coefficients
    float baseLuminance; // Rec.709 luminance of the base colour factor (texture modulation)
    vec4 emission;       // emission's coefficients (xyz) and scale (w); w = 0: not emissive
    vec3 attenuation;    // attenuation colour's sigmoid-polynomial coefficients
    uint pad0;
    vec3 emissionRgb;    // spectrum::emissionRgb(emission): the emission seen directly
    uint pad1;
};
HD_CHECK_SIZE(GpuMaterialSpectrum, 64);
HD_CHECK_OFFSET(GpuMaterialSpectrum, emissionRgb, 48);

// Textures are packed by hand into one texel buffer (lavapipe has no descriptor
// indexing): RGBA8 texels, one uint each, rows top to bottom.
// A texture as one material slot reads it: its texels, and its KHR_texture_transform
// as the two rows of the affine map uv' = (uRow · (u, v, 1), vRow · (u, v, 1)): 48 bytes.
// Slots of one image with different transforms have one entry each, sharing texels.
struct GpuTexture {
    uint firstTexel;
    uint width;
    uint height;
    uint flags;
    vec3 uRow;
    uint pad0;
    vec3 vRow;
    uint pad1;
};
HD_CHECK_SIZE(GpuTexture, 48);
HD_CHECK_OFFSET(GpuTexture, uRow, 16);
HD_CHECK_OFFSET(GpuTexture, vRow, 32);

HD_CONST(uint, kTextureTexCoord1, 1u);  // flags: the slot reads TEXCOORD_1, not TEXCOORD_0

// Power-proportional emissive triangle choice (Vose alias table): 16 bytes.
struct GpuEmissiveTriangle {
    uint triangle;      // index in GPU (BVH) order
    float probability;  // of keeping this slot
    uint alias;         // slot taken otherwise
    float pdf;          // probability of choosing this triangle = power / total
};
HD_CHECK_SIZE(GpuEmissiveTriangle, 16);

// The light index of the environment where a light index is stored (reservoirs' n2 of
// a kSampleDirectional sample, the solve pass's light samples).
HD_CONST(uint, kEnvironmentLight, 0xfffffffeu);

struct GpuPunctualLight {
    vec3 position;
    uint type;           // 0 point, 1 spot, 2 directional
    vec3 direction;      // direction the light travels
    float range;         // 0: infinite
    vec3 spectrum;       // uplifted colour x intensity: emissionSpectrum coefficients (xyz) ...
    float cosInner;
    float cosOuter;
    float spectrumScale; // ... and scale (w), lib/spectrum.glsl; cd (point/spot) or lux
    uint pad0;
    uint pad1;
};
HD_CHECK_SIZE(GpuPunctualLight, 64);

// The environment light (include/huygens/scene.hpp Environment), at the start of its
// buffer: 32 bytes, then width x height GpuEnvironmentTexel in the map's row order.
struct GpuEnvironmentInfo {
    uint width;
    uint height;
    uint texelCount;   // width x height; 0: the scene has no environment
    float rotation_rad;  // about +Y
    float pdfScale;    // texel pdf -> solid-angle pdf: width x height / (2π²) (÷ sin θ)
    uint pad0;
    uint pad1;
    uint pad2;
};
HD_CHECK_SIZE(GpuEnvironmentInfo, 32);

// One texel: its radiance as lib/spectrum.glsl emissionSpectrum takes it (× intensity),
// that spectrum's RGB (what the camera sees of it directly), and its slot of the alias
// table that picks texels ∝ luminance × sin θ: 40 bytes.
struct GpuEnvironmentTexel {
    vec4 emission;      // sigmoid coefficients (xyz), scale (w)
    vec3 rgb;           // spectrum::emissionRgb(emission)
    float probability;  // of keeping this slot
    uint alias;         // slot taken otherwise
    float pdf;          // probability of choosing this texel
};
HD_CHECK_SIZE(GpuEnvironmentTexel, 40);
HD_CHECK_OFFSET(GpuEnvironmentTexel, probability, 28);

HD_END_NAMESPACE
#endif
