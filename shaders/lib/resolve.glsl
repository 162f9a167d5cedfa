// Resolving a reservoir (docs/resampling.md "Final pass"): its sample's beams through the
// receiver's non-delta scatter to the detector, measured and weighted by W, added to the
// pixel's radiance. The spatial pass resolves the samples it chooses; the final pass the
// mirror pixels' and, in temporal mode, every pixel's.
#ifndef HUYGENS_RESOLVE_GLSL
#define HUYGENS_RESOLVE_GLSL
#include "shared/plt_layout.h"
#include "shared/resample_layout.h"
#include "lib/detector.glsl"
#include "lib/resample_pass.glsl"

layout(set = 0, binding = kResolvedRadianceBinding, scalar) buffer RadianceBuffer { vec4 radiance[]; };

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

// W · the contribution of the reservoir's sample, where it has one.
vec3 resolveWeighted(Reservoir r, Receiver rc, ViewPath view, uvec2 pixel, inout uint invalid) {
    return sampleKind(r.h) != kSampleNone && r.h.W > 0.0 ? resolve(r, rc, view, pixel, invalid) * r.h.W : vec3(0.0);
}
#endif
