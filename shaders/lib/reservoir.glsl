// Reservoirs of stored PLT beams (docs/resampling.md): the reservoir in registers, the
// target function, weighted streaming; their storage is lib/reservoir_storage.glsl.
#ifndef HUYGENS_RESERVOIR_GLSL
#define HUYGENS_RESERVOIR_GLSL
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_control_flow_attributes : require
#include "shared/resample_layout.h"
#include "lib/beam.glsl"
#include "lib/detector.glsl"
#include "lib/emission.glsl"
#include "lib/environment.glsl"
#include "lib/materials/materials.glsl"
#include "lib/punctual_lights.glsl"
#include "lib/spectrum.glsl"

struct Reservoir {
    ReservoirHeader h;
    Beam beams[kMaxStoredBeams];
    uint heroMask;  // bit k: beam k lives on the hero wavelength only
};

// The layer this pass handles (shared/resample_layout.h), or kLayersBoth.
layout(constant_id = kReservoirLayerConstantId) const uint kReservoirLayer = kLayersBoth;

uint sampleKind(ReservoirHeader h) { return h.info & 3u; }
uint beamCount(ReservoirHeader h) { return (h.info >> kSampleBeamCountShift) & 15u; }
uint sampleAge(ReservoirHeader h) { return (h.info >> kSampleAgeShift) & 255u; }
bool sampleRough(ReservoirHeader h) { return (h.info & kSampleRough) != 0u; }
bool isLightSample(ReservoirHeader h) { return (h.info & kSampleLight) != 0u; }
// Whether the reservoir's sample, if it has one, is a light sample: known at compile time
// in a pass of one layer (the direct layer holds light samples alone, the indirect none).
bool holdsLightSample(ReservoirHeader h) {
    return kReservoirLayer == kLayersBoth ? isLightSample(h) : kReservoirLayer == kLayerDirect;
}
// Beam slots a reservoir of this pass's layer may fill: 1 in the direct layer.
uint beamSlots() { return kReservoirLayer == kLayerDirect ? 1u : kMaxStoredBeams; }
uint sampleInfo(uint kind, bool rough, uint beams, uint age) {
    return kind | (rough ? kSampleRough : 0u) | (beams << kSampleBeamCountShift) | (min(age, 255u) << kSampleAgeShift);
}

Reservoir emptyReservoir() {
    Reservoir r;
    r.h.x1 = vec3(0.0);
    r.h.n1 = 0u;
    r.h.x2 = vec3(0.0);
    r.h.n2 = 0u;
    r.h.W = 0.0;
    r.h.M = 0.0;
    r.h.heroU = 0.0;
    r.h.info = kSampleNone;
    r.h.material = kInvalidIndex;
    r.h.targetValue = 0.0;
    r.h.depth = 0.0;
    r.h.x2Triangle = kInvalidIndex;
    r.heroMask = 0u;
    return r;
}

// Direction the stored beams travel: from x2 toward x1.
vec3 sampleDirection(ReservoirHeader h) {
    return sampleKind(h) == kSampleDirectional ? -h.x2 : normalize(h.x1 - h.x2);
}

// A light sample's coherence where it leaves its source (kind: kSampleSurface,
// kSamplePointLight or kSampleDirectional; light: the punctual light or
// kEnvironmentLight; emitter: the emissive triangle; environmentPdf: the environment
// sampler's density toward a directional sample of it).
Coherence lightSourceCoherence(uint kind, uint light, uint emitter, float environmentPdf) {
    if (kind == kSampleSurface) return coherenceFromAreaSource(triangleArea(emitter));
    if (sceneHas(kSceneFeaturePunctualLights) && kind == kSamplePointLight) return coherenceFromPointSource();
    if (hasEnvironment() && light == kEnvironmentLight) return environmentCoherence(environmentPdf);
    return coherenceFromDistantSource(kSunSolidAngle_sr);  // a directional light: the sun
}

// A sample as the target function weighs it (targetAt): the header and the incident
// intensity of its beams — for the spatial pass's neighbours, of which it keeps one.
struct TargetSource {
    ReservoirHeader h;
    vec4 incident;  // incidentIntensity, or a light sample's lightIncidentIntensity
};

// (Defined below: loading a TargetSource weighs a light sample as targetSourceOf does.)
vec4 lightIncidentIntensity(ReservoirHeader h);

// What one beam's S0 adds to incidentIntensity: a hero-only beam its hero lane alone.
vec4 incidentOfBeam(vec4 s0, bool heroOnly) {
    s0 = max(s0, vec4(0.0));
    return heroOnly ? vec4(s0.x, 0.0, 0.0, 0.0) : s0;
}

#include "lib/reservoir_storage.glsl"

