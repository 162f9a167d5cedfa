// Scene storage buffers, declared once for every pass. Define SCENE_BINDING (the pass's
// k<Pass>SceneBinding) before including: the scene takes bindings SCENE_BINDING +
// kScene* of set 0 (shared/scene_layout.h), bound by GpuScene::bindings().
#ifndef HUYGENS_SCENE_BUFFERS_GLSL
#define HUYGENS_SCENE_BUFFERS_GLSL
#include "shared/scene_layout.h"
#include "shared/grating_layout.h"
#include "lib/scene_features.glsl"

// Triangles and nodes, the traversal's hot data, are uniform texel buffers of RGBA32UI
// texels (GpuScene::texelBindings): on lavapipe a texel fetch is one vector gather while
// a storage-buffer load loops over the SIMD lanes. loadTriangle / loadNode rebuild the
// shared structs (GpuTriangle: 3 texels, GpuBvhNode: kBvhNodeTexels).
layout(set = 0, binding = SCENE_BINDING + kSceneTriangleTexels) uniform usamplerBuffer triangleTexels;
layout(set = 0, binding = SCENE_BINDING + kSceneShading, scalar) readonly buffer ShadingBuffer { GpuTriangleShading triangleShading[]; };
layout(set = 0, binding = SCENE_BINDING + kSceneNodeTexels) uniform usamplerBuffer nodeTexels;
layout(set = 0, binding = SCENE_BINDING + kSceneMaterials, scalar) readonly buffer MaterialBuffer { GpuMaterial materials[]; };
layout(set = 0, binding = SCENE_BINDING + kSceneTextures, scalar) readonly buffer TextureBuffer { GpuTexture textures[]; };
layout(set = 0, binding = SCENE_BINDING + kSceneTexels, scalar) readonly buffer TexelBuffer { uint texels[]; };
layout(set = 0, binding = SCENE_BINDING + kSceneMaterialSpectra, scalar) readonly buffer SpectrumBuffer { GpuMaterialSpectrum materialSpectra[]; };
layout(set = 0, binding = SCENE_BINDING + kSceneEmissive, scalar) readonly buffer EmissiveBuffer { GpuEmissiveTriangle emissiveTriangles[]; };
layout(set = 0, binding = SCENE_BINDING + kScenePunctualLights, scalar) readonly buffer LightBuffer { GpuPunctualLight punctualLights[]; };
layout(set = 0, binding = SCENE_BINDING + kSceneGratings, scalar) readonly buffer GratingBuffer { GpuGrating materialGratings[]; };
layout(set = 0, binding = SCENE_BINDING + kSceneUpliftTable, scalar) readonly buffer UpliftBuffer { float upliftTable[]; };
layout(set = 0, binding = SCENE_BINDING + kSceneGratingPlanes, scalar) readonly buffer GratingPlaneBuffer { GpuGratingPlane gratingPlanes[]; };
layout(set = 0, binding = SCENE_BINDING + kSceneEnvironment, scalar) readonly buffer EnvironmentBuffer {
    GpuEnvironmentInfo environmentInfo;
    GpuEnvironmentTexel environmentTexels[];
};

GpuTriangle loadTriangle(uint index) {
    int base = int(3u * index);
    vec4 a = uintBitsToFloat(texelFetch(triangleTexels, base));
    vec4 b = uintBitsToFloat(texelFetch(triangleTexels, base + 1));
    vec4 c = uintBitsToFloat(texelFetch(triangleTexels, base + 2));
    GpuTriangle t;
    t.v0 = a.xyz;
    t.material = floatBitsToUint(a.w);
    t.edge1 = b.xyz;
    t.sourceIndex = floatBitsToUint(b.w);
    t.edge2 = c.xyz;
    t.flags = floatBitsToUint(c.w);
    return t;
}

GpuBvhNode loadNode(uint index) {
    int base = int(kBvhNodeTexels * index);
    GpuBvhNode n;
    n.minX = uintBitsToFloat(texelFetch(nodeTexels, base));
    n.minY = uintBitsToFloat(texelFetch(nodeTexels, base + 1));
    n.minZ = uintBitsToFloat(texelFetch(nodeTexels, base + 2));
    n.maxX = uintBitsToFloat(texelFetch(nodeTexels, base + 3));
    n.maxY = uintBitsToFloat(texelFetch(nodeTexels, base + 4));
    n.maxZ = uintBitsToFloat(texelFetch(nodeTexels, base + 5));
    n.child = texelFetch(nodeTexels, base + 6);
    return n;
}
#endif
