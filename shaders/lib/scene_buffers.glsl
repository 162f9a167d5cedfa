// Scene storage buffers, declared once for every pass. Define SCENE_BINDING before
// including: the scene takes bindings SCENE_BINDING .. SCENE_BINDING+11 of set 0
// (GpuScene::bindings()).
#ifndef HUYGENS_SCENE_BUFFERS_GLSL
#define HUYGENS_SCENE_BUFFERS_GLSL
#include "shared/scene_layout.h"
#include "shared/grating_layout.h"
#include "lib/scene_features.glsl"

// Triangles and nodes, the traversal's hot data, are uniform texel buffers of RGBA32UI
// texels (GpuScene::texelBindings): on lavapipe a texel fetch is one vector gather while
// a storage-buffer load loops over the SIMD lanes. loadTriangle / loadNode rebuild the
// shared structs (GpuTriangle: 3 texels, GpuBvhNode: 4 texels).
layout(set = 0, binding = SCENE_BINDING + 0) uniform usamplerBuffer triangleTexels;
layout(set = 0, binding = SCENE_BINDING + 1, scalar) readonly buffer ShadingBuffer { GpuTriangleShading triangleShading[]; };
layout(set = 0, binding = SCENE_BINDING + 2) uniform usamplerBuffer nodeTexels;
layout(set = 0, binding = SCENE_BINDING + 3, scalar) readonly buffer MaterialBuffer { GpuMaterial materials[]; };
layout(set = 0, binding = SCENE_BINDING + 4, scalar) readonly buffer TextureBuffer { GpuTexture textures[]; };
layout(set = 0, binding = SCENE_BINDING + 5, scalar) readonly buffer TexelBuffer { uint texels[]; };
layout(set = 0, binding = SCENE_BINDING + 6, scalar) readonly buffer SpectrumBuffer { GpuMaterialSpectrum materialSpectra[]; };
layout(set = 0, binding = SCENE_BINDING + 7, scalar) readonly buffer EmissiveBuffer { GpuEmissiveTriangle emissiveTriangles[]; };
layout(set = 0, binding = SCENE_BINDING + 8, scalar) readonly buffer LightBuffer { GpuPunctualLight punctualLights[]; };
layout(set = 0, binding = SCENE_BINDING + 9, scalar) readonly buffer GratingBuffer { GpuGrating materialGratings[]; };
layout(set = 0, binding = SCENE_BINDING + 10, scalar) readonly buffer UpliftBuffer { float upliftTable[]; };
layout(set = 0, binding = SCENE_BINDING + 11, scalar) readonly buffer GratingPlaneBuffer { GpuGratingPlane gratingPlanes[]; };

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
    int base = int(4u * index);
    vec4 a = uintBitsToFloat(texelFetch(nodeTexels, base));
    vec4 b = uintBitsToFloat(texelFetch(nodeTexels, base + 1));
    vec4 c = uintBitsToFloat(texelFetch(nodeTexels, base + 2));
    vec4 d = uintBitsToFloat(texelFetch(nodeTexels, base + 3));
    GpuBvhNode n;
    n.min0 = a.xyz;
    n.index0 = floatBitsToUint(a.w);
    n.max0 = b.xyz;
    n.count0 = floatBitsToUint(b.w);
    n.min1 = c.xyz;
    n.index1 = floatBitsToUint(c.w);
    n.max1 = d.xyz;
    n.count1 = floatBitsToUint(d.w);
    return n;
}
#endif
