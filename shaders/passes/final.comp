#version 460
// Final pass (docs/resampling.md): each layer's selected sample's beams go through the
// non-delta scatter at x1 toward the detector, are measured and weighted by the reservoir's
// contribution weight W, and are added to what the solve pass measured directly
// (emission at x1 and the paths through x1's delta lobes). A mirror receiver's beams
// scatter toward x1 and reach the detector through x1's mirror, with the receiver's own
// emission (docs/resampling.md "Mirror receivers").
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_scalar_block_layout : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#extension GL_EXT_control_flow_attributes : require

#define SCENE_BINDING kFinalSceneBinding
#define HUYGENS_RESOLVES_MIRROR_RECEIVERS
#include "shared/frame_layout.h"
#include "shared/resample_layout.h"
#include "shared/plt_layout.h"
#include "lib/detector.glsl"
#include "lib/dispatch.glsl"
#include "lib/reservoir_shift.glsl"
#include "lib/resample_pass.glsl"

layout(local_size_x = kTileSize, local_size_y = kTileSize) in;

layout(set = 0, binding = kFinalRadianceBinding, scalar) buffer RadianceBuffer { vec4 radiance[]; };

// Which pixels this pipeline resolves (shared/resample_layout.h): the plain one compiles
// the mirror code out and leaves mirror pixels to the mirror one, dispatched over the
// tiles that hold them.
layout(constant_id = kFinalPixelsConstantId) const uint kFinalPixels = kFinalPlainPixels;

// The contribution of one reservoir's sample, measured at the camera (W not applied).
// Light samples are measured at this pixel's own wavelengths (the solve pass's stream)
// and more stratified sets, as measureLightSample does for plt's NEE: the reservoir
// resamples only where on the lights, and the colour noise of direct light falls like
// plt's instead of being frozen into the reused sample. Path samples' beams keep their
// wavelengths. Both go through one loop: one inlined scatter, one way to the eye.
vec3 resolve(Reservoir r, Receiver rc, ViewPath view, uvec2 pixel, inout uint invalid) {
    bool light = isLightSample(r.h);
    RandomStream pathRng = pathStream(pixel, tile.sampleIndex, frame.seed);
    float heroU = nextRandom(pathRng);
    vec4 emission = light ? reservoirLightSpectrum(r.h, rc.position) : vec4(0.0);
    uint count = light ? kLightSampleSpectra : beamCount(r.h);
    vec3 rgb = vec3(0.0);
    for (uint k = 0u; k < count; ++k) {
        WavelengthSample wavelengths = light ? sourceWavelengths(heroU, k, count) : sampleWavelengths(r.h.heroU);
        Beam beam = storedBeam(r, light ? 0u : k);
        if (light) beam = sourceBeam(emissionSpectrum4(emission, wavelengths.lambda_nm), beam.frame.direction, beam.coherence);
        bool heroOnly = !light && (r.heroMask & (1u << k)) != 0u;
        rgb += measureFromReceiver(beam, wavelengths, heroOnly, true, rc, view, frame.worldFromCamera[0].xyz, tile,
                                   invalid) /
               float(light ? count : 1u);
    }
    return rgb;
}

void main() {
    uvec2 pixel;
    bool mirrorDispatch = kFinalPixels == kFinalMirrorPixels;
    if (!(mirrorDispatch ? mirrorTilePixel(resampling, frame.dispatch, pixel) : tilePixel(frame.dispatch, pixel))) return;
    uint index = pixel.y * frame.dispatch.imageSize.x + pixel.x;
    MirrorTexel mirror = loadMirrorTexel(resampling, index);
    if ((mirror.triangle != kInvalidIndex) != mirrorDispatch) return;  // the other pipeline's pixel
    if (!mirrorDispatch) mirror = MirrorTexel(kInvalidIndex, 0u);      // compiles the mirror code out
    Receiver rc;
    float unusedDepth;
    if (!pixelReceiverAt(index, mirror, rc, unusedDepth)) return;
    vec3 rgb = vec3(0.0);
    uint invalid = 0u;
    ViewPath view = straightView(cameraPosition(rc.position));
    if (mirror.triangle != kInvalidIndex) {
        GBufferTexel g = gbuffer[index];
        view.eye = cameraPosition(g.position);
        view.throughMirror = true;
        view.mirror = receiverAt(g, view.eye);
        // The receiver's own emission toward x1, seen through the mirror in every frame
        // (the solve leaves the path's hit of it out), as the solve measures x1's.
        SurfacePoint p = surfaceAt(mirror.triangle, unpackUnorm2x16(mirror.barycentrics));
        if (rc.bsdf.emission.w > 0.0 && dot(p.geometricNormal, rc.toCamera) > 0.0) {
            RandomStream pathRng = pathStream(pixel, tile.sampleIndex, frame.seed);
            rgb += measureSourceSets(rc.bsdf.emission, 1.0, rc.toCamera, coherenceFromAreaSource(triangleArea(p.triangle)),
                                     false, kEmissionSpectra, rc, nextRandom(pathRng), view, frame.worldFromCamera[0].xyz,
                                     tile, invalid);
        }
    }
    for (uint layer = 0u; layer < kReservoirLayers; ++layer) {
        ReservoirStore store = tile.resample == kFinalFromSpatial ? spatialStore(resampling, layer)
                                                                  : currentStore(resampling, layer);
        Reservoir r = loadFrom(store, index);
        if (sampleKind(r.h) != kSampleNone && r.h.W > 0.0) rgb += resolve(r, rc, view, pixel, invalid) * r.h.W;
    }
    if (invalid > 0u) atomicAdd(stats.invalidBeams, invalid);
    radiance[index].rgb += rgb;
}