// Beam k of the reservoir, read by selects over the slots: read at an index that is not a
// constant, lavapipe would keep the reservoir's beams in scratch memory
// (docs/performance.md "Constant tables on lavapipe").
Beam storedBeam(Reservoir r, uint k) {
    Beam b = r.beams[0];
    [[unroll]] for (uint slot = 1u; slot < kMaxStoredBeams; ++slot)
        if (slot == k) b = r.beams[slot];
    return b;
}

// Adds a beam arriving along the sample's direction. Past the last slot beams are folded
// into it: their Stokes vectors add (incoherent superposition, exact for intensity and
// polarization) and the slot keeps the coherence of the stronger part (an approximation,
// docs/resampling.md).
// The slots are written and read at constant indices (unrolled selects): lavapipe keeps
// an array indexed by a varying value in scratch memory (docs/performance.md "Constant
// tables on lavapipe"), which made the beam loops most of the spatial pass.
void addStoredBeam(inout Reservoir r, Beam b, bool heroOnly, uint beamsPerPixel) {
    uint count = beamCount(r.h);
    if (count < beamsPerPixel) {
        [[unroll]] for (uint k = 0u; k < kMaxStoredBeams; ++k)
            if (k == count) r.beams[k] = b;
        if (heroOnly) r.heroMask |= 1u << count;
        r.h.info = (r.h.info & ~(15u << kSampleBeamCountShift)) | ((count + 1u) << kSampleBeamCountShift);
        return;
    }
    uint last = beamsPerPixel - 1u;
    Beam folded = storedBeam(r, last);
    beamRotateTo(b, folded.frame.tangent);
    vec4 before = beamIntensity(folded);
    bool keepOld = dot(before, vec4(1.0)) >= dot(beamIntensity(b), vec4(1.0));
    if (!keepOld) folded.coherence = b.coherence;
    // A hero-only beam folded with a full-spectrum one keeps only its hero lane alive.
    if (heroOnly && (r.heroMask & (1u << last)) == 0u) b.stokes[1] = b.stokes[2] = b.stokes[3] = vec4(0.0);
    for (uint i = 0u; i < 4u; ++i) folded.stokes[i] += b.stokes[i];
    [[unroll]] for (uint k = 0u; k < kMaxStoredBeams; ++k)
        if (k == last) r.beams[k] = folded;
}

// ---- the target function ----------------------------------------------------------------

// A light sample's emission at its source as lib/spectrum.glsl emissionSpectrum takes it
// (coefficients xyz, scale w): an area light's at its point x2 (emitter: the emissive
// triangle, GPU order), a punctual light's (light: its index), or the environment's along
// x2 (light: kEnvironmentLight). A spectrum, not values: the final pass reads light
// samples at the receiver's own wavelengths (docs/resampling.md "Wavelengths"), several
// sets of them. kind: kSampleSurface, kSamplePointLight or kSampleDirectional.
vec4 lightSourceSpectrum(uint kind, uint emitter, uint light, vec3 x2) {
    if (kind == kSampleSurface) {
        uint material = loadTriangle(emitter).material;
        if (!hasEmissiveTexture(material)) return materialSpectra[material].emission;
        return surfaceEmission(material, surfaceAt(emitter, barycentricsOf(emitter, x2)).texCoords);
    }
    // x2 of a directional sample is the direction toward it.
    if (hasEnvironment() && kind == kSampleDirectional && light == kEnvironmentLight) return environmentEmission(x2);
    if (!sceneHas(kSceneFeaturePunctualLights)) return vec4(0.0);  // no sample of another kind is left
    GpuPunctualLight l = punctualLights[light];
    return vec4(l.spectrum, l.spectrumScale);
}
// What of a light sample's emission depends on the receiver x1: a point light's falloff
// (inverse square, spot cone); 1 for every other kind.
float lightSampleFalloff(uint kind, uint light, vec3 x1) {
    if (!sceneHas(kSceneFeaturePunctualLights) || kind != kSamplePointLight) return 1.0;
    return punctualFalloff(punctualLights[light], x1);
}
// The emission arriving at the receiver x1: the source's, its scale × the falloff.
vec4 lightSampleSpectrum(uint kind, uint emitter, uint light, vec3 x2, vec3 x1) {
    vec4 source = lightSourceSpectrum(kind, emitter, light, x2);
    source.w *= lightSampleFalloff(kind, light, x1);
    return source;
}
vec4 reservoirLightSpectrum(ReservoirHeader h, vec3 x1) {
    return lightSampleSpectrum(sampleKind(h), h.x2Triangle, h.n2, h.x2, x1);
}

// What the reservoir's receiver x1 looks like (for the target and the final scatter).
// "Camera" is where its light goes: the eye, or x1 for a mirror receiver
// (lib/mirror_receiver.glsl).
struct Receiver {
    vec3 position;
    vec3 normal;    // shading normal toward the camera
    vec3 side;      // geometric normal toward the camera
    vec3 toCamera;
    uint material;  // | kMirrorReceiverFlag for a mirror receiver
    PltMaterial bsdf;
};

