// The detector: a beam arriving at the camera is turned into the camera's frame, passes
// the optional linear polarizer, and its S0 per wavelength becomes linear Rec.709 with
// spectral MIS (lib/spectrum.glsl). Shared by the solve and final passes.
//
// The beams of a pixel's light paths are mutually incoherent, so at the detector their
// Stokes vectors add, and the measurement — linear in them — is taken once of the sum
// (DetectorSum): a path's light events share its wavelengths, and the polarizer and the
// colour-matching weights are applied once per path instead of once per beam.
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

// Whether a polarizer is in front of the detector (RenderOptions::polarizer, fixed for a
// renderer): without one, S0 is all the detector reads, and turning a beam into the
// camera's frame — which leaves S0 as it is — compiles out.
layout(constant_id = kDetectorPolarizerConstantId) const uint kDetectorPolarizer = 1u;

// Beams arriving at the camera, summed in its frame. heroOnly: those after a dispersive
// lobe, where only the hero wavelength has the path's direction (measured with
// collapseToHero's weights).
struct DetectorSum {
    mat4 all;       // column i: (S0, S1, S2, S3) of wavelength i
    mat4 heroOnly;
};

DetectorSum emptyDetectorSum() { return DetectorSum(mat4(0.0), mat4(0.0)); }

// Adds a beam; false (and nothing added) for a NaN or Inf beam: one must not poison a pixel.
bool addToDetector(inout DetectorSum sum, Beam beam, bool heroOnly, vec3 cameraRight) {
    if (kDetectorPolarizer != 0u) beamRotateTo(beam, cameraRight);
    mat4 s = beam.stokes;
    vec4 s0 = beamIntensity(beam);
    bool finite = kDetectorPolarizer != 0u
                      ? !(any(isnan(s[0])) || any(isnan(s[1])) || any(isnan(s[2])) || any(isnan(s[3])) ||
                          any(isinf(s[0])) || any(isinf(s[1])) || any(isinf(s[2])) || any(isinf(s[3])))
                      : !(any(isnan(s0)) || any(isinf(s0)));
    if (!finite) return false;
    if (heroOnly) sum.heroOnly += s;
    else sum.all += s;
    return true;
}

// The summed beams' linear Rec.709, at the path's wavelengths.
vec3 detectorRgb(DetectorSum sum, SpectralResponse response, TilePush tile) {
    if (kDetectorPolarizer != 0u && tile.polarizer != 0u) {
        mat4 m = muellerLinearPolarizer(tile.polarizerAngle_rad, tile.polarizerStrength);
        sum.all = mat4(m * sum.all[0], m * sum.all[1], m * sum.all[2], m * sum.all[3]);
        sum.heroOnly = mat4(m * sum.heroOnly[0], m * sum.heroOnly[1], m * sum.heroOnly[2], m * sum.heroOnly[3]);
    }
    vec4 all = vec4(sum.all[0].x, sum.all[1].x, sum.all[2].x, sum.all[3].x);
    vec4 hero = vec4(sum.heroOnly[0].x, sum.heroOnly[1].x, sum.heroOnly[2].x, sum.heroOnly[3].x);
    vec3 rgb = responseToRgb(response, all) + responseToRgb(heroOnlyResponse(response), hero);
    return !any(isnan(rgb)) && !any(isinf(rgb)) ? rgb : vec3(0.0);
}

// The share of unpolarized light the detector reads: 1, or the polarizer's M00. With it a
// source seen directly is measured as its spectrum's RGB (spectrum::emissionRgb) × this,
// the mean of what its beams would measure, without their colour noise.
float unpolarizedDetectorGain(TilePush tile) {
    if (kDetectorPolarizer == 0u || tile.polarizer == 0u) return 1.0;
    return muellerLinearPolarizer(tile.polarizerAngle_rad, tile.polarizerStrength)[0][0];
}

// One beam alone (valid = false, black, for a NaN or Inf beam).
vec3 measureBeam(Beam beam, SpectralResponse response, bool heroOnly, vec3 cameraRight, TilePush tile,
                 out bool valid) {
    DetectorSum sum = emptyDetectorSum();
    valid = addToDetector(sum, beam, heroOnly, cameraRight);
    return detectorRgb(sum, response, tile);
}
#endif
