// Mirror receivers (docs/resampling.md "Mirror receivers"): where the visible point x1 is
// a smooth mirror whose reflection outweighs its base, the pixel's reservoirs live at the
// point x1's mirror sees, x_m; the final pass carries what they resolve back through the
// mirror to the camera. The solve pass decides and writes a MirrorTexel per pixel; the
// temporal, spatial and final passes read it.
#ifndef HUYGENS_MIRROR_RECEIVER_GLSL
#define HUYGENS_MIRROR_RECEIVER_GLSL
#include "shared/dispatch.h"
#include "shared/resample_layout.h"
#include "lib/reservoir.glsl"

layout(buffer_reference, scalar, buffer_reference_align = 4) buffer MirrorTexelRef { MirrorTexel texel; };

#define mirrorReceiversOn(rs) (sceneHas(kSceneFeatureMirrors) && (rs).mirrorTexels != 0ul)

MirrorTexel loadMirrorTexel(ResampleConstants rs, uint pixel) {
    if (!mirrorReceiversOn(rs)) return MirrorTexel(kInvalidIndex, 0u);
    return MirrorTexelRef(rs.mirrorTexels + uint64_t(pixel) * 8ul).texel;
}

void storeMirrorTexel(ResampleConstants rs, uint pixel, MirrorTexel texel) {
    if (mirrorReceiversOn(rs)) MirrorTexelRef(rs.mirrorTexels + uint64_t(pixel) * 8ul).texel = texel;
}

// The mirror tiles (shared/resample_layout.h MirrorTilesHeader): the header, a mark per
// tile, then the listed tiles.
layout(buffer_reference, scalar, buffer_reference_align = 4) buffer MirrorTilesRef {
    MirrorTilesHeader header;
    uint words[];
};

// Lists the scan-order tile of `pixel` for the final pass's mirror dispatch, once.
void markMirrorTile(ResampleConstants rs, TileDispatch d, uvec2 pixel) {
    MirrorTilesRef t = MirrorTilesRef(rs.mirrorTiles);
    uint tile = (pixel.y / kTileSize) * d.tilesX + pixel.x / kTileSize;
    if (atomicOr(t.words[tile], 1u) == 0u) t.words[d.tileCount + atomicAdd(t.header.groupsX, 1u)] = tile;
}

// The pixel of this invocation in the mirror dispatch: workgroup w renders listed tile w.
bool mirrorTilePixel(ResampleConstants rs, TileDispatch d, out uvec2 pixel) {
    uint tile = MirrorTilesRef(rs.mirrorTiles).words[d.tileCount + gl_WorkGroupID.x];
    pixel = uvec2(tile % d.tilesX, tile / d.tilesX) * kTileSize + gl_LocalInvocationID.xy;
    return all(lessThan(pixel, d.imageSize));
}

// Whether x1's light is resampled behind its mirror: a smooth or nearly smooth interface
// (α ≤ kMirrorMaxAlpha; no clear coat, no refraction or grating) whose coherent mirror
// reflects at least as much as its glossy lobe and its base together, at three
// wavelengths across the visible (the film taken as incoherent: the
// rule must not flicker with the frame's wavelengths). Deterministic per pixel, so that
// the receiver stays put from frame to frame.
bool mirrorReceives(PltMaterial m, vec3 n, vec3 toViewer) {
    if (!(isCoated(m) || isConductor(m)) || !hasBaseInterface(m) || m.alpha > kMirrorMaxAlpha || m.coat > 0.0)
        return false;
    float cosView = max(dot(n, toViewer), 1e-4);
    float mirror = 0.0, rest = 0.0;
    for (uint i = 0u; i < 3u; ++i) {
        float lambda_nm = 450.0 + 100.0 * float(i);
        float specular = interfaceReflectance(m, cosView, lambda_nm);
        float coherentShare = mirrorFraction(m, cosView, cosView, lambda_nm);
        mirror += specular * coherentShare;
        rest += specular * (1.0 - coherentShare);  // the glossy lobe
        if (hasDiffuseBase(m)) rest += (1.0 - specular) * sigmoidPolynomial(m.reflectance, lambda_nm);
    }
    return mirror >= rest;
}

// Whether a point of this material can be a mirror receiver: not glass (a receiver would
// need the media of both sides) and no grating. A mirror seen in a mirror can: the paths
// through both are measured per pixel. Decided per material so that it stays put.
bool mirrorReceiverMaterial(uint material) {
    bool glass = sceneHas(kSceneFeatureTransmission) && materials[material].transmission > 0.0;
    bool grating = sceneHas(kSceneFeatureGrating) && materialGratings[material].profile != kGratingProfileNone;
    return !glass && !grating;
}

// Reuse compares receivers' depths: a visible point's view depth, a mirror receiver's
// distance from the camera's origin (its view depth may be behind the camera).
float receiverDepth(vec3 position, uint material, vec3 cameraOrigin, float viewDepth) {
    return (material & kMirrorReceiverFlag) != 0u ? distance(position, cameraOrigin) : viewDepth;
}
#endif