// The receiver at a surface point of material `bsdf`, seen from `viewer`.
Receiver receiverFrom(SurfacePoint p, PltMaterial bsdf, vec3 viewer) {
    Receiver rc;
    rc.position = p.position;
    rc.toCamera = normalize(viewer - p.position);
    bool front = dot(p.geometricNormal, rc.toCamera) > 0.0;
    rc.normal = front ? p.shadingNormal : -p.shadingNormal;
    rc.side = front ? p.geometricNormal : -p.geometricNormal;
    rc.material = p.material;
    rc.bsdf = bsdf;
    return rc;
}

// The receiver at a point of a triangle, seen from `viewer`.
Receiver receiverOn(uint triangle, vec2 barycentrics, vec3 viewer) {
    SurfacePoint p = surfaceAt(triangle, barycentrics);
    return receiverFrom(p, pltMaterial(p), viewer);
}

// The way from the receiver to the eye: straight, or (a mirror receiver's) through x1's
// mirror, whose Mueller operator depends on the beam's coherence and so is applied to
// each resolved beam. Only the final pass resolves mirror receivers
// (HUYGENS_RESOLVES_MIRROR_RECEIVERS): every other pass compiles the straight way alone.
struct ViewPath {
    vec3 eye;
    bool throughMirror;
    Receiver mirror;  // x1, seen from the eye
};

ViewPath straightView(vec3 eye) {
    ViewPath v;
    v.eye = eye;
    v.throughMirror = false;
    return v;
}

// A beam leaving the receiver at `from` toward its camera, carried to the eye.
void propagateToEye(inout Beam beam, vec3 from, ViewPath view, vec4 lambda_nm) {
#ifdef HUYGENS_RESOLVES_MIRROR_RECEIVERS
    if (view.throughMirror) {
        beamPropagate(beam, distance(from, view.mirror.position));
        interfaceMirrorApply(beam, view.mirror.bsdf, view.mirror.normal, view.mirror.toCamera, lambda_nm);
        from = view.mirror.position;
    }
#endif
    beamPropagate(beam, distance(from, view.eye));
}

// The intensity S0 the reservoir's beams bring to x1, summed over the beams, per
// wavelength lane (a hero-only beam's other lanes left out): all the target function
// reads of a path sample's beams, so candidates can be weighed without loading or moving
// their beams (lib/reservoir_storage.glsl loadTargetSourceFrom).
vec4 incidentIntensity(Reservoir r) {
    vec4 sum = vec4(0.0);
    [[unroll]] for (uint k = 0u; k < kMaxStoredBeams; ++k) {
        if (k >= beamSlots() || k >= beamCount(r.h)) break;
        sum += incidentOfBeam(beamIntensity(r.beams[k]), (r.heroMask & (1u << k)) != 0u);
    }
    return sum;
}

// Light samples are measured at the receiver's wavelengths (final.comp), so their target
// must not depend on the wavelengths they were drawn with: it takes fixed ones.
WavelengthSample targetWavelengths(ReservoirHeader h, bool light) { return sampleWavelengths(light ? 0.5 : h.heroU); }

// A light sample's S0 at the target's wavelengths as it leaves its source: its target at
// any receiver is this × the falloff there × the receiver's response. Weighed once per
// sample, not at every receiver it is tried at.
vec4 lightIncidentIntensity(ReservoirHeader h) {
    return emissionSpectrum4(lightSourceSpectrum(sampleKind(h), h.x2Triangle, h.n2, h.x2),
                             targetWavelengths(h, true).lambda_nm);
}

// What the target reads of the reservoir's beams (`light`: a light sample's, its source's).
vec4 incidentOf(Reservoir r, bool light) { return light ? lightIncidentIntensity(r.h) : incidentIntensity(r); }

TargetSource targetSourceOf(Reservoir r) { return TargetSource(r.h, incidentOf(r, holdsLightSample(r.h))); }

