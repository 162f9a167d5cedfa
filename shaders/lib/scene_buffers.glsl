// Scene storage buffers, declared once for every pass. Define SCENE_BINDING before
// including: the scene takes bindings SCENE_BINDING .. SCENE_BINDING+5 of set 0.
#ifndef HUYGENS_SCENE_BUFFERS_GLSL
#define HUYGENS_SCENE_BUFFERS_GLSL
#include "shared/scene_layout.h"

layout(set = 0, binding = SCENE_BINDING + 0, scalar) readonly buffer TriangleBuffer { GpuTriangle triangles[]; };
layout(set = 0, binding = SCENE_BINDING + 1, scalar) readonly buffer ShadingBuffer { GpuTriangleShading triangleShading[]; };
layout(set = 0, binding = SCENE_BINDING + 2, scalar) readonly buffer NodeBuffer { GpuBvhNode bvhNodes[]; };
layout(set = 0, binding = SCENE_BINDING + 3, scalar) readonly buffer MaterialBuffer { GpuMaterial materials[]; };
layout(set = 0, binding = SCENE_BINDING + 4, scalar) readonly buffer TextureBuffer { GpuTexture textures[]; };
layout(set = 0, binding = SCENE_BINDING + 5, scalar) readonly buffer TexelBuffer { uint texels[]; };
#endif
