// How image passes map workgroups to 8x8 pixel tiles.
//
// Lavapipe gives each of its threads one contiguous block of workgroup ids. With tiles in
// scan order, a thread whose block is empty sky finishes at once while another gets all
// the geometry. Workgroup w therefore renders tile (w * stride) mod tileCount, with stride
// coprime to tileCount and near tileCount / golden ratio: a bijection whose contiguous
// blocks are spread over the whole image. On GPUs it costs one multiply.
#ifndef HUYGENS_DISPATCH_H
#define HUYGENS_DISPATCH_H
#include "host_device.h"

HD_BEGIN_NAMESPACE

HD_CONST(uint, kTileSize, 8u);  // pixels per tile side = workgroup size

struct TileDispatch {
    uvec2 imageSize;   // pixels
    uint tilesX;       // tiles per row
    uint tileCount;    // tilesX * tilesY = workgroups dispatched
    uint tileStride;   // coprime with tileCount (1: scan order)
    uint pad0;
    uint pad1;
    uint pad2;
};
HD_CHECK_SIZE(TileDispatch, 32);

HD_END_NAMESPACE
#endif