// p̂ of a sample (header h; `incident` as incidentIntensity or lightIncidentIntensity
// give it) arriving at the receiver from `toSample`: Σ S0 over live wavelengths
// (kTargetIncident), or after x1's non-delta scatter toward the camera (kTargetResponse).
// 0 when the sample is below x1's surface. `light`: whether it is a light sample, for
// callers that know it at compile time.
float targetAt(ReservoirHeader h, vec4 incident, vec3 toSample, Receiver rc, uint target, bool light) {
    if (sampleKind(h) == kSampleNone || (light && beamCount(h) == 0u)) return 0.0;
    if (dot(toSample, rc.side) <= 0.0 || dot(toSample, rc.normal) <= 0.0) return 0.0;
    WavelengthSample wl = targetWavelengths(h, light);
    // The response is x1's f · cos for unpolarized light (an approximation is enough for
    // a target: any positive function that all passes agree on keeps the estimate unbiased).
    vec4 response = target == kTargetResponse ? materialEvaluate(rc.bsdf, rc.normal, rc.toCamera, toSample, wl.lambda_nm)
                                              : vec4(1.0);
    vec4 s0 = light ? incident * lightSampleFalloff(sampleKind(h), h.n2, rc.position) : incident;
    float sum = dot(max(s0 * response, vec4(0.0)), vec4(1.0));
    return (isnan(sum) || isinf(sum)) ? 0.0 : sum;
}
// p̂ of the reservoir's sample at its receiver.
float targetOf(Reservoir r, Receiver rc, uint target, bool light) {
    if (sampleKind(r.h) == kSampleNone) return 0.0;
    return targetAt(r.h, incidentOf(r, light), -sampleDirection(r.h), rc, target, light);
}

// One beam at the receiver: through its non-delta lobes when `scatter` (else leaving it
// as it is), to the eye, measured. Each inlined copy is a scatter's code: the final pass
// resolves light samples and path samples through one.
vec3 measureFromReceiver(Beam beam, WavelengthSample wl, bool heroOnly, bool scatter, Receiver rc, ViewPath view,
                         vec3 cameraRight, TilePush tile, inout uint invalid) {
    vec4 base;
    if (scatter) materialApplyScatter(beam, rc.bsdf, rc.normal, rc.toCamera, wl.lambda_nm, 1.0, base);
    propagateToEye(beam, rc.position, view, wl.lambda_nm);
    bool valid;
    vec3 rgb = measureBeam(beam, spectralResponse(wl), heroOnly, cameraRight, tile, valid);
    if (!valid) ++invalid;
    return rgb;
}

// A source of known spectrum (`emission`, as lightSampleSpectrum gives it) × `weight`,
// measured at `sets` stratified wavelength sets of the pixel's hero number heroU
// (docs/resampling.md "Wavelengths"): a beam along `direction` with `coherence`, through
// the receiver's non-delta lobes when `scatter` (else leaving rc.position as it is), to
// the camera.
vec3 measureSourceSets(vec4 emission, float weight, vec3 direction, Coherence coherence, bool scatter, uint sets,
                       Receiver rc, float heroU, ViewPath view, vec3 cameraRight, TilePush tile, inout uint invalid) {
    vec3 rgb = vec3(0.0);
    [[dont_unroll]] for (uint set = 0u; set < sets; ++set) {
        WavelengthSample wl = sourceWavelengths(heroU, set, sets);
        Beam beam = sourceBeam(emissionSpectrum4(emission, wl.lambda_nm) * weight, direction, coherence);
        rgb += measureFromReceiver(beam, wl, false, scatter, rc, view, cameraRight, tile, invalid) / float(sets);
    }
    return rgb;
}

// A light sample arriving at the receiver (`arriving`: its direction and coherence at x1),
// through x1's non-delta lobes to the camera, at kLightSampleSpectra wavelength sets.
// Shared by plt's NEE at x1 (solve) and the direct layer's resolve (final).
vec3 measureLightSample(vec4 emission, Beam arriving, float weight, Receiver rc, float heroU, ViewPath view,
                        vec3 cameraRight, TilePush tile, inout uint invalid) {
    return measureSourceSets(emission, weight, arriving.frame.direction, arriving.coherence, true, kLightSampleSpectra,
                             rc, heroU, view, cameraRight, tile, invalid);
}

// ---- streaming ----------------------------------------------------------------------------

// The running state of one merge: Σ w, Σ M, the chosen source.
struct Merge {
    float weightSum;
    float M;
    int chosen;  // source index; -1: none yet
};

Merge beginMerge() { return Merge(0.0, 0.0, -1); }

// Streams source `index` with resampling weight w = p̂_r(y)·W·M·|J| (docs/resampling.md
// "Merging reservoirs"); returns true when it becomes the chosen sample. Non-finite
// weights never enter.
bool streamSource(inout Merge merge, int index, float w, float u) {
    if (!(w > 0.0) || isinf(w) || isnan(w)) return false;
    merge.weightSum += w;
    if (u * merge.weightSum < w) {
        merge.chosen = index;
        return true;
    }
    return false;
}

// W of the chosen sample: Σw / (normalization · p̂(y)); 0 for an empty merge.
float contributionWeight(Merge merge, float normalization, float chosenTarget) {
    float W = merge.weightSum / (normalization * chosenTarget);
    return (merge.chosen >= 0 && chosenTarget > 0.0 && normalization > 0.0 && !isnan(W) && !isinf(W)) ? W : 0.0;
}
#endif
