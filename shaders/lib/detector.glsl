// The detector: a beam arriving at the camera is turned into the camera's frame, passes
// the optional linear polarizer, and its S0 per wavelength becomes linear Rec.709 with
// spectral MIS (lib/spectrum.glsl). Shared by the solve and final passes.
#ifndef HUYGENS_DETECTOR_GLSL
#define HUYGENS_DETECTOR_GLSL
#include "shared/plt_layout.h"
#include "lib/beam.glsl"
#include "lib/spectrum.glsl"

// A source's own spectrum (emission seen directly, a light sample's emission) is known
// at every wavelength, so it is measured at several stratified wavelength sets — the
// rotations u + k / sets of the path's hero number — instead of at the path's four
// only: the colour noise of bright emitters would dominate a 1-spp frame.
const uint kEmissionSpectra = 16u;    // emission seen directly: a few multiplies each
const uint kLightSampleSpectra = 4u;  // a light sample through x1's diffuse scatter
WavelengthSample sourceWavelengths(float heroU, uint set, uint sets) {
    return sampleWavelengths(fract(heroU + float(set) / float(sets)));
}

// heroOnly: after a dispersive lobe only the hero wavelength has the path's direction.
// valid = false (and black) for a NaN or Inf beam: one must not poison a pixel.
vec3 measureBeam(Beam beam, WavelengthSample wavelengths, bool heroOnly, vec3 cameraRight, TilePush tile,
                 out bool valid) {
    beamRotateTo(beam, cameraRight);
    if (tile.polarizer != 0u) {
        mat4 m = muellerLinearPolarizer(tile.polarizerAngle_rad, tile.polarizerStrength);
        beamApply(beam, m, m, m, m);
    }
    vec3 rgb = spectrumToRgb(heroOnly ? collapseToHero(wavelengths) : wavelengths, beamIntensity(beam));
    valid = !any(isnan(rgb)) && !any(isinf(rgb));
    return valid ? rgb : vec3(0.0);
}
#endif
