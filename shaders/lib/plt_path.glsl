// What the PLT sample and solve passes share: the tile mapping, the random streams they
// must agree on, and how a path's next vertex is traced and recorded (the solve traces a
// mirror receiver's ray as the sample pass traces the mirror lobe: the same point, bit
// for bit, docs/resampling.md "Mirror receivers").
#ifndef HUYGENS_PLT_PATH_GLSL
#define HUYGENS_PLT_PATH_GLSL
#include "shared/plt_layout.h"
#include "lib/bvh.glsl"
#include "lib/environment.glsl"
#include "lib/materials/materials.glsl"
#include "lib/random.glsl"

// Workgroup w covers the w-th 8x8 block of the tile, in scan order (tiles are small, so
// lavapipe's contiguous thread blocks still mix rows). slot: the pixel's index in the tile.
bool tilePixel(TilePush tile, out uvec2 pixel, out uint slot) {
    uint blocksX = (tile.size.x + kTileSize - 1u) / kTileSize;
    uvec2 block = uvec2(gl_WorkGroupID.x % blocksX, gl_WorkGroupID.x / blocksX);
    uvec2 local = block * kTileSize + gl_LocalInvocationID.xy;
    pixel = tile.origin + local;
    slot = local.y * tile.size.x + local.x;
    return all(lessThan(local, tile.size));
}

// The stream both passes draw the wavelengths from (first number: the hero), so the
// solve pass sees the sample pass's wavelengths without storing them.
RandomStream pathStream(uvec2 pixel, uint sampleIndex, uint seed) {
    return randomStream(pixel, sampleIndex, seed ^ 0x5bd1e995u);
}
// The solve pass's own stream (light sampling).
RandomStream lightStream(uvec2 pixel, uint sampleIndex, uint seed) {
    return randomStream(pixel, sampleIndex, seed ^ 0x68e31da4u);
}

vec2 surfaceBarycentrics(SurfacePoint p) { return p.barycentrics; }
// A vertex's barycentrics as the path buffer keeps them (PathVertex.barycentrics).
uint packedBarycentrics(SurfacePoint p) { return packUnorm2x16(surfaceBarycentrics(p)); }

// Lifts a ray origin off the surface to the side it leaves by, scaled to the position's
// magnitude so large scenes do not self-intersect.
vec3 offsetRayOrigin(vec3 position, vec3 sideNormal) {
    float scale = 1e-4 * (1.0 + max(max(abs(position.x), abs(position.y)), abs(position.z)));
    return position + scale * sideNormal;
}

// The geometric normal on the side a direction leaves p by: the viewer's side, or the far
// side for a lobe that transmits.
vec3 leavingSide(SurfacePoint p, bool viewerInFront, bool transmits) {
    return viewerInFront == !transmits ? p.geometricNormal : -p.geometricNormal;
}

// The closest surface from p along `direction`, leaving by `side`: a path's next vertex.
Hit traceNext(vec3 position, vec3 side, vec3 direction) {
    Ray ray;
    ray.origin = offsetRayOrigin(position, side);
    ray.direction = direction;
    return traceClosest(ray, 1.0 / 0.0);
}
#endif
