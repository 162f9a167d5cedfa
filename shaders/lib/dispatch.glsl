// Pixel of this invocation under the interleaved tile mapping of shared/dispatch.h.
#ifndef HUYGENS_DISPATCH_GLSL
#define HUYGENS_DISPATCH_GLSL
#include "shared/dispatch.h"

// Returns false for invocations past the image's right or bottom edge.
bool tilePixel(TileDispatch d, out uvec2 pixel) {
    uint tile = uint((uint64_t(gl_WorkGroupID.x) * uint64_t(d.tileStride)) % uint64_t(d.tileCount));
    uvec2 tileXY = uvec2(tile % d.tilesX, tile / d.tilesX);
    pixel = tileXY * kTileSize + gl_LocalInvocationID.xy;
    return all(lessThan(pixel, d.imageSize));
}
#endif
